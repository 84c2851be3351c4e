"""The comparison figure of a campaign over methods (rescue.plot.campaign, tools/plot
campaign): named categories, no lines between methods, n/a where a metric does not apply,
a log axis over decades, the legend beside the data, and the paired differences."""
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import rescue  # noqa: E402
from conftest import ROOT  # noqa: E402

COMPARE = os.path.join(ROOT, "experiments", "compare")


@pytest.fixture(scope="module")
def comparison(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("comparison")
    c = json.load(open(os.path.join(COMPARE, "defences.json")))
    c["scenario"] = os.path.join(COMPARE, "team.json")
    c["repetitions"] = 3
    (tmp / "c.json").write_text(json.dumps(c))
    return rescue.campaign.run(tmp / "c.json", tmp / "out")


METRICS = ["detection_rate", "cooperative_consensus_error"]


def test_methods_are_named_categories_never_joined(comparison):
    fig = rescue.plot.campaign(comparison, "detector", METRICS)
    top = fig.axes[:2]
    names = [t.get_text() for t in top[0].get_xticklabels()]
    assert names == ["two_hop", "dp_msr F=1", "dp_msr F=2", "none"]
    for ax in top:
        for line in ax.get_lines():
            if len(line.get_xdata()) > 1:
                assert line.get_linestyle() == "None", "a line joins categorical points"
    plt.close(fig)


def test_not_applicable_is_written_and_decades_get_a_log_axis(comparison):
    fig = rescue.plot.campaign(comparison, "detector", METRICS)
    rate, error = fig.axes[0], fig.axes[1]
    na = [t for t in rate.texts if t.get_text() == "n/a"]
    assert len(na) == 3 * 2  # DP-MSR F=1, F=2 and none, at both placement.F
    assert rate.get_yscale() == "linear"
    assert error.get_yscale() == "log"  # no defence: errors of about 10, RESCUE: about 1e-3
    plt.close(fig)


def test_the_legend_is_beside_the_panels_and_the_paired_row_is_there(comparison):
    fig = rescue.plot.campaign(comparison, "detector", METRICS)
    assert len(fig.axes) == 4  # two metrics, and a row of paired differences
    assert fig.axes[2].get_title().startswith("paired difference to two_hop")
    fig.canvas.draw()
    legend = fig.legends[0].get_window_extent()
    right = max(ax.get_window_extent().x1 for ax in fig.axes)
    assert legend.x0 >= right
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["placement.F = 1", "placement.F = 2"]
    plt.close(fig)


def test_labels_name_the_methods_and_tools_plot_draws_the_same(comparison, tmp_path):
    two_hop = json.dumps(json.load(open(os.path.join(COMPARE, "defences.json")))["sweep"]["detector"][0],
                         sort_keys=True)
    fig = rescue.plot.campaign(comparison, "detector", METRICS, labels={two_hop: "RESCUE"})
    assert fig.axes[0].get_xticklabels()[0].get_text() == "RESCUE"
    plt.close(fig)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "plot"), "campaign", comparison.out, "--x", "detector",
                        "--y", ",".join(METRICS), "--labels", json.dumps({two_hop: "RESCUE"}),
                        "-o", str(tmp_path / "cmp")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert os.path.getsize(tmp_path / "cmp.png") > 0
    bad = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "plot"), "campaign", comparison.out, "--x",
                          "detector", "--y", "detection_rate", "--labels", "[1]", "-o", str(tmp_path / "x")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "expected a JSON object" in bad.stderr


def test_a_numeric_sweep_names_the_other_values_shortly_beside_the_data(comparison):
    fig = rescue.plot.campaign(comparison, "placement.F", "cooperative_consensus_error")
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "detector = two_hop", "detector = dp_msr F=1", "detector = dp_msr F=2", "detector = none"]
    assert ax.get_yscale() == "log"
    assert list(ax.get_xticks()) == [1, 2]
    fig.canvas.draw()
    assert ax.get_legend().get_window_extent().x0 >= ax.get_window_extent().x1
    plt.close(fig)
