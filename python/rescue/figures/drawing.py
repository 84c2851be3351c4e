"""Drawing the figures of rescue-sim (matplotlib) from a run's model (`Run`, model.py) or a
campaign's summary (the run over time is time_series.py's): the figures return matplotlib
figures; `save` writes one as PNG and PDF."""
import bisect
import collections
import json
import math
import os
import tempfile
import textwrap

import matplotlib.pyplot as plt

from .colours import adversary_dash, agent_colours
from .comparison import check_campaign as _check, short_labels, value_key
from .model import PlotError, default_instants, event_log, frame_indices, in_dos, isolations, links_at, positions_at


def view_limits(run):
    """[(lo, hi), ...] per axis: the whole team's extent over the run, cut at twice the
    cooperative agents' extent beyond it when an adversary flies off, with a margin."""
    adversaries = set(run.summary.get("adversaries", []))
    coop = [i for i in range(len(run.pos)) if i not in adversaries] or list(range(len(run.pos)))
    out = []
    for k in range(run.dimension):
        clo, chi = min(min(run.pos[i][k]) for i in coop), max(max(run.pos[i][k]) for i in coop)
        alo, ahi = min(min(p[k]) for p in run.pos), max(max(p[k]) for p in run.pos)
        span = max(chi - clo, 1e-6)
        lo, hi = max(alo, clo - 2 * span), min(ahi, chi + 2 * span)
        pad = 0.06 * (hi - lo) + 0.15
        out.append((lo - pad, hi + pad))
    return out

def _axes_label(ax, d):
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if d == 3:
        ax.set_zlabel("z (m)")

def _limit(ax, limits, zoom=0.9):
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    if len(limits) == 3:
        from matplotlib.ticker import MaxNLocator
        ax.set_zlim(*limits[2])
        ax.set_box_aspect([hi - lo for lo, hi in limits], zoom=zoom)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(MaxNLocator(4))
        ax.tick_params(labelsize=7)
    else:
        ax.set_aspect("equal", adjustable="box")

def _draw_team(ax, run, when, colours, cut, trail=True, fontsize=6):
    """The team at time `when` on `ax`: links in use grey, links isolated by then red
    dashed, agents (adversaries red crosses) with their ids; returns the links in use."""
    adversaries = set(run.summary.get("adversaries", []))
    pts = positions_at(run, when)
    if trail:
        k = bisect.bisect_right(run.t, when)
        for i, axes in enumerate(run.pos):
            ax.plot(*[s[:k] for s in axes], color=colours[i], lw=0.6, alpha=0.35, zorder=1)
    links = links_at(run.network, when)
    for i, j in links:
        ax.plot(*zip(pts[i], pts[j]), color="0.35", lw=1.0, zorder=2)
    for t_cut, (i, j), _ in cut:
        if t_cut <= when + 1e-9:
            ax.plot(*zip(pts[i], pts[j]), color="tab:red", lw=1.0, ls=(0, (3, 2)), zorder=2)
    for i, p in enumerate(pts):
        bad = i in adversaries
        ax.plot(*[[c] for c in p], marker="X" if bad else "o", ms=7 if bad else 5, color=colours[i],
                mec="k", mew=0.4, ls="none", zorder=4)
        ax.text(*p, f"  {i}", fontsize=fontsize, color="darkred" if bad else "k", va="bottom", zorder=5)
    return links

def _adversary_keys(adversaries, colours, limit, ms=6, ls="--"):
    """Legend keys of the adversaries: one each, in its colour (one for them all past
    `limit`)."""
    from matplotlib.lines import Line2D

    def key(i, label):
        return Line2D([], [], marker="X", ms=ms, color=colours[i], mec="k", mew=0.4,
                      ls=adversary_dash(i, adversaries) if ls != "none" else "none", label=label)

    if len(adversaries) > limit:
        return [key(adversaries[0], f"{len(adversaries)} adversaries (X, a colour each)")]
    return [key(i, f"agent {i} (adversary)") for i in adversaries]

