#!/usr/bin/python3
"""Cost of agents in R^d against the same team on a line (issue: d = 2 at most 2.2x d = 1).

    python3 bench/planar/dimension_bench.py [--agents 500] [--horizon 20] [--repeat 3]

Generates one team with `rescue scenario generate --dimension d` for d = 1, 2, 3: the same
mode graphs, DoS windows, detector and attackers at every d (the other axes' positions and
the attackers' directions come from a stream of their own). Each round runs the three
cases once, one whole `rescue run` process each, in turn, so a slow phase of the machine
falls on all of them; the fastest round of each case is kept. Prints, per d, the run's own
clock (summary wall_time_s, the simulation without start-up and output) and the process
wall time, and their ratios to d = 1.
"""
import argparse, json, os, subprocess, sys, tempfile, time

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rescue", default=os.path.join(root, "build/tools/rescue"))
    ap.add_argument("--agents", type=int, default=500)
    ap.add_argument("--horizon", type=float, default=20.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=3, help="rounds; the fastest of each case is kept")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="rescue-dimension-")
    files = {}
    for d in (1, 2, 3):
        files[d] = os.path.join(tmp, f"team_d{d}.json")
        subprocess.run([args.rescue, "scenario", "generate", "--agents", str(args.agents), "--horizon", str(args.horizon),
                        "--events", str(max(2, int(10 * args.horizon))), "--seed", str(args.seed), "--dimension", str(d),
                        "-o", files[d]], check=True, stdout=subprocess.DEVNULL)
    best = {d: (float("inf"), float("inf")) for d in files}
    events = {}
    for _ in range(args.repeat):
        for d, f in files.items():
            t0 = time.perf_counter()
            out = subprocess.run([args.rescue, "run", f, "--threads", str(args.threads)], check=True,
                                 capture_output=True, text=True).stdout
            wall = time.perf_counter() - t0
            s = json.loads(out)
            events[d] = (s["events"]["total"], len(s["detections"]), s["propagation"])
            best[d] = (min(best[d][0], s["wall_time_s"]), min(best[d][1], wall))
    print(f"N = {args.agents}, horizon {args.horizon} s, {args.threads} thread(s), fastest of {args.repeat} rounds")
    print("d  run clock (s)  ratio  process (s)  ratio  events  detections  propagation")
    for d in files:
        r, w = best[d]
        print(f"{d}  {r:13.3f}  {r / best[1][0]:5.2f}  {w:11.3f}  {w / best[1][1]:5.2f}  {events[d][0]:6d}  {events[d][1]:10d}  {events[d][2]}")


if __name__ == "__main__":
    sys.exit(main())
