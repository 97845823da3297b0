#!/usr/bin/env bash
# Install what the tests need on a fresh machine (apt packages, a Python venv)
# and run every test: Rust unit and integration tests, the Rust `fmi` crate
# harness, and the Python (fmpy) tests against freshly built FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)

need_apt=()
# libclang for the bindgen build of the `fmi` crate (Rust import-side harness)
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
python3 -c "import venv, ensurepip" >/dev/null 2>&1 || need_apt+=(python3-venv)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "== installing system packages: ${need_apt[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

# shellcheck source=scripts/venv.sh
source scripts/venv.sh
TIMES=()
timed() { # timed NAME CMD...: run CMD and record its wall time
  local name=$1 t0=$SECONDS
  shift
  local rc=0
  "$@" || rc=$?
  TIMES+=("$(printf '%-24s %5d s' "$name" $((SECONDS - t0)))")
  return $rc
}
show_times() {
  echo "== test.sh stage times"
  printf '  %s\n' "${TIMES[@]}"
}
trap show_times EXIT

timed "Python venv" ensure_venv "fmpy, numpy, matplotlib, pytest, scipy, pymoo, distributed"

echo "== building FMUs (cargo xtask build-fmus)"
timed "build FMUs" cargo xtask build-fmus

echo "== Rust tests"
mkdir -p "$ROOT/build"
rust_tests() { cargo test --workspace --release 2>&1 | tee "$ROOT/build/cargo-test.log"; }
timed "Rust tests" rust_tests

# C importer (dlopen) checks, valgrind, cargo-fuzz; FUZZ_SECONDS (120)
timed "robustness.sh" bash scripts/robustness.sh
echo "== Python tests"
set +e
python_tests() { "$VENV/bin/python" -m pytest -q tests/python; }
timed "Python tests" python_tests
rc=$?
set -e
if [ $rc -ne 0 ]; then
  echo "Python tests failed (pytest exit $rc)"
  exit $rc
fi
