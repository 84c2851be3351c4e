#!/usr/bin/env python3
"""End-to-end scale benchmark (the scale issue): `rescue scenario generate` teams of
N = 125, 250, 500, 1000 agents (mean degree 8, 4 modes, 100 s horizon, 100 Hz detector
sampling, about 1000 network events, 10 ramp attackers), each run once by `rescue run`,
then paper Example 2. Prints wall time, CPU time, events per second, peak memory, and
the exponent b of wall ~ N^b fitted by least squares on the four team sizes.

    python3 bench/scale/scale.py [--rescue build/tools/rescue] [--threads 1]
                                 [--agents 125,250,500,1000] [--seed 1] [--repeat R]
                                 [--json FILE]

With --repeat R every case runs once per round, R rounds, and each case's fastest run
is reported (this VM's speed varies by up to 1.6x from run to run; the minimum is the
machine's own speed; rounds keep a slow phase from landing on one case only).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time


def run(rescue, scenario, threads):
    """(summary, wall s, cpu s, peak MiB) of one whole `rescue run` process."""
    start = time.perf_counter()
    proc = subprocess.Popen([rescue, "run", scenario, "--threads", str(threads)],
                            stdout=subprocess.PIPE)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"{scenario}: rescue run exited with status {status}")
    return json.loads(out), wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rescue", default=os.path.join(root, "build/tools/rescue"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--agents", default="125,250,500,1000")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=1, help="runs per case; the fastest is reported")
    ap.add_argument("--json", help="also write the rows to this file")
    a = ap.parse_args()
    rows = []
    print(f"{'scenario':22} {'agents':>6} {'events':>7} {'wall s':>8} {'cpu s':>8} {'events/s':>9} {'peak MiB':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        cases = []
        for n in (int(x) for x in a.agents.split(",")):
            path = os.path.join(tmp, f"scale_{n}.json")
            subprocess.run([a.rescue, "scenario", "generate", "--agents", str(n), "--degree", "8",
                            "--modes", "4", "--dos-p", "0.3", "--adversaries", "10", "--horizon", "100",
                            "--sample-period", "0.01", "--events", "1000", "--seed", str(a.seed),
                            "-o", path], check=True)
            cases.append((f"generated N={n}", n, path))
        cases.append(("example2", 84, os.path.join(root, "experiments/paper/example2.json")))
        # Rounds over every case (not R runs of one case, then the next): a slow phase of
        # the VM then slows one run of each case instead of all runs of one case.
        best = {}
        for _ in range(a.repeat):
            for name, n, path in cases:
                r = run(a.rescue, path, a.threads)
                if name not in best or r[1] < best[name][1]:
                    best[name] = r
        for name, n, path in cases:
            summary, wall, cpu, mib = best[name]
            events = summary["events"]["total"]
            rows.append({"scenario": name, "agents": n, "events": events, "wall_s": wall, "cpu_s": cpu,
                         "peak_mib": mib, "threads": a.threads, "propagation": summary.get("propagation")})
            print(f"{name:22} {n:6d} {events:7d} {wall:8.2f} {cpu:8.2f} {events / wall:9.0f} {mib:9.1f}",
                  flush=True)
    team = [r for r in rows if r["scenario"].startswith("generated")]
    if len(team) >= 2:
        b = slope([r["agents"] for r in team], [r["wall_s"] for r in team])
        print(f"fitted exponent of wall time in N: {b:.2f} (target <= 1.2)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
