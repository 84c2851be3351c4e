#!/usr/bin/env bash
# The planar example: 12 ground robots holding a two-ring hexagonal formation in the plane
# under range-based links (1.6 m), two DoS windows and two attackers, whom the 2-hop
# detectors isolate (experiments/planar/hexagon12.json). From a fresh Debian 12 machine:
# installs what is missing, builds, runs, prints the summary JSON, and writes under
# out/planar/ the trace, samples, residuals, the figure (figure.png, figure.pdf, and the
# time series figure_time.png, .pdf) and the animation (animation.gif).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target rescue >&2
out=out/planar
mkdir -p "$out"
./build/tools/rescue run experiments/planar/hexagon12.json --out "$out" \
  --trace "$out/trace.jsonl" --samples "$out/samples.csv" --sample-dt 0.02 \
  --residuals "$out/residuals.csv" --residual-agents 3
/usr/bin/python3 tools/plot run "$out" --agent 3 -o "$out/figure" >&2
/usr/bin/python3 tools/plot run "$out" --animate -o "$out/animation" >&2
