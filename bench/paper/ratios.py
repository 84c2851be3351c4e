#!/usr/bin/env python3
"""Whole-process timings of `rescue run` on the paper examples beside the Python
reference's (tests/data/reference/reference_results.json: exported from the public Python
implementation, timed on a 2-core machine like ours).

    python3 bench/paper/ratios.py [--rescue build/tools/rescue] [--repeat 3] [--reference FILE]

Each example runs --repeat times as a child process (os.wait4); the median wall time, its CPU
time (user + system) and the peak resident memory are printed with the speed-up over the reference.
The loop-alone figures (without process start-up) are Google Benchmark's:
build/bench/sim_bench.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

EXAMPLES = [  # (scenario, reference run)
    ("experiments/paper/example1.json", "exp1_attacked"),
    ("experiments/paper/example1_free.json", "exp1_free"),
    ("experiments/paper/example1_dpmsr.json", "exp1_dpmsr"),
    ("experiments/paper/example2.json", "exp2_attacked"),
    ("experiments/paper/example2_free.json", "exp2_free"),
]


def measure(rescue, scenario):
    """(wall s, user + system s, peak MiB) of one whole `rescue run` process."""
    start = time.perf_counter()
    proc = subprocess.Popen([rescue, "run", scenario], stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"{scenario}: rescue run exited with status {status}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def reference_wall(run):
    timing = run["timing"]
    return timing.get("wall_s_median", timing.get("wall_s")), timing.get("peak_MiB_median", timing.get("peak_MiB"))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rescue", default=os.path.join(root, "build/tools/rescue"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--reference", default=os.path.join(root, "tests/data/reference/reference_results.json"))
    a = ap.parse_args()
    ref = json.load(open(a.reference))["runs"]
    print(f"{'scenario':38} {'wall s':>8} {'cpu s':>8} {'peak MiB':>9} {'ref wall s':>10} {'ref MiB':>8} {'speed-up':>9}")
    for scenario, name in EXAMPLES:
        runs = sorted((measure(a.rescue, os.path.join(root, scenario)) for _ in range(a.repeat)))
        wall, user, mib = runs[len(runs) // 2]
        rwall, rmib = reference_wall(ref[name])
        print(f"{scenario:38} {wall:8.3f} {user:8.3f} {mib:9.1f} {rwall:10.2f} {rmib:8.1f} {rwall / max(wall, 1e-3):8.0f}x")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
