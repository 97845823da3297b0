# Sourced by demo.sh, study.sh and test.sh (from the repository root):
# ensure_venv "mod, mod, ..." makes .venv a Python venv with
# scripts/requirements.txt unless it already imports every listed module;
# installs python3-venv with apt-get first on a machine without it.
ensure_venv() {
  local modules="$1"
  VENV="$(pwd)/.venv"
  if [ -x "$VENV/bin/python" ] && "$VENV/bin/python" -c "import $modules" >/dev/null 2>&1; then
    return 0
  fi
  if ! python3 -c "import venv, ensurepip" >/dev/null 2>&1; then
    echo "== installing python3-venv"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq python3-venv >/dev/null
  fi
  echo "== creating Python venv in .venv"
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q --upgrade pip
  "$VENV/bin/pip" install -q -r scripts/requirements.txt
}
