#!/bin/sh
# Writes the benchmark graphs with `rescue graph generate` (the very generator calls
# graph_bench makes in-process), so the Python anchors run on the same graphs.
# usage: bench/graph/graphs.sh RESCUE_BINARY OUT_DIR
set -eu
rescue=$1 out=$2 src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
"$rescue" graph generate gnp -n 1000 -p 0.008008 --seed 2 -o "$out/kappa_gnp1000_deg8.json"
"$rescue" graph generate regular -n 1000 -k 8 --seed 1 -o "$out/kappa_reg1000_k8.json"
for s in 1 2 3; do
  "$rescue" graph generate gnp -n 40 -p 0.18 --seed $s -o "$out/r_sparse40_s$s.json"
done
"$rescue" graph generate gnp -n 40 -p 0.5 --seed 1 -o "$out/r_gnp40_half.json"
cp "$src/tests/data/reference/example2_adj84.json" "$out/r_example2_adj84.json"
