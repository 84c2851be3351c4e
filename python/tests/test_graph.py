"""rescue.graph against `rescue graph`: metrics of networkx graphs, numpy adjacencies and
edge lists equal the command line's on the same graphs written to files; generated
graphs equal the files the command line writes."""
import json

import networkx as nx
import numpy as np
import pytest

import rescue
from conftest import cli, cli_json

GRAPHS = {
    "petersen": nx.petersen_graph(),
    "karate": nx.Graph(nx.karate_club_graph().edges()),  # without its interaction counts
    "gnp": nx.gnp_random_graph(25, 0.3, seed=4),
    "barbell": nx.barbell_graph(5, 2),
    "path": nx.path_graph(6),
    "disconnected": nx.disjoint_union(nx.complete_graph(4), nx.cycle_graph(5)),
}


def written(g, path):
    path.write_text(json.dumps({"nodes": g.number_of_nodes(), "edges": [list(e) for e in g.edges()]}))
    return path


@pytest.mark.parametrize("name", GRAPHS)
def test_metrics_of_networkx_graphs_equal_the_command_lines(name, tmp_path):
    g = GRAPHS[name]
    expected = cli_json("graph", "metrics", written(g, tmp_path / "g.json"), "--json")
    assert rescue.graph.metrics(g) == expected
    adjacency = nx.to_numpy_array(g, nodelist=sorted(g.nodes()), weight=None)
    assert rescue.graph.metrics(adjacency) == expected
    assert rescue.graph.metrics(list(g.edges()), nodes=g.number_of_nodes()) == expected
    assert rescue.graph.metrics(str(tmp_path / "g.json")) == expected


def test_lambda2_and_connectivity_agree_with_networkx():
    for name, g in GRAPHS.items():
        m = rescue.graph.metrics(g)
        assert m["vertex_connectivity"] == nx.node_connectivity(g), name
        assert m["edge_connectivity"] == nx.edge_connectivity(g), name
        a = nx.to_numpy_array(g, nodelist=sorted(g.nodes()), weight=None)
        lambda2 = np.sort(np.linalg.eigvalsh(np.diag(a.sum(1)) - a))[1]
        assert m["lambda2"] == pytest.approx(lambda2, abs=1e-9), name


def test_graphs_with_node_labels_are_renumbered_in_sorted_order():
    g = nx.relabel_nodes(nx.path_graph(4), {0: "d", 1: "c", 2: "b", 3: "a"})
    assert rescue.graph.metrics(g) == rescue.graph.metrics(nx.path_graph(4))


@pytest.mark.parametrize("bad, expected", [
    (np.ones((2, 3)), "expected a square adjacency matrix"),
    (np.array([[0, 1], [0, 0]]), "expected a symmetric adjacency matrix"),
    (np.eye(2), "expected no self-loops"),
    (nx.DiGraph([(0, 1)]), "expected an undirected graph"),
    ([(0, 0)], "self-loop"),
    (np.array([[0, 0.5], [0.5, 0]]), "entry \\[0, 1\\]: 0.5 \\(expected 0 or 1\\)"),
    (np.array([[0, np.nan], [np.nan, 0]]), "entry \\[0, 1\\]: nan"),
    (nx.Graph([(0, 1, {"weight": 2.0})]), "weight 2.0"),
    (nx.MultiGraph([(0, 1)]), "not a multigraph"),
    ([(0, 1), (1, 0)], "edges\\[1\\]: repeated edge \\[0, 1\\]"),
    (42, "expected a networkx graph, an \\(N, N\\) numpy adjacency, an edge list"),
    ([(0, 1.5)], "expected an integer, got 1.5"),
])
def test_bad_graphs_raise_input_error(bad, expected):
    with pytest.raises(rescue.InputError, match=expected) as e:
        rescue.graph.metrics(bad)
    assert (e.value.file, e.value.path) == ("rescue.graph.metrics", "graph")


GENERATED = [  # (the name in Python and scenario files, its parameters, the command line's name and options)
    ("erdos_renyi", {"nodes": 30, "p": 0.2}, "gnp", ["-n", 30, "-p", 0.2]),
    ("random_geometric", {"nodes": 40, "radius": 0.3}, "geometric", ["-n", 40, "--radius", 0.3]),
    ("random_geometric_torus", {"nodes": 40, "radius": 0.25}, "geometric-torus", ["-n", 40, "--radius", 0.25]),
    ("random_regular", {"nodes": 20, "k": 4}, "regular", ["-n", 20, "-k", 4]),
    ("preferential_attachment", {"nodes": 30, "r": 3}, "pa-robust", ["-n", 30, "-r", 3]),
    ("circulant", {"nodes": 12, "k": 3}, "circulant", ["-n", 12, "-k", 3]),
    ("complete_bipartite", {"a": 3, "b": 4}, "bipartite", ["-a", 3, "-b", 4]),
    ("leblanc_fig6", {}, "leblanc-fig6", []),
]


@pytest.mark.parametrize("kind, kwargs, command, options", GENERATED, ids=[g[0] for g in GENERATED])
def test_generated_graphs_equal_the_command_lines_files(kind, kwargs, command, options, tmp_path):
    f = tmp_path / "g.json"
    r = cli("graph", "generate", command, *options, "--seed", 11, "-o", f)
    assert r.status == 0, r.err
    g = rescue.graph.generate(kind, seed=11, **kwargs)
    assert sorted(g.nodes()) == list(range(json.loads(f.read_text())["nodes"]))
    assert rescue.graph.edges(g) == [tuple(e) for e in json.loads(f.read_text())["edges"]]
    back = rescue.graph.read(f)
    assert nx.utils.graphs_equal(back, g)


def test_generator_errors_are_the_command_lines():
    r = cli("graph", "generate", "circulant", "-n", 4, "-k", 3, "-o", "/tmp/never-written.json")
    assert r.status == 2
    with pytest.raises(rescue.InputError) as e:
        rescue.graph.generate("circulant", nodes=4, k=3)
    assert e.value.expected == r.err.rstrip().split(": ", 3)[-1]
    with pytest.raises(rescue.InputError, match="expected one of erdos_renyi, random_geometric"):
        rescue.graph.generate("smallworld", nodes=4)
    with pytest.raises(rescue.InputError, match="expected radius= for a random_geometric graph"):
        rescue.graph.generate("random_geometric", nodes=4)
    with pytest.raises(rescue.InputError) as e:
        rescue.graph.generate("random_regular", nodes=5, k=3)  # 5 x 3 is odd
    assert e.value.path == "random_regular"


def test_a_weighted_adjacency_is_refused_as_its_npy_file_is(tmp_path):
    a = np.array([[0, 0.5, 0], [0.5, 0, 2.0], [0, 2.0, 0]])
    np.save(tmp_path / "w.npy", a)
    r = cli("graph", "metrics", tmp_path / "w.npy", "--json")
    assert r.status == 2 and "(expected 0 or 1)" in r.err
    with pytest.raises(rescue.InputError, match="expected 0 or 1"):
        rescue.graph.metrics(a)


def test_generate_refuses_parameters_the_kind_does_not_take():
    with pytest.raises(rescue.InputError, match="a path graph takes nodes, not p="):
        rescue.graph.generate("path", nodes=5, p=0.3)
    with pytest.raises(rescue.InputError, match="takes no parameters, not nodes="):
        rescue.graph.generate("leblanc_fig6", nodes=5)
