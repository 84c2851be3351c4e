"""The figure of a run over time (`tools/plot run`, `rescue.plot.run`): positions and
velocities, one detector's residuals, the adversaries' links as they are isolated and
mu(t), sharing the time axis; with a zoomed column on the detection phase when it is
short beside the horizon."""
import math

import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from .colours import FALSE_ALARM_COLOUR, adversary_dash, adversary_marker, agent_colours
from .model import AXES, PlotError, residuals_of

ZOOM_FRACTION = 0.3  # every detection in the first 30% of the horizon: a zoomed column too
RESIDUAL_FLOOR = 1e-4
OUTSIDE = {"loc": "upper left", "bbox_to_anchor": (1.02, 1.0), "borderaxespad": 0.0, "fontsize": 7,
           "frameon": False}


def detection_phase_end(summary, horizon):
    """The end of the zoomed column, or None: when every detection and isolation falls in
    the first ZOOM_FRACTION of the horizon, a round time a little past the last."""
    times = [d["time"] for d in summary.get("detections", [])]
    times += [x["time"] for x in summary.get("isolated_links", [])]
    if not times or max(times) > ZOOM_FRACTION * horizon:
        return None
    last = max(1.1 * max(times), horizon / 100)
    step = 10 ** math.floor(math.log10(last)) / 2
    return min(horizon, math.ceil(last / step) * step)


def run_figure(summary, t, pos, vel, windows=(), residual_rows=None, agent=None, pe=None):
    """Positions and velocities over time (DoS windows shaded, detections dotted in the
    suspect's colour), with residual rows the |residuals| of detector `agent` (default: the
    first that detected) against its threshold, each adversary's links not yet isolated
    (with adversaries or isolations), and with `pe` (the JSON of `rescue graph pe --json`)
    mu(t), each window's value drawn at the window's centre. One colour per agent in every
    panel. When the detections all fall in the first ZOOM_FRACTION of the horizon, a left
    column shows the detection phase. With agents in the plane or in space (pos[i][k]:
    agent i along axis k), one panel of positions per axis and one of speeds |v|."""
    adversaries = sorted(set(summary.get("adversaries", [])))
    detections = summary.get("detections", [])
    d = len(pos[0]) if pos and pos[0] and isinstance(pos[0][0], (list, tuple)) else 1
    if d == 1:
        strips = ((pos, "position p"), (vel, "velocity v"))
    else:
        speeds = [[math.sqrt(sum(v[k][j] ** 2 for k in range(d))) for j in range(len(t))] for v in vel]
        strips = tuple(([p[k] for p in pos], f"position {AXES[k]}") for k in range(d)) + ((speeds, "speed |v|"),)
    residuals = None
    if residual_rows is not None:
        if agent is None:
            agent = detections[0]["detector"] if detections else 0
        residuals = residuals_of(residual_rows, agent)
        if not residuals:
            raise PlotError(f"no residuals of agent {agent} (the run recorded those of other detectors)")
    isolations = "adversary_links_each" in summary and bool(adversaries or summary.get("isolated_links"))
    heights = [2.2] * len(strips) + [2.2] * (residuals is not None) + [1.5] * isolations + [1.6] * (pe is not None)
    horizon = t[-1]
    zoom = detection_phase_end(summary, horizon)
    fig, grid = plt.subplots(len(heights), 2 if zoom else 1, sharex="col", sharey="row", squeeze=False,
                             figsize=(12.5 if zoom else 9.0, sum(heights) + 0.7), layout="constrained",
                             gridspec_kw={"height_ratios": heights, "width_ratios": [1, 1.5] if zoom else [1]})
    colours = agent_colours(len(pos), adversaries)
    styles = {"colours": colours, "adversaries": adversaries, "windows": windows, "detections": detections}
    for k, (series, label) in enumerate(strips):
        for ax in grid[k]:
            _strip(ax, t, series, styles, nonnegative=label.startswith("speed"))
        grid[k][0].set_ylabel(label)
    grid[0][-1].legend(handles=_agent_keys(len(pos), styles), **OUTSIDE)
    row = len(strips)
    if residuals is not None:
        for ax in grid[row]:
            _residual_panel(ax, residuals, agent, styles)
        grid[row][0].set_ylabel(f"agent {agent}\n|residual|")
        grid[row][-1].legend(markerscale=4, ncol=1 if len(residuals) <= 12 else 2, **OUTSIDE)
        row += 1
    if isolations:
        for ax in grid[row]:
            _isolation_panel(ax, summary, t[0], horizon, styles)
        grid[row][0].set_ylabel("adversary links\nnot isolated")
        grid[row][-1].legend(**OUTSIDE)
        row += 1
    if pe is not None:
        for ax in grid[row]:
            _mu_panel(ax, pe, windows)
        grid[row][0].set_ylabel(f"mu(t), T = {pe['window']:g} s\n(at window centres)")
        grid[row][-1].legend(**OUTSIDE)
    for column in zip(*grid):
        column[-1].set_xlabel("time (s)")
    grid[0][-1].set_xlim(t[0], horizon)
    if zoom:
        grid[0][0].set_xlim(t[0], zoom)
        grid[0][0].set_title(f"detection phase: {t[0]:g} to {zoom:g} s", fontsize=9)
        grid[0][1].set_title(f"whole run: {t[0]:g} to {horizon:g} s (dashed: end of the detection phase)",
                             fontsize=9)
        for ax in grid[:, 1]:
            ax.axvline(zoom, color="0.35", lw=0.8, ls=(0, (4, 2)), zorder=3)
    fig.suptitle(f"{summary['scenario']}: {summary.get('detector', '')}, {len(detections)} detections, "
                 f"{summary['false_alarms']} false alarms", fontsize=10)
    return fig


