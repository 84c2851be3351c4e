"""rescue.pe and rescue.check: PE connectivity of a scenario's switching signal and the
paper's theorem checks, as ``rescue graph pe --json`` and ``rescue check --json`` give them."""
from __future__ import annotations

import json
from typing import Any, Mapping, Optional, Sequence, Union

import pandas as pd

from . import _core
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
        df = pd.DataFrame(self.report["mu_t"], columns=["time", "mu"])
        induced = self.report["induced"]["mu_t"]
        if induced:
            df["mu_without_adversaries"] = [mu for _, mu in induced]
        return df

    @property
    def pe_graph(self):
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
    sc = as_scenario(scenario)
    text = _core.pe(sc._loaded, float(window), float(delta), int(grid), float(time_limit), bool(isolations),
                    None if adversaries is None else [int(a) for a in adversaries])
    return PeResult(json.loads(text))


def check(scenario: ScenarioLike, *, window: Optional[float] = None, delta: float = 1e-9, F: Optional[int] = None,
          time_limit: float = 60.0, beta: Optional[float] = None, lambda_x: Optional[float] = None,
          graph_only: bool = False) -> dict:
    """The paper's theorem checks on a scenario, as ``rescue check SCENARIO --json``:
    ``{"scenario", "window", "delta", "checks": [...], "violations"}``, each check with its
    LaTeX label, status (holds, violated, not_applicable, consistency), premise,
    conclusion and numbers (docs/checks.md). The arguments are the command's options:
    ``window`` T (default: one period of a periodic schedule, else horizon/10), ``F`` of
    F-total/F-local (default |A|), ``beta``/``lambda_x`` overriding
    prop:convergence_PE_like's pair, ``graph_only`` for the graph checks alone."""
    sc = as_scenario(scenario)
    text = _core.check(sc._loaded, None if window is None else float(window), float(delta),
                       None if F is None else int(F), float(time_limit), None if beta is None else float(beta),
                       None if lambda_x is None else float(lambda_x), not graph_only)
    return json.loads(text)
