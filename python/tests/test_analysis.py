"""rescue.pe and rescue.check equal `rescue graph pe --json` and `rescue check --json`."""
import os

import pytest

import rescue
from conftest import PAPER, cli, cli_json


@pytest.mark.parametrize("example", ["example1.json", "example2_two_mode.json"])
def test_pe_equals_the_command_line(example):
    path = os.path.join(PAPER, example)
    expected = cli_json("graph", "pe", path, "--window", 1, "--json")
    got = rescue.pe(path, window=1.0)
    assert got.report == expected
    assert list(got.mu_t["time"]) == [t for t, _ in expected["mu_t"]]
    assert list(got.mu_t["mu"]) == [mu for _, mu in expected["mu_t"]]
    assert list(got.mu_t["mu_without_adversaries"]) == [mu for _, mu in expected["induced"]["mu_t"]]
    g = got.pe_graph
    assert sorted(tuple(sorted(e)) for e in g.edges()) == sorted(tuple(e) for e in expected["pe_edges"])
    assert rescue.graph.metrics(g, time_limit=60) == expected["pe_metrics"]


def test_pe_options_and_their_errors_are_the_command_lines():
    path = os.path.join(PAPER, "example1.json")
    expected = cli_json("graph", "pe", path, "--window", 0.5, "--delta", 0.2, "--grid", 11, "--isolations",
                        "--adversaries", "4", "--json")
    assert rescue.pe(path, 0.5, 0.2, grid=11, isolations=True, adversaries=[4]).report == expected
    r = cli("graph", "pe", path, "--window", 20)
    with pytest.raises(rescue.InputError) as e:
        rescue.pe(path, window=20)
    assert (e.value.file, e.value.path) == ("rescue.pe", "window")
    assert e.value.expected == r.err.rstrip().split(": ", 3)[-1]


@pytest.mark.parametrize("example, options", [
    ("example1.json", []),
    ("example1_free.json", ["--window", 1]),
    ("example1_additive.json", ["--graph-only", "--F", 1]),
])
def test_check_equals_the_command_line(example, options):
    path = os.path.join(PAPER, example)
    expected = cli_json("check", path, "--json", *options)
    kwargs = {"window": 1.0} if "--window" in options else {}
    if "--graph-only" in options:
        kwargs.update(graph_only=True, F=1)
    assert rescue.check(path, **kwargs) == expected


@pytest.mark.parametrize("option, keyword, value", [
    ("--beta", "beta", -1), ("--lambda-x", "lambda_x", 0), ("--window", "window", -1), ("--F", "F", -1),
    ("--delta", "delta", 2), ("--time-limit", "time_limit", -1), ("--window", "window", 1e-12)])
def test_check_refuses_bad_options_as_the_command_line_does_naming_its_keyword(option, keyword, value):
    path = os.path.join(PAPER, "example1.json")
    r = cli("check", path, option, value)
    assert r.status == 2, r.err
    with pytest.raises(rescue.InputError) as e:
        rescue.check(path, **{keyword: value})
    assert (e.value.file, e.value.path) == ("rescue.check", keyword)
    assert r.err.rstrip() == f"rescue: command line: {option}: {e.value.expected}"


@pytest.mark.parametrize("kwargs, keyword, expected", [
    ({"window": 1e-12}, "window", "expected a window of at least 1 ns"),
    ({"window": 1.0, "time_limit": -1}, "time_limit", "expected finite seconds >= 0"),
    ({"window": 1.0, "adversaries": [4, 4]}, "adversaries", "expected distinct agent ids"),
    ({"window": 1.0, "grid": 2**40}, "grid", "expected an integer in"),
])
def test_pe_refuses_bad_arguments_naming_its_keyword(kwargs, keyword, expected):
    with pytest.raises(rescue.InputError) as e:
        rescue.pe(os.path.join(PAPER, "example1.json"), **kwargs)
    assert (e.value.file, e.value.path) == ("rescue.pe", keyword)
    assert expected in e.value.expected