def _shade(ax, windows):
    for a, b in windows:
        ax.axvspan(a, b, color="0.85", lw=0, zorder=0)


def _suspect_colour(suspect, styles):
    return styles["colours"][suspect] if suspect in styles["adversaries"] else FALSE_ALARM_COLOUR


def _strip(ax, t, series, styles, nonnegative=False):
    adversaries, colours = styles["adversaries"], styles["colours"]
    _shade(ax, styles["windows"])
    for x in styles["detections"]:
        ax.axvline(x["time"], color=_suspect_colour(x["suspect"], styles), lw=0.6, ls=":", zorder=1)
    for i, s in enumerate(series):
        bad = i in adversaries
        ax.plot(t, s, lw=1.4 if bad else 0.9, ls=adversary_dash(i, adversaries) if bad else "-", color=colours[i],
                label=f"agent {i}" + (" (adversary)" if bad else ""), zorder=3 if bad else 2)
    coop = [i for i in range(len(series)) if i not in adversaries]
    if adversaries and coop:  # the cooperative agents' range: an attacker's e^t would flatten them
        lo = min(min(series[i]) for i in coop)
        hi = max(max(series[i]) for i in coop)
        pad = 0.5 * (hi - lo + 1e-9)
        ax.set_ylim(max(0.0, lo - pad) if nonnegative else lo - pad, hi + pad)


