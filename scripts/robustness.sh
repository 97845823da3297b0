#!/usr/bin/env bash
# Robustness checks of the built FMUs (issue 3), run by scripts/test.sh after
# `cargo xtask build-fmus`:
#
#  1. tests/robustness/fmu_driver.c, a C importer that dlopens the FMU's
#     shared library from an unpacked FMU (path with a space, 'ü' and '%'):
#     1000 instances alive at once; 8 threads vs serial runs, bit-exact;
#     10,000 instantiate/initialize/step/free cycles with bounded RSS;
#     50 dlopen/dlclose rounds (library unmapped each time); the
#     call-sequence smoke matrix (illegal calls -> fmi2Error, then fmi2Reset
#     and a rerun reproduce a clean run bit-exactly). Its logger is a real
#     variadic function and fails a check on any unescaped '%'.
#     PVplus_360 gets every mode; every other machine FMU in build/fmus gets
#     many, reload and matrix (ROBUST_ALL=1: every mode on every one);
#     controller and circuit-component FMUs are skipped (SKIP line). Negative
#     controls show that the RSS and unmap checks catch a leak and a library
#     that stays mapped. `statecheck`: edited serialized FMU states with NaN
#     or out-of-range values must be refused.
#  2. valgrind (memcheck, definite/indirect leaks and invalid accesses are
#     errors) on a full PVplus_360 simulation, on the matrix and on the
#     reload rounds; plus negative controls: a leak and an over-read injected
#     on the driver's side must be caught.
#  3. the libFuzzer target fuzz/fuzz_targets/fmi_calls.rs (built with plain
#     cargo and cargo-fuzz's flags, see below) for FUZZ_SECONDS
#     (default 120) seconds; any crash, timeout (a step > FUZZ_TIMEOUT s,
#     default 30) or leak fails.
#
# Idempotent; installs what it needs (cc, valgrind). Prints one
# PASS/FAIL line per check and exits non-zero if any failed. Logs go to
# build/robustness/.
#
# Environment: FMU_DIR (default build/fmus), FUZZ_SECONDS, FUZZ_TIMEOUT,
# SKIP_FUZZ=1, SKIP_VALGRIND=1.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
FMU_DIR=${FMU_DIR:-$ROOT/build/fmus}
FUZZ_SECONDS=${FUZZ_SECONDS:-120}
FUZZ_TIMEOUT=${FUZZ_TIMEOUT:-30}
LOGS=$ROOT/build/robustness
mkdir -p "$LOGS"
T0=$SECONDS
passed=0
failed=0
failures=()

pass() { passed=$((passed + 1)); echo "PASS $*"; }
fail() { failed=$((failed + 1)); failures+=("$1"); echo "FAIL $*"; }

# ----- the libFuzzer target -----------------------------------------------------------
# The flags `cargo fuzz build` (cargo-fuzz 0.13) passes, so the target is
# built with plain cargo and no 8-minute `cargo install cargo-fuzz`:
# SanitizerCoverage (inline 8-bit counters, PC table, comparison tracing,
# stack depth) for libFuzzer's feedback, AddressSanitizer, --cfg fuzzing, one
# codegen unit (the sancov passes defeat ThinLTO otherwise). --target keeps
# RUSTFLAGS away from build scripts and proc macros.
export RUSTC_BOOTSTRAP=1 # -Zsanitizer is nightly-only
FUZZ_TRIPLE=$(rustc -vV | sed -n 's/^host: //p')
FUZZ_BIN=$ROOT/fuzz/target/$FUZZ_TRIPLE/release/fmi_calls
build_fuzz() {
  local flags="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4"
  flags+=" -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table"
  flags+=" -Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing"
  flags+=" -Cllvm-args=-simplifycfg-branch-fold-threshold=0 -Zsanitizer=address"
  flags+=" -Cllvm-args=-sanitizer-coverage-stack-depth -Ccodegen-units=1"
  RUSTFLAGS="$flags" cargo build --manifest-path fuzz/Cargo.toml --target "$FUZZ_TRIPLE" \
    --release --config 'profile.release.debug="line-tables-only"' --bin fmi_calls >"$LOGS/fuzz-build.log" 2>&1
}
if [ "${1:-}" = --build-fuzz-only ]; then # scripts/test.sh's build phase
  build_fuzz || { tail -30 "$LOGS/fuzz-build.log"; exit 1; }
  echo "built $FUZZ_BIN"
  exit 0
fi

# ----- prerequisites ------------------------------------------------------------

need_apt=()
command -v cc >/dev/null 2>&1 || need_apt+=(gcc libc6-dev)
if [ "${SKIP_VALGRIND:-0}" != 1 ]; then
  command -v valgrind >/dev/null 2>&1 || need_apt+=(valgrind)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "== installing system packages: ${need_apt[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

