"""Reading a run's and a campaign's files for the figures (`rescue run --out DIR`,
`rescue campaign run --out DIR`): summary.json, samples.csv, trace.jsonl, residuals.csv,
results.csv. Standard library only."""
import csv
import json
import os

from .model import PlotError, Run, dos_windows, events, network_steps


def _need(path, what):
    if not os.path.exists(path):
        raise PlotError(f"{path}: missing ({what})")
    return path

def read_json(path, what):
    """The JSON value of a file `what` writes, or PlotError naming the file and the place."""
    try:
        with open(_need(path, what), encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:  # truncated or not JSON at all
        raise PlotError(f"{path}: line {e.lineno} column {e.colno}: not the JSON {what} writes ({e.msg})") from None
    except (ValueError, RecursionError) as e:  # not UTF-8; nested past the parser's stack
        raise PlotError(f"{path}: not the JSON {what} writes ({type(e).__name__}: {e})") from None
    except OSError as e:
        raise PlotError(f"{path}: cannot read ({e.strerror})") from None

def _csv_rows(path, what, dicts=False):
    """The rows of a CSV file `what` writes (lists, or dicts by the header)."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            return list(csv.DictReader(f) if dicts else csv.reader(f))
    except (ValueError, csv.Error) as e:
        raise PlotError(f"{path}: not the CSV {what} writes ({e})") from None
    except OSError as e:
        raise PlotError(f"{path}: cannot read ({e.strerror})") from None

def _number(text, path, row):
    try:
        return float(text)
    except (TypeError, ValueError):
        raise PlotError(f"{path}: row {row}: {text!r} is not a number") from None

def sample_columns(header):
    """(agents, dimension) of samples.csv's header: t,p0,p1,...,v0,v1,... with d = 1,
    t,p0_x,p0_y[,p0_z],p1_x,...,v0_x,... with d = 2 or 3."""
    if not header or header[0] != "t":
        raise PlotError("no header t,p0,... (not written by rescue run --samples)")
    ps = [h for h in header[1:] if h.startswith("p")]
    d = sum(1 for h in ps if h.split("_")[0] == "p0") if ps and "_" in ps[0] else 1
    n = len(ps) // d
    if not 1 <= d <= 3 or n * d != len(ps) or len(header) != 1 + 2 * n * d:
        raise PlotError(f"header {','.join(header[:4])},... is not that of rescue run --samples")
    return n, d

def read_run(run_dir):
    """A run directory (`rescue run --out DIR` with the trace, samples and residuals in DIR)
    of agents on a line, in the plane or in space: a `Run`."""
    path = os.path.join(run_dir, "summary.json")
    summary = read_json(path, "rescue run --out")
    if not isinstance(summary, dict):
        raise PlotError(f"{path}: not the summary of rescue run --out (not an object)")
    samples = _need(os.path.join(run_dir, "samples.csv"), "rescue run --samples")
    rows = _csv_rows(samples, "rescue run --samples")
    if not rows:
        raise PlotError(f"{samples}: empty (rescue run --samples)")
    try:
        n, d = sample_columns(rows[0])
    except PlotError as e:
        raise PlotError(f"{samples}: {e}") from None
    if d != summary.get("dimension", 1) or n != summary.get("agents", n):
        raise PlotError(f"{samples}: {n} agents in {d} dimensions, but summary.json has "
                        f"{summary.get('agents')} in {summary.get('dimension', 1)} (not the same run)")
    data = [[_number(x, samples, k) for x in r] for k, r in enumerate(rows[1:], 2) if r]
    for k, r in enumerate(data, 2):
        if len(r) != len(rows[0]):
            raise PlotError(f"{samples}: row {k}: {len(r)} values under a header of {len(rows[0])}")
    if not data:
        raise PlotError(f"{samples}: no sample (rescue run --samples)")
    t = [r[0] for r in data]
    pos = [[[r[1 + d * i + k] for r in data] for k in range(d)] for i in range(n)]
    vel = [[[r[1 + d * (n + i) + k] for r in data] for k in range(d)] for i in range(n)]
    trace, records = os.path.join(run_dir, "trace.jsonl"), []
    if os.path.exists(trace):
        records = _trace_records(trace)
    applied = events(records)
    residual_rows = None
    res_path = os.path.join(run_dir, "residuals.csv")
    if os.path.exists(res_path):
        columns = ("t", "detector", "neighbour", "residual", "threshold")
        residual_rows = []
        for k, r in enumerate(_csv_rows(res_path, "rescue run --residuals", dicts=True), 2):
            if any(r.get(c) in (None, "") for c in columns):
                raise PlotError(f"{res_path}: row {k}: expected the columns {','.join(columns)}")
            residual_rows.append(tuple(r[c] for c in columns))
    return Run(summary, d, t, pos, vel, dos_windows(summary), residual_rows, applied,
               network_steps(applied))

def _trace_records(path):
    """The trace's lines as dicts (rescue run --trace: one JSON object a line)."""
    records = []
    try:
        with open(path, encoding="utf-8") as f:
            for k, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    record = json.loads(line)
                except ValueError as e:
                    raise PlotError(f"{path}: line {k}: not JSON ({e})") from None
                if not isinstance(record, dict):
                    raise PlotError(f"{path}: line {k}: expected an event object")
                records.append(record)
    except UnicodeDecodeError as e:
        raise PlotError(f"{path}: not UTF-8 text ({e})") from None
    except OSError as e:
        raise PlotError(f"{path}: cannot read ({e.strerror})") from None
    return records

def read_run_dir(run_dir):
    """summary, times, positions, velocities, DoS windows and residual rows (None without
    residuals.csv) of `rescue run --out DIR` with the trace, samples and residuals in DIR.
    With d = 1, pos[i] and vel[i] are agent i's series; with d = 2 or 3 (summary
    "dimension"), pos[i][k] and vel[i][k] those of agent i along axis k (`read_run` gives
    the trace's network too)."""
    return read_run(run_dir).series()

def read_campaign_dir(campaign_dir):
    """summary.json and the rows of results.csv (dicts of strings) of a campaign directory."""
    path = os.path.join(campaign_dir, "summary.json")
    summary = read_json(path, "rescue campaign run")
    if not (isinstance(summary, dict) and isinstance(summary.get("sweep"), (list, dict))
            and isinstance(summary.get("points"), list)
            and all(isinstance(p, dict) and isinstance(p.get("values"), dict) and isinstance(p.get("metrics"), dict)
                    for p in summary["points"])):
        raise PlotError(f"{path}: not the summary of rescue campaign run (expected sweep, and points with values "
                        "and metrics)")
    rows = _csv_rows(_need(os.path.join(campaign_dir, "results.csv"), "rescue campaign run"), "rescue campaign run",
                     dicts=True)
    return summary, rows