def team_figure(run, at=None):
    """A run in the plane (d = 2) or in space (d = 3), from `read_run`: the agents'
    trajectories (cooperative agents one colour each, adversaries red dashed; start circle,
    end square or cross) and the network at the instants `at` (default, in the plane,
    `default_instants`; in space, none but the end, drawn with the trajectories): one panel
    per instant, links in use grey (the trace's network lines), links isolated by then red
    dashed (the caption says when each was cut), "DoS" in the title and a red tint inside
    a window cutting every link."""
    d = run.dimension
    if d not in (2, 3):
        raise PlotError(f"the team's figure draws agents in the plane or in space (dimension 2 or 3), "
                        f"not dimension {d}")
    summary, horizon = run.summary, run.t[-1]
    if at is None:
        at = default_instants(run) if d == 2 else []
    for when in at:
        if not run.t[0] - 1e-9 <= when <= horizon + 1e-9:
            raise PlotError(f"--at {when:g}: outside the samples [{run.t[0]:g}, {horizon:g}] s")
    adversaries = set(summary.get("adversaries", []))
    n = len(run.pos)
    colours = agent_colours(n, adversaries)
    cut = isolations(run)
    limits = view_limits(run)
    proj = {"projection": "3d"} if d == 3 else {}
    # Column units of u inches: the trajectories 2 x 2 units, each instant 1 x 1 (2 x 2 when
    # there is one), each as tall as the view's aspect makes it.
    aspect = 1.0 if d == 3 else (limits[1][1] - limits[1][0]) / (limits[0][1] - limits[0][0])
    aspect = min(max(aspect, 0.4), 2.5)
    u = min(2.5, 3.4 / aspect)
    rows = 1 if len(at) <= 1 else 2
    cols = 0 if not at else 2 if len(at) == 1 else math.ceil(len(at) / 2)
    fig = plt.figure(figsize=((2 + cols) * u + 0.6, 2 * u * aspect + 1.9), layout="constrained")
    grid = fig.add_gridspec(rows, 1 + (len(at) > 0) if len(at) <= 1 else 2 + cols,
                            width_ratios=None if len(at) <= 1 else [1, 1] + [1] * cols)
    main = fig.add_subplot(grid[:, 0] if len(at) <= 1 else grid[:, :2], **proj)
    for i, axes in enumerate(run.pos):
        bad = i in adversaries
        main.plot(*axes, color=colours[i], lw=1.3 if bad else 1.0, ls=adversary_dash(i, adversaries) if bad else "-",
                  zorder=2)
        main.plot(*[[s[0]] for s in axes], marker="o", ms=5, mfc="white", mec=colours[i], mew=1.0, ls="none",
                  zorder=3)
        main.plot(*[[s[-1]] for s in axes], marker="X" if bad else "s", ms=7 if bad else 4.5, color=colours[i],
                  mec="k", mew=0.4, ls="none", zorder=3)
    if d == 3:
        _draw_team(main, run, horizon, colours, cut, trail=False, fontsize=7)
        main.set_title(f"trajectories, {run.t[0]:g} to {horizon:g} s, and the network at the end "
                       f"({len(links_at(run.network, horizon))} links)", fontsize=9)
    else:
        for i, axes in enumerate(run.pos):
            main.text(axes[0][-1], axes[1][-1], f"  {i}", fontsize=7, va="bottom",
                      color="darkred" if i in adversaries else "k", zorder=5)
        main.set_title(f"trajectories, {run.t[0]:g} to {horizon:g} s (ids at the end)", fontsize=9)
    _limit(main, limits)
    _axes_label(main, d)
    main.grid(alpha=0.25)
    from matplotlib.lines import Line2D
    keys = [Line2D([], [], marker="o", mfc="white", mec="0.3", ls="none", label="start"),
            Line2D([], [], marker="s", color="0.3", ls="none", label="end"),
            *_adversary_keys(sorted(adversaries), colours, limit=6, ls="--"),
            Line2D([], [], color="0.35", lw=1.0, label="link in use"),
            Line2D([], [], color="tab:red", ls=(0, (3, 2)), label="isolated link")]
    main.legend(handles=keys, fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.07),
                frameon=False)
    for k, when in enumerate(at):
        ax = fig.add_subplot(grid[0, 1] if len(at) == 1 else grid[k // cols, 2 + k % cols], **proj)
        links = _draw_team(ax, run, when, colours, cut)
        dos = in_dos(run.windows, when)
        ax.set_title(f"t = {when:g} s: {len(links)} links" + (", DoS (every link cut)" if dos else ""),
                     fontsize=8, color="darkred" if dos else "k")
        if dos:
            ax.set_facecolor("#fbe4e4")
        _limit(ax, limits)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.25)
    if cut:
        groups = {}
        for t_cut, (i, j), _ in cut:
            groups.setdefault(t_cut, []).append(f"{i}\u2013{j}")
        parts = [f"{', '.join(links)} at {t_cut:g} s" for t_cut, links in groups.items()]
        shown = "; ".join(parts[:8]) + (f"; and {len(parts) - 8} more instants" if len(parts) > 8 else "")
        fig.supxlabel(f"isolated links (red dashed): {shown}", fontsize=8, color="darkred")
    where = "in the plane" if d == 2 else "in space"
    dos = ", ".join(f"[{a:g}, {b:g})" for a, b in run.windows)
    fig.suptitle(f"{summary['scenario']}: {n} agents {where}, {summary.get('detector', '')}, "
                 f"{len(summary.get('detections', []))} detections, {summary.get('false_alarms', 0)} false alarms"
                 + (f"; DoS {dos} s" if dos else "")
                 + ("" if run.events else " (no trace.jsonl: links unknown)"), fontsize=10)
    return fig

TeamAnimation = collections.namedtuple("TeamAnimation", "fig draw frames")
TeamAnimation.__doc__ = """What `team_animation` gives: the figure, draw(k) drawing the team at
sample k, and the frames (sample indices). `save_animation` writes it;
matplotlib.animation.FuncAnimation(fig, draw, frames) shows it in a notebook."""

def team_animation(run, frames=200, trail=1.5):
    """A `TeamAnimation` of a run in the plane or in space, from `read_run`: the agents at
    sample instants (at most `frames`, evenly spread) with their last `trail` seconds, the
    links in use (the trace's network lines), isolated links red dashed (thick for 0.75 s
    after the cut), a red tint and "DoS" inside a window cutting every link, the time and
    the latest events ("2.93 s  agents 3 and 8 isolate 2")."""
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    d = run.dimension
    if d not in (2, 3):
        raise PlotError(f"--animate: the agents of this run move on a line (dimension {d}); animations are "
                        f"drawn for runs in the plane or in space (dimension 2 or 3)")
    summary = run.summary
    adversaries = set(summary.get("adversaries", []))
    n = len(run.pos)
    colours = agent_colours(n, adversaries)
    cut = isolations(run)
    log = event_log(run)
    limits = view_limits(run)
    indices = frame_indices(len(run.t), frames)
    # In inches: the view 4.6 high (as wide as its aspect makes it), a 2.9 wide column right
    # of it for the time, the keys and the events.
    height, right = 5.6, 2.9
    if d == 3:
        from mpl_toolkits.mplot3d.art3d import Line3DCollection
        width_ax, left = 5.2, 0.1
    else:
        aspect = (limits[1][1] - limits[1][0]) / (limits[0][1] - limits[0][0])
        width_ax, left = min(max(4.6 / aspect, 3.0), 7.5), 0.65
    width = left + width_ax + 0.35 + right
    fig = plt.figure(figsize=(width, height))
    if d == 3:
        ax = fig.add_axes([left / width, 0.04, width_ax / width, 0.92], projection="3d")
        Collection = Line3DCollection
    else:
        ax = fig.add_axes([left / width, 0.55 / height, width_ax / width, 4.6 / height])
        Collection = LineCollection
    _limit(ax, limits, zoom=0.8)
    _axes_label(ax, d)
    ax.grid(alpha=0.25)
    links = Collection([], colors="0.35", linewidths=1.1, zorder=2)
    old = Collection([], colors="tab:red", linewidths=1.0, linestyles=(0, (3, 2)), zorder=2)
    new = Collection([], colors="tab:red", linewidths=3.5, zorder=3)
    for c in (links, old, new):
        ax.add_collection(c)
    trails = [ax.plot(*[[] for _ in range(d)], color=colours[i], lw=0.8, alpha=0.5, zorder=1)[0] for i in range(n)]
    dots = [ax.plot(*[[0.0] for _ in range(d)], marker="X" if i in adversaries else "o",
                    ms=9 if i in adversaries else 7, color=colours[i], mec="k", mew=0.5, ls="none", zorder=4)[0]
            for i in range(n)]
    labels = [ax.text(*[0.0] * d, f"  {i}", fontsize=7, color="darkred" if i in adversaries else "k",
                      va="bottom", zorder=5) for i in range(n)]
    x0 = (left + width_ax + 0.35) / width
    where = "in the plane" if d == 2 else "in space"
    title = f"{summary['scenario']}: {n} agents {where}, {summary.get('detector', '')}"
    fig.text(x0, 0.97, "\n".join(textwrap.wrap(title, 40)[:2]), fontsize=9, va="top")
    clock = fig.text(x0, 0.87, "", fontsize=14, family="monospace", va="top")
    dos_text = fig.text(x0, 0.785, "", fontsize=11, color="darkred", weight="bold", va="top",
                        bbox=dict(boxstyle="round,pad=0.25", fc="#fbe4e4", ec="darkred"))
    keys = [Line2D([], [], marker="o", color=colours[min(set(range(n)) - adversaries, default=0)], mec="k",
                   mew=0.5, ls="none", label="cooperative agent"),
            *_adversary_keys(sorted(adversaries), colours, limit=3, ms=8, ls="none"),
            Line2D([], [], color="0.35", lw=1.1, label="link in use"),
            Line2D([], [], color="tab:red", lw=1.0, ls=(0, (3, 2)), label="isolated link"),
            Line2D([], [], color="tab:red", lw=3.5, label="just isolated")]
    fig.legend(handles=keys, loc="upper left", bbox_to_anchor=(x0 - 0.01, 0.72), fontsize=8, frameon=False)
    fig.text(x0, 0.47, "events", fontsize=9, weight="bold", va="top")
    lines = [fig.text(x0, 0.43 - 0.042 * k, "", fontsize=8, va="top") for k in range(8)]
    dos = ", ".join(f"[{a:g}, {b:g})" for a, b in run.windows)
    fig.text(x0, 0.03, (f"DoS windows {dos} s" if dos else "no DoS window")
             + ("" if run.events else "\n(no trace.jsonl: links unknown)"), fontsize=8, va="bottom", color="0.3")

    def draw(k):
        when = run.t[k]
        pts = positions_at(run, when)
        links.set_segments([(pts[i], pts[j]) for i, j in links_at(run.network, when)])
        old.set_segments([(pts[i], pts[j]) for t_cut, (i, j), _ in cut if t_cut <= when + 1e-9])
        fresh = [(pts[i], pts[j]) for t_cut, (i, j), _ in cut if 0 <= when - t_cut < 0.75]
        new.set_segments(fresh)
        first = bisect.bisect_left(run.t, when - trail)
        for i in range(n):
            if d == 3:
                trails[i].set_data_3d(*[s[first:k + 1] for s in run.pos[i]])
                dots[i].set_data_3d(*[[c] for c in pts[i]])
                labels[i].set_position_3d(pts[i])
            else:
                trails[i].set_data(*[s[first:k + 1] for s in run.pos[i]])
                dots[i].set_data(*[[c] for c in pts[i]])
                labels[i].set_position(pts[i])
        clock.set_text(f"t = {when:5.2f} s")
        dos = in_dos(run.windows, when)
        dos_text.set_text("DoS: every link cut" if dos else "")
        dos_text.set_visible(dos)
        ax.set_facecolor("#fbe4e4" if dos else "white")
        past = [e for e in log if e[0] <= when + 1e-9][-len(lines):]
        for line, k2 in zip(lines, range(len(lines))):
            if k2 < len(past):
                t_e, what = past[k2]
                line.set_text(f"{t_e:5.2f} s  {what}")
                line.set_color("darkred" if when - t_e < 1.5 else "0.35")
            else:
                line.set_text("")
        return []

    return TeamAnimation(fig, draw, indices)

def save_animation(animation, path, fps=20, dpi=100):
    """Writes a `TeamAnimation` to `path` (.gif with matplotlib's PillowWriter, .mp4 with
    its FFMpegWriter), whole or not at all; returns [path]."""
    from matplotlib import animation as writers

    if fps <= 0:
        raise PlotError(f"--fps {fps}: more than 0")
    ext = os.path.splitext(path)[1].lower()
    if ext == ".mp4":
        if not writers.FFMpegWriter.isAvailable():
            raise PlotError("--animation-format mp4: ffmpeg not found; use gif")
        writer = writers.FFMpegWriter(fps=fps)
    elif ext == ".gif":
        writer = writers.PillowWriter(fps=fps)
    else:
        raise PlotError(f"{path}: an animation is a .gif or an .mp4")
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), suffix=ext)
    os.close(fd)
    try:
        # Each frame drawn once (FuncAnimation.save would draw it twice: for the canvas, then
        # for the writer).
        with writer.saving(animation.fig, tmp, dpi):
            for k in animation.frames:
                animation.draw(k)
                writer.grab_frame()
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return [path]

