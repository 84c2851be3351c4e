"""rescue.metrics: one definition of the per-run metrics for a single run and for a
campaign's rows (docs/campaign.md, results.csv), computed by the campaign's own code."""
import json
import os
import subprocess

import pytest

import rescue
from conftest import CLI, PAPER, ROOT


def test_a_runs_metrics_follow_their_definitions():
    m = rescue.metrics(rescue.run(os.path.join(PAPER, "example1.json")))
    assert m["detects"] is True
    assert m["detection_rate"] == m["detected_pairs"] / m["true_pairs"]
    chances = 2 * m["cooperative_links"] + m["pre_attack_links"]
    assert m["false_alarm_rate_with_early"] == (m["false_alarms"] + m["early_detections"]) / chances
    assert m["isolation_correct"] == (1.0 if m["missed"] == 0 and m["false_alarms"] == 0 else 0.0)
    assert m["adversaries"] == [4, 5] and m["detected_pairs"] > 0


def test_a_defence_that_tests_for_nothing_has_no_rates():
    m = rescue.metrics(rescue.run(os.path.join(PAPER, "example1_dpmsr.json")))
    assert m["detects"] is False
    assert m["detection_rate"] is None and m["false_alarm_rate_with_early"] is None
    assert m["isolation_correct"] is None


def test_a_campaign_row_has_the_metrics_of_its_run_rerun(tmp_path):
    c = json.load(open(os.path.join(ROOT, "experiments", "compare", "defences.json")))
    c["scenario"] = os.path.join(ROOT, "experiments", "compare", "team.json")
    c["repetitions"] = 2
    (tmp_path / "c.json").write_text(json.dumps(c))
    result = rescue.campaign.run(tmp_path / "c.json", tmp_path / "out")
    for k in (0, 3, 9):
        row = rescue.metrics(result.results.iloc[k])
        shown = subprocess.run([CLI, "campaign", "show", str(tmp_path / "out"), "--run", str(k)],
                               capture_output=True, text=True, check=True).stdout
        scenario = json.loads(shown)  # the resolved scenario of run k
        again = rescue.metrics(rescue.run(rescue.Scenario.from_dict(scenario, base_dir=os.path.join(ROOT, "experiments", "compare"))))
        for name, value in again.items():
            if name == "adversaries":
                assert str(row[name]) == " ".join(map(str, value)), name
            elif isinstance(value, float):
                assert row[name] == pytest.approx(value, rel=0, abs=0), name
            elif value is None:
                assert row[name] is None, name
            else:
                assert row[name] == value, name


def test_anything_else_is_an_input_error():
    with pytest.raises(rescue.InputError):
        rescue.metrics({"detected_pairs": 1})
    with pytest.raises(rescue.InputError):
        rescue.metrics(3)
