"""rescue.Scenario: a validated scenario (docs/scenario.md), from a file, a dict or networkx
graphs."""
from __future__ import annotations

import copy
import json
import math
import os
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

from . import _core
from .errors import input_error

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

    # ---- construction ---------------------------------------------------------------

    @classmethod
    def load(cls, path: PathLike) -> "Scenario":
        """Reads and validates a scenario file; relative file names inside it resolve
        against the file's directory."""
        path = os.fspath(path)
        loaded = _core.load_scenario(path)
        return cls(loaded, json.loads(loaded.source_json()), os.path.dirname(path) or ".")

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, file: str = "<dict>", base_dir: PathLike = ".") -> "Scenario":
        """Validates a scenario given as a dict (the JSON of docs/scenario.md). ``file``
        names it in error messages; relative file names inside (graph files, samples)
        resolve against ``base_dir``."""
        if not isinstance(d, Mapping):
            raise input_error(file, "(top level)", f"expected an object (a dict), got {type(d).__name__}")
        bad = _first_non_finite(d, "")
        if bad is not None:
            raise input_error(file, bad[0] or "(top level)",
                              f"expected a finite number (JSON has no NaN or infinity), got {bad[1]}")
        try:
            text = json.dumps(d, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise input_error(file, "(top level)", f"expected JSON values only ({e})") from None
        base_dir = os.fspath(base_dir)
        return cls(_core.scenario_from_text(text, file, base_dir), json.loads(text), base_dir)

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
        graphs = [graphs] if hasattr(graphs, "nodes") else list(graphs)
        if not graphs:
            raise input_error("rescue.Scenario.from_networkx", "graphs", "expected at least one graph")
        nodes = sorted(graphs[0].nodes())
        index = {v: k for k, v in enumerate(nodes)}
        modes = []
        for m, g in enumerate(graphs):
            if sorted(g.nodes()) != nodes:
                raise input_error("rescue.Scenario.from_networkx", f"graphs[{m}]", "expected the nodes of graphs[0]")
            modes.append({"edges": sorted(sorted((index[a], index[b])) for a, b in g.edges() if a != b)})
        dwells = [float(dwell)] * len(modes) if isinstance(dwell, (int, float)) else [float(x) for x in dwell]
        network: dict = {"modes": modes, "schedule": {"kind": "periodic", "dwell": dwells}}
        top: dict = {}
        for key, value in sections.items():
            if key.startswith("network_"):
                network[key[len("network_"):]] = value
            else:
                top[key] = value
        n = len(nodes)
        d = {"name": name, "horizon": horizon,
             "agents": {"count": n, "position": list(map(float, position)),
                        "velocity": list(map(float, velocity)) if velocity is not None else [0.0] * n},
             "control": {"alpha": alpha, "gamma": gamma}, "network": network, **top}
        return cls.from_dict(d, file="rescue.Scenario.from_networkx")

    def with_values(self, values: Mapping[str, Any]) -> "Scenario":
        """A copy with the values at dotted paths replaced, as a campaign sweep writes them
        (``{"control.gamma": 25, "detector.threshold": {"kind": "theorem"}}``; list
        indices as numbers: ``"attacks.0.signal.slope"``), validated again."""
        d = copy.deepcopy(self._source)
        for path, value in values.items():
            parts = path.split(".")
            node = d
            for p in parts[:-1]:
                node = node[int(p)] if isinstance(node, list) else node.setdefault(p, {})
            last = parts[-1]
            if isinstance(node, list):
                node[int(last)] = value
            else:
                node[last] = value
        return Scenario.from_dict(d, file=self.file or "<dict>", base_dir=self._base_dir)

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
        return (f"<rescue.Scenario {self.name!r}: {self.agents} agents, horizon {self.horizon:g} s, "
                f"adversaries {self.adversaries}>")


def as_scenario(scenario: Union[Scenario, PathLike, Mapping[str, Any]]) -> Scenario:
    """A Scenario from a Scenario, a file name or a dict."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, Mapping):
        return Scenario.from_dict(scenario)
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.load(scenario)
    raise TypeError(f"expected a rescue.Scenario, a file name or a dict, got {type(scenario).__name__}")


def _first_non_finite(value, path):
    """(JSON path, value) of the first NaN or infinity in a dict's values, in the paths
    the C++ reader names (a.b[2].c), or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return path, value
    if isinstance(value, Mapping):
        for k, v in value.items():
            found = _first_non_finite(v, f"{path}.{k}" if path else str(k))
            if found:
                return found
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            found = _first_non_finite(v, f"{path}[{i}]")
            if found:
                return found
    return None
