"""rescue.pe and rescue.check: PE connectivity of a scenario's switching signal and the
paper's theorem checks, as ``rescue graph pe --json`` and ``rescue check --json`` give them."""
from __future__ import annotations

import json
from typing import Any, Mapping, Optional, Sequence, Union

import pandas as pd

from . import _core
from .errors import flag, integer, integers, number
from .scenario import PathLike, Scenario, as_scenario

ScenarioLike = Union[Scenario, PathLike, Mapping[str, Any]]


class PeResult:
    """(mu, T)-PE connectivity (paper def:comm_capability) of the switching signal a run
    of the scenario applies.

    report
        the dict of ``rescue graph pe --json`` (keys: docs/graphs.md);
    mu, mu_bar
        inf_t mu(t) of the network, and of the network without the adversaries;
    mu_t
        DataFrame ``time``, ``mu`` and, when at least two agents remain without the
        adversaries, ``mu_without_adversaries``;
    pe_graph
        the PE edge set E_T^mu(delta) as a networkx graph on all agents, each edge with
        ``min_weight``, the least average weight over the windows.
    """

    def __init__(self, report: dict):
        self.report = report
        self.window = report["window"]
        self.mu = report["mu"]
        self.mu_bar = report["induced"]["mu_bar"]

    @property
    def mu_t(self) -> pd.DataFrame:
        """time, mu (and mu_without_adversaries) on the grid."""
        df = pd.DataFrame(self.report["mu_t"], columns=["time", "mu"])
        induced = self.report["induced"]["mu_t"]
        if induced:
            df["mu_without_adversaries"] = [mu for _, mu in induced]
        return df

    @property
    def pe_graph(self):
        """The PE edge set as a networkx.Graph on 0..N-1 (edge attribute min_weight)."""
        import networkx as nx

        g = nx.Graph()
        g.add_nodes_from(range(self.report["pe_metrics"]["nodes"]))
        for (i, j), w in zip(self.report["pe_edges"], self.report["pe_edge_min_weights"]):
            g.add_edge(i, j, min_weight=w)
        return g

    def __repr__(self) -> str:
        return (f"<rescue.PeResult T = {self.window:g} s: mu {self.mu:.6g}, mu_bar {self.mu_bar:.6g}, "
                f"{len(self.report['pe_edges'])} PE edges>")


def pe(scenario: ScenarioLike, window: float, delta: float = 1e-9, *, grid: int = 201, time_limit: float = 60.0,
       isolations: bool = False, adversaries: Optional[Sequence[int]] = None) -> PeResult:
    """PE connectivity of the scenario's switching signal over windows of ``window``
    seconds, as ``rescue graph pe SCENARIO --window T --json``: mu(t) on ``grid`` points
    of [0, horizon - T], its exact infimum, the PE edges (average weight >= ``delta`` over
    every window) and their metrics (exact r-robustness within ``time_limit`` seconds),
    and the same without ``adversaries`` (default: the scenario's attackers). With
    ``isolations`` the scenario's detector runs and its isolations enter the signal."""
    w = "rescue.pe"
    args = (number(window, w, "window"), number(delta, w, "delta"), integer(grid, w, "grid"),
            number(time_limit, w, "time_limit"), flag(isolations, w, "isolations"),
            None if adversaries is None else integers(adversaries, w, "adversaries"))
    sc = as_scenario(scenario)
    text = _core.pe(sc._loaded, *args)
    return PeResult(json.loads(text))


def check(scenario: ScenarioLike, *, window: Optional[float] = None, delta: float = 1e-9, F: Optional[int] = None,
          time_limit: float = 60.0, beta: Optional[float] = None, lambda_x: Optional[float] = None,
          graph_only: bool = False, for_all: Union[bool, float] = False) -> dict:
    """The paper's theorem checks on a scenario, as ``rescue check SCENARIO --json``:
    ``{"scenario", "window", "delta", "checks": [...], "violations"}``, each check with its
    LaTeX label, status (holds, violated, not_applicable, consistency), premise,
    conclusion and numbers (docs/checks.md). The arguments are the command's options:
    ``window`` T (default: one period of a periodic schedule, else horizon/10), ``delta``
    the PE threshold (edges whose average weight over every window is >= delta), ``F``
    of F-total/F-local (default |A|), ``time_limit`` seconds per exact r-robustness
    search (then certified bounds), ``beta``/``lambda_x`` overriding
    prop:convergence_PE_like's pair, ``graph_only`` for the graph checks alone, ``for_all``
    True for the two bounded checks for every x(0) (``--for-all``), or a radius R for that
    and the attacked run's bound for every x(0) within R of the scenario's
    (``--for-all=R``)."""
    w = "rescue.check"
    radius = None
    if not isinstance(for_all, bool):
        radius = number(for_all, w, "for_all")
    args = (None if window is None else number(window, w, "window"), number(delta, w, "delta"),
            None if F is None else integer(F, w, "F"), number(time_limit, w, "time_limit"),
            None if beta is None else number(beta, w, "beta"),
            None if lambda_x is None else number(lambda_x, w, "lambda_x"), not flag(graph_only, w, "graph_only"),
            radius is not None or for_all is True, radius)
    sc = as_scenario(scenario)
    text = _core.check(sc._loaded, *args)
    return json.loads(text)


def reach(scenario: ScenarioLike, *, ball: Optional[float] = None, box: Optional[Mapping[str, Any]] = None,
          positions_only: bool = False, sample_dt: Optional[float] = None, threads: int = 1,
          propagation: str = "auto") -> dict:
    """The scenario run for every initial state of a set at once, as ``rescue reach SCENARIO
    --json`` gives it (docs/reach.md): ``ball`` a radius around the scenario's x(0) (positions
    and velocities), or ``box`` half-widths ``{"position": ..., "velocity": ...}`` in the
    scenario's agents form; ``positions_only`` keeps the velocities. With neither, the
    scenario's own ``initial_set``. The dict has
    ``decisions`` ("certified" or {"undecided": ...} with two witnesses), ``pairs``,
    ``disagreement`` and ``speed``, each maximum with its time and ``worst_x0``."""
    w = "rescue.reach"
    sc = as_scenario(scenario)
    text = _core.reach(sc._loaded, None if ball is None else number(ball, w, "ball"),
                       None if box is None else json.dumps(box), flag(positions_only, w, "positions_only"),
                       None if sample_dt is None else number(sample_dt, w, "sample_dt"),
                       integer(threads, w, "threads"), propagation)
    return json.loads(text)
