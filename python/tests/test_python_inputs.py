"""Python values a scenario dict or graph may hold that JSON cannot: each is a
rescue.InputError naming its JSON path (never a RecursionError, a position in the package's
own JSON text, or numpy's "truth value of an array is ambiguous"); and a pickled Scenario
refuses to come back over files that changed since it was loaded."""
import json
import os
import pickle
import shutil

import networkx as nx
import numpy as np
import pytest

import rescue
from conftest import PAPER, ROOT

EXAMPLE1 = os.path.join(PAPER, "example1.json")


def example1():
    return json.load(open(EXAMPLE1))


def nested(depth):
    top = inner = {}
    for _ in range(depth):
        inner["x"] = {}
        inner = inner["x"]
    return top


def raises_at(call, path, expected):
    with pytest.raises(rescue.InputError) as e:
        call()
    assert e.value.path == path and expected in e.value.expected, str(e.value)
    return e.value


def test_a_dict_nested_3000_deep_is_refused_at_the_loaders_depth():
    d = example1()
    d["description"] = nested(3000)
    e = raises_at(lambda: rescue.run(d), "description" + ".x" * 64, "nesting deeper than 64 levels")
    # The loader says the same of the same value in a file.
    with pytest.raises(rescue.InputError) as from_text:
        rescue._core.scenario_from_text(json.dumps({**example1(), "description": nested(100)}), "<dict>", ".")
    assert from_text.value.path == e.path


@pytest.mark.parametrize("make, path", [
    (lambda d: d["agents"].__setitem__("self", d), "agents.self"),
    (lambda d: d.__setitem__("attacks", [d["attacks"][0], d]), "attacks[1]"),
])
def test_a_dict_that_contains_itself_is_refused_where_it_does(make, path):
    d = example1()
    make(d)
    raises_at(lambda: rescue.Scenario.from_dict(d), path, "contains itself")
    raises_at(lambda: rescue.run(d), path, "contains itself")


def test_a_value_shared_twice_is_not_a_cycle():
    d = example1()
    same = [0.0] * 8
    d["agents"]["velocity"] = same
    d["agents"]["formation"] = same
    assert rescue.Scenario.from_dict(d).agents == 8


def test_lone_surrogates_are_named_at_their_place_in_the_dict():
    d = example1()
    d["name"] = "ab\ud800c"
    raises_at(lambda: rescue.Scenario.from_dict(d), "name", "lone surrogate U+D800 at character 2")
    d = example1()
    d["control"]["\udc80"] = 1
    raises_at(lambda: rescue.Scenario.from_dict(d), "control", "in a key")


def test_an_array_as_edge_weight_is_refused_as_a_weight():
    g = nx.path_graph(3)
    g[0][1]["weight"] = np.array([1, 1])
    raises_at(lambda: rescue.Scenario.from_networkx(g, position=[0, 1, 2]), "graphs", "weight array([1, 1])")
    raises_at(lambda: rescue.graph.metrics(g), "graph", "weight array([1, 1])")
    g[0][1]["weight"] = np.float64(1.0)  # a number equal to 1 is a link
    assert rescue.Scenario.from_networkx(g, position=[0, 1, 2]).agents == 3


def test_a_non_json_object_is_named_at_its_path():
    d = example1()
    d["control"]["gamma"] = object()
    raises_at(lambda: rescue.Scenario.from_dict(d), "control.gamma", "expected JSON values only")


def test_a_pickled_scenario_refuses_a_graph_file_that_changed(tmp_path):
    for name in ("full.json", "ring10.json", "attack.csv"):
        shutil.copy(os.path.join(ROOT, "docs", "examples", name), tmp_path / name)
    sc = rescue.Scenario.load(tmp_path / "full.json")
    data = pickle.dumps(sc)
    assert rescue.run(pickle.loads(data)).fingerprint == rescue.run(sc).fingerprint  # unchanged: the same run
    ring = json.load(open(tmp_path / "ring10.json"))
    ring["edges"] = ring["edges"][:-1]  # still a valid graph file: another network
    (tmp_path / "ring10.json").write_text(json.dumps(ring))
    e = raises_at(lambda: pickle.loads(data), str(tmp_path / "ring10.json"), "changed since the scenario was pickled")
    assert e.file == str(tmp_path / "full.json")


def test_bytes_that_are_not_utf8_in_a_file_or_its_name_give_an_input_error(tmp_path):
    # The message quotes the bytes as \xNN (it used to raise UnicodeDecodeError), and a
    # directory name that is not UTF-8 is opened (it used to be a pybind11 TypeError).
    text = open(EXAMPLE1, "rb").read().rstrip()
    assert text.endswith(b"}")
    bad = text[:-1] + b', "\xff\xfe": 1}'
    folder = os.path.join(os.fsencode(tmp_path), b"d\xff")
    os.mkdir(folder)
    for name in (os.path.join(os.fsencode(tmp_path), b"bad.json"), os.path.join(folder, b"bad.json")):
        open(name, "wb").write(bad)
        with pytest.raises(rescue.InputError) as e:
            rescue.Scenario.load(os.fsdecode(name))
        assert "ill-formed UTF-8" in str(e.value) and "\\xff" in str(e.value), str(e.value)
    good = os.path.join(folder, b"good.json")
    open(good, "wb").write(text)
    assert rescue.Scenario.load(os.fsdecode(good)).to_dict()["name"] == example1()["name"]
