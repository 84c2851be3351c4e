"""Every case of the bad-input catalogue (tests/bad_inputs/) raises rescue.InputError with
the command line's message, and its attributes are the message's parts."""
import json
import os

import pytest

import rescue
from conftest import ROOT, cli

CATALOGUE = os.path.join(ROOT, "tests", "bad_inputs")
CASES = sorted(json.load(open(os.path.join(CATALOGUE, "expected.json"))).items())


def python_equivalent(command, path, out):
    if command == "graph":
        rescue.graph.metrics(path)
    elif command == "campaign":
        rescue.campaign.run(path, out, progress=False)
    else:
        rescue.run(rescue.Scenario.load(path), samples=0.1, trace=True)


@pytest.mark.parametrize("name, case", CASES, ids=[name for name, _ in CASES])
def test_raises_input_error_with_the_command_lines_message(name, case, tmp_path):
    path = os.path.join(CATALOGUE, name)
    command = case.get("command", "run")
    if command == "graph":
        r = cli("graph", "metrics", path, "--json")
    elif command == "campaign":
        r = cli("campaign", "run", path, "--out", tmp_path / "cli", "--quiet")
    else:
        r = cli("run", path, "--samples", tmp_path / "s.csv", "--sample-dt", "0.1", "--trace", tmp_path / "t.jsonl")
    assert r.status == 2 and r.err.startswith("rescue: "), r.err
    with pytest.raises(rescue.InputError) as e:
        python_equivalent(command, path, tmp_path / "py")
    assert str(e.value) == r.err[len("rescue: "):].rstrip("\n")
    assert str(e.value) == f"{e.value.file}: {e.value.path}: {e.value.expected}" if e.value.path else \
        str(e.value) == f"{e.value.file}: {e.value.expected}"
    assert e.value.file.startswith(CATALOGUE)  # the case's file, or (a graph a scenario names) one beside it
    assert case["where"] in e.value.path or case["where"] in str(e.value)
    assert not os.path.exists(tmp_path / "py"), "the campaign wrote its results folder"


@pytest.mark.parametrize("name", [n for n, c in CASES if c.get("command", "run") == "run"])
def test_from_dict_refuses_the_same_scenario_with_the_same_message(name):
    path = os.path.join(CATALOGUE, name)
    try:
        d = json.load(open(path))
    except ValueError:
        pytest.skip("not JSON: a dict cannot hold it")
    with pytest.raises(rescue.InputError) as from_file:
        rescue.run(rescue.Scenario.load(path))
    try:
        rescue.run(rescue.Scenario.from_dict(d, file=path, base_dir=os.path.dirname(path)))
    except rescue.InputError as e:
        if "NaN or infinity" in e.expected:  # json.load read 1e400 or NaN as a float
            assert e.path in from_file.value.path
        else:
            assert str(e) == str(from_file.value)
    else:
        # A mistake only the text can hold (a repeated key, which a dict cannot).
        assert "repeated" in str(from_file.value) or "duplicate" in str(from_file.value), str(from_file.value)


def test_a_dict_that_is_not_json_is_refused():
    with pytest.raises(rescue.InputError, match=r"^<dict>: agents.position\[1\]: expected a finite number"):
        rescue.Scenario.from_dict({"name": "x", "agents": {"position": [0.0, float("inf")]}})
    with pytest.raises(rescue.InputError, match="expected JSON values only"):
        rescue.Scenario.from_dict({"name": object()})
    with pytest.raises(rescue.InputError, match=r"^<dict>: \(top level\): expected an object"):
        rescue.Scenario.from_dict([1, 2])
