"""rescue.campaign: run a campaign (``rescue campaign run``) and read its outputs back as
DataFrames (docs/campaign.md)."""
from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from typing import Any, Mapping, Optional, Union

import numpy as np
import pandas as pd

from . import _core
from .errors import InputError, flag, input_error, integer
from .scenario import _json_text


class CampaignResult:
    """The outputs of a campaign directory.

    results
        results.csv as a DataFrame, one row per run with typed columns: ``run``,
        ``point``, ``repetition`` (int), ``seed`` (uint64), the swept values (JSON
        values), every metric as its own numeric column (NaN where a run has none),
        ``check:LABEL`` statuses (category), ``fingerprint``, ``error`` ("" for none),
        ``wall_time_s``;
    summary
        summary.json as a dict;
    points
        the per-point summary as a DataFrame: ``point``, the swept values, ``runs``,
        ``failures`` and, per metric M, ``M`` (the mean), ``M_lo`` and ``M_hi`` (its 95%
        interval);
    paired
        for a campaign with ``common_random_numbers``, the paired differences against the
        reference values (summary.json's ``paired``) as a DataFrame, one row per comparison
        and metric: the other swept values, the paired values, ``metric``, ``n``,
        ``mean_difference``, ``sd``, ``lo`` and ``hi`` (its 95% interval); None otherwise.
    """

    def __init__(self, out: "os.PathLike[str] | str", report: Optional[dict] = None):
        self.out = os.fspath(out)
        #: what the run that returned this did (runs, skipped, ran, failed, jobs, wall_time_s);
        #: None when loaded with rescue.campaign.load.
        self.report = report
        if not os.path.isdir(self.out):
            raise FileNotFoundError(f"{self.out}: no such campaign directory")
        for name in ("results.csv", "summary.json"):
            if not os.path.exists(os.path.join(self.out, name)):
                raise FileNotFoundError(f"{os.path.join(self.out, name)}: missing (a campaign writes it when "
                                        "every run is done; an interrupted one continues with resume=True)")
        with open(os.path.join(self.out, "summary.json")) as f:
            self.summary: dict = json.load(f)
        self.results = _read_results(os.path.join(self.out, "results.csv"), list(self.summary["sweep"]))
        self.points = _points(self.summary)
        self.paired = _paired(self.summary["paired"]) if "paired" in self.summary else None

    def __repr__(self) -> str:
        s = self.summary
        return f"<rescue.CampaignResult {s['campaign']!r}: {s['finished']} of {s['runs']} runs, {s['failures']} failed>"


def _read_results(path: str, swept: list) -> pd.DataFrame:
    strings = {name: "string" for name in ("fingerprint", "graph_fingerprint", "dos_fingerprint", "error")}
    df = pd.read_csv(path, dtype={"seed": np.uint64, **strings}, float_precision="round_trip")
    df["error"] = df["error"].fillna("")
    for column in df.columns:
        if column.startswith("check:"):
            df[column] = df[column].astype("category")
        elif column in swept and df[column].dtype == object:  # JSON values that are not numbers
            df[column] = [json.loads(v) if isinstance(v, str) else v for v in df[column]]
    return df


def _paired(paired: dict) -> pd.DataFrame:
    rows = []
    for c in paired["comparisons"]:
        for metric, d in c["differences"].items():
            lo, hi = d.get("ci95") or (None, None)
            rows.append({**c["cell"], **c["values"], "metric": metric, "n": d["n"],
                         "mean_difference": d["mean"], "sd": d["sd"], "lo": lo, "hi": hi})
    return pd.DataFrame(rows)


def _points(summary: dict) -> pd.DataFrame:
    rows = []
    for p in summary["points"]:
        row = {"point": p["point"], **p["values"], "runs": p["runs"], "failures": p["failures"]}
        for name, m in p["metrics"].items():
            lo, hi = m.get("ci95") or (None, None)
            row[name], row[name + "_lo"], row[name + "_hi"] = m.get("mean"), lo, hi
        rows.append(row)
    return pd.DataFrame(rows)


def load(out: "os.PathLike[str] | str") -> CampaignResult:
    """The outputs of ``rescue campaign run ... --out OUT`` (or of :func:`run`)."""
    return CampaignResult(out)


class _Bar:
    """Runs done / total, redrawn in place: a display in a notebook, a line on a terminal's
    stderr, nothing elsewhere until the end."""

    def __init__(self):
        self.handle, self.start, self.last = None, time.monotonic(), None
        try:
            from IPython import get_ipython

            shell = get_ipython()
            if shell is not None and "IPKernelApp" in shell.config:
                from IPython.display import Pretty, display

                self._pretty = Pretty
                self.handle = display(Pretty(""), display_id=True)
        except ImportError:
            pass
        self.terminal = self.handle is None and sys.stderr.isatty()

    def text(self, done, failed, total):
        width = 30
        filled = width * done // max(1, total)
        rate = done / max(1e-9, time.monotonic() - self.start)
        return (f"[{'#' * filled}{'.' * (width - filled)}] {done}/{total} runs"
                f"{f', {failed} failed' if failed else ''}, {rate:.1f} runs/s")

    def __call__(self, done, failed, total):
        if (done, failed) == self.last:
            return
        self.last = (done, failed)
        if self.handle is not None:
            self.handle.update(self._pretty(self.text(done, failed, total)))
        elif self.terminal:
            print("\r" + self.text(done, failed, total), end="", file=sys.stderr, flush=True)

    def close(self):
        if self.terminal:
            print(file=sys.stderr)


