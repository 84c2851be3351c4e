#!/usr/bin/env bash
# Builds everything and runs the whole test suite, from a fresh Debian 12 machine:
# installs missing packages, builds Release and runs ctest, then does the same
# under AddressSanitizer + UndefinedBehaviorSanitizer (skip with RESCUE_SKIP_ASAN=1).
set -euo pipefail
cd "$(dirname "$0")/.."
RESCUE_WITH_TESTS=1 bash scripts/install-deps.sh
jobs=$(nproc)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
if [ "${RESCUE_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs"
fi