shopt -s nullglob
fmus=("$FMU_DIR"/*.fmu)
shopt -u nullglob
if [ ${#fmus[@]} -eq 0 ]; then
  echo "FAIL no FMU in $FMU_DIR; run 'cargo xtask build-fmus' first"
  exit 1
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/apfmu robustness.XXXXXX")
trap 'rm -rf "$WORK"' EXIT

echo "== compiling tests/robustness/fmu_driver.c"
DRIVER=$WORK/fmu_driver
if ! cc -O2 -g -Wall -Wextra -Werror -std=c11 -o "$DRIVER" tests/robustness/fmu_driver.c \
    -ldl -lpthread -lm; then
  echo "FAIL compiling tests/robustness/fmu_driver.c"
  exit 1
fi

unpack() { # FMU DIR
  python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$1" "$2"
}

# run_driver NAME [ENV=VALUE ...] -- ARGS...: the driver's own PASS/FAIL
# lines are shown; the check passes if it exits 0.
run_driver() {
  local name=$1 log="$LOGS/$1.log" t=$SECONDS rc
  shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  env ${envs[@]+"${envs[@]}"} "$DRIVER" "$@" >"$log" 2>&1
  rc=$?
  [ "$SHOW_INFO" = 1 ] && grep -v -E '^(PASS|FAIL) ' "$log" | head -20
  if [ $rc -eq 0 ]; then
    pass "$name ($((SECONDS - t)) s): $(grep -m1 '^PASS ' "$log" | cut -d' ' -f3-)"
  else
    grep -E '^FAIL ' "$log" | head -5
    fail "$name (exit $rc, $((SECONDS - t)) s; log: $log)"
  fi
}

# ----- 1. the C driver against every FMU ------------------------------------------

SHOW_INFO=1
run_driver selftest -- selftest
for fmu in "${fmus[@]}"; do
  id=$(basename "$fmu" .fmu)
  dir="$WORK/$id ü 100%"
  if ! unpack "$fmu" "$dir"; then
    fail "$id: cannot unpack $fmu"
    continue
  fi
  if ! grep -q 'name="swivel_angle"' "$dir/modelDescription.xml"; then
    echo "SKIP $id: not a machine FMU (no swivel_angle); the C driver's scenarios are for machines"
    continue
  fi
  # every mode on the PVplus 360; the quick ones on every other machine FMU
  modes=(many reload matrix)
  [ "$id" = PVplus_360 ] || [ "${ROBUST_ALL:-0}" = 1 ] && modes=(many threads cycles reload matrix)
  echo "== $id: C importer checks: ${modes[*]} (dlopen of $id.so from '$dir')"
  SHOW_INFO=0
  [ "$id" = PVplus_360 ] && SHOW_INFO=1
  for mode in "${modes[@]}"; do
    run_driver "$id-$mode" -- "$mode" "$dir"
  done
done

PV="$WORK/PVplus_360 ü 100%"
if [ ! -d "$PV" ]; then
  fail "PVplus_360.fmu is not in $FMU_DIR"
else
  # negative control: the RSS check must catch a leak of 2 kB per cycle
  log="$LOGS/cycles-negative-control.log"
  if ROBUST_CYCLES=3000 ROBUST_INJECT_LEAK=2048 "$DRIVER" cycles "$PV" >"$log" 2>&1; then
    fail "cycles-negative-control: a 2 kB/cycle leak on the driver's side was not caught (log: $log)"
  elif grep -q 'RSS grew by' "$log"; then
    pass "cycles-negative-control: an injected 2 kB/cycle leak is caught ($(grep -o 'RSS grew by [0-9]* kB' "$log"))"
  else
    fail "cycles-negative-control: failed for another reason (log: $log)"
  fi
  # edited serialized FMU states holding NaN or out-of-range values must be
  # refused by fmi2DeSerializeFMUstate (the registry's declared ranges)
  log="$LOGS/PVplus_360-statecheck.log"
  if "$DRIVER" statecheck "$PV" >"$log" 2>&1; then
    pass "PVplus_360-statecheck: $(grep -m1 '^PASS ' "$log" | cut -d' ' -f3-)"
  else
    fail "PVplus_360-statecheck: edited serialized states with NaN/out-of-range values were accepted (log: $log)"
  fi
  # negative control: the unmap check must catch a library that stays mapped
  log="$LOGS/reload-negative-control.log"
  if ROBUST_NODELETE=1 "$DRIVER" reload "$PV" >"$log" 2>&1; then
    fail "reload-negative-control: a library opened with RTLD_NODELETE was not caught (log: $log)"
  elif grep -q 'stays mapped after dlclose' "$log"; then
    pass "reload-negative-control: a library opened with RTLD_NODELETE is caught (stays mapped)"
  else
    fail "reload-negative-control: failed for another reason (log: $log)"
  fi
fi

# ----- 2. valgrind ------------------------------------------------------------------

VG=(valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect
    --show-leak-kinds=definite,indirect --error-exitcode=97 --num-callers=30)

# run_valgrind NAME MODE DIR [ENV=VALUE ...]: 0 if clean
run_valgrind() {
  local name=$1 mode=$2 dir=$3 t=$SECONDS rc
  shift 3
  local vlog="$LOGS/$name.valgrind.log" log="$LOGS/$name.log"
  env "$@" "${VG[@]}" --log-file="$vlog" "$DRIVER" "$mode" "$dir" >"$log" 2>&1
  rc=$?
  VG_SUMMARY="$(grep -h -o -E '(ERROR SUMMARY: [0-9]+ errors|definitely lost: [0-9,]+ bytes|indirectly lost: [0-9,]+ bytes|still reachable: [0-9,]+ bytes|All heap blocks were freed)' "$vlog" | paste -sd ';' - | sed 's/;/; /g')"
  VG_TIME=$((SECONDS - t))
  return $rc
}

if [ "${SKIP_VALGRIND:-0}" = 1 ]; then
  echo "== valgrind skipped (SKIP_VALGRIND=1)"
elif [ -d "$PV" ]; then
  echo "== valgrind memcheck ($(valgrind --version))"
  GEN="$WORK/Generic ü 100%"
  vg_runs=("PVplus_360 sim" "PVplus_360 matrix" "PVplus_360 reload")
  [ -d "$GEN" ] && vg_runs+=("Generic matrix")
  for run in "${vg_runs[@]}"; do
    set -- $run
    name="valgrind-$1-$2"
    # 10 reload rounds under valgrind (50 natively)
    if run_valgrind "$name" "$2" "$WORK/$1 ü 100%" ROBUST_RELOAD_ROUNDS=10; then
      pass "$name ($VG_TIME s): clean: $VG_SUMMARY"
    else
      grep -E '^FAIL ' "$LOGS/$name.log" | head -5
      grep -E -A12 'Invalid|definitely lost in|indirectly lost in|uninitialised' \
        "$LOGS/$name.valgrind.log" | head -60
      fail "$name ($VG_TIME s): $VG_SUMMARY (log: $LOGS/$name.valgrind.log)"
    fi
  done
  # negative controls: faults on the driver's side must make valgrind fail
  # (while the simulation itself passes)
  for inj in leak overread; do
    name="valgrind-negative-control-$inj"
    if run_valgrind "$name" sim "$PV" ROBUST_INJECT=$inj; then
      fail "$name: an injected $inj was not reported"
    elif [ $? -eq 97 ] && grep -q '^PASS sim' "$LOGS/$name.log"; then
      pass "$name: an injected $inj is reported ($VG_SUMMARY)"
    else
      fail "$name: failed for another reason (log: $LOGS/$name.log)"
    fi
  done
fi

# ----- 3. fuzzing ---------------------------------------------------------------------

if [ "${SKIP_FUZZ:-0}" = 1 ]; then
  echo "== fuzzing skipped (SKIP_FUZZ=1)"
else
  echo "== libFuzzer: fuzz/fuzz_targets/fmi_calls.rs for $FUZZ_SECONDS s"
  t=$SECONDS
  if ! build_fuzz; then
    tail -30 "$LOGS/fuzz-build.log"
    fail "fuzz-build (log: $LOGS/fuzz-build.log)"
  else
    echo "   built in $((SECONDS - t)) s"
    t=$SECONDS
    ART=fuzz/artifacts/fmi_calls
    mkdir -p fuzz/corpus/fmi_calls "$ART"
    before=$(ls "$ART" | wc -l)
    flog="$LOGS/fuzz.log"
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_odr_violation=0 "$FUZZ_BIN" \
      -artifact_prefix="$ROOT/$ART/" fuzz/corpus/fmi_calls \
      -max_total_time="$FUZZ_SECONDS" -timeout="$FUZZ_TIMEOUT" -max_len=4096 -len_control=0 \
      -rss_limit_mb=4096 -print_final_stats=1 >"$flog" 2>&1
    rc=$?
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$flog" | grep -o '[0-9]*$')
    last=$(grep -E '^#[0-9]+' "$flog" | tail -1)
    cov=$(echo "$last" | grep -o 'cov: [0-9]*')
    ft=$(echo "$last" | grep -o 'ft: [0-9]*')
    corp=$(echo "$last" | grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*')
    new=$(( $(ls "$ART" | wc -l) - before ))
    echo "   ${execs:-?} executions in $((SECONDS - t)) s; $cov, $ft, $corp"
    if [ $rc -eq 0 ] && [ "$new" -eq 0 ]; then
      pass "fuzz: ${execs:-?} executions of fmi_calls in $FUZZ_SECONDS s, no crash, timeout or leak ($cov, $corp)"
    else
      grep -E -B2 -A30 'panicked|ERROR: AddressSanitizer|ERROR: libFuzzer|ALARM|LeakSanitizer|deadly signal' "$flog" | head -80
      ls -l "$ART"
      fail "fuzz (exit $rc, $new new artifact(s) in $ROOT/$ART; log: $flog; reproduce: ASAN_OPTIONS=detect_odr_violation=0 $FUZZ_BIN <artifact>)"
    fi
  fi
fi

# ----- summary -------------------------------------------------------------------------

echo "== robustness checks took $((SECONDS - T0)) s"
if [ $failed -gt 0 ]; then
  printf 'failed: %s\n' "${failures[@]}"
fi
echo "robustness: $passed passed, $failed failed"
[ $failed -eq 0 ]
