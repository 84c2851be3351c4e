#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever is needed and not already installed.
# Safe to run again: it does nothing when all is there.
#
#   bash scripts/install-deps.sh           build `rescue`, run it, plot (scripts/example1.sh)
#   RESCUE_WITH_PYTHON=1 bash scripts/...   also the Python package's: pybind11 and the
#                                           interpreter's headers, pandas, networkx
#   RESCUE_WITH_TESTS=1 bash scripts/...    also the test suite's (the Python package's
#                                           included): clang with its sanitizer and libFuzzer
#                                           runtime and OpenMP for the sanitizer pass, CBC and
#                                           networkx (independent references of some tests),
#                                           jsonschema (schema test), pytest, nbclient and
#                                           ipykernel (the notebook test)
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libboost-graph-dev libboost-math-dev libspdlog-dev nlohmann-json3-dev libexpat1-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libssl-dev libsqlite3-dev
  libopenmpi-dev openmpi-bin python3 python3-matplotlib python3-numpy
)
if [ "${RESCUE_WITH_PYTHON:-0}" = 1 ] || [ "${RESCUE_WITH_TESTS:-0}" = 1 ]; then
  packages+=(pybind11-dev python3-pybind11 python3-dev python3-pandas python3-networkx)
fi
if [ "${RESCUE_WITH_TESTS:-0}" = 1 ]; then
  packages+=(clang libclang-rt-14-dev libomp-dev coinor-cbc python3-jsonschema python3-pytest
             python3-nbclient python3-nbformat python3-ipykernel)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=""
if [ "$(id -u)" != 0 ]; then sudo_cmd=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
