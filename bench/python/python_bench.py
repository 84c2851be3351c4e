#!/usr/bin/python3
"""Benchmarks of the Python package, side by side with their baselines in the same run:

  overhead   rescue.run(scenario), call by call, against the same call's own run_scenario
             (the one function `rescue run` calls, timed in C++ around it: the in-run time
             of the summary's wall_time_s plus freeing the run), on the paper's Examples 1
             and 2; with `rescue run` as a process for scale. Medians over about 3 s of runs.
  threads    Example 2 once on one Python thread, then twice at once on two threads:
             with the GIL released the pair takes clearly less than twice one run.

usage: PYTHONPATH=build/python bench/python/python_bench.py [--repeat K] [--cli build/tools/rescue]
"""
import argparse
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
    calls, over_call, over_in_run, in_run = [], [], [], []
    for _ in range(repeat):  # each call against its own baseline: the same machine, the same moment
        t = time.perf_counter()
        r = rescue.run(sc)
        wall = time.perf_counter() - t
        calls.append(wall)
        over_call.append(wall - r._raw["run_scenario_s"])
        over_in_run.append(wall - r.summary["wall_time_s"])
        in_run.append(r.summary["wall_time_s"])
    process = median_time(lambda: subprocess.run([cli, "run", path], capture_output=True, check=True), 15)
    call, extra, extra_in_run, inner = map(statistics.median, (calls, over_call, over_in_run, in_run))
    print(f"{example:14s} ({repeat:4d} runs) rescue.run {call * 1e3:8.3f} ms, in-run {inner * 1e3:8.3f} ms; "
          f"over run_scenario {extra * 1e6:6.1f} us = {100 * extra / inner:5.2f}% of the in-run time "
          f"(over the in-run clock {100 * extra_in_run / inner:5.2f}%); `rescue run` process {process * 1e3:7.3f} ms")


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