def _label(value):
    return value if isinstance(value, str) else json.dumps(value)

def _groups(summary, x):
    """Points grouped by the values of the other swept paths, each group sorted along x."""
    others = [p for p in summary["sweep"] if p != x]
    groups = {}
    for p in summary["points"]:
        groups.setdefault(tuple(value_key(p["values"][o]) for o in others), []).append(p)
    numeric = all(isinstance(p["values"][x], (int, float)) for p in summary["points"])
    # Short names of the other paths' values ("dp_msr F=1" for a defence object).
    names = {}
    for o in others:
        values = list({value_key(p["values"][o]): p["values"][o] for p in summary["points"]}.values())
        names[o] = dict(zip((value_key(v) for v in values), short_labels(values)))
    out = []
    for points in groups.values():
        if numeric:
            points.sort(key=lambda p: p["values"][x])
        out.append((", ".join(f"{o} = {names[o][value_key(points[0]['values'][o])]}" for o in others), points))
    return out, numeric

def _errors(metrics):
    """errorbar's [below, above] from means and 95% intervals (never negative from rounding)."""
    return [[max(0.0, m["mean"] - m["ci95"][0]) for m in metrics],
            [max(0.0, m["ci95"][1] - m["mean"]) for m in metrics]]

def metric_figure(summary, x, y):
    """A metric's mean and 95% interval against the swept value at x, one line per value of
    the other swept paths."""
    _check(summary, x, [y])
    groups, numeric = _groups(summary, x)
    categories = [] if numeric else list(dict.fromkeys(value_key(p["values"][x]) for p in summary["points"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    drawn = []
    for label, points in groups:
        xs = [p["values"][x] if numeric else categories.index(value_key(p["values"][x])) for p in points]
        pts = [(xv, p["metrics"][y]) for xv, p in zip(xs, points) if p["metrics"][y]["mean"] is not None]
        for xv, p in zip(xs, points):
            if p["metrics"][y].get("applicable") is False:  # a defence that tests for nothing
                ax.text(xv, 0.5, "n/a", transform=ax.get_xaxis_transform(), ha="center", fontsize=7, color="0.4")
        if pts:
            ax.errorbar([a for a, _ in pts], [m["mean"] for _, m in pts], yerr=_errors([m for _, m in pts]),
                        marker="o", ms=4, capsize=3, lw=1.2, label=label or None)
            drawn += [m["mean"] for _, m in pts]
    positive = [v for v in drawn if v > 0]
    if len(positive) >= 2 and len(positive) == len(drawn) and max(positive) / min(positive) > 100:
        ax.set_yscale("log")  # values over decades
    if not numeric:
        ax.set_xticks(range(len(categories)), short_labels([json.loads(c) for c in categories]), rotation=20)
    elif all(isinstance(p["values"][x], int) for p in summary["points"]):
        ax.set_xticks(sorted({p["values"][x] for p in summary["points"]}))  # counts: whole ticks
    interval = summary["points"][0]["metrics"][y]["interval"]
    interval = {"wilson": "Wilson", "student_t": "Student t"}.get(interval, interval)
    ax.set_xlabel(x)
    ax.set_ylabel(f"{y}\n(mean, 95% {interval} interval)")
    ax.set_title(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    if any(label for label, _ in groups):
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)  # beside the data
    ax.grid(alpha=0.3)
    return fig  # saved with bbox_inches="tight": the legend beside the axes is kept

def roc_figure(summary, rows, x):
    """The ROC curve over the threshold swept at x (detection rate against false-alarm rate,
    one point per threshold) and the distribution of the runs' times to detection; `rows`
    are results.csv's (dicts with the columns x, error and mean_time_to_detection)."""
    # Alarms on agents behaving cooperatively at the time: detections of a cooperative agent
    # and detections of an adversary before its attack started.
    alarm = "false_alarm_rate_with_early"
    _check(summary, x, ["detection_rate", alarm])
    groups, numeric = _groups(summary, x)
    fig, (roc, ttd) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, points in groups:
        pts = [p for p in points
               if p["metrics"]["detection_rate"]["mean"] is not None and p["metrics"][alarm]["mean"] is not None]
        if not pts:
            continue
        fa = [p["metrics"][alarm] for p in pts]
        dr = [p["metrics"]["detection_rate"] for p in pts]
        xs, ys = [m["mean"] for m in fa], [m["mean"] for m in dr]
        roc.errorbar(xs, ys, xerr=_errors(fa), yerr=_errors(dr), marker="o", ms=4, capsize=2, lw=1.0,
                     label=label or None)
        for xv, yv, p in zip(xs, ys, pts):
            roc.annotate(_label(p["values"][x]), (xv, yv), fontsize=6, xytext=(3, -8), textcoords="offset points")
    roc.set_xlabel("false-alarm rate (alarms on agents not attacking at the time,\n"
                   "early detections of adversaries included, / link directions)")
    roc.set_ylabel("detection rate (detected after the attack's start\n/ existing attacker links)")
    roc.set_xlim(left=-0.02)
    roc.set_ylim(-0.02, 1.02)
    roc.set_title(f"ROC over {x} (95% Wilson intervals)", fontsize=9)
    roc.grid(alpha=0.3)
    if any(label for label, _ in groups):
        roc.legend(fontsize=7, loc="lower right")
    times = {}
    for row in rows:
        value = row["mean_time_to_detection"]
        if row["error"] or value in ("", None) or (isinstance(value, float) and math.isnan(value)):
            continue
        x_value = row[x] if not isinstance(row[x], str) else json.loads(row[x])
        times.setdefault(value_key(x_value), []).append(float(value))
    points = sorted(summary["points"], key=lambda p: p["values"][x]) if numeric else summary["points"]
    values = list({value_key(p["values"][x]): p["values"][x] for p in points}.values())
    shown = [(v, times[value_key(v)]) for v in values if times.get(value_key(v))]
    if shown:
        ttd.boxplot([d for _, d in shown], labels=[_label(v) for v, _ in shown], showmeans=True)
    ttd.set_xlabel(x)
    ttd.set_ylabel("time to detection (s) from the attack's start\n(per run: mean over detected attacker links)")
    ttd.set_title("time-to-detection distribution", fontsize=9)
    ttd.grid(alpha=0.3)
    fig.suptitle(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    return fig

def save(fig, stem):
    """Writes STEM.png and STEM.pdf, each whole or not at all; returns their paths. The
    figure stays open (a notebook still shows it; plt.close(fig) frees it)."""
    written = []
    for ext in ("png", "pdf"):
        out = f"{stem}.{ext}"
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(out)), suffix="." + ext)
        os.close(fd)
        try:
            fig.savefig(tmp, dpi=150, bbox_inches="tight")
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would hide the figure from others
            os.replace(tmp, out)
        except BaseException:
            os.unlink(tmp)
            raise
        written.append(out)
    return written
