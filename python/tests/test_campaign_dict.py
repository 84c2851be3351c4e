"""rescue.campaign.run takes a campaign as a dict (what a campaign file holds), read as if
it were a file in base_dir; anything else is a rescue.InputError saying what it expects."""
import json
import os

import pytest

import rescue
from conftest import ROOT
from test_campaign import rows_without_wall_time

EXAMPLES = os.path.join(ROOT, "docs", "examples")
CAMPAIGN = os.path.join(EXAMPLES, "first_campaign.json")


def test_a_dict_runs_as_its_file_does(tmp_path):
    from_file = rescue.campaign.run(CAMPAIGN, tmp_path / "file", jobs=2, progress=False)
    d = json.load(open(CAMPAIGN))
    from_dict = rescue.campaign.run(d, tmp_path / "dict", jobs=2, progress=False, base_dir=EXAMPLES)
    assert from_dict.summary["finished"] == 15
    assert rows_without_wall_time(tmp_path / "dict" / "results.csv") == rows_without_wall_time(
        tmp_path / "file" / "results.csv")
    assert from_file.summary["points"] == from_dict.summary["points"]
    again = rescue.campaign.run(d, tmp_path / "dict", jobs=2, progress=False, base_dir=EXAMPLES, resume=True)
    assert again.report["skipped"] == 15  # the same campaign: its text and inputs are the same


def test_files_named_inside_an_inline_scenario_resolve_against_base_dir(tmp_path):
    full = json.load(open(os.path.join(EXAMPLES, "full.json")))  # names ring10.json and attack.csv
    d = {"name": "inline", "scenario": full, "repetitions": 2, "seed": 1}
    c = rescue.campaign.run(d, tmp_path / "out", progress=False, base_dir=EXAMPLES)
    assert c.summary["finished"] == 2 and (c.results["error"] == "").all()
    with pytest.raises(rescue.InputError, match="ring10.json"):
        rescue.campaign.run(d, tmp_path / "elsewhere", progress=False, base_dir=tmp_path)
    swept = {**d, "repetitions": 1, "sweep": {"attacks[2].signal.file": ["attack.csv"],
                                              "network.modes[1]": [{"file": "ring10.json"}]}}
    c = rescue.campaign.run(swept, tmp_path / "swept", progress=False, base_dir=EXAMPLES)
    assert c.summary["finished"] == 1 and (c.results["error"] == "").all()


def test_a_bad_dict_is_named_as_a_dict():
    d = json.load(open(CAMPAIGN))
    del d["repetitions"]
    with pytest.raises(rescue.InputError) as e:
        rescue.campaign.run(d, "/nonexistent/never-written", progress=False, base_dir=EXAMPLES)
    assert str(e.value) == '<dict>: (top level): missing required key "repetitions"'
    assert (e.value.file, e.value.path) == ("<dict>", "(top level)")
    with pytest.raises(rescue.InputError) as e:
        rescue.campaign.run({**d, "repetitions": 0}, "/nonexistent/never-written", progress=False,
                            base_dir=EXAMPLES, file="sweep dict")
    assert (e.value.file, e.value.path) == ("sweep dict", "repetitions")


@pytest.mark.parametrize("campaign", [42, ["first_campaign.json"], None])
def test_anything_else_is_an_input_error_saying_what_is_expected(campaign, tmp_path):
    with pytest.raises(rescue.InputError) as e:
        rescue.campaign.run(campaign, tmp_path / "out", progress=False)
    assert (e.value.file, e.value.path) == ("rescue.campaign.run", "campaign")
    assert "expected a campaign file name or a dict" in e.value.expected
    assert not (tmp_path / "out").exists()
