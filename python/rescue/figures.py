"""The figures of rescue-sim, drawn from plain data: one implementation for `tools/plot`
(which reads a run's or a campaign's files) and `rescue.plot` (which has them in memory).

This module imports only matplotlib and the standard library, never the compiled
package, so `tools/plot` loads it by path on a machine without the Python package.
The functions return matplotlib figures; `save` writes one as PNG and PDF.
"""
import csv
import json
import math
import os
import tempfile

import matplotlib.pyplot as plt


class PlotError(Exception):
    """A figure cannot be drawn from what was given (the message says what is missing)."""


def _need(path, what):
    if not os.path.exists(path):
        raise PlotError(f"{path}: missing ({what})")
    return path


# ---- data of a run --------------------------------------------------------------------


def dos_windows(events, horizon):
    """Intervals during which every link was down, from the trace's dos_start/dos_end events
    (dicts with "type", "t" and, for a per-link window, "links")."""
    open_all, windows, start = 0, [], None
    for e in events:
        if e["type"] not in ("dos_start", "dos_end") or e.get("links"):
            continue
        if e["type"] == "dos_start":
            open_all += 1
            if open_all == 1:
                start = e["t"]
        else:
            open_all -= 1
            if open_all == 0:
                windows.append((start, e["t"]))
    if open_all > 0:
        windows.append((start, horizon))
    return windows


def residuals_of(rows, agent):
    """{neighbour: [(t, |r|, threshold), ...]} of one detector, from (t, detector, neighbour,
    residual, threshold) rows."""
    out = {}
    for t, detector, neighbour, r, eps in rows:
        if int(detector) == agent:
            out.setdefault(int(neighbour), []).append((float(t), abs(float(r)), float(eps)))
    return out