def run(campaign: Union["os.PathLike[str]", str, Mapping[str, Any]], out: "os.PathLike[str] | str", *,
        jobs: Optional[int] = None, resume: bool = False, traces: bool = False, progress: bool = True,
        protocol=None, detector=None, isolate: bool = True, base_dir: "os.PathLike[str] | str" = ".",
        file: str = "<dict>") -> CampaignResult:
    """Runs every run of a campaign on ``jobs`` threads (default: the cores), as
    ``rescue campaign run CAMPAIGN --out OUT``, and returns its outputs (with ``.report``:
    runs, skipped, ran, failed, jobs, wall_time_s). ``campaign`` is a campaign file, or a
    dict holding what such a file holds (docs/campaign.md): then it is read as if it were
    a file in ``base_dir`` (its relative file names resolve there), and ``file`` names it
    in error messages. Each finished
    run is committed to OUT/results.sqlite as it finishes; with ``resume`` only the runs
    missing from OUT run; ``traces`` writes OUT/traces/run-K.jsonl for every run
    (``--traces``). ``progress`` draws a bar (in a notebook or on a terminal).
    ``protocol``, ``detector`` and ``isolate`` take part in every run as in
    :func:`rescue.run`; the runs then go one at a time on one thread (``jobs`` must be 1
    or None), since every run calls the same objects (their ``start`` method is called at
    the start of each run).

    Ctrl-C raises KeyboardInterrupt once the runs in progress finish: those already
    finished stay stored, results.csv and summary.json are not written, and
    ``resume=True`` continues. A bad campaign or directory raises rescue.InputError
    before any run."""
    w = "rescue.campaign.run"
    if not isinstance(campaign, (str, os.PathLike, Mapping)):
        raise input_error(w, "campaign", "expected a campaign file name or a dict (the JSON of a campaign file), "
                          f"got {type(campaign).__name__}")
    if not isinstance(out, (str, os.PathLike)):
        raise input_error(w, "out", f"expected a directory name, got {type(out).__name__}")
    jobs = 0 if jobs is None else integer(jobs, w, "jobs", 1, 4096)
    if jobs == 0 and (protocol is not None or detector is not None):
        jobs = 1  # Python participants: one run at a time
    isolate = flag(isolate, w, "isolate")
    resume, traces = flag(resume, w, "resume"), flag(traces, w, "traces")
    bar = _Bar() if flag(progress, w, "progress") else None
    try:
        if isinstance(campaign, Mapping):
            report = _run_dict(campaign, out, os.fspath(base_dir), file,
                               (jobs, resume, traces, bar, protocol, detector, isolate))
        else:
            report = _core.run_campaign(os.fspath(campaign), os.fspath(out), jobs, resume, traces, bar, protocol,
                                        detector, isolate)
    finally:
        if bar is not None:
            bar.close()
    return CampaignResult(out, dict(report))


def _run_dict(campaign: Mapping[str, Any], out, base_dir: str, file: str, options: tuple) -> dict:
    """Runs a campaign given as a dict, from its text in a private temporary file: errors
    name ``file``, not that file."""
    text = _json_text(_absolute_files(campaign, os.path.abspath(base_dir)), file)
    with tempfile.TemporaryDirectory(prefix="rescue-campaign-") as folder:
        path = os.path.join(folder, "campaign.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        try:
            return _core.run_campaign(path, os.fspath(out), *options)
        except InputError as e:
            def named(s: str) -> str:
                return s.replace(path, file)

            raise InputError(named(str(e)), named(e.file), e.path, named(e.expected)) from None


def _absolute_files(campaign: Mapping[str, Any], base_dir: str) -> dict:
    """A copy whose relative file names are joined to base_dir, as the campaign would
    resolve them from a file in base_dir: its "scenario" file; with an inline scenario,
    every "file" key inside it and the "set" and "sweep" values at paths ending in "file"
    (with a scenario file, those resolve against its folder, which stays the same)."""
    def joined(name):
        return os.path.join(base_dir, name) if isinstance(name, str) and not os.path.isabs(name) else name

    if not isinstance(campaign.get("scenario"), Mapping):
        return {**campaign, "scenario": joined(campaign.get("scenario"))} if "scenario" in campaign else dict(campaign)

    def inside(value):
        if isinstance(value, Mapping):
            return {k: joined(v) if k == "file" else inside(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [inside(v) for v in value]
        return value

    def at_file(path) -> bool:
        return isinstance(path, str) and (path == "file" or path.endswith(".file"))

    d = {k: inside(v) for k, v in campaign.items()}
    if isinstance(d.get("set"), Mapping):
        d["set"] = {p: joined(v) if at_file(p) else v for p, v in d["set"].items()}
    if isinstance(d.get("sweep"), Mapping):
        d["sweep"] = {p: [joined(v) for v in vs] if at_file(p) and isinstance(vs, list) else vs
                      for p, vs in d["sweep"].items()}
    return d
