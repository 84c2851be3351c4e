"""rescue.plot draws tools/plot's figures (the same code) from results in memory."""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import rescue  # noqa: E402
from conftest import PAPER, ROOT, cli  # noqa: E402

CAMPAIGN = os.path.join(ROOT, "docs", "examples", "first_campaign.json")


def lines_of(fig):
    return [[(tuple(l.get_xdata()), tuple(l.get_ydata())) for l in ax.get_lines()] for ax in fig.axes]


def test_run_figure_equals_the_one_tools_plot_draws_from_the_files(tmp_path):
    path = os.path.join(PAPER, "example1.json")
    r = rescue.run(path, samples=0.01, residuals=True, residual_agents=[6], trace=True)
    pe = rescue.pe(path, window=1.0)
    fig = rescue.plot.run(r, agent=6, pe=pe)
    assert len(fig.axes) == 5  # positions, velocities, residuals, isolations, mu(t)
    assert "9 detections, 0 false alarms" in fig._suptitle.get_text()
    # The same data through the files tools/plot reads.
    d = tmp_path / "run"
    assert cli("run", path, "--out", d, "--trace", d / "trace.jsonl", "--samples", d / "samples.csv",
               "--sample-dt", 0.01, "--residuals", d / "residuals.csv", "--residual-agents", 6).status == 0
    (d / "pe.json").write_text(cli("graph", "pe", path, "--window", 1, "--json").out)
    figures = rescue.figures
    from_files = figures.run_figure(*figures.read_run_dir(str(d))[:6], agent=6,
                                    pe=__import__("json").loads((d / "pe.json").read_text()))
    assert lines_of(fig) == lines_of(from_files)
    # DoS windows were shaded from the summary: as many spans as the run has windows, and
    # they are the intervals during which the trace's every-link DoS windows were open.
    windows = figures.dos_windows(r.summary)
    assert len(windows) > 0 and len(fig.axes[0].patches) == len(windows)
    assert windows == _open_intervals(r.trace_records(), r.summary["horizon"])
    written = rescue.plot.save(fig, str(tmp_path / "fig"))
    assert [os.path.basename(w) for w in written] == ["fig.png", "fig.pdf"]
    out = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "plot"), "run", str(d), "--agent", "6",
                          "--pe", str(d / "pe.json"), "-o", str(tmp_path / "cli")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def _open_intervals(records, horizon):
    """The test's own reading of the trace: where at least one every-link window is open."""
    depth, start, out = 0, None, []
    for e in records:
        if e["type"] in ("dos_start", "dos_end") and not e.get("links"):
            depth += 1 if e["type"] == "dos_start" else -1
            if depth == 1 and e["type"] == "dos_start":
                start = e["t"]
            elif depth == 0:
                out.append((start, e["t"]))
    return out + ([(start, horizon)] if depth else [])


def test_run_figure_needs_samples():
    r = rescue.run(os.path.join(PAPER, "example1.json"))
    with pytest.raises(rescue.plot.PlotError, match="samples=dt"):
        rescue.plot.run(r)


def test_campaign_figures(tmp_path):
    c = rescue.campaign.run(CAMPAIGN, tmp_path / "out", progress=False)
    fig = rescue.plot.campaign(c, "detector.threshold.value", "detection_rate")
    (line,) = [l for l in fig.axes[0].get_lines() if l.get_marker() == "o"]
    assert list(line.get_xdata()) == [0.3, 0.5, 1.0]
    assert list(line.get_ydata()) == list(c.points["detection_rate"])
    roc = rescue.plot.campaign(tmp_path / "out", "detector.threshold.value", roc=True)
    assert len(roc.axes) == 2
    with pytest.raises(rescue.plot.PlotError, match="not a swept path"):
        rescue.plot.campaign(c, "control.gamma", "detection_rate")


def test_the_trace_model_knows_every_event_type_of_the_simulator():
    names = cli("reference", "events").out.split()
    assert tuple(names) == rescue.figures.EVENT_TYPES
    with pytest.raises(rescue.figures.PlotError, match="unknown event type 'warp'"):
        rescue.figures.events([{"t": 0.0, "type": "warp"}])
