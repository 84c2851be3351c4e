"""rescue.reach equals `rescue reach --json`, and its worst initial states replay with rescue.run."""
import json
import os

import pytest

import rescue
from conftest import PAPER, cli_json


def test_reach_equals_the_command_line_and_a_worst_x0_attains_its_maximum():
    path = os.path.join(PAPER, "example1.json")
    got = rescue.reach(path, ball=0.01)
    assert got == cli_json("reach", path, "--ball", 0.01, "--json")
    assert got["decisions"] == "certified"
    pair = max(got["pairs"], key=lambda p: p["max"])
    scenario = json.load(open(path))
    scenario["agents"]["position"] = pair["worst_x0"]["position"]
    scenario["agents"]["velocity"] = pair["worst_x0"]["velocity"]
    res = rescue.run(scenario, residuals=True).residuals
    row = res[(abs(res["time"] - pair["time"]) < 1e-12) & (res["detector"] == pair["detector"])
              & (res["neighbour"] == pair["neighbour"])]
    assert len(row) == 1
    assert abs(abs(row.iloc[0]["value"]) - pair["max"]) <= 1e-9 * max(1.0, pair["max"])


def test_a_box_and_the_positions_alone():
    path = os.path.join(PAPER, "example1.json")
    box = {"position": [0.01] * 8, "velocity": [0.0] * 8}
    got = rescue.reach(path, box=box)
    assert got["set"]["kind"] == "box"
    only = rescue.reach(path, box={"position": [0.01] * 8}, positions_only=True)
    assert only["columns"] == 8 and got["columns"] == 16
    for a, b in zip(got["pairs"], only["pairs"]):  # zero velocity widths: the same envelopes
        assert a["max"] == pytest.approx(b["max"], rel=1e-12)


def test_the_scenarios_initial_set_stands_for_ball():
    path = os.path.join(PAPER, "example1.json")
    scenario = json.load(open(path))
    scenario["initial_set"] = {"ball": 0.01}
    assert rescue.reach(scenario) == rescue.reach(path, ball=0.01)
    with pytest.raises(rescue.InputError, match="positions_only"):
        rescue.reach(scenario, positions_only=True)


@pytest.mark.parametrize("kwargs, where", [
    ({}, "ball"),
    ({"ball": 0.1, "box": {"position": [0.1] * 8}}, "ball"),
    ({"ball": -1.0}, "ball"),
    ({"ball": 0.1, "sample_dt": 0.0}, "sample_dt"),
    ({"ball": 0.1, "propagation": "euler"}, "propagation"),
    ({"box": {"position": [0.1] * 7, "velocity": [0.0] * 8}}, "position"),
])
def test_bad_arguments_are_input_errors(kwargs, where):
    with pytest.raises(rescue.InputError) as e:
        rescue.reach(os.path.join(PAPER, "example1.json"), **kwargs)
    assert where in str(e.value)


def test_check_for_all_with_a_radius_equals_the_command_line(tmp_path):
    scenario = json.load(open(os.path.join(PAPER, "example1_additive.json")))
    scenario["control"]["gamma"] = 25.0
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scenario))
    got = rescue.check(str(path), for_all=0.01, time_limit=1)
    assert got == cli_json("check", str(path), "--for-all=0.01", "--time-limit", 1, "--json")
    part = [c for c in got["checks"] if c["label"] == "thm:detectability_local"][0]["attacked_run"]
    assert part["holds_for_all"] is True and part["radius"] == 0.01
    with pytest.raises(rescue.InputError, match="for-all|for_all"):
        rescue.check(str(path), for_all=-1.0)
