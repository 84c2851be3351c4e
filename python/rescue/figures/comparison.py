"""Comparing methods in a campaign: categorical values of one swept path (the methods) on
x, one panel per metric, the other swept values as side-by-side groups, never joined by
lines; with summary.json's "paired" (common_random_numbers), a second row with each
method's mean paired difference to the reference and its 95% interval."""
import json
import math

import matplotlib.pyplot as plt

from .model import PlotError

# A metric whose positive values span more than this ratio is drawn on a log axis.
LOG_SPAN = 100.0
# The per-run metric (results.csv, paired differences) behind a summary metric, where
# the names differ; a pooled count-based metric without one has no paired panel.
PER_RUN = {"isolation_rate": "isolation_correct"}


def short_labels(values, labels=None):
    """A short name for each value of the method axis: from `labels` ({JSON text or str:
    name}) where given, else the defence's kind and the parameters that tell values of one
    kind apart ("dp_msr F=1"), else the value's JSON cut to 24 characters."""
    labels = labels or {}
    kinds = {}
    for v in values:
        if isinstance(v, dict) and "kind" in v:
            kinds.setdefault(v["kind"], []).append(v)
    out = []
    for v in values:
        text = v if isinstance(v, str) else json.dumps(v, sort_keys=True)
        if text in labels or (isinstance(v, str) and v in labels):
            out.append(str(labels[text]))
        elif isinstance(v, dict) and "kind" in v:
            same = kinds[v["kind"]]
            differ = sorted(k for k in v if k != "kind" and any(o.get(k) != v[k] for o in same))
            out.append(" ".join([v["kind"]] + [f"{k}={_short(v[k])}" for k in differ]))
        else:
            out.append(text if len(text) <= 24 else text[:21] + "...")
    return out


def _short(x):
    text = x if isinstance(x, str) else json.dumps(x, sort_keys=True)
    return text if len(text) <= 12 else text[:9] + "..."


def value_key(value):
    """A JSON value as a hashable key (objects with their keys sorted)."""
    return json.dumps(value, sort_keys=True)


def check_campaign(summary, x, metrics=()):
    """Refuses, as a PlotError, an x that is not swept, a summary without a finished point,
    or a metric summary.json does not have."""
    if x not in summary["sweep"]:
        swept = ", ".join(summary["sweep"]) or "nothing"
        raise PlotError(f"{x}: not a swept path of this campaign (swept: {swept})")
    if not summary["points"]:
        raise PlotError("summary.json holds no finished point")
    known = summary["points"][0]["metrics"]
    for m in metrics:
        if m not in known:
            raise PlotError(f"{m}: not a metric of summary.json (metrics: {', '.join(known)})")


def _decades(values):
    positive = [v for v in values if v is not None and v > 0]
    return len(positive) >= 2 and max(positive) / min(positive) > LOG_SPAN


