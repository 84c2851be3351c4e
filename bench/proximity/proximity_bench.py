#!/usr/bin/env python3
"""Proximity switching at scale against the same team on a fixed graph (issue 15).

N agents on a line in a formation with unit spacing, started off it by a random jitter
and velocity, radius 4.5 (mean degree about 8), the two-hop detector at 100 Hz that
never fires, horizon 100 s. The fixed-graph twin runs the links of the proximity run at
t = 0 as its one mode. Both are timed in the same invocation, alternately, the fastest
of --repeat rounds each; the ratio is what issue 15 bounds (at most 2).

    python3 bench/proximity/proximity_bench.py [--agents 1000] [--horizon 100] [--repeat 3]
                                               [--speed 0.2] [--binary build/tools/rescue]
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def team(n, horizon, speed, seed=1):
    rng = random.Random(seed)
    formation = [float(i) for i in range(n)]
    position = [f + rng.uniform(-0.3, 0.3) for f in formation]
    velocity = [rng.uniform(-speed, speed) for _ in range(n)]
    return {
        "name": "proximity-bench",
        "horizon": horizon,
        "agents": {"count": n, "position": position, "velocity": velocity,
                   "formation": formation},
        "control": {"alpha": 1.0, "gamma": 3.0},
        "detector": {"kind": "two_hop", "sample_period": 0.01,
                     "threshold": {"kind": "constant", "value": 1e9}, "isolate": False},
    }


def initial_links(s, radius):
    p = s["agents"]["position"]
    n = len(p)
    return [[i, j] for i in range(n) for j in range(i + 1, n) if abs(p[i] - p[j]) < radius]


def run(binary, path):
    start = time.perf_counter()
    out = subprocess.run([binary, "run", path], check=True, capture_output=True, text=True)
    return time.perf_counter() - start, json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--agents", type=int, default=1000)
    ap.add_argument("--horizon", type=float, default=100.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--speed", type=float, default=0.2,
                    help="initial velocities are uniform in [-speed, speed] (more: more link events)")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "tools", "rescue"))
    a = ap.parse_args()
    radius = 4.5
    prox = team(a.agents, a.horizon, a.speed)
    prox["network"] = {"schedule": {"kind": "proximity", "radius": radius}}
    fixed = team(a.agents, a.horizon, a.speed)
    links = initial_links(prox, radius)
    fixed["network"] = {"schedule": {"kind": "periodic", "dwell": [a.horizon]},
                        "modes": [{"edges": links}]}
    with tempfile.TemporaryDirectory() as d:
        paths = {}
        for name, s in (("proximity", prox), ("fixed", fixed)):
            paths[name] = os.path.join(d, name + ".json")
            with open(paths[name], "w") as f:
                json.dump(s, f)
        best = {"proximity": float("inf"), "fixed": float("inf")}
        summary = {}
        for _ in range(a.repeat):
            for name in ("fixed", "proximity"):
                t, summary[name] = run(a.binary, paths[name])
                best[name] = min(best[name], t)
    ev = summary["proximity"]["events"]
    print(f"agents {a.agents}, horizon {a.horizon} s, mean degree at t = 0 "
          f"{2 * len(links) / a.agents:.2f}")
    print(f"proximity link events: {ev.get('link_up', 0)} up, {ev.get('link_down', 0)} down")
    print(f"fixed graph  {best['fixed']:8.2f} s")
    print(f"proximity    {best['proximity']:8.2f} s")
    print(f"ratio        {best['proximity'] / best['fixed']:8.2f}")


if __name__ == "__main__":
    sys.exit(main())
