"""tools/plot draws runs of agents in the plane or in space: the team's figure (trajectories,
the network at chosen instants, isolated links, DoS windows), the time series, and the
animation; runs on a line keep their figure. The figures' code is the package
rescue/figures/, loaded here from the source tree by path (as tools/plot loads it)."""
import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402
from PIL import Image  # noqa: E402

from conftest import PAPER, ROOT, cli  # noqa: E402

PLOT = os.path.join(ROOT, "tools", "plot")
HEXAGON = os.path.join(ROOT, "experiments", "planar", "hexagon12.json")

_dir = os.path.join(ROOT, "python", "rescue", "figures")
_spec = importlib.util.spec_from_file_location("rescue_figures_src", os.path.join(_dir, "__init__.py"),
                                               submodule_search_locations=[_dir])
figures = importlib.util.module_from_spec(_spec)
sys.modules["rescue_figures_src"] = figures
_spec.loader.exec_module(figures)


def plot(*args):
    return subprocess.run([sys.executable, PLOT, *map(str, args)], capture_output=True, text=True)


def record(scenario, d, dt):
    """Runs `rescue run` with the files tools/plot reads into d."""
    d.mkdir(parents=True, exist_ok=True)
    r = cli("run", scenario, "--out", d, "--trace", d / "trace.jsonl", "--samples", d / "samples.csv",
            "--sample-dt", dt, "--residuals", d / "residuals.csv")
    assert r.status == 0, r.err
    return d


@pytest.fixture(scope="module")
def hexagon(tmp_path_factory):
    """The hexagon of experiments/planar cut to 6 s (DoS [3, 3.5), agent 2 isolated at 2.93
    and 3.73 s, agent 9 at 5.71 s), sampled every 0.1 s: 61 samples."""
    base = tmp_path_factory.mktemp("hexagon")
    with open(HEXAGON) as f:
        s = json.load(f)
    s["horizon"] = 6.0
    s["network"]["dos"]["windows"] = [w for w in s["network"]["dos"]["windows"] if w["end"] <= 6.0]
    path = base / "hexagon6.json"
    path.write_text(json.dumps(s))
    return record(path, base / "run", 0.1)


@pytest.fixture(scope="module")
def line_run(tmp_path_factory):
    """The paper's Example 1: agents on a line (d = 1)."""
    return record(os.path.join(PAPER, "example1.json"), tmp_path_factory.mktemp("line") / "run", 0.01)


def network_lines(trace):
    """The trace's network lines in file order, as (t, sorted links)."""
    with open(trace) as f:
        events = [json.loads(line) for line in f]
    return [(e["t"], sorted(tuple(sorted(l)) for l in e["links"])) for e in events if e["type"] == "network"]


# ---- pure helpers -----------------------------------------------------------------------


def test_links_at_is_the_network_step_in_force():
    steps = figures.network_steps(figures.events([
        {"t": 0.0, "type": "network", "links": [[1, 0]]},
        {"t": 0.5, "type": "link_up", "links": [[1, 2]]},
        {"t": 0.5, "type": "network", "links": [[0, 1], [1, 2]]},
        {"t": 1.0, "type": "dos_start"},
        {"t": 1.0, "type": "network", "links": []},
        {"t": 1.5, "type": "network", "links": [[2, 1]]},
        {"t": 1.5, "type": "network", "links": [[2, 1], [0, 2]]},  # the last line of an instant holds
    ]))
    assert steps == [(0.0, [(0, 1)]), (0.5, [(0, 1), (1, 2)]), (1.0, []), (1.5, [(0, 2), (1, 2)])]
    assert figures.links_at(steps, -0.1) == []
    assert figures.links_at(steps, 0.0) == [(0, 1)]
    assert figures.links_at(steps, 0.49) == [(0, 1)]
    assert figures.links_at(steps, 0.5) == [(0, 1), (1, 2)]  # in use from that instant on
    assert figures.links_at(steps, 1.2) == []
    assert figures.links_at(steps, 99.0) == [(0, 2), (1, 2)]
    assert figures.links_at([], 1.0) == []


def test_frame_indices_spread_at_most_the_frames_asked():
    assert figures.frame_indices(5, 200) == [0, 1, 2, 3, 4]
    ks = figures.frame_indices(601, 200)
    assert len(ks) == 200 and ks[0] == 0 and ks[-1] == 600 and ks == sorted(set(ks))
    assert figures.frame_indices(601, 1) == [600]
    with pytest.raises(figures.PlotError, match="--frames 0"):
        figures.frame_indices(10, 0)


