"""rescue.graph: metrics of a graph (``rescue graph metrics``) and the generators
(``rescue graph generate``), for networkx graphs, edge lists and numpy adjacencies."""
from __future__ import annotations

import json
import os
import warnings
from typing import Any, Optional, Sequence, Tuple

import numpy as np

from . import _core
from .errors import InputError, input_error, integer, number
from .scenario import graph_edges


def _edges_of(g: Any, nodes: Optional[int]) -> Tuple[int, list]:
    """(N, [(i, j), ...]) with nodes 0..N-1 from a networkx graph (renumbered in sorted
    order when its nodes are not already 0..N-1), a square numpy adjacency (nonzero
    entries are edges; it must be symmetric) or an edge list (N = nodes, or max id + 1)."""
    where = "rescue.graph.metrics"
    if hasattr(g, "nodes") and hasattr(g, "edges"):
        edges, order = graph_edges(g, where, "graph")
        return len(order), edges
    if isinstance(g, np.ndarray):
        if g.ndim != 2 or g.shape[0] != g.shape[1]:
            raise input_error(where, "graph", f"expected a square adjacency matrix, got shape {g.shape}")
        if g.dtype.kind not in "biuf":
            raise input_error(where, "graph", f"expected a numeric adjacency matrix, got dtype {g.dtype}")
        bad = np.argwhere(~((g == 0) | (g == 1)))
        if len(bad):  # as a .npy graph file: links are on or off
            i, j = bad[0]
            raise input_error(where, "graph", f"entry [{i}, {j}]: {g[i, j]} (expected 0 or 1)")
        if not np.array_equal(g, g.T):
            raise input_error(where, "graph", "expected a symmetric adjacency matrix (an undirected graph)")
        if np.any(np.diag(g) != 0):
            raise input_error(where, "graph", "expected no self-loops (a zero diagonal)")
        i, j = np.nonzero(np.triu(g != 0, 1))
        return g.shape[0], list(zip(i.tolist(), j.tolist()))
    try:
        edges = [(integer(a, where, "graph"), integer(b, where, "graph")) for a, b in g]
    except (TypeError, ValueError) as e:
        if isinstance(e, InputError):
            raise
        raise input_error(where, "graph", "expected a networkx graph, an (N, N) numpy adjacency, an edge list "
                          f"of (i, j) pairs or a graph file name, got {type(g).__name__}") from None
    n = integer(nodes, where, "nodes") if nodes is not None else (max((max(e) for e in edges), default=-1) + 1)
    return n, edges


def metrics(g: Any, *, nodes: Optional[int] = None, time_limit: float = 60.0) -> dict:
    """lambda2, vertex and edge connectivity, minimum degree, connectedness and exact
    r-robustness with a witness (S1, S2), as ``rescue graph metrics FILE --json`` (keys:
    docs/graphs.md). ``g`` is a networkx graph, an (N, N) numpy adjacency, an edge list
    (with ``nodes`` = N, default max id + 1) or a graph file name (.json, .graphml, .dot,
    .gv, .npy). Past ``time_limit`` seconds (0: none) r is given as certified bounds with
    ``exact`` false."""
    time_limit = number(time_limit, "rescue.graph.metrics", "time_limit")
    if isinstance(g, (str, os.PathLike)):
        n, edges = _core.read_graph_file(os.fspath(g))
    else:
        n, edges = _edges_of(g, nodes)
    return json.loads(_core.graph_metrics(n, edges, time_limit))


# Python names the generators as scenario files do (a mode's "generate": {"kind": ...},
# docs/scenario.md), so one name works in both; the command line's catalogue
# (`rescue graph generate`) keeps its own. Canonical name: catalogue name.
CATALOGUE_NAMES = {
    "erdos_renyi": "gnp", "random_geometric": "geometric", "random_geometric_torus": "geometric-torus",
    "random_regular": "regular", "preferential_attachment": "pa-robust", "circulant": "circulant",
    "complete": "complete", "complete_bipartite": "bipartite", "path": "path", "cycle": "cycle",
    "star": "star", "leblanc_fig6": "leblanc-fig6",
}
# The names Python used before: they still work, with a DeprecationWarning.
DEPRECATED_NAMES = {old: new for new, old in CATALOGUE_NAMES.items() if old != new}


def kinds() -> dict:
    """{kind: (help, seeded, [parameters])} of every generator, by the names scenario
    files use (docs/python.md has the table with the command line's names)."""
    by_catalogue = {name: (help_, seeded, params) for name, help_, seeded, params in _core.generator_kinds()}
    # random_regular's degree is k, as in a scenario file (only it takes the catalogue's degree)
    return {kind: (by_catalogue[c][0], by_catalogue[c][1], ["k" if q == "degree" else q for q in by_catalogue[c][2]])
            for kind, c in CATALOGUE_NAMES.items()}


