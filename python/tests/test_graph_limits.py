"""rescue.graph.metrics holds a graph from Python to the limits of a graph file (one rule,
graph/io_rules.hpp): the same node limit, the same edge rules, each refused before any work
as rescue.InputError naming the argument (nodes, or the graph for its edges), never a
MemoryError or a raw TypeError."""
import json

import pytest

import rescue
from conftest import cli

WHERE = "rescue.graph.metrics"


def refusal(*args, **kwargs):
    with pytest.raises(rescue.InputError) as e:
        rescue.graph.metrics(*args, **kwargs)
    assert "\n" not in str(e.value)
    return e.value


def test_a_node_count_past_the_limit_is_refused_not_allocated():
    e = refusal([], nodes=2**31 - 1)  # was a MemoryError (bad_alloc)
    assert (e.file, e.path) == (WHERE, "nodes")
    assert e.expected == "too many nodes (limit 100000), got 2147483647"


def test_the_node_limit_is_the_graph_files(tmp_path):
    f = tmp_path / "big.json"
    f.write_text(json.dumps({"nodes": 200000, "edges": []}))
    r = cli("graph", "metrics", f, "--json")
    assert r.status == 2
    e = refusal([], nodes=200000)  # was accepted
    assert e.path == "nodes"
    assert r.err.rstrip().endswith(": nodes: " + e.expected)
    with pytest.raises(rescue.InputError) as from_file:
        rescue.graph.metrics(str(f))
    assert from_file.value.expected == e.expected


def test_an_edge_id_past_the_limit_names_the_edge():
    e = refusal([(0, 1), (0, 2**31 - 1)])  # nodes inferred as 2**31: was a raw TypeError
    assert (e.file, e.path) == (WHERE, "graph")
    assert e.expected.startswith("edges[1]: vertex id out of range: expected 0 <= id < 100000")


def test_edges_out_of_the_given_range_and_negative_counts():
    e = refusal([(0, 1), (1, 5)], nodes=3)
    assert (e.path, e.expected) == ("graph", "edges[1]: vertex id out of range: expected 0 <= id < 3, got [1, 5]")
    assert refusal([], nodes=-1).path == "nodes"
    e = refusal([(0, 1), (2, 3), (1, 0)])
    assert e.expected == "edges[2]: repeated edge [0, 1] (first at edges[0])"


def test_a_graph_at_the_limits_edge_is_accepted():
    m = rescue.graph.metrics([(0, 1), (1, 2)], nodes=3)
    assert (m["nodes"], m["edges"]) == (3, 2)
