#!/usr/bin/env bash
# The main job: the paper's Example 1 (8 agents, switching graph, DoS windows,
# adversaries 4 and 5), from a fresh Debian 12 machine. Installs what is missing,
# builds, runs, prints the summary JSON, and writes everything under out/example1/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target rescue >&2
mkdir -p out/example1
./build/tools/rescue run experiments/paper/example1.json --out out/example1 \
  --trace out/example1/trace.jsonl --samples out/example1/samples.csv --sample-dt 0.01