def test_sample_columns_of_each_dimension():
    assert figures.sample_columns(["t", "p0", "p1", "v0", "v1"]) == (2, 1)
    assert figures.sample_columns(["t", "p0_x", "p0_y", "p1_x", "p1_y", "v0_x", "v0_y", "v1_x", "v1_y"]) == (2, 2)
    header = ["t"] + [f"{q}{i}_{a}" for q in "pv" for i in range(3) for a in "xyz"]
    assert figures.sample_columns(header) == (3, 3)
    with pytest.raises(figures.PlotError, match="header"):
        figures.sample_columns(["t", "p0_x", "p0_y", "v0_x"])


# ---- a run in the plane -------------------------------------------------------------------


def test_read_run_gives_each_agent_each_axis(hexagon):
    run = figures.read_run(str(hexagon))
    summary = json.loads((hexagon / "summary.json").read_text())
    assert run.dimension == 2 and len(run.pos) == 12 and len(run.t) == 61
    with open(hexagon / "samples.csv") as f:
        rows = list(csv.DictReader(f))
    assert run.pos[7][1] == [float(r["p7_y"]) for r in rows]
    assert run.vel[11][0] == [float(r["v11_x"]) for r in rows]
    for i, p in enumerate(summary["final_state"]["position"]):
        assert [axis[-1] for axis in run.pos[i]] == pytest.approx(p, abs=1e-12)
    assert run.windows == [(3.0, 3.5)]
    assert run.network == [(t, links) for t, links in network_lines(hexagon / "trace.jsonl")]
    # read_run_dir: the same summary and series, per agent and axis.
    s, t, pos, vel, windows, rows6 = figures.read_run_dir(str(hexagon))
    assert s == summary and t == run.t and pos == run.pos and vel == run.vel and rows6 is not None
    cuts = figures.isolations(run)
    assert [(c[0], c[1]) for c in cuts] == [(x["time"], tuple(x["link"])) for x in summary["isolated_links"]]
    assert (2.93, "agents 3 and 8 isolate 2") in figures.event_log(run)


def test_the_links_drawn_at_an_instant_are_the_network_line_in_force(hexagon):
    run = figures.read_run(str(hexagon))
    lines = network_lines(hexagon / "trace.jsonl")
    instants = [0.0, 0.3, 2.93, 3.0, 3.25, 3.5, 4.0, 5.71, 6.0]
    for when in instants:
        in_force = [links for t, links in lines if t <= when][-1]  # the file's last line at or before
        assert figures.links_at(run.network, when) == in_force, when
    fig = figures.team_figure(run, at=instants)
    panels = fig.axes[1:]
    assert len(panels) == len(instants)
    for ax, when in zip(panels, instants):
        pts = figures.positions_at(run, when)
        grey = [l for l in ax.get_lines() if l.get_color() == "0.35"]
        drawn = sorted(tuple(sorted((l.get_xydata()[0].tolist(), l.get_xydata()[1].tolist()))) for l in grey)
        expected = sorted(tuple(sorted((list(pts[i]), list(pts[j])))) for i, j in figures.links_at(run.network, when))
        assert drawn == expected, when
        dashed = [l for l in ax.get_lines() if l.get_color() == "tab:red" and l.get_linestyle() == "--"]
        assert len(dashed) == sum(1 for t, _, _ in figures.isolations(run) if t <= when), when
        assert ("DoS" in ax.get_title()) == (3.0 <= when < 3.5), when
    matplotlib.pyplot.close(fig)


def test_tools_plot_draws_the_team_and_the_time_series(hexagon, tmp_path):
    r = plot("run", hexagon)
    assert r.returncode == 0, r.stderr
    stems = [str(hexagon / "figure"), str(hexagon / "figure_time")]
    assert r.stdout.split() == [f"{s}.{e}" for s in stems for e in ("png", "pdf")]
    for path in r.stdout.split():
        assert os.path.getsize(path) > 20000, path
    with Image.open(hexagon / "figure.png") as im:
        assert im.size[0] > 800 and im.size[1] > 600
    # The time series of a run in the plane: one panel per axis, speeds, residuals, isolations.
    run = figures.read_run(str(hexagon))
    fig = figures.run_figure(*run.series())
    assert [ax.get_ylabel() for ax in fig.axes] == ["position x", "position y", "speed |v|", "agent 3\n|residual|",
                                                    "adversary links\nnot isolated"]
    matplotlib.pyplot.close(fig)
    # --at: one panel per instant; an instant outside the run is refused.
    r = plot("run", hexagon, "--at", "1,3.2", "-o", tmp_path / "at")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "at.png").exists() and (tmp_path / "at_time.pdf").exists()
    r = plot("run", hexagon, "--at", "7", "-o", tmp_path / "late")
    assert r.returncode == 2 and r.stderr.strip() == "tools/plot: --at 7: outside the samples [0, 6] s"


