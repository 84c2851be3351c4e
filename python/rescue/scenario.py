"""rescue.Scenario: a validated scenario (docs/scenario.md), from a file, a dict or networkx
graphs."""
from __future__ import annotations

import copy
import hashlib
import json
import math
import numbers
import os
from typing import Any, Mapping, Optional, Sequence, Union

from . import _core
from .errors import ScenarioWarning, input_error, number

PathLike = Union[str, "os.PathLike[str]"]


class Scenario:
    """A scenario, validated exactly as ``rescue run`` validates it.

    Build one with :meth:`load` (a JSON file), :meth:`from_dict` or :meth:`from_networkx`;
    a bad one raises :class:`rescue.InputError` with the command line's message. A
    Scenario is immutable: :meth:`with_values` returns a changed copy.
    """

    def __init__(self, loaded: "_core.LoadedScenario", source: dict, base_dir: str):
        self._loaded = loaded
        self._source = source
        self._base_dir = base_dir
        self._inputs = _input_hashes(loaded)  # the files it read, as it read them

    # ---- construction ---------------------------------------------------------------

    @classmethod
    def load(cls, path: PathLike) -> "Scenario":
        """Reads and validates a scenario file; relative file names inside it resolve
        against the file's directory."""
        path = os.fspath(path)
        loaded = _core.load_scenario(os.fsencode(path))  # bytes: any name the file system allows
        _warn_about(loaded)
        return cls(loaded, json.loads(loaded.source_json()), os.path.abspath(os.path.dirname(path) or "."))

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, file: str = "<dict>", base_dir: PathLike = ".") -> "Scenario":
        """Validates a scenario given as a dict (the JSON of docs/scenario.md). ``file``
        names it in error messages; relative file names inside (graph files, samples)
        resolve against ``base_dir``."""
        if not isinstance(d, Mapping):
            raise input_error(file, "(top level)", f"expected an object (a dict), got {type(d).__name__}")
        text = _json_text(d, file)
        base_dir = os.path.abspath(os.fspath(base_dir))
        loaded = _core.scenario_from_text(text, str(file), base_dir)
        _warn_about(loaded)
        return cls(loaded, json.loads(text), base_dir)

    @classmethod
    def from_networkx(cls, graphs, *, position: Sequence[float], velocity: Optional[Sequence[float]] = None,
                      horizon: float = 10.0, dwell: Union[float, Sequence[float]] = 1.0, alpha: float = 1.0,
                      gamma: float = 3.0, name: str = "networkx", **sections: Any) -> "Scenario":
        """A scenario whose topology is a networkx graph, or a list of them as modes
        switched periodically with the given dwell time(s).

        Nodes are renumbered 0..N-1 in sorted order (every graph must have the same
        nodes). ``position`` and ``velocity`` (default zero) are per agent in that order.
        Further top-level sections (``attacks``, ``detector``, ``seed``, ...) and network
        keys (``network_dos``, ``network_packet_loss``: the key after "network_") pass
        through as in the JSON.
        """
        where = "rescue.Scenario.from_networkx"
        single = hasattr(graphs, "nodes")
        graphs = [graphs] if single else list(graphs) if isinstance(graphs, (list, tuple)) else None
        if not graphs:
            raise input_error(where, "graphs", "expected a networkx graph or a non-empty list of them")
        modes, nodes = [], None
        for m, g in enumerate(graphs):
            argument = "graphs" if single else f"graphs[{m}]"
            edges, order = graph_edges(g, where, argument)
            if nodes is None:
                nodes = order
            elif order != nodes:
                raise input_error(where, argument, "expected the nodes of graphs[0]")
            modes.append({"edges": sorted(sorted(e) for e in edges)})
        if isinstance(dwell, (list, tuple)):
            dwells = [number(x, where, f"dwell[{k}]") for k, x in enumerate(dwell)]
        else:
            dwells = [number(dwell, where, "dwell")] * len(modes)
        for key, seq in (("position", position), ("velocity", velocity)):
            if seq is not None and (isinstance(seq, (str, bytes)) or not hasattr(seq, "__len__")):
                raise input_error(where, key, f"expected a list of numbers, got {seq!r}")
        position = [number(x, where, f"position[{k}]") for k, x in enumerate(position)]
        if velocity is not None:
            velocity = [number(x, where, f"velocity[{k}]") for k, x in enumerate(velocity)]
        network: dict = {"modes": modes, "schedule": {"kind": "periodic", "dwell": dwells}}
        top: dict = {}
        for key, value in sections.items():
            if key.startswith("network_"):
                network[key[len("network_"):]] = value
            else:
                top[key] = value
        n = len(nodes)
        d = {"name": name, "horizon": horizon,
             "agents": {"count": n, "position": position,
                        "velocity": velocity if velocity is not None else [0.0] * n},
             "control": {"alpha": alpha, "gamma": gamma}, "network": network, **top}
        return cls.from_dict(d, file="rescue.Scenario.from_networkx")

    def with_values(self, values: Mapping[str, Any]) -> "Scenario":
        """A copy with the values at these paths replaced, validated again. Paths are
        those of a campaign's ``sweep`` and ``set`` (docs/campaign.md), with the same
        rule: ``{"control.gamma": 25, "attacks[0].signal.slope": 0.4,
        "detector.threshold": {"kind": "theorem"}}``; every step but the last must exist."""
        where = "rescue.Scenario.with_values"
        if not isinstance(values, Mapping):
            raise input_error(where, "values", f"expected a dict of path: value, got {type(values).__name__}")
        changes = []
        for path, value in values.items():
            if not isinstance(path, str):
                raise input_error(where, "values", f"expected paths as strings, got {path!r}")
            changes.append((path, _json_text(value, where, path)))
        text = _core.set_paths(_json_text(self._source, where), changes)
        return Scenario.from_dict(json.loads(text), file=self.file or "<dict>", base_dir=self._base_dir)

    # ---- pickling (multiprocessing, joblib, caches): the JSON, validated again on loading,
    # ---- and the SHA-256 of every file it names, so that a changed file is refused ----

    def __getstate__(self):
        return {"source": self._source, "file": self.file, "base_dir": self._base_dir, "sha256": self.sha256,
                "inputs": self._inputs}

    def __setstate__(self, state):
        text = _json_text(state["source"], state["file"])
        loaded = _core.scenario_from_text(text, state["file"], state["base_dir"], state["sha256"])
        self.__init__(loaded, json.loads(text), state["base_dir"])
        for (path, then), (_, now) in zip(state.get("inputs", self._inputs), self._inputs):
            if then != now:
                raise input_error(state["file"] or "<dict>", path,
                                  f"changed since the scenario was pickled (SHA-256 {then[:12]}... then, "
                                  f"{now[:12]}... now): the copy would run another network; load it again")

    def __deepcopy__(self, memo):
        return self  # immutable

    # ---- what it is -------------------------------------------------------------------

    def to_dict(self) -> dict:
        """The scenario as JSON values (a deep copy)."""
        return copy.deepcopy(self._source)

    @property
    def name(self) -> str:
        return self._loaded.name

    @property
    def file(self) -> str:
        """The file it was loaded from, or the name given to from_dict."""
        return self._loaded.file

    @property
    def agents(self) -> int:
        return self._loaded.agents

    @property
    def dimension(self) -> int:
        """The agents move in R^dimension: 1 (a line), 2 (the plane) or 3 (space)."""
        return self._loaded.dimension

    @property
    def horizon(self) -> float:
        """Seconds."""
        return self._loaded.horizon

    @property
    def adversaries(self) -> list:
        """Ascending ids of the agents with an attack."""
        return list(self._loaded.adversaries)

    @property
    def sha256(self) -> str:
        """Of the file's bytes (or of the dict's JSON text): the run's provenance."""
        return self._loaded.sha256

    def __repr__(self) -> str:
        space = "" if self.dimension == 1 else f" in R^{self.dimension}"
        return (f"<rescue.Scenario {self.name!r}: {self.agents} agents{space}, horizon {self.horizon:g} s, "
                f"adversaries {self.adversaries}>")


