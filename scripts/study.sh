#!/usr/bin/env bash
# Run a system study from a fresh checkout in one command: creates the Python
# venv if needed, builds the FMUs and SSP files (cargo xtask build-fmus), runs
# the study through fmpy's SSP runner at its documented step and writes
# build/studies/<study>_ssp.csv and .png. For `regeneration` it then runs
# regeneration (SSP runner, documented step): the energy balance
# (energy in, recovered, every loss) beside the monolithic reference's.
#
#   bash scripts/study.sh STUDY [run_ssp options]
#   STUDY: mmc_load_steps | c24_over_centre | regeneration
#   options (.venv/bin/run_ssp --help): --step S, --stop S,
#   --set inst.var=value, --out DIR
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  ls studies/*.json | sed 's#studies/\(.*\)\.json#  study: \1#'
  exit 2
fi
study="$1"
shift
if [ ! -f "studies/$study.json" ]; then
  echo "error: no study '$study' (studies/$study.json); the studies are:" >&2
  ls studies/*.json | sed 's#studies/\(.*\)\.json#  \1#' >&2
  exit 2
fi
# shellcheck source=scripts/venv.sh
source scripts/venv.sh
ensure_venv ""
cargo xtask build-fmus
"$VENV/bin/run_ssp" "$study" "$@"
if [ "$study" = regeneration ]; then
  "$VENV/bin/regeneration" --runner ssp --monolithic
fi
