"""A paired campaign (common_random_numbers) read back in Python: the pairing columns,
the per-run rates (NaN where a defence tests for nothing) and the paired differences as a
DataFrame, checked against differences recomputed from the results."""
import json
import os

import numpy as np

import rescue
from conftest import ROOT

COMPARE = os.path.join(ROOT, "experiments", "compare")


def small_comparison(tmp_path, paired=True):
    c = json.load(open(os.path.join(COMPARE, "defences.json")))
    c["scenario"] = os.path.join(COMPARE, "team.json")
    c["repetitions"] = 3
    c["sweep"]["detector"] = [c["sweep"]["detector"][0], c["sweep"]["detector"][1]]  # RESCUE, DP-MSR F=1
    if not paired:
        del c["common_random_numbers"]
    path = tmp_path / "campaign.json"
    path.write_text(json.dumps(c))
    return rescue.campaign.run(path, tmp_path / "out")


def test_paired_runs_share_their_draws_and_the_differences_are_those_of_the_results(tmp_path):
    result = small_comparison(tmp_path)
    df = result.results
    assert len(df) == 2 * 2 * 3
    for _, pair in df.groupby("pair_key"):
        assert len(pair) == 2
        for column in ("seed", "replicate", "graph_fingerprint", "dos_fingerprint", "adversaries"):
            assert pair[column].nunique() == 1, column
    kinds = df["detector"].map(lambda d: d["kind"])
    assert (df["detects"][kinds == "two_hop"] == 1).all() and (df["detects"][kinds == "dp_msr"] == 0).all()
    assert df["detection_rate"][kinds == "dp_msr"].isna().all()
    assert df["detection_rate"][kinds == "two_hop"].notna().all()

    paired = result.paired
    assert set(paired["metric"]) >= {"cooperative_consensus_error", "detection_rate", "missed"}
    for F in (1, 2):
        row = paired[(paired["placement.F"] == F) & (paired["metric"] == "cooperative_consensus_error")]
        assert len(row) == 1
        d = [g.loc[g["detector"].map(lambda x: x["kind"]) == "dp_msr", "cooperative_consensus_error"].iloc[0]
             - g.loc[g["detector"].map(lambda x: x["kind"]) == "two_hop", "cooperative_consensus_error"].iloc[0]
             for _, g in df[df["placement.F"] == F].groupby("pair_key")]
        assert row["n"].iloc[0] == 3
        assert np.isclose(row["mean_difference"].iloc[0], np.mean(d), rtol=1e-12, atol=1e-15)
        assert row["lo"].iloc[0] <= row["mean_difference"].iloc[0] <= row["hi"].iloc[0]
        na = paired[(paired["placement.F"] == F) & (paired["metric"] == "detection_rate")]
        assert na["n"].iloc[0] == 0  # DP-MSR tests for nothing: no pair has a detection rate


def test_without_common_random_numbers_there_is_no_pairing(tmp_path):
    result = small_comparison(tmp_path, paired=False)
    assert result.paired is None
    assert "pair_key" not in result.results.columns
