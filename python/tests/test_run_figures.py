"""The figure of a run over time shows the run as it happened: mu(t) of each window at
the window's centre, the isolations, one colour per adversary in every panel, legends
beside the data, and a zoomed column on a detection phase that is short beside the
horizon (Example 2)."""
import os

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import rescue  # noqa: E402
from conftest import PAPER  # noqa: E402


def rows(fig):
    """{the row's y label: [its axes, left to right]}."""
    by_row = {}
    for ax in fig.axes:
        by_row.setdefault(ax.get_subplotspec().rowspan.start, []).append(ax)
    return {axes[0].get_ylabel(): sorted(axes, key=lambda a: a.get_subplotspec().colspan.start)
            for axes in by_row.values()}


def row(fig, start):
    (axes,) = [axes for label, axes in rows(fig).items() if label.startswith(start)]
    return axes


def line(ax, label):
    (found,) = [l for l in ax.get_lines() if l.get_label() == label]
    return found


@pytest.fixture(scope="module")
def example1():
    sc = rescue.Scenario.load(os.path.join(PAPER, "example1.json"))
    r = rescue.run(sc, samples=0.01, residuals=True, residual_agents=[6], trace=True)
    pe = rescue.pe(sc, window=1.0)
    fig = rescue.plot.run(r, agent=6, pe=pe)
    yield r, pe, fig
    plt.close(fig)


def test_mu_of_a_window_is_drawn_at_its_centre(example1):
    _, pe, fig = example1
    (ax,) = row(fig, "mu(t)")
    starts = list(pe.mu_t["time"])
    assert list(line(ax, "mu(t), network").get_xdata()) == [s + 0.5 for s in starts]
    assert list(line(ax, "mu(t), without the adversaries").get_xdata()) == [s + 0.5 for s in starts]
    assert list(line(ax, "mu(t), network").get_ydata()) == list(pe.mu_t["mu"])


def test_each_adversarys_links_step_down_at_its_isolations(example1):
    r, _, fig = example1
    (ax,) = row(fig, "adversary links")
    each = dict(zip(r.summary["adversaries"], r.summary["adversary_links_each"]))
    for a in r.summary["adversaries"]:
        cuts = sorted(x["time"] for x in r.summary["isolated_links"] if a in x["link"])
        assert cuts, a
        (step,) = [l for l in ax.get_lines() if l.get_label().startswith(f"agent {a}: ")]
        assert step.get_label().startswith(f"agent {a}: {len(cuts)} of {each[a]} links isolated")
        assert list(step.get_xdata()[1:-1]) == cuts
        y = step.get_ydata()
        assert y[0] == pytest.approx(each[a], abs=0.3) and y[0] - y[-1] == pytest.approx(len(cuts))


def test_every_adversary_has_its_own_colour_in_every_panel(example1):
    r, _, fig = example1
    adversaries = r.summary["adversaries"]
    positions, velocities = row(fig, "position")[0], row(fig, "velocity")[0]
    colour = {a: line(positions, f"agent {a} (adversary)").get_color() for a in adversaries}
    assert len(set(colour.values())) == len(adversaries) == 2
    cooperative = {line(positions, f"agent {i}").get_color()
                   for i in range(r.summary["agents"]) if i not in adversaries}
    assert not set(colour.values()) & cooperative
    for a in adversaries:
        assert line(velocities, f"agent {a} (adversary)").get_color() == colour[a]
        (step,) = [l for l in row(fig, "adversary links")[0].get_lines() if l.get_label().startswith(f"agent {a}: ")]
        assert step.get_color() == colour[a]
    assert line(row(fig, "agent 6")[0], "|r| of 5 (adversary)").get_color() == colour[5]


def test_legends_are_beside_the_data(example1):
    fig = example1[2]
    fig.canvas.draw()
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert len(legends) == 4  # agents, residuals, isolations, mu(t)
    for legend in legends:
        box = legend.get_window_extent()
        for ax in fig.axes:
            assert not box.overlaps(ax.get_window_extent()), (legend.get_texts()[0].get_text(), ax.get_ylabel())


def test_a_short_detection_phase_gets_a_zoomed_column():
    r = rescue.run(os.path.join(PAPER, "example2.json"), samples=0.05)
    horizon, last = r.summary["horizon"], max(x["time"] for x in r.summary["detections"])
    assert last < rescue.figures.ZOOM_FRACTION * horizon
    fig = rescue.plot.run(r)
    zoomed, whole = row(fig, "position")
    end = zoomed.get_xlim()[1]
    assert last < end <= rescue.figures.ZOOM_FRACTION * horizon
    assert whole.get_xlim() == (0.0, horizon)
    assert zoomed.get_title().startswith("detection phase")
    plt.close(fig)


def test_a_detection_phase_over_much_of_the_horizon_is_not_zoomed(example1):
    r, _, fig = example1
    assert max(x["time"] for x in r.summary["detections"]) > rescue.figures.ZOOM_FRACTION * r.summary["horizon"]
    assert len(row(fig, "position")) == 1
    summary = {"detections": [{"time": 3.0}], "isolated_links": [{"time": 3.2, "link": [0, 1]}]}
    assert rescue.figures.detection_phase_end(summary, 100.0) == 4.0  # 1.1 x 3.2 up to 0.5 s
    assert rescue.figures.detection_phase_end(summary, 10.0) is None
    assert rescue.figures.detection_phase_end({"detections": []}, 100.0) is None
