"""Agents in the plane and in space from Python: the scenario's dimension, the samples as
(K, N, d) arrays and per-axis columns, the same numbers as the CLI's CSV, and the team's
figure and animation from memory."""
import csv
import io
import os

import numpy as np
import pytest

import rescue
from conftest import ROOT, cli

HEXAGON = os.path.join(ROOT, "experiments", "planar", "hexagon12.json")


@pytest.fixture(scope="module")
def hexagon():
    sc = rescue.Scenario.from_dict({**rescue.Scenario.load(HEXAGON).to_dict(), "horizon": 8.0})
    return rescue.run(sc, samples=0.05, trace=True, residuals=True)


def test_the_scenario_knows_its_dimension():
    sc = rescue.Scenario.load(HEXAGON)
    assert sc.dimension == 2
    assert "in R^2" in repr(sc)
    assert rescue.Scenario.load(os.path.join(ROOT, "experiments", "paper", "example1.json")).dimension == 1


def test_samples_are_per_agent_per_axis_and_match_the_csv(hexagon, tmp_path):
    r = hexagon
    k = len(r.times)
    assert r.dimension == 2
    assert r.positions.shape == (k, 12, 2) and r.velocities.shape == (k, 12, 2)
    df = r.samples
    assert list(df.columns) == ["time", "agent", "position_x", "position_y", "velocity_x", "velocity_y"]
    assert len(df) == 12 * k
    # the final sample is the summary's final state
    np.testing.assert_array_equal(r.positions[-1], np.array(r.summary["final_state"]["position"]))
    # the CLI's CSV holds the same numbers, column p{i}_{axis}
    sc = tmp_path / "s.json"
    sc.write_text(__import__("json").dumps({**rescue.Scenario.load(HEXAGON).to_dict(), "horizon": 8.0}))
    out = tmp_path / "samples.csv"
    c = cli("run", sc, "--samples", out, "--sample-dt", 0.05)
    assert c.status == 0, c.err
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert len(rows) == k
    for i in (0, 2, 9):
        for a, axis in enumerate("xy"):
            assert [float(row[f"p{i}_{axis}"]) for row in rows] == r.positions[:, i, a].tolist()
            assert [float(row[f"v{i}_{axis}"]) for row in rows] == r.velocities[:, i, a].tolist()


def test_the_trace_carries_the_network_in_use(hexagon):
    t = hexagon.trace
    network = t[t["type"] == "network"]
    assert len(network) >= 2 and network.iloc[0]["t"] == 0.0
    dos = t[t["type"] == "dos_start"]["t"].tolist()
    assert 3.0 in dos
    during = [links for time, links in zip(network["t"], network["links"]) if time == 3.0]
    assert during == [[]]  # every link cut by the DoS window


def test_team_figure_and_animation_from_memory(hexagon, tmp_path):
    fig = rescue.plot.team(hexagon, at=[0.0, 3.2])
    assert len(fig.axes) >= 3
    gif = rescue.plot.animation(hexagon, tmp_path / "a.gif", frames=12, fps=10)
    from PIL import Image
    assert Image.open(gif).n_frames == 12
    with pytest.raises(rescue.plot.PlotError, match="dimension 1"):
        rescue.plot.team(rescue.run(os.path.join(ROOT, "experiments", "paper", "example1.json"),
                                    samples=0.5, trace=True))