def _input_hashes(loaded) -> tuple:
    """((path, SHA-256 of its bytes), ...) of the files a scenario names (graph files, samples)."""
    out = []
    for path in loaded.input_files:
        h = hashlib.sha256()
        try:
            with open(path, "rb") as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    h.update(block)
        except OSError as e:
            raise input_error(path, "", f"cannot read: {e.strerror}") from None
        out.append((path, h.hexdigest()))
    return tuple(out)


def _warn_about(loaded: "_core.LoadedScenario") -> None:
    """Each warning of a scenario just loaded as a rescue.ScenarioWarning, attributed to
    the first caller outside the package (the user's Scenario.load or rescue.run line)."""
    import sys
    import warnings

    package = os.path.dirname(os.path.abspath(__file__))
    level, frame = 2, sys._getframe(1)
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(package + os.sep):
        level, frame = level + 1, frame.f_back
    for file, path, message, text in loaded.warnings:
        warnings.warn(ScenarioWarning(text, file, path, message), stacklevel=level)


def as_scenario(scenario: Union[Scenario, PathLike, Mapping[str, Any]]) -> Scenario:
    """A Scenario from a Scenario, a file name or a dict."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, Mapping):
        return Scenario.from_dict(scenario)
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.load(scenario)
    raise TypeError(f"expected a rescue.Scenario, a file name or a dict, got {type(scenario).__name__}")


# The loader's limit (experiments/scenario/json_reader.hpp, kMaxJsonDepth): deeper values
# are refused here, with their path, before any recursion could run out of stack.
_MAX_DEPTH = _core.max_json_depth


def _json_text(value, file, path=""):
    """The JSON text of a dict's values (numpy values as the plain ones they hold), or
    rescue.InputError naming the JSON path (a.b[2].c) of the first value JSON cannot hold."""
    plain = _json_value(value, file, path, 0, set())
    return json.dumps(plain, allow_nan=False)


def _json_value(value, file, path, depth, ancestors):
    """value as plain JSON values, checked: NaN or infinity, a lone surrogate in a string,
    a non-JSON object, a container holding itself or nested deeper than the loader reads
    are InputErrors at their path. Recursion is bounded by _MAX_DEPTH."""
    where = path or "(top level)"
    value = _plain(value)
    if isinstance(value, str):
        return _text(value, file, where)
    if isinstance(value, float) and not math.isfinite(value):
        raise input_error(file, where, f"expected a finite number (JSON has no NaN or infinity), got {value}")
    if value is None or isinstance(value, (bool, int, float)):
        return value
    if not isinstance(value, (Mapping, list, tuple)):
        raise input_error(file, where, f"expected JSON values only (numbers, strings, booleans, None, lists, dicts), "
                          f"got a {type(value).__name__}")
    if id(value) in ancestors:
        raise input_error(file, where, "expected JSON values, but this container contains itself")
    if depth > _MAX_DEPTH:
        raise input_error(file, where, f"nesting deeper than {_MAX_DEPTH} levels")
    ancestors.add(id(value))
    try:
        if isinstance(value, Mapping):
            out = {}
            for k, v in value.items():
                if isinstance(k, str):
                    k = _text(k, file, where, " in a key")
                elif not (k is None or isinstance(k, (bool, int, float))):
                    raise input_error(file, where, f"expected keys that are strings, got {k!r}")
                out[k] = _json_value(v, file, f"{path}.{k}" if path else str(k), depth + 1, ancestors)
            return out
        return [_json_value(v, file, f"{path}[{i}]", depth + 1, ancestors) for i, v in enumerate(value)]
    finally:
        ancestors.discard(id(value))


def _text(s, file, where, in_what=""):
    """s if it is Unicode text (UTF-8 can hold it): a lone surrogate (from a bad decode) is not."""
    try:
        s.encode("utf-8")
    except UnicodeEncodeError as e:
        raise input_error(file, where, f"expected Unicode text, got a lone surrogate U+{ord(s[e.start]):04X} "
                          f"at character {e.start}{in_what}") from None
    return s


def _plain(value):
    """numpy scalars and arrays as the JSON values they hold (values taken from a DataFrame);
    anything else as it is."""
    import numpy as np

    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


def graph_edges(g, where, name):
    """([(i, j), ...], sorted node labels) of an undirected networkx graph, nodes renumbered
    0..N-1 in sorted order; refuses what a graph file refuses (docs/graphs.md)."""
    if not (hasattr(g, "nodes") and hasattr(g, "edges")):
        raise input_error(where, name, f"expected a networkx graph, got {type(g).__name__}")
    if g.is_directed():
        raise input_error(where, name, "expected an undirected graph (networkx.Graph)")
    if g.is_multigraph():
        raise input_error(where, name, "expected a simple graph (networkx.Graph), not a multigraph")
    try:
        order = sorted(g.nodes())
    except TypeError:
        raise input_error(where, name, "expected node labels that sort (all numbers or all strings)") from None
    index = {v: k for k, v in enumerate(order)}
    edges = []
    for a, b, attributes in g.edges(data=True):
        if a == b:
            raise input_error(where, name, f"edge ({a!r}, {b!r}): a self-loop")
        w = attributes.get("weight", 1)
        # A number equal to 1; anything else (an array, whose == is elementwise) is refused.
        if isinstance(w, bool) or not isinstance(w, numbers.Real) or w != 1:
            raise input_error(where, name, f"edge ({a!r}, {b!r}): weight {w!r} (expected 1: links are on or off; "
                              "nx.Graph(G.edges()) drops the weights)")
        edges.append((index[a], index[b]))
    return edges, order
