"""rescue.Scenario: from a file, a dict and networkx graphs, to a dict, changed copies."""
import json
import os

import networkx as nx
import pytest

import rescue
from conftest import PAPER, cli_json, without_wall_time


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
    changed = sc.with_values({"control.gamma": 25.0, "attacks.0.signal.slope": 0.4})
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
