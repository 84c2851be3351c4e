#!/bin/sh
# Writes the benchmark graphs with `rescue graph generate` (the very generator calls
# graph_bench makes in-process), so the Python anchors run on the same graphs; with
# ANCHORS_DIR, also runs the anchors on them and prints what they print.
#
# usage: bench/graph/graphs.sh RESCUE_BINARY OUT_DIR [ANCHORS_DIR]
#
# The anchors are not part of this repository (bench/graph/README.md says what they
# are): ANCHORS_DIR is a folder holding kappa_networkx.py and rrobust_milp.py.
set -eu
rescue=$1 out=$2 anchors=${3:-} src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
"$rescue" graph generate gnp -n 1000 -p 0.008008 --seed 2 -o "$out/kappa_gnp1000_deg8.json"
"$rescue" graph generate regular -n 1000 -k 8 --seed 1 -o "$out/kappa_reg1000_k8.json"
for s in 1 2 3; do
  "$rescue" graph generate gnp -n 40 -p 0.18 --seed $s -o "$out/r_sparse40_s$s.json"
done
"$rescue" graph generate gnp -n 40 -p 0.5 --seed 1 -o "$out/r_gnp40_half.json"
cp "$src/tests/data/reference/example2_adj84.json" "$out/r_example2_adj84.json"
[ -n "$anchors" ] || exit 0
for f in kappa_networkx.py rrobust_milp.py; do
  [ -f "$anchors/$f" ] || { echo "graphs.sh: $anchors/$f: no such anchor script" >&2; exit 2; }
done
for g in kappa_gnp1000_deg8 kappa_reg1000_k8; do
  echo "$g: $(/usr/bin/python3 "$anchors/kappa_networkx.py" "$out/$g.json")"
done
for g in r_sparse40_s1 r_sparse40_s2 r_sparse40_s3 r_example2_adj84 r_gnp40_half; do
  echo "$g: $(/usr/bin/python3 "$anchors/rrobust_milp.py" "$out/$g.json" --time-limit 1200)"
done
