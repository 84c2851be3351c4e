"""Figures from rescue-sim outputs (samples CSV, trace JSONL, summary JSON, residuals CSV)."""
import csv, json, math, os, tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class PlotError(Exception):
    pass


def _read(path, what):
    if not os.path.exists(path):
        raise PlotError(f"{path}: missing ({what})")
    return path


def read_samples(path):
    with open(_read(path, "rescue run --samples")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    n = sum(1 for h in header if h.startswith("p"))
    t = [r[0] for r in data]
    pos = [[r[1 + i] for r in data] for i in range(n)]
    vel = [[r[1 + n + i] for r in data] for i in range(n)]
    return t, pos, vel


def dos_windows(trace_path, horizon):
    """Intervals during which every link was down, from dos_start/dos_end events."""
    if not os.path.exists(trace_path):
        return []
    open_all, windows, start = 0, [], None
    with open(trace_path) as f:
        for line in f:
            e = json.loads(line)
            if e["type"] not in ("dos_start", "dos_end") or "links" in e:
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


def read_residuals(path, agent):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if int(r["detector"]) != agent:
                continue
            rows.setdefault(int(r["neighbour"]), []).append((float(r["t"]), abs(float(r["residual"])), float(r["threshold"])))
    return rows


def _shade(ax, windows):
    for a, b in windows:
        ax.axvspan(a, b, color="0.85", lw=0, zorder=0)


def _mark(ax, detections):
    for d in detections:
        ax.axvline(d["time"], color="tab:red", lw=0.6, ls=":", zorder=1)


def _save(fig, stem):
    written = []
    for ext in ("png", "pdf"):
        out = f"{stem}.{ext}"
        d = os.path.dirname(os.path.abspath(out))
        fd, tmp = tempfile.mkstemp(dir=d, suffix="." + ext)
        os.close(fd)
        fig.savefig(tmp, dpi=150, bbox_inches="tight")
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would hide the figure from others
        os.replace(tmp, out)
        written.append(out)
    plt.close(fig)
    return written


def run_figure(run_dir, stem, agent=None, pe_path=None):
    summary = json.load(open(_read(os.path.join(run_dir, "summary.json"), "rescue run --out")))
    t, pos, vel = read_samples(os.path.join(run_dir, "samples.csv"))
    windows = dos_windows(os.path.join(run_dir, "trace.jsonl"), summary["horizon"])
    adversaries = set(summary.get("adversaries", []))
    detections = summary.get("detections", [])
    res_path = os.path.join(run_dir, "residuals.csv")
    has_res = os.path.exists(res_path)
    panels = 2 + (1 if has_res else 0) + (1 if pe_path else 0)
    fig, axes = plt.subplots(panels, 1, figsize=(7.5, 2.3 * panels), sharex=True)
    # One colour per agent in every panel: red (dashed) for adversaries only, viridis for
    # the cooperative agents in id order.
    coop = [i for i in range(len(pos)) if i not in adversaries]
    cmap = plt.get_cmap("viridis")

    def colour(i):
        return "tab:red" if i in adversaries else cmap(0.9 * coop.index(i) / max(1, len(coop) - 1))

    title = f"{summary['scenario']}: {summary.get('detector', '')}, {len(detections)} detections, " \
            f"{summary['false_alarms']} false alarms"
    axes[0].set_title(title, fontsize=10)
    for k, (series, label) in enumerate(((pos, "position p"), (vel, "velocity v"))):
        ax = axes[k]
        _shade(ax, windows)
        _mark(ax, detections)
        for i, s in enumerate(series):
            bad = i in adversaries
            ax.plot(t, s, lw=1.4 if bad else 0.9, ls="--" if bad else "-", color=colour(i),
                    label=f"agent {i}" + (" (adv.)" if bad else ""))
        ax.set_ylabel(label)
        if adversaries and k == 0:
            lo = min(min(s) for i, s in enumerate(series) if i not in adversaries)
            hi = max(max(s) for i, s in enumerate(series) if i not in adversaries)
            pad = 0.5 * (hi - lo + 1e-9)
            ax.set_ylim(lo - pad, hi + pad)
    if len(pos) <= 12:
        axes[0].legend(fontsize=6, ncol=4, loc="upper left")
    row = 2
    if has_res:
        ax = axes[row]
        row += 1
        if agent is None:
            agent = detections[0]["detector"] if detections else 0
        res = read_residuals(res_path, agent)
        if not res:
            raise PlotError(f"{res_path}: no residuals of agent {agent} (run with --residual-agents {agent})")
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
    if pe_path:
        pe = json.load(open(_read(pe_path, "rescue graph pe --json")))
        ax = axes[row]
        _shade(ax, windows)
        ax.plot([p[0] for p in pe["mu_t"]], [p[1] for p in pe["mu_t"]], lw=1.0, label="mu(t), network")
        if "induced" in pe and "mu_t" in pe["induced"]:
            ax.plot([p[0] for p in pe["induced"]["mu_t"]], [p[1] for p in pe["induced"]["mu_t"]], lw=1.0,
                    label="mu(t), without adversaries")
        ax.set_ylabel(f"mu(t), T = {pe['window']} s")
        ax.legend(fontsize=6, loc="upper left")
    axes[-1].set_xlabel("time (s)")
    return _save(fig, stem)
