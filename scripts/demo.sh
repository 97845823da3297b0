#!/usr/bin/env bash
# Build every FMU and run a demo simulation of the PVplus 360 on its built-in
# defaults plus a control-pressure step; prints the swivel angle and writes a
# plot to build/demo/pvplus_360_step.png. Installs what it needs (a Python venv
# with fmpy) on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/venv.sh
source scripts/venv.sh
ensure_venv "fmpy, numpy, matplotlib"
cargo xtask build-fmus
"$VENV/bin/python" scripts/demo.py --fmu build/fmus/PVplus_360.fmu --out build/demo
