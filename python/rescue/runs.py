"""rescue.run: one exact simulation, its summary and its recorded outputs as DataFrames."""
from __future__ import annotations

import json
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _core
from .scenario import PathLike, Scenario, as_scenario


class RunResult:
    """What one run gave (docs/outputs.md has every key).

    summary
        the dict ``rescue run`` prints (final state, detections, isolations, events,
        fingerprint, provenance, wall time);
    samples
        with ``samples=dt``: a long DataFrame, one row per (time, agent): ``time``,
        ``agent``, ``position`` (with the formation offset, as the CSV), ``velocity``;
        ``times``, ``positions`` and ``velocities`` are the same numbers as numpy arrays
        (shape (K,), (K, N), (K, N)), the CSV's rows;
    residuals
        with ``residuals=True``: a DataFrame ``time``, ``detector``, ``neighbour``,
        ``value``, ``threshold``, one row per residual test (the CSV's rows);
    trace
        with ``trace=True``: a DataFrame of the applied events (the JSONL's records;
        fields an event lacks are NaN);
    detections, isolations
        DataFrames of the summary's detections (time, crossing_time, detector, suspect)
        and isolated links (time, i, j);
    fingerprint
        SHA-256 of the applied event sequence: equal fingerprints, equal runs.
    """

    def __init__(self, scenario: Scenario, raw: dict):
        self.scenario = scenario
        self.summary: dict = json.loads(raw["summary"])
        self._samples = raw.get("samples")
        self._residuals = raw.get("residuals")
        self._trace_text = raw.get("trace")
        self._trace = None

    @property
    def fingerprint(self) -> str:
        return self.summary["fingerprint"]

    @property
    def detections(self) -> pd.DataFrame:
        return pd.DataFrame(self.summary["detections"], columns=["time", "crossing_time", "detector", "suspect"])

    @property
    def isolations(self) -> pd.DataFrame:
        rows = [(d["time"], d["link"][0], d["link"][1]) for d in self.summary["isolated_links"]]
        return pd.DataFrame(rows, columns=["time", "i", "j"])

    def _need(self, what, option):
        if what is None:
            raise ValueError(f"this run recorded no {option[0]}: run it with {option[1]}")
        return what

    @property
    def times(self) -> np.ndarray:
        return self._need(self._samples, ("samples", "samples=dt"))[:, 0]

    @property
    def positions(self) -> np.ndarray:
        s, n = self._need(self._samples, ("samples", "samples=dt")), self.summary["agents"]
        return s[:, 1:1 + n]

    @property
    def velocities(self) -> np.ndarray:
        s, n = self._need(self._samples, ("samples", "samples=dt")), self.summary["agents"]
        return s[:, 1 + n:1 + 2 * n]

    @property
    def samples(self) -> pd.DataFrame:
        n = self.summary["agents"]
        t = self.times
        return pd.DataFrame({"time": np.repeat(t, n), "agent": np.tile(np.arange(n), len(t)),
                             "position": self.positions.ravel(), "velocity": self.velocities.ravel()})

    @property
    def residuals(self) -> pd.DataFrame:
        r = self._need(self._residuals, ("residuals", "residuals=True"))
        return pd.DataFrame({k: r[k] for k in ("time", "detector", "neighbour", "value", "threshold")})

    @property
    def trace(self) -> pd.DataFrame:
        if self._trace is None:
            text = self._need(self._trace_text, ("trace", "trace=True"))
            self._trace = pd.DataFrame([json.loads(line) for line in text.splitlines()])
        return self._trace

    def trace_records(self) -> list:
        """The trace as the JSONL's dicts, in order."""
        return [json.loads(line) for line in self._need(self._trace_text, ("trace", "trace=True")).splitlines()]

    def __repr__(self) -> str:
        s = self.summary
        return (f"<rescue.RunResult {s['scenario']!r}: {s['events']['total']} events, "
                f"{len(s['detections'])} detections, {s['false_alarms']} false alarms, "
                f"fingerprint {s['fingerprint'][:12]}>")


def run(scenario: Union[Scenario, PathLike, Mapping[str, Any]], *, samples: Optional[float] = None,
        residuals: bool = False, residual_agents: Optional[Sequence[int]] = None, trace: bool = False,
        threads: int = 1, propagation: str = "auto") -> RunResult:
    """Runs a scenario exactly (closed form between events), as ``rescue run`` does.

    scenario
        a :class:`rescue.Scenario`, a scenario file name or a dict;
    samples
        record the state every ``samples`` seconds (a multiple of 1 ns) and at the
        horizon (``rescue run --samples --sample-dt``);
    residuals, residual_agents
        record every residual test, of every detector or of these (``--residuals``;
        needs an observer detector);
    trace
        record every applied event (``--trace``);
    threads
        threads for the per-agent work of large systems (results are identical for
        any count; the setting is process-wide);
    propagation
        "auto", "dense", "cascade" or "sparse" (``--propagation``).

    Recording never changes the run: the same scenario gives the same summary and
    fingerprint whatever is recorded. The GIL is released while the simulation runs;
    Ctrl-C raises KeyboardInterrupt within about 50 ms of simulated work. Raises
    :class:`rescue.InputError` for bad input, :class:`rescue.RunError` when the
    trajectory goes non-finite.
    """
    sc = as_scenario(scenario)
    sample_dt = 0.0 if samples is None else float(samples)
    if samples is not None and sample_dt == 0:
        sample_dt = float("nan")  # asked for, and not positive: refused as such
    raw = _core.run(sc._loaded, sample_dt, bool(residuals),
                    [int(i) for i in (residual_agents or [])], bool(trace), int(threads), str(propagation))
    return RunResult(sc, raw)
