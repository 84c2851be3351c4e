"""rescue.pe and rescue.check equal `rescue graph pe --json` and `rescue check --json`."""
import os

import networkx as nx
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


def test_check_refuses_bad_options_as_the_command_line_does():
    path = os.path.join(PAPER, "example1.json")
    r = cli("check", path, "--beta", -1)
    assert r.status == 2
    with pytest.raises(rescue.InputError) as e:
        rescue.check(path, beta=-1)
    assert str(e.value) == r.err[len("rescue: "):].rstrip()
