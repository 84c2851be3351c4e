"""rescue.run: one exact simulation, its summary and its recorded outputs as DataFrames."""
from __future__ import annotations

import json
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _core
from .errors import flag, input_error, integer, integers, number
from .scenario import PathLike, Scenario, as_scenario


class RunResult:
    """What one run gave (docs/outputs.md has every key).

    summary
        the dict ``rescue run`` prints (final state, detections, isolations, events,
        fingerprint, provenance, wall time);
    samples
        with ``samples=dt``: a long DataFrame, one row per (time, agent): ``time``,
        ``agent``, ``position`` (with the formation offset, as the CSV), ``velocity``
        (in the plane or in space ``position_x``, ``position_y``[, ``position_z``] and
        the same for ``velocity``); ``times``, ``positions`` and ``velocities`` are the same
        numbers as numpy arrays (shape (K,), (K, N), (K, N); (K, N, d) for d > 1), the
        CSV's rows;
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
        SHA-256 of the applied event sequence: equal fingerprints, equal runs;
    metrics
        the run's per-run metrics, as a campaign's results.csv has them (:func:`metrics`).
    """

    def __init__(self, scenario: Scenario, raw: dict):
        self.scenario = scenario
        self._raw = raw
        self.summary: dict = json.loads(raw["summary"])
        self.metrics: dict = json.loads(raw["metrics"])
        self._samples = raw.get("samples")
        self._residuals = raw.get("residuals")
        for a in [self._samples] + list((self._residuals or {}).values()):
            if a is not None:
                a.setflags(write=False)  # the run's record: every view of it stays as the run left it
        self._trace_text = raw.get("trace")
        self._trace = None

    def __getstate__(self):
        return {"scenario": self.scenario, "raw": self._raw}

    def __setstate__(self, state):
        self.__init__(state["scenario"], state["raw"])

    @property
    def fingerprint(self) -> str:
        """SHA-256 hex of the applied event sequence."""
        return self.summary["fingerprint"]

    @property
    def detections(self) -> pd.DataFrame:
        """time (the test that flagged), crossing_time (when the residual reached the
        threshold), detector, suspect: one row per detection."""
        return pd.DataFrame(self.summary["detections"], columns=["time", "crossing_time", "detector", "suspect"])

    @property
    def isolations(self) -> pd.DataFrame:
        """time, i, j: one row per isolated link (i < j)."""
        rows = [(d["time"], d["link"][0], d["link"][1]) for d in self.summary["isolated_links"]]
        return pd.DataFrame(rows, columns=["time", "i", "j"])

    def _need(self, what, option):
        if what is None:
            raise ValueError(f"this run recorded no {option[0]}: run it with {option[1]}")
        return what

    @property
    def times(self) -> np.ndarray:
        """Sample times, shape (K,) (read-only)."""
        return self._need(self._samples, ("samples", "samples=dt"))[:, 0]

    @property
    def dimension(self) -> int:
        """The agents move in R^dimension (1, 2 or 3)."""
        return self.summary.get("dimension", 1)

    def _state(self, which: int) -> np.ndarray:
        s, n, d = self._need(self._samples, ("samples", "samples=dt")), self.summary["agents"], self.dimension
        block = s[:, 1 + which * n * d:1 + (which + 1) * n * d]
        return block if d == 1 else block.reshape(len(s), n, d)

    @property
    def positions(self) -> np.ndarray:
        """Positions with the formation offsets, shape (K, N), or (K, N, d) in R^d, d > 1
        (read-only)."""
        return self._state(0)

    @property
    def velocities(self) -> np.ndarray:
        """Velocities, shape (K, N), or (K, N, d) in R^d, d > 1 (read-only)."""
        return self._state(1)

    @property
    def samples(self) -> pd.DataFrame:
        """Long format: time, agent, position, velocity (position_x, position_y, ... in R^d,
        d > 1); one row per sample and agent."""
        n, d = self.summary["agents"], self.dimension
        t = self.times
        columns = {"time": np.repeat(t, n), "agent": np.tile(np.arange(n), len(t))}
        if d == 1:
            columns.update(position=self.positions.ravel(), velocity=self.velocities.ravel())
        else:
            for what, a in (("position", self.positions), ("velocity", self.velocities)):
                for k in range(d):
                    columns[f"{what}_{'xyz'[k]}"] = a[:, :, k].ravel()
        return pd.DataFrame(columns)

    @property
    def residuals(self) -> pd.DataFrame:
        """time, detector, neighbour, value (the residual, signed: compare abs(value) with
        the threshold), threshold; one row per residual test."""
        r = self._need(self._residuals, ("residuals", "residuals=True"))
        df = pd.DataFrame({k: r[k] for k in ("time", "detector", "neighbour", "value", "threshold")})
        return df.astype({"detector": np.int64, "neighbour": np.int64})

    @property
    def trace(self) -> pd.DataFrame:
        """The applied events (the JSONL's records as rows; t, t_ns, type, and the fields
        each type has, NaN where an event lacks one)."""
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
        threads: int = 1, propagation: str = "auto", protocol=None, detector=None,
        isolate: bool = True) -> RunResult:
    """Runs a scenario exactly (closed form between events), as ``rescue run`` does.

    scenario
        a :class:`rescue.Scenario`, a scenario file name or a dict;
    samples
        record the state every ``samples`` seconds (a multiple of 1 ns) and at the
        horizon (``rescue run --samples --sample-dt``);
    residuals, residual_agents
        record every residual test, of every detector (None) or of these
        (``--residuals``, ``--residual-agents``; needs an observer detector);
    trace
        record every applied event (``--trace``);
    threads
        threads for the per-agent work of large systems (results are identical for
        any count; the setting is this call's alone);
    propagation
        "auto", "dense", "cascade" or "sparse" (``--propagation``);
    protocol, detector, isolate
        your own :class:`rescue.Protocol` (a sampled control law in place of the
        scenario's) and :class:`rescue.Detector` (in place of its observers; ``isolate``:
        a flag cuts the link), called at their own sample instants (rescue/participants.py).
        A Python exception inside them stops the run and propagates with its traceback; a
        wrong return is a :class:`rescue.InputError` naming the call and the instant.

    Recording never changes the run: the same scenario gives the same summary and
    fingerprint whatever is recorded. The GIL is released while the simulation runs;
    Ctrl-C raises KeyboardInterrupt within about 50 ms of simulated work. Raises
    :class:`rescue.InputError` for bad input, :class:`rescue.RunError` when the
    trajectory goes non-finite.
    """
    where = "rescue.run"
    sample_dt = 0.0 if samples is None else number(samples, where, "samples")
    if samples is not None and sample_dt == 0:
        sample_dt = float("nan")  # asked for, and not positive: refused as such
    agents = [] if residual_agents is None else integers(residual_agents, where, "residual_agents")
    if residual_agents is not None and not agents:
        raise input_error(where, "residual_agents", "expected at least one agent id (None: every detector)")
    residuals, trace = flag(residuals, where, "residuals"), flag(trace, where, "trace")
    threads = integer(threads, where, "threads", 1, 256)
    if not isinstance(propagation, str):
        raise input_error(where, "propagation", f"expected a string, got {propagation!r}")
    isolate = flag(isolate, where, "isolate")
    sc = as_scenario(scenario)
    raw = _core.run(sc._loaded, sample_dt, residuals, agents, trace, threads, propagation, protocol,
                    detector, isolate)
    return RunResult(sc, raw)


