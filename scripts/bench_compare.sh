#!/usr/bin/env bash
# Two builds of examples/bench_step side by side (issue 20): per case,
# callgrind's instructions inside MachineModel::do_step per doStep (exact,
# the figure to compare on a shared machine) and the wall-clock median of
# REPEATS runs, old then new in turn so that both see the same load.
#
#   scripts/bench_compare.sh OLD_BENCH NEW_BENCH [REPEATS]
#
# OLD_BENCH, NEW_BENCH: bench_step binaries (e.g. a worktree of the old
# commit built with `--target-dir`, the same examples/bench_step.rs copied
# in so both run the same cases). Prints a markdown table.
set -euo pipefail
old=$1
new=$2
repeats=${3:-9}
cases="table:0.0001 table:0.001 off:0.0001 off:0.001 mean:0.0001 mean:0.001 pistons:0.0001"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# instructions per doStep of one case: callgrind counts only inside do_step
count() {
    local bin=$1 mode=$2 h=$3 out="$tmp/cg.out"
    valgrind --tool=callgrind --callgrind-out-file="$out" \
        --toggle-collect='*MachineModel*do_step*' "$bin" 1 "$mode" "$h" >"$tmp/cg.txt" 2>/dev/null
    local ir steps
    ir=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1; exit}')
    steps=$(awk 'NR == 3 {print $5}' "$tmp/cg.txt")
    echo $((ir / steps))
}

# one line of bench_step's output for a case: us per doStep, steps/rev,
# rhs/step, beta_end
timing() {
    "$1" "$repeats" "$2" "$3" | awk 'NR == 3 {print $3, $6, $7, $8}'
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| step [s] | pulsation | old: instructions per doStep | new: instructions per doStep | ratio | old: us per doStep | new: us per doStep | old / new steps per rev | old / new rhs per step | old / new beta_end [deg] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for c in $cases; do
    mode=${c%%:*}
    h=${c##*:}
    io=$(count "$old" "$mode" "$h")
    in=$(count "$new" "$mode" "$h")
    read -r to so ro bo <<<"$(timing "$old" "$mode" "$h")"
    read -r tn sn rn bn <<<"$(timing "$new" "$mode" "$h")"
    ratio=$(awk -v a="$io" -v b="$in" 'BEGIN {printf "%.2f", a / b}')
    echo "| $h | $mode | $io | $in | $ratio | $to | $tn | $so / $sn | $ro / $rn | $bo / $bn |"
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
