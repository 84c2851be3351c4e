#!/usr/bin/env bash
# Installs the Python package `rescue` for Debian's python3, offline, on a fresh Debian 12
# machine: the packages it needs (apt-get), the Release build of its extension, then
# `cmake --install --component python` into python3's site directory for local packages
# (/usr/local/lib/python3.11/dist-packages; RESCUE_PYTHON_SITE=DIR puts it elsewhere).
# Afterwards `python3 -c "import rescue"` works from any directory (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
RESCUE_WITH_PYTHON=1 bash scripts/install-deps.sh
site=()
if [ -n "${RESCUE_PYTHON_SITE:-}" ]; then site=(-DRESCUE_PYTHON_SITE="$RESCUE_PYTHON_SITE"); fi
cmake --preset release -DRESCUE_PYTHON=REQUIRED "${site[@]}" >/dev/null
cmake --build --preset release -j "$(nproc)" --target _core >&2
sudo_cmd=""
if [ "$(id -u)" != 0 ]; then sudo_cmd=sudo; fi
$sudo_cmd cmake --install build --component python
cd /
/usr/bin/python3 -c 'import rescue; print("rescue", rescue.__version__, "installed in", rescue.__path__[0])'