def metrics(result) -> dict:
    """The per-run metrics of docs/campaign.md (results.csv's columns: detected_pairs,
    early_detections, false_alarms, detection_rate, false_alarm_rate_with_early,
    mean_time_to_detection, isolation_correct, cooperative_consensus_error, detects, ...)
    of a :class:`RunResult`, or of a row of a campaign's ``results`` (a dict or a pandas
    Series): one definition, computed by the same code as a campaign's. A metric that does
    not apply (the detection rate of a defence that tests for nothing) is None."""
    # The reach_* metrics belong to runs over a scenario's initial_set (docs/reach.md): a
    # plain run has none, and a campaign's results have them only where some run had one.
    names = [n for n in _core.metric_names() if not n.startswith("reach_")]
    if isinstance(result, RunResult):
        return {n: v for n, v in result.metrics.items() if not n.startswith("reach_")}
    if isinstance(result, (Mapping, pd.Series)):
        names += [n for n in _core.metric_names() if n.startswith("reach_") and n in result]
        missing = [n for n in names if n not in result]
        if missing:
            raise input_error("rescue.metrics", "result", "expected a RunResult or a row of a campaign's results "
                              f"(lacks {', '.join(missing)})")
        out = {}
        for n in names:
            v = result[n]
            out[n] = None if (isinstance(v, float) and np.isnan(v)) or v is pd.NA else v
        return out
    raise input_error("rescue.metrics", "result",
                      f"expected a RunResult or a row of a campaign's results, got {type(result).__name__}")