def _canonical(kind: Any, degree: Optional[int], k: Optional[int]) -> Tuple[str, Optional[int]]:
    """(the canonical kind, k) for a kind given by any of its names; a deprecated name or
    degree= warns, naming what replaces it."""
    w = "rescue.graph.generate"
    if not isinstance(kind, str) or kind not in CATALOGUE_NAMES and kind not in DEPRECATED_NAMES:
        raise input_error(w, "kind", f"expected one of {', '.join(CATALOGUE_NAMES)}, got {kind!r}")
    if kind in DEPRECATED_NAMES:
        warnings.warn(f"{w}: kind {kind!r} is deprecated: use {DEPRECATED_NAMES[kind]!r} (the name scenario "
                      "files use)", DeprecationWarning, stacklevel=3)
        kind = DEPRECATED_NAMES[kind]
    if degree is not None:
        if kind != "random_regular":
            raise input_error(w, "degree", f"a {kind} graph takes {', '.join(kinds()[kind][2]) or 'no parameters'}, "
                              "not degree=")
        if k is not None:
            raise input_error(w, "degree", "expected k= or degree= (the same), not both")
        warnings.warn(f"{w}: degree= is deprecated: use k= (as a scenario file's random_regular)",
                      DeprecationWarning, stacklevel=3)
        k = degree
    return kind, k


def generate(kind: str, *, seed: int = 0, nodes: Optional[int] = None, p: Optional[float] = None,
             radius: Optional[float] = None, k: Optional[int] = None, a: Optional[int] = None,
             b: Optional[int] = None, r: Optional[int] = None, degree: Optional[int] = None):
    """A generated graph as a networkx.Graph on nodes 0..N-1, the same as
    ``rescue graph generate KIND ... --seed S`` writes. Kinds are named as in scenario
    files: erdos_renyi (nodes, p), random_geometric and random_geometric_torus (nodes,
    radius), random_regular (nodes, k), preferential_attachment (nodes, r), circulant
    (nodes, k), complete, path, cycle, star (nodes), complete_bipartite (a, b),
    leblanc_fig6 (none); :func:`kinds` lists them. The earlier names (gnp, geometric,
    regular with degree=, pa-robust, ...) still work and raise a DeprecationWarning. The
    same (kind, parameters, seed) give the same graph everywhere (docs/graphs.md)."""
    import networkx as nx

    kind, k = _canonical(kind, degree, k)
    given = {"nodes": nodes, "p": p, "radius": radius, "k": k, "a": a, "b": b, "r": r}
    takes = kinds()[kind][2]
    for name, v in given.items():
        if name in takes and v is None:
            raise input_error("rescue.graph.generate", name, f"expected {name}= for a {kind} graph")
        if name not in takes and v is not None:
            raise input_error("rescue.graph.generate", name,
                              f"a {kind} graph takes {', '.join(takes) or 'no parameters'}, not {name}=")
    w = "rescue.graph.generate"
    seed = integer(seed, w, "seed", 0, 2**64 - 1)
    for name, v in given.items():
        if v is not None:
            given[name] = number(v, w, name) if name in ("p", "radius") else integer(v, w, name)
    nodes, p, radius, k, a, b, r = (0 if v is None else v for v in given.values())
    regular = kind == "random_regular"  # the catalogue's degree
    try:
        n, edges = _core.generate(CATALOGUE_NAMES[kind], int(nodes), float(p), float(radius),
                                  int(k) if regular else 0, 0 if regular else int(k), int(a), int(b), int(r), seed)
    except InputError as e:  # at the canonical name, not the catalogue's
        raise input_error(w, kind, e.expected) from None
    g = nx.Graph()
    g.add_nodes_from(range(n))
    g.add_edges_from(edges)
    return g


def read(path: "os.PathLike[str] | str"):
    """A graph file (.json, .graphml, .dot, .gv, .npy; docs/graphs.md) as a networkx.Graph."""
    import networkx as nx

    n, edges = _core.read_graph_file(os.fspath(path))
    g = nx.Graph()
    g.add_nodes_from(range(n))
    g.add_edges_from(edges)
    return g


def edges(g: Any) -> Sequence[Tuple[int, int]]:
    """The sorted edge list (i < j) of a networkx graph on 0..N-1, for scenario modes."""
    return sorted(tuple(sorted(e)) for e in g.edges())
