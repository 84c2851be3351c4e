"""Figures of a campaign directory (summary.json, results.csv of `rescue campaign run`)."""
import csv, json, os

from figures import PlotError, _read, _save, plt


def read_summary(campaign_dir):
    with open(_read(os.path.join(campaign_dir, "summary.json"), "rescue campaign run")) as f:
        return json.load(f)


def _key(value):
    return json.dumps(value, sort_keys=True)


def _label(value):
    return value if isinstance(value, str) else json.dumps(value)


def _check(summary, x, metrics=()):
    if x not in summary["sweep"]:
        swept = ", ".join(summary["sweep"]) or "nothing"
        raise PlotError(f"--x {x}: not a swept path of this campaign (swept: {swept})")
    if not summary["points"]:
        raise PlotError("summary.json holds no finished point")
    known = summary["points"][0]["metrics"]
    for m in metrics:
        if m not in known:
            raise PlotError(f"--y {m}: not a metric of summary.json (metrics: {', '.join(known)})")


def _groups(summary, x):
    """Points grouped by the values of the other swept paths, each group sorted along x."""
    others = [p for p in summary["sweep"] if p != x]
    groups = {}
    for p in summary["points"]:
        key = tuple(_key(p["values"][o]) for o in others)
        groups.setdefault(key, []).append(p)
    numeric = all(isinstance(p["values"][x], (int, float)) for p in summary["points"])
    out = []
    for key, points in groups.items():
        if numeric:
            points.sort(key=lambda p: p["values"][x])
        label = ", ".join(f"{o} = {_label(points[0]['values'][o])}" for o in others)
        out.append((label, points))
    return out, numeric


def _positions(points, x, numeric, categories):
    if numeric:
        return [p["values"][x] for p in points]
    return [categories.index(_key(p["values"][x])) for p in points]


def _errors(metrics):
    """errorbar's [below, above] from means and 95% intervals (never negative from rounding)."""
    return [[max(0.0, m["mean"] - m["ci95"][0]) for m in metrics],
            [max(0.0, m["ci95"][1] - m["mean"]) for m in metrics]]


def _interval_name(metric):
    return {"wilson": "Wilson", "student_t": "Student t"}.get(metric["interval"], metric["interval"])


def metric_figure(campaign_dir, x, y, stem):
    summary = read_summary(campaign_dir)
    _check(summary, x, [y])
    groups, numeric = _groups(summary, x)
    categories = [] if numeric else list(dict.fromkeys(_key(p["values"][x]) for p in summary["points"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    for label, points in groups:
        pts = [(xv, p["metrics"][y]) for xv, p in zip(_positions(points, x, numeric, categories), points)
               if p["metrics"][y]["mean"] is not None]
        if not pts:
            continue
        xs = [a for a, _ in pts]
        means = [m["mean"] for _, m in pts]
        ax.errorbar(xs, means, yerr=_errors([m for _, m in pts]), marker="o", ms=4, capsize=3, lw=1.2, label=label or None)
    if not numeric:
        ax.set_xticks(range(len(categories)), [_label(json.loads(c)) for c in categories], rotation=20)
    interval = _interval_name(summary["points"][0]["metrics"][y])
    ax.set_xlabel(x)
    ax.set_ylabel(f"{y}\n(mean, 95% {interval} interval)")
    ax.set_title(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    if any(label for label, _ in groups):
        ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return _save(fig, stem)


def _detection_times(campaign_dir, x):
    """mean_time_to_detection of every successful run, by the run's value at x."""
    times = {}
    with open(_read(os.path.join(campaign_dir, "results.csv"), "rescue campaign run")) as f:
        for row in csv.DictReader(f):
            if row["error"] or not row["mean_time_to_detection"]:
                continue
            times.setdefault(_key(json.loads(row[x])), []).append(float(row["mean_time_to_detection"]))
    return times


def roc_figure(campaign_dir, x, stem):
    summary = read_summary(campaign_dir)
    # Alarms on agents behaving cooperatively at the time: detections of a cooperative agent
    # and detections of an adversary before its attack started (summary stores of format 2).
    alarm = "false_alarm_rate_with_early"
    _check(summary, x, ["detection_rate", alarm])
    groups, numeric = _groups(summary, x)
    fig, (roc, ttd) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, points in groups:
        pts = [p for p in points
               if p["metrics"]["detection_rate"]["mean"] is not None
               and p["metrics"][alarm]["mean"] is not None]
        if not pts:
            continue
        fa = [p["metrics"][alarm] for p in pts]
        dr = [p["metrics"]["detection_rate"] for p in pts]
        xs, ys = [m["mean"] for m in fa], [m["mean"] for m in dr]
        roc.errorbar(xs, ys, xerr=_errors(fa), yerr=_errors(dr), marker="o", ms=4, capsize=2, lw=1.0, label=label or None)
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
    times = _detection_times(campaign_dir, x)
    values = [p["values"][x] for p in sorted(summary["points"], key=lambda p: p["values"][x])] \
        if numeric else [p["values"][x] for p in summary["points"]]
    values = list({_key(v): v for v in values}.values())
    data = [times.get(_key(v), []) for v in values]
    shown = [(v, d) for v, d in zip(values, data) if d]
    if shown:
        ttd.boxplot([d for _, d in shown], labels=[_label(v) for v, _ in shown], showmeans=True)
    ttd.set_xlabel(x)
    ttd.set_ylabel("time to detection (s) from the attack's start\n(per run: mean over detected attacker links)")
    ttd.set_title("time-to-detection distribution", fontsize=9)
    ttd.grid(alpha=0.3)
    fig.suptitle(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    return _save(fig, stem)
