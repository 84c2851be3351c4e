#!/usr/bin/python3
"""Benchmarks of the Python package, side by side with their baselines in the same run:

  overhead   rescue.run(scenario) against the in-run time it reports (summary wall_time_s,
             the time run_scenario spends) and against `rescue run` as a process, on the
             paper's Examples 1 and 2: the median of --repeat runs each.
  threads    Example 2 once on one Python thread, then twice at once on two threads:
             with the GIL released the pair takes clearly less than twice one run.

usage: PYTHONPATH=build/python bench/python/python_bench.py [--repeat K] [--cli build/tools/rescue]
"""
import argparse
import json
import os
import statistics
import subprocess
import threading
import time

import rescue

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def median_time(f, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def overhead(example, repeat, cli):
    path = os.path.join(ROOT, "experiments", "paper", example)
    sc = rescue.Scenario.load(path)
    first = median_time(lambda: rescue.run(sc), 3)
    repeat = max(repeat, int(3.0 / first))  # about 3 s of runs each: a fast example gets more
    calls, in_run, cli_in_run = [], [], []
    for _ in range(repeat):  # interleaved, so that both see the same machine
        t = time.perf_counter()
        r = rescue.run(sc)
        calls.append(time.perf_counter() - t)
        in_run.append(r.summary["wall_time_s"])
        out = subprocess.run([cli, "run", path], capture_output=True, text=True, check=True).stdout
        cli_in_run.append(json.loads(out)["wall_time_s"])
    process = median_time(lambda: subprocess.run([cli, "run", path], capture_output=True, check=True), repeat)
    call, inner, cli_inner = map(statistics.median, (calls, in_run, cli_in_run))
    print(f"{example:16s} ({repeat:4d} runs) rescue.run {call * 1e3:9.3f} ms   its in-run time {inner * 1e3:9.3f} ms   "
          f"overhead {100 * (call - inner) / inner:+6.2f}%   | CLI in-run {cli_inner * 1e3:9.3f} ms, "
          f"CLI process {process * 1e3:9.3f} ms")


def threads(repeat):
    path = os.path.join(ROOT, "experiments", "paper", "example2.json")
    sc = rescue.Scenario.load(path)
    one = median_time(lambda: rescue.run(sc), repeat)

    def two():
        ts = [threading.Thread(target=rescue.run, args=(sc,)) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    pair = median_time(two, repeat)
    print(f"Example 2: one run {one:.3f} s; two runs on two threads at once {pair:.3f} s "
          f"= {pair / one:.2f} x one run (2.00 would be serial)")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=15, help="least number of runs per figure")
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "tools", "rescue"))
    a = p.parse_args()
    print(f"rescue {rescue.__version__}, {os.cpu_count()} cores, medians")
    for example in ("example1.json", "example2.json"):
        overhead(example, a.repeat, a.cli)
    threads(a.repeat)


if __name__ == "__main__":
    main()