def comparison_figure(summary, x, metrics, labels=None):
    """Each metric's mean and 95% interval for every value of the swept path `x`, grouped by
    the other swept values; "n/a" where a metric does not apply to a method."""
    check_campaign(summary, x, metrics)
    known = summary["points"][0]["metrics"]
    methods = list({value_key(p["values"][x]): p["values"][x] for p in summary["points"]}.values())
    names = short_labels(methods, labels)
    others = [s for s in summary["sweep"] if s != x]
    groups = list(dict.fromkeys(tuple(value_key(p["values"][o]) for o in others) for p in summary["points"]))
    group_names = [", ".join(f"{o} = {json.loads(g[k]) if not isinstance(json.loads(g[k]), (dict, list)) else g[k]}"
                             for k, o in enumerate(others)) for g in groups]
    paired = summary.get("paired") if summary.get("paired", {}).get("axes") == [x] else None
    rows = 2 if paired else 1
    fig, axes = plt.subplots(rows, len(metrics), figsize=(3.6 * len(metrics) + 1.8, 3.4 * rows), squeeze=False)
    width = 0.7 / max(1, len(groups))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for col, metric in enumerate(metrics):
        ax = axes[0][col]
        shown = []
        for g, group in enumerate(groups):
            offset = (g - (len(groups) - 1) / 2) * width
            for p in summary["points"]:
                if tuple(value_key(p["values"][o]) for o in others) != group:
                    continue
                at = [value_key(v) for v in methods].index(value_key(p["values"][x]))
                m = p["metrics"][metric]
                if m.get("mean") is None:
                    ax.text(at + offset, 0.5, "n/a", transform=ax.get_xaxis_transform(), ha="center",
                            va="center", fontsize=7, color="0.4", rotation=90)
                    continue
                lo, hi = m["ci95"] if m.get("ci95") else (m["mean"], m["mean"])
                ax.errorbar([at + offset], [m["mean"]], yerr=[[max(0.0, m["mean"] - lo)], [max(0.0, hi - m["mean"])]],
                            marker="o", ms=4, capsize=3, lw=1.2, ls="none", color=colours[g % len(colours)])
                shown += [m["mean"], lo, hi]
        if _decades(shown):
            ax.set_yscale("log")
        ax.set_xticks(range(len(methods)), names, rotation=25, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(methods) - 0.4)
        interval = known[metric].get("interval", "")
        ax.set_title(f"{metric}\n(mean, 95% {interval} interval)", fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        if paired:
            _paired_panel(axes[1][col], paired, x, metric, methods, names, groups, others, colours, width)
    handles = [plt.Line2D([], [], marker="o", ls="none", color=colours[g % len(colours)]) for g in range(len(groups))]
    if any(group_names):
        fig.legend(handles, group_names, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8, frameon=False)
    fig.suptitle(f"{summary['campaign']}: {summary['finished']} runs", fontsize=10)
    fig.tight_layout()
    return fig


def _paired_panel(ax, paired, x, metric, methods, names, groups, others, colours, width):
    """Each method's mean paired difference to the reference, per group, with its interval."""
    reference = paired["reference"][x]
    ref_at = [value_key(m) for m in methods].index(value_key(reference))
    ax.text(ref_at, 0.5, "reference", transform=ax.get_xaxis_transform(), ha="center", va="center", fontsize=7,
            color="0.4", rotation=90)
    metric = PER_RUN.get(metric, metric)
    if paired["comparisons"] and metric not in paired["comparisons"][0]["differences"]:
        ax.text(0.5, 0.5, f"{metric}: no per-run value to pair", transform=ax.transAxes, ha="center", fontsize=8)
        ax.set_xticks([])
        return
    values = []
    for c in paired["comparisons"]:
        group = tuple(value_key(c["cell"].get(o)) for o in others)
        g = groups.index(group) if group in groups else 0
        at = [value_key(m) for m in methods].index(value_key(c["values"][x]))
        d = c["differences"].get(metric)
        offset = (g - (len(groups) - 1) / 2) * width
        if not d or d.get("mean") is None:
            ax.text(at + offset, 0.5, "n/a", transform=ax.get_xaxis_transform(), ha="center", va="center",
                    fontsize=7, color="0.4", rotation=90)
            continue
        lo, hi = d["ci95"]
        ax.errorbar([at + offset], [d["mean"]], yerr=[[d["mean"] - lo], [hi - d["mean"]]], marker="s", ms=4,
                    capsize=3, lw=1.2, ls="none", color=colours[g % len(colours)])
        values += [lo, hi]
    ax.axhline(0.0, color="0.3", lw=0.8)
    if values and _decades([abs(v) for v in values]):
        # Linear within three decades of the largest difference, logarithmic beyond: the
        # decades are labelled, the linear band around 0 only by 0 itself.
        top = math.floor(math.log10(max(abs(v) for v in values)))
        linthresh = 10.0 ** (top - 3)
        ax.set_yscale("symlog", linthresh=linthresh)
        lo, hi = min(min(values), -linthresh), max(max(values), linthresh)
        ticks = [10.0 ** k for k in range(top - 2, top + 2)]
        ax.set_yticks([-t for t in reversed(ticks) if -t >= lo * 2] + [0.0] + [t for t in ticks if t <= hi * 2])
        ax.set_ylim(lo * 2, hi * 2)
    ax.set_xticks(range(len(methods)), names, rotation=25, ha="right", fontsize=8)
    ax.set_xlim(-0.6, len(methods) - 0.4)
    ref = names[[value_key(m) for m in methods].index(value_key(reference))]
    ax.set_title(f"paired difference to {ref}\n(mean over replicates, 95% Student t)", fontsize=8)
    ax.grid(alpha=0.3, axis="y")
