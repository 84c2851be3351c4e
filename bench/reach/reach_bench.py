#!/usr/bin/python3
"""Cost of `rescue reach` (every x(0) of a ball at once) against `rescue run` (one x(0)).

    python3 bench/reach/reach_bench.py [--scenario FILE] [--ball R] [--threads 1,2] [--repeat 3]

Each round runs, for each thread count, one `rescue run` and one `rescue reach --no-paper`
process of the scenario, in turn, so a slow phase of the machine falls on both; the
fastest round of each case is kept. Prints the process wall times, their ratio and the
bound the method promises: 2N + d copies of the state instead of d.
"""
import argparse, json, os, subprocess, sys, time

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def timed(cmd):
    t0 = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return time.perf_counter() - t0, out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rescue", default=os.path.join(root, "build/tools/rescue"))
    ap.add_argument("--scenario", default=os.path.join(root, "experiments/paper/example2.json"))
    ap.add_argument("--ball", default="1e-6")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeat", type=int, default=3, help="rounds; the fastest of each case is kept")
    args = ap.parse_args()
    threads = [int(t) for t in args.threads.split(",")]
    best = {}
    info = None
    for _ in range(args.repeat):
        for t in threads:
            run_s, out = timed([args.rescue, "run", args.scenario, "--threads", str(t)])
            reach_s, rout = timed([args.rescue, "reach", args.scenario, "--ball", args.ball, "--no-paper",
                                   "--json", "--threads", str(t)])
            r = json.loads(rout)
            info = (json.loads(out)["events"]["total"], r["columns"], r["decisions"] == "certified", r["tests"])
            old = best.get(t, (float("inf"), float("inf")))
            best[t] = (min(old[0], run_s), min(old[1], reach_s))
    events, columns, certified, tests = info
    print(f"{os.path.basename(args.scenario)}: ball {args.ball}, {columns} columns, {tests} tests, "
          f"{'certified' if certified else 'undecided'}, {events} events; fastest of {args.repeat} rounds")
    print("threads  run (s)  reach (s)  ratio  bound (columns + 1)")
    for t in threads:
        run_s, reach_s = best[t]
        print(f"{t:7d}  {run_s:7.2f}  {reach_s:9.2f}  {reach_s / run_s:5.1f}  {columns + 1}")


if __name__ == "__main__":
    sys.exit(main())
