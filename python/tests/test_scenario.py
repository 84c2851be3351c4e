"""rescue.Scenario: from a file, a dict and networkx graphs, to a dict, changed copies."""
import json
import os

import networkx as nx
import pytest

import rescue
from conftest import PAPER, ROOT, cli_json, without_wall_time


def test_from_dict_runs_as_the_file_does():
    path = os.path.join(PAPER, "example1.json")
    from_file = rescue.Scenario.load(path)
    from_dict = rescue.Scenario.from_dict(json.load(open(path)))
    assert from_dict.to_dict() == from_file.to_dict() == json.load(open(path))
    assert rescue.run(from_dict).fingerprint == rescue.run(from_file).fingerprint
    assert (from_dict.name, from_dict.agents, from_dict.horizon, from_dict.adversaries) == ("example1", 8, 10.0, [4, 5])
    assert from_dict.file == "<dict>" and from_file.file == path


def test_with_values_changes_a_copy_and_validates_it(tmp_path):
    sc = rescue.Scenario.load(os.path.join(PAPER, "example1.json"))
    changed = sc.with_values({"control.gamma": 25.0, "attacks[0].signal.slope": 0.4})
    assert changed.to_dict()["control"]["gamma"] == 25.0
    assert changed.to_dict()["attacks"][0]["signal"]["slope"] == 0.4
    assert sc.to_dict()["control"]["gamma"] == 3.0
    f = tmp_path / "changed.json"
    f.write_text(json.dumps(changed.to_dict()))
    assert without_wall_time(rescue.run(changed).summary)["fingerprint"] == cli_json("run", f)["fingerprint"]
    with pytest.raises(rescue.InputError) as e:
        sc.with_values({"control.gamma": -1})
    assert e.value.path == "control.gamma"


def test_from_networkx_builds_periodic_modes_in_sorted_node_order(tmp_path):
    a = nx.relabel_nodes(nx.cycle_graph(4), {0: "a", 1: "b", 2: "c", 3: "d"})
    b = nx.Graph([("a", "c"), ("b", "d"), ("a", "b")])
    sc = rescue.Scenario.from_networkx([a, b], position=[0, 1, 2, 3], horizon=4.0, dwell=[0.5, 1.0], gamma=3.0,
                                       seed=7)
    d = sc.to_dict()
    assert d["network"]["modes"] == [{"edges": [[0, 1], [0, 3], [1, 2], [2, 3]]}, {"edges": [[0, 1], [0, 2], [1, 3]]}]
    assert d["network"]["schedule"] == {"kind": "periodic", "dwell": [0.5, 1.0]}
    assert d["agents"]["velocity"] == [0.0] * 4 and d["seed"] == 7
    f = tmp_path / "nx.json"
    f.write_text(json.dumps(d))
    assert rescue.run(sc).fingerprint == cli_json("run", f)["fingerprint"]
    with pytest.raises(rescue.InputError, match="graphs\\[1\\]: expected the nodes of graphs\\[0\\]"):
        rescue.Scenario.from_networkx([a, nx.path_graph(4)], position=[0, 1, 2, 3])
    with pytest.raises(rescue.InputError) as e:
        rescue.Scenario.from_networkx(a, position=[0, 1, 2])
    assert e.value.path == "agents.position"


@pytest.mark.parametrize("graphs", [nx.path_graph(3), [nx.path_graph(3), nx.cycle_graph(3)]],
                         ids=["one graph", "two modes"])
def test_from_networkx_keeps_the_name_given(graphs):
    sc = rescue.Scenario.from_networkx(graphs, position=[0, 1, 2], name="x")
    assert sc.name == "x" and sc.to_dict()["name"] == "x"
    assert rescue.Scenario.from_networkx(graphs, position=[0, 1, 2]).name == "networkx"


@pytest.mark.parametrize("values, path, expected", [
    ({"attacks[9].signal.slope": 1}, "attacks[9].signal.slope", "attacks has 2 elements"),
    ({"control.gamma.x": 1}, "control.gamma.x", "control.gamma is"),
    ({"attacks.0.signal": 1}, "attacks.0.signal", "attacks is an array"),
    ({"nothing.here": 1}, "nothing.here", 'has no key "nothing"'),
    ({"control.gamma": float("nan")}, "control.gamma", "expected a finite number"),
])
def test_with_values_uses_the_campaign_paths_and_refuses_what_they_refuse(values, path, expected):
    sc = rescue.Scenario.load(os.path.join(PAPER, "example1.json"))
    with pytest.raises(rescue.InputError) as e:
        sc.with_values(values)
    assert e.value.path == path and expected in e.value.expected, str(e.value)


def test_numpy_scalars_are_json_values_and_scenarios_pickle(tmp_path, monkeypatch):
    import pickle

    import numpy as np

    full = rescue.Scenario.load(os.path.join(ROOT, "docs", "examples", "full.json"))
    monkeypatch.chdir(tmp_path)  # relative graph files inside still resolve
    changed = full.with_values({"seed": np.int64(2), "control.gamma": np.float64(4.0)})
    assert changed.to_dict()["seed"] == 2
    back = pickle.loads(pickle.dumps(changed))
    assert back.to_dict() == changed.to_dict() and back.sha256 == changed.sha256
    assert rescue.run(back).fingerprint == rescue.run(changed).fingerprint


def test_from_networkx_refuses_what_a_graph_file_refuses():
    with pytest.raises(rescue.InputError, match="a self-loop"):
        rescue.Scenario.from_networkx(nx.Graph([(0, 1), (1, 1)]), position=[0, 1])
    with pytest.raises(rescue.InputError, match="expected an undirected graph"):
        rescue.Scenario.from_networkx(nx.DiGraph([(0, 1)]), position=[0, 1])
    with pytest.raises(rescue.InputError, match="weight 0.5"):
        rescue.Scenario.from_networkx(nx.Graph([(0, 1, {"weight": 0.5})]), position=[0, 1])
    with pytest.raises(rescue.InputError, match="node labels that sort"):
        rescue.Scenario.from_networkx(nx.Graph([(0, "a")]), position=[0, 1])
    with pytest.raises(rescue.InputError, match="expected a list of numbers"):
        rescue.Scenario.from_networkx(nx.path_graph(4), position="0123")
