"""rescue.campaign: a campaign run from Python equals the command line's results.csv
(apart from the wall time), reads back with typed columns, and stops on request
leaving only what finished."""
import csv
import json
import os

import numpy as np
import pandas as pd
import pytest

import rescue
from conftest import ROOT, cli

CAMPAIGN = os.path.join(ROOT, "docs", "examples", "first_campaign.json")


def rows_without_wall_time(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    w = rows[0].index("wall_time_s")
    return [r[:w] + r[w + 1:] for r in rows]


def test_results_equal_the_command_lines(tmp_path):
    r = cli("campaign", "run", CAMPAIGN, "--out", tmp_path / "cli", "--quiet", "--jobs", 2)
    assert r.status == 0, r.err
    got = rescue.campaign.run(CAMPAIGN, tmp_path / "py", jobs=2, progress=False)
    assert rows_without_wall_time(tmp_path / "py" / "results.csv") == rows_without_wall_time(
        tmp_path / "cli" / "results.csv")
    assert got.summary["finished"] == 15


def test_results_have_typed_columns_and_points_a_row_per_point(tmp_path):
    got = rescue.campaign.run(CAMPAIGN, tmp_path / "out", progress=False)
    df = got.results
    assert df["seed"].dtype == np.uint64 and df["run"].dtype == np.int64
    assert df["seed"].iloc[0] == int(next(csv.DictReader(open(tmp_path / "out" / "results.csv")))["seed"])
    assert df["true_pairs"].dtype == np.int64
    assert df["mean_time_to_detection"].dtype == np.float64
    assert (df["error"] == "").all()
    assert sorted(df["detector.threshold.value"].unique()) == [0.3, 0.5, 1.0]
    pts = got.points
    assert list(pts["point"]) == [0, 1, 2] and list(pts["runs"]) == [5, 5, 5]
    assert {"detection_rate", "detection_rate_lo", "detection_rate_hi"} <= set(pts.columns)
    p0 = got.summary["points"][0]["metrics"]["detection_rate"]
    assert (pts["detection_rate"][0], pts["detection_rate_lo"][0], pts["detection_rate_hi"][0]) == (
        p0["mean"], p0["ci95"][0], p0["ci95"][1])
    again = rescue.campaign.load(tmp_path / "out")
    pd.testing.assert_frame_equal(again.results, df)


def test_a_callback_that_raises_stops_the_campaign_and_resume_finishes_it(tmp_path, monkeypatch):
    out = tmp_path / "out"
    calls = []

    class Stop(Exception):
        pass

    def progress(done, failed, total):
        calls.append(done)
        if done >= 3:
            raise Stop()

    with pytest.raises(Stop):
        rescue._core.run_campaign(CAMPAIGN, str(out), 1, False, False, progress)
    assert calls[0] == 0 and calls[-1] >= 3
    assert not (out / "results.csv").exists() and not (out / "summary.json").exists()
    assert [p.name for p in out.iterdir() if ".tmp" in p.name] == []
    status = cli("campaign", "status", out)
    assert status.status == 0 and '"stored":' in status.out
    stored = int(status.out.split('"stored":')[1].split(",")[0])
    assert 3 <= stored < 15
    got = rescue.campaign.run(CAMPAIGN, out, resume=True, progress=False)
    assert got.summary["finished"] == 15
    rescue.campaign.run(CAMPAIGN, tmp_path / "full", progress=False)
    assert rows_without_wall_time(out / "results.csv") == rows_without_wall_time(tmp_path / "full" / "results.csv")


def test_bad_campaign_arguments_raise_input_error(tmp_path):
    with pytest.raises(rescue.InputError) as e:
        rescue.campaign.run(CAMPAIGN, tmp_path / "out", jobs=0)
    assert e.value.path == "jobs"
    assert not (tmp_path / "out").exists()
    with pytest.raises(FileNotFoundError, match="results.csv: missing"):
        rescue.campaign.load(tmp_path)


def test_text_columns_checks_and_several_adversaries_read_back(tmp_path):
    # Example 1 (adversaries "4 5" in one column), a constant threshold swept, and the graph checks.
    campaign = tmp_path / "c.json"
    campaign.write_text(json.dumps({
        "name": "two-adversaries", "scenario": os.path.join(ROOT, "experiments", "paper", "example1.json"),
        "repetitions": 2, "seed": 5, "sweep": {"detector.threshold.value": [0.8, 0.95]}, "checks": True}))
    got = rescue.campaign.run(campaign, tmp_path / "out", jobs=2, progress=False)
    df = got.results
    assert list(df["adversaries"]) == ["4 5"] * 4
    assert df["check:prop:graph_bounds"].dtype.name == "category"
    assert set(df["check:prop:graph_bounds"]) == {"consistency"}
    assert list(df["detector.threshold.value"]) == [0.8, 0.8, 0.95, 0.95]
    assert got.report["ran"] == 4 and got.report["skipped"] == 0
