"""rescue.ScenarioWarning: the loader's warnings about valid but suspicious input
(docs/scenario.md, "Warnings"), issued through Python's warnings module with the command
line's line, by Scenario.load, Scenario.from_dict and rescue.run."""
import json
import os
import warnings

import pytest

import rescue
from conftest import ROOT, cli

SUSPICIOUS = os.path.join(ROOT, "tests", "suspicious_inputs")


def test_load_warns_with_the_command_lines_line():
    path = os.path.join(SUSPICIOUS, "dwell_in_milliseconds.json")
    with pytest.warns(rescue.ScenarioWarning) as caught:
        sc = rescue.Scenario.load(path)
    assert len(caught) == 1
    w = caught[0].message
    assert isinstance(w, UserWarning)
    assert (w.file, w.path) == (path, "network.schedule.dwell[0]")
    assert "so the topology never switches" in w.message
    assert cli("run", path).err == f"warning: {w}\n"
    assert caught[0].filename == __file__  # attributed to the caller
    assert sc.horizon == 15.0  # loaded as given


def load_json(path):
    with open(path) as f:
        return json.load(f)


def test_run_of_a_dict_warns_and_runs_as_given():
    d = load_json(os.path.join(ROOT, "docs", "examples", "first.json"))
    d["attacks"][0]["start"] = d["horizon"]
    with pytest.warns(rescue.ScenarioWarning, match=r"attacks\[0\]\.start: the attack starts at the horizon") as caught:
        r = rescue.run(d)
    assert r.summary["missed"] == [4]
    assert [w.filename for w in caught] == [__file__]  # the caller's line, not the package's


def test_warnings_as_errors_raise_before_the_run():
    d = load_json(os.path.join(SUSPICIOUS, "sample_period_seconds.json"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", rescue.ScenarioWarning)
        with pytest.raises(rescue.ScenarioWarning, match="detector.sample_period: 10 s is more than half"):
            rescue.run(d)


def test_good_scenarios_do_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error", rescue.ScenarioWarning)
        for name in ("first.json", "full.json", "minimal.json", "proximity.json"):
            rescue.Scenario.load(os.path.join(ROOT, "docs", "examples", name))
        rescue.Scenario.from_dict(load_json(os.path.join(ROOT, "experiments", "paper", "example1.json")))
