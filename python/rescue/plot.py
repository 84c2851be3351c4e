"""rescue.plot: the figures of ``tools/plot`` (the same code: rescue/figures/) from
results in memory. Each function returns a matplotlib Figure; ``save(fig, stem)``
writes STEM.png and STEM.pdf."""
from __future__ import annotations

import os
from typing import Optional, Union

from . import figures
from .analysis import PeResult
from .campaign import CampaignResult
from .runs import RunResult

PlotError = figures.PlotError
save = figures.save


def run(result: RunResult, *, agent: Optional[int] = None, pe: Union[PeResult, dict, None] = None):
    """Positions and velocities over time with DoS windows shaded and detections dotted in
    the suspect's colour; with recorded residuals, the |residuals| of detector ``agent``
    (default: the first that detected) against its threshold; each adversary's links not
    isolated yet; with ``pe`` (rescue.pe's result), mu(t) of the network and of the
    network without the adversaries, each window's value at its centre. One colour per
    agent in every panel; a left column on the detection phase when it is short beside
    the horizon (docs/outputs.md). Needs a run with ``samples=dt``."""
    if result._samples is None:
        raise PlotError("the run recorded no samples: run it with samples=dt")
    t = result.times.tolist()
    # figures' series: pos[i] of agent i on a line, pos[i][k] along axis k in R^d
    pos = result.positions.T.tolist() if result.dimension == 1 else result.positions.transpose(1, 2, 0).tolist()
    vel = result.velocities.T.tolist() if result.dimension == 1 else result.velocities.transpose(1, 2, 0).tolist()
    windows = figures.dos_windows(result.summary)
    rows = None
    if result._residuals is not None:
        r = result._residuals
        rows = list(zip(r["time"], r["detector"], r["neighbour"], r["value"], r["threshold"]))
    report = pe.report if isinstance(pe, PeResult) else pe
    return figures.run_figure(result.summary, t, pos, vel, windows, rows, agent, report)


def _team_run(result: RunResult):
    if result._samples is None or result._trace_text is None:
        raise PlotError("the run recorded no samples or no trace: run it with samples=dt, trace=True")
    if result.dimension == 1:
        raise PlotError("the team's picture is for agents in the plane or in space (dimension 1 here): use plot.run")
    events = figures.events(result.trace_records())
    pos = result.positions.transpose(1, 2, 0).tolist()
    vel = result.velocities.transpose(1, 2, 0).tolist()
    rows = None
    if result._residuals is not None:
        r = result._residuals
        rows = list(zip(r["time"], r["detector"], r["neighbour"], r["value"], r["threshold"]))
    return figures.Run(result.summary, result.dimension, result.times.tolist(), pos, vel,
                       figures.dos_windows(result.summary), rows, events,
                       figures.network_steps(events))


def team(result: RunResult, *, at=None):
    """Agents in the plane (or in space): trajectories, adversaries marked, and the links
    in use at the instants ``at`` (default: a few), isolated links drawn apart -- the
    figure of ``tools/plot run`` for d > 1. Needs ``samples=dt`` and ``trace=True``."""
    return figures.team_figure(_team_run(result), at)


def animation(result: RunResult, path: str, *, fps: int = 20, frames: int = 200):
    """Writes the team's animation (``tools/plot run --animate``) to ``path`` (.gif, or .mp4
    where ffmpeg is installed) and returns the path."""
    figures.save_animation(figures.team_animation(_team_run(result), frames=frames), os.fspath(path), fps=fps)
    return os.fspath(path)


def campaign(out: Union[str, CampaignResult], x: str, y=None, *, roc: bool = False, labels=None):
    """A campaign's metric ``y`` (mean and 95% interval) against the swept path ``x``, one
    line per value of the other swept paths; or, with ``roc`` and ``x`` a swept detector
    threshold, the ROC curve and the time-to-detection distribution (``rescue campaign
    plot``). When ``x``'s values are not numbers (methods), ``y`` is a list of metrics or
    ``labels`` ({value: name}) is given, a comparison: one panel per metric, methods as
    named categories, "n/a" where a metric does not apply, and for a paired campaign the
    paired differences to the first method (tools/plot --help says all)."""
    directory = out.out if isinstance(out, CampaignResult) else os.fspath(out)
    summary, rows = figures.read_campaign_dir(directory)
    if roc:
        return figures.roc_figure(summary, rows, x)
    if not y:
        raise PlotError("y: a metric of summary.json is required (or roc=True)")
    metrics = [y] if isinstance(y, str) else list(y)
    categorical = any(not isinstance(p["values"].get(x), (int, float)) for p in summary["points"])
    if len(metrics) > 1 or categorical or labels:
        return figures.comparison_figure(summary, x, metrics, labels)
    return figures.metric_figure(summary, x, metrics[0])