def read_run_dir(run_dir):
    """summary, times, positions, velocities, DoS windows and residual rows (None without
    residuals.csv) of `rescue run --out DIR` with the trace, samples and residuals in DIR."""
    with open(_need(os.path.join(run_dir, "summary.json"), "rescue run --out")) as f:
        summary = json.load(f)
    with open(_need(os.path.join(run_dir, "samples.csv"), "rescue run --samples")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    n = sum(1 for h in header if h.startswith("p"))
    t = [r[0] for r in data]
    pos = [[r[1 + i] for r in data] for i in range(n)]
    vel = [[r[1 + n + i] for r in data] for i in range(n)]
    events = []
    trace = os.path.join(run_dir, "trace.jsonl")
    if os.path.exists(trace):
        with open(trace) as f:
            events = [json.loads(line) for line in f]
    residual_rows = None
    res_path = os.path.join(run_dir, "residuals.csv")
    if os.path.exists(res_path):
        with open(res_path) as f:
            residual_rows = [(r["t"], r["detector"], r["neighbour"], r["residual"], r["threshold"])
                             for r in csv.DictReader(f)]
    return summary, t, pos, vel, dos_windows(events, summary["horizon"]), residual_rows


# ---- the figure of a run --------------------------------------------------------------


def _shade(ax, windows):
    for a, b in windows:
        ax.axvspan(a, b, color="0.85", lw=0, zorder=0)


def _mark(ax, detections):
    for d in detections:
        ax.axvline(d["time"], color="tab:red", lw=0.6, ls=":", zorder=1)


def run_figure(summary, t, pos, vel, windows=(), residual_rows=None, agent=None, pe=None):
    """Positions and velocities over time (DoS windows shaded, detections dotted), with
    residual rows the |residuals| of detector `agent` (default: the first that detected)
    against its threshold, and with `pe` (the JSON of `rescue graph pe --json`) mu(t)."""
    adversaries = set(summary.get("adversaries", []))
    detections = summary.get("detections", [])
    panels = 2 + (residual_rows is not None) + (pe is not None)
    fig, axes = plt.subplots(panels, 1, figsize=(7.5, 2.3 * panels), sharex=True)
    # One colour per agent in every panel: red (dashed) for adversaries only, viridis for
    # the cooperative agents in id order.
    coop = [i for i in range(len(pos)) if i not in adversaries]
    cmap = plt.get_cmap("viridis")

    def colour(i):
        return "tab:red" if i in adversaries else cmap(0.9 * coop.index(i) / max(1, len(coop) - 1))

    axes[0].set_title(f"{summary['scenario']}: {summary.get('detector', '')}, {len(detections)} "
                      f"detections, {summary['false_alarms']} false alarms", fontsize=10)
    for k, (series, label) in enumerate(((pos, "position p"), (vel, "velocity v"))):
        ax = axes[k]
        _shade(ax, windows)
        _mark(ax, detections)
        for i, s in enumerate(series):
            bad = i in adversaries
            ax.plot(t, s, lw=1.4 if bad else 0.9, ls="--" if bad else "-", color=colour(i),
                    label=f"agent {i}" + (" (adv.)" if bad else ""))
        ax.set_ylabel(label)
        if adversaries and coop:  # the cooperative agents' range: an attacker's e^t would flatten them
            lo = min(min(series[i]) for i in coop)
            hi = max(max(series[i]) for i in coop)
            pad = 0.5 * (hi - lo + 1e-9)
            ax.set_ylim(lo - pad, hi + pad)
    if len(pos) <= 12:
        axes[0].legend(fontsize=6, ncol=4, loc="upper left")
    row = 2
    if residual_rows is not None:
        ax = axes[row]
        row += 1
        if agent is None:
            agent = detections[0]["detector"] if detections else 0
        res = residuals_of(residual_rows, agent)
        if not res:
            raise PlotError(f"no residuals of agent {agent} (the run recorded those of other detectors)")
        _shade(ax, windows)
        floor = 1e-4
        for j, pts in sorted(res.items()):
            bad = j in adversaries
            ax.plot([p[0] for p in pts], [max(p[1], floor) for p in pts], ".", ms=1.8 if bad else 1.2,
                    color=colour(j), label=f"|r| of {j}" + (" (adv.)" if bad else ""))
        thr = sorted({(p[0], p[2]) for pts in res.values() for p in pts})
        ax.plot([p[0] for p in thr], [p[1] for p in thr], "k-", lw=0.9, label="threshold")
        ax.set_ylim(floor, 5 * max(p[1] for p in thr))
        for d in detections:
            if d["detector"] == agent:
                ax.axvline(d["time"], color="tab:red", lw=0.8, ls=":")
        ax.set_ylabel(f"agent {agent}\n|residual|")
        ax.set_yscale("log")
        ax.legend(fontsize=6, ncol=3, loc="best")
    if pe is not None:
        ax = axes[row]
        _shade(ax, windows)
        ax.plot([p[0] for p in pe["mu_t"]], [p[1] for p in pe["mu_t"]], lw=1.0, label="mu(t), network")
        if pe.get("induced", {}).get("mu_t"):
            ax.plot([p[0] for p in pe["induced"]["mu_t"]], [p[1] for p in pe["induced"]["mu_t"]], lw=1.0,
                    label="mu(t), without adversaries")
        ax.set_ylabel(f"mu(t), T = {pe['window']} s")
        ax.legend(fontsize=6, loc="upper left")
    axes[-1].set_xlabel("time (s)")
    return fig


# ---- the figures of a campaign --------------------------------------------------------


def read_campaign_dir(campaign_dir):
    """summary.json and the rows of results.csv (dicts of strings) of a campaign directory."""
    with open(_need(os.path.join(campaign_dir, "summary.json"), "rescue campaign run")) as f:
        summary = json.load(f)
    with open(_need(os.path.join(campaign_dir, "results.csv"), "rescue campaign run")) as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def _key(value):
    return json.dumps(value, sort_keys=True)


def _label(value):
    return value if isinstance(value, str) else json.dumps(value)


def _check(summary, x, metrics=()):
    if x not in summary["sweep"]:
        swept = ", ".join(summary["sweep"]) or "nothing"
        raise PlotError(f"{x}: not a swept path of this campaign (swept: {swept})")
    if not summary["points"]:
        raise PlotError("summary.json holds no finished point")
    known = summary["points"][0]["metrics"]
    for m in metrics:
        if m not in known:
            raise PlotError(f"{m}: not a metric of summary.json (metrics: {', '.join(known)})")


def _groups(summary, x):
    """Points grouped by the values of the other swept paths, each group sorted along x."""
    others = [p for p in summary["sweep"] if p != x]
    groups = {}
    for p in summary["points"]:
        groups.setdefault(tuple(_key(p["values"][o]) for o in others), []).append(p)
    numeric = all(isinstance(p["values"][x], (int, float)) for p in summary["points"])
    out = []
    for points in groups.values():
        if numeric:
            points.sort(key=lambda p: p["values"][x])
        out.append((", ".join(f"{o} = {_label(points[0]['values'][o])}" for o in others), points))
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
    categories = [] if numeric else list(dict.fromkeys(_key(p["values"][x]) for p in summary["points"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    for label, points in groups:
        xs = [p["values"][x] if numeric else categories.index(_key(p["values"][x])) for p in points]
        pts = [(xv, p["metrics"][y]) for xv, p in zip(xs, points) if p["metrics"][y]["mean"] is not None]
        if pts:
            ax.errorbar([a for a, _ in pts], [m["mean"] for _, m in pts], yerr=_errors([m for _, m in pts]),
                        marker="o", ms=4, capsize=3, lw=1.2, label=label or None)
    if not numeric:
        ax.set_xticks(range(len(categories)), [_label(json.loads(c)) for c in categories], rotation=20)
    interval = summary["points"][0]["metrics"][y]["interval"]
    interval = {"wilson": "Wilson", "student_t": "Student t"}.get(interval, interval)
    ax.set_xlabel(x)
    ax.set_ylabel(f"{y}\n(mean, 95% {interval} interval)")
    ax.set_title(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    if any(label for label, _ in groups):
        ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return fig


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
        roc.legend(fontsize=7)
    times = {}
    for row in rows:
        value = row["mean_time_to_detection"]
        if row["error"] or value in ("", None) or (isinstance(value, float) and math.isnan(value)):
            continue
        x_value = row[x] if not isinstance(row[x], str) else json.loads(row[x])
        times.setdefault(_key(x_value), []).append(float(value))
    points = sorted(summary["points"], key=lambda p: p["values"][x]) if numeric else summary["points"]
    values = list({_key(p["values"][x]): p["values"][x] for p in points}.values())
    shown = [(v, times[_key(v)]) for v in values if times.get(_key(v))]
    if shown:
        ttd.boxplot([d for _, d in shown], labels=[_label(v) for v, _ in shown], showmeans=True)
    ttd.set_xlabel(x)
    ttd.set_ylabel("time to detection (s) from the attack's start\n(per run: mean over detected attacker links)")
    ttd.set_title("time-to-detection distribution", fontsize=9)
    ttd.grid(alpha=0.3)
    fig.suptitle(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    return fig


# ---- files ------------------------------------------------------------------------------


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