def _agent_keys(n, styles):
    adversaries, colours = styles["adversaries"], styles["colours"]
    coop = [i for i in range(n) if i not in adversaries]
    if len(coop) <= 12:
        keys = [Line2D([], [], color=colours[i], lw=0.9, label=f"agent {i}") for i in coop]
    else:
        keys = [Line2D([], [], color=colours[coop[len(coop) // 2]], lw=0.9,
                       label=f"{len(coop)} cooperative agents\n(viridis by id)")]
    keys += [Line2D([], [], color=colours[a], lw=1.4, ls=adversary_dash(a, adversaries), label=f"agent {a} (adversary)")
             for a in adversaries]
    if styles["windows"]:
        keys.append(Patch(color="0.85", label="DoS: every link cut"))
    if styles["detections"]:
        keys.append(Line2D([], [], color="0.3", lw=0.6, ls=":", label="detection\n(the suspect's colour)"))
    return keys


def _residual_panel(ax, residuals, agent, styles):
    adversaries, colours = styles["adversaries"], styles["colours"]
    _shade(ax, styles["windows"])
    for j, pts in sorted(residuals.items()):
        bad = j in adversaries
        ax.plot([p[0] for p in pts], [max(p[1], RESIDUAL_FLOOR) for p in pts], ".", ms=1.8 if bad else 1.2,
                color=colours[j], label=f"|r| of {j}" + (" (adversary)" if bad else ""))
    thr = sorted({(p[0], p[2]) for pts in residuals.values() for p in pts})
    ax.plot([p[0] for p in thr], [p[1] for p in thr], "k-", lw=0.9, label="threshold")
    ax.set_ylim(RESIDUAL_FLOOR, 5 * max(p[1] for p in thr))
    for x in styles["detections"]:
        if x["detector"] == agent:
            ax.axvline(x["time"], color=_suspect_colour(x["suspect"], styles), lw=0.8, ls=":")
    ax.set_yscale("log")


def _isolation_panel(ax, summary, start, horizon, styles):
    """Per adversary, its links to cooperative agents (those the topology offered during
    the run) not isolated yet: a step down at each isolation, marked; isolated links
    between cooperative agents (false alarms) counted up in grey."""
    adversaries, colours = styles["adversaries"], styles["colours"]
    cut = {a: [] for a in adversaries}
    cooperative = []
    for x in summary.get("isolated_links", []):
        ends = [e for e in x["link"] if e in cut]
        (cut[ends[0]] if ends else cooperative).append(x["time"])
    offered = dict(zip(summary.get("adversaries", []), summary["adversary_links_each"]))
    spread = min(0.12, 0.5 / max(1, len(adversaries)))  # equal counts drawn apart, not over each other
    for k, a in enumerate(adversaries):
        times, n = sorted(cut[a]), offered[a]
        y0 = n + spread * (k - (len(adversaries) - 1) / 2)
        ax.step([start] + times + [horizon], [y0 - c for c in range(len(times) + 1)] + [y0 - len(times)],
                where="post", color=colours[a], ls=adversary_dash(a, adversaries), lw=1.3,
                label=f"agent {a}: {len(times)} of {n} links isolated"
                      + (f" by {times[-1]:g} s" if times and len(times) == n else ""))
        ax.plot(times, [y0 - c - 1 for c in range(len(times))], adversary_marker(a, adversaries), ms=3,
                color=colours[a])
    if cooperative:
        times = sorted(cooperative)
        ax.step([start] + times + [horizon], list(range(len(times) + 1)) + [len(times)], where="post",
                color=FALSE_ALARM_COLOUR, lw=1.1, label=f"links between cooperative agents isolated: {len(times)}")
    top = max(list(offered.values()) + [len(cooperative), 1])
    ax.set_ylim(-0.6, top + 0.6)
    ax.yaxis.set_major_locator(MaxNLocator(integer=True, nbins=5))


def _mu_panel(ax, pe, windows):
    _shade(ax, windows)
    half = pe["window"] / 2  # mu_t's [s, mu] is the window [s, s + T): drawn at s + T/2
    ax.plot([p[0] + half for p in pe["mu_t"]], [p[1] for p in pe["mu_t"]], lw=1.0, color="tab:blue",
            label="mu(t), network")
    if pe.get("induced", {}).get("mu_t"):
        ax.plot([p[0] + half for p in pe["induced"]["mu_t"]], [p[1] for p in pe["induced"]["mu_t"]], lw=1.0,
                ls="--", color="tab:green", label="mu(t), without the adversaries")