def test_animation_has_one_frame_per_sample_up_to_frames(hexagon, tmp_path):
    r = plot("run", hexagon, "--animate")
    assert r.returncode == 0, r.stderr
    gif = str(hexagon / "animation.gif")
    assert r.stdout.split() == [gif]
    assert 50000 < os.path.getsize(gif) < 5_000_000
    with Image.open(gif) as im:
        assert im.n_frames == 61  # every sample: fewer than --frames' 200
        assert im.info["duration"] == 50  # 20 frames a second
        assert im.size[0] <= 1000 and im.size[1] <= 700  # 100 dpi
    r = plot("run", hexagon, "--animate", "--frames", 12, "--fps", 10, "-o", tmp_path / "short")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(tmp_path / "short.gif")]
    with Image.open(tmp_path / "short.gif") as im:
        assert im.n_frames == 12 and im.info["duration"] == 100


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="ffmpeg is installed: mp4 is written")
def test_mp4_without_ffmpeg_says_so(hexagon, tmp_path):
    r = plot("run", hexagon, "--animate", "--animation-format", "mp4", "-o", tmp_path / "movie")
    assert r.returncode == 2
    assert r.stderr.strip() == "tools/plot: --animation-format mp4: ffmpeg not found; use gif"
    assert not os.listdir(tmp_path)


# ---- a run in space -----------------------------------------------------------------------


def test_a_run_in_space(tmp_path):
    corners = [[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    s = {"name": "cube8", "horizon": 3.0, "seed": 1,
         "agents": {"count": 8, "dimension": 3, "formation": corners,
                    "position": [[c + 0.05 * ((i + k) % 3 - 1) for k, c in enumerate(p)] for i, p in enumerate(corners)],
                    "velocity": [[0.0, 0.0, 0.0] for _ in corners]},
         "control": {"alpha": 1.0, "gamma": 2.0},
         "network": {"schedule": {"kind": "proximity", "radius": 1.2}},
         "attacks": [{"agent": 5, "mode": "replace", "start": 0.5, "direction": [0.0, 0.0, 1.0],
                      "signal": {"kind": "constant", "value": 0.3}}],
         "detector": {"kind": "two_hop", "hv": 1.0, "sample_period": 0.01,
                      "threshold": {"kind": "exponential", "k": 1.0, "rate": 1.0, "floor": 0.03}, "isolate": True}}
    (tmp_path / "cube.json").write_text(json.dumps(s))
    d = record(tmp_path / "cube.json", tmp_path / "run", 0.1)
    run = figures.read_run(str(d))
    assert run.dimension == 3 and len(run.pos[0]) == 3
    fig = figures.team_figure(run)
    assert len(fig.axes) == 1 and fig.axes[0].name == "3d"
    matplotlib.pyplot.close(fig)
    r = plot("run", d)
    assert r.returncode == 0, r.stderr
    assert len(r.stdout.split()) == 4
    r = plot("run", d, "--animate", "--frames", 4)
    assert r.returncode == 0, r.stderr
    with Image.open(d / "animation.gif") as im:
        assert im.n_frames == 4


# ---- a run on a line keeps its figure -----------------------------------------------------


def test_a_run_on_a_line_keeps_its_figure_and_has_no_animation(line_run):
    r = plot("run", line_run)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(line_run / "figure.png"), str(line_run / "figure.pdf")]
    summary, t, pos, vel, windows, rows = figures.read_run_dir(str(line_run))
    assert "dimension" not in summary and len(pos) == summary["agents"]
    assert all(isinstance(x, float) for x in pos[0]) and len(pos[0]) == len(t)
    with open(line_run / "samples.csv") as f:
        samples = list(csv.DictReader(f))
    assert pos[3] == [float(s["p3"]) for s in samples] and vel[0] == [float(s["v0"]) for s in samples]
    fig = figures.run_figure(summary, t, pos, vel, windows, rows)
    assert [ax.get_ylabel() for ax in fig.axes][:2] == ["position p", "velocity v"]
    matplotlib.pyplot.close(fig)
    r = plot("run", line_run, "--animate")
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.splitlines()) == 1
    assert r.stderr.startswith(f"tools/plot: {line_run}: --animate: ") and "dimension 1" in r.stderr
    assert not (line_run / "animation.gif").exists()
    r = plot("run", line_run, "--at", "1")
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1 and "dimension 1" in r.stderr
