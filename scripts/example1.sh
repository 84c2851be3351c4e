#!/usr/bin/env bash
# The main job: the paper's Example 1 (8 agents, switching graph, DoS windows,
# adversaries 4 and 5), from a fresh Debian 12 machine. Installs what is missing,
# builds, runs, prints the summary JSON, and writes under out/example1/ the trace,
# samples, residuals and the figure (figure.png, figure.pdf).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target rescue >&2
out=out/example1
mkdir -p "$out"
./build/tools/rescue run experiments/paper/example1.json --out "$out" \
  --trace "$out/trace.jsonl" --samples "$out/samples.csv" --sample-dt 0.01 \
  --residuals "$out/residuals.csv" --residual-agents 6
./build/tools/rescue graph pe experiments/paper/example1.json --window 1 --json > "$out/pe.json.tmp"
mv "$out/pe.json.tmp" "$out/pe.json"
/usr/bin/python3 tools/plot run "$out" --agent 6 --pe "$out/pe.json" -o "$out/figure" >&2
