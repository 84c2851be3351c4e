"""rescue.graph.generate names its generators as scenario files do: a name of a mode's
"generate" means the same graph in Python; the earlier Python names still work, with a
DeprecationWarning naming the canonical one; docs/python.md's table lists them all."""
import os
import re

import pytest

import rescue
from conftest import ROOT

AGENTS = 10
# kind: (a scenario mode's parameters, what Python needs besides them for the same graph)
SCENARIO_KINDS = {
    "erdos_renyi": ({"p": 0.3, "seed": 5}, {}),
    "random_geometric": ({"radius": 0.45, "seed": 5}, {}),
    "random_regular": ({"k": 4, "seed": 5}, {}),
    "preferential_attachment": ({"r": 2, "seed": 5}, {}),
    "circulant": ({"k": 2}, {}),
    "complete_bipartite": ({"a": 3}, {"b": AGENTS - 3}),
    "complete": ({}, {}),
    "path": ({}, {}),
    "cycle": ({}, {}),
    "star": ({}, {}),
}

# The names Python had before, and the names that replace them.
EARLIER = {"gnp": "erdos_renyi", "geometric": "random_geometric", "geometric-torus": "random_geometric_torus",
           "regular": "random_regular", "pa-robust": "preferential_attachment", "bipartite": "complete_bipartite",
           "leblanc-fig6": "leblanc_fig6"}


def scenario(generate):
    return {"name": "one generated mode", "horizon": 1.0,
            "agents": {"count": AGENTS, "position": [float(i) for i in range(AGENTS)], "velocity": [0.0] * AGENTS},
            "control": {"alpha": 1.0, "gamma": 3.0},
            "network": {"modes": [{"generate": generate}], "schedule": {"kind": "periodic", "dwell": [1.0]}}}


def test_the_kinds_are_those_scenario_files_know_and_cover_the_command_lines():
    with pytest.raises(rescue.InputError) as e:
        rescue.Scenario.from_dict(scenario({"kind": "nope"}))
    in_scenarios = re.findall(r'"(\w+)"', e.value.expected.split(", got")[0])
    assert sorted(in_scenarios) == sorted(SCENARIO_KINDS)
    assert set(in_scenarios) <= set(rescue.graph.kinds())
    catalogue = {name for name, *_ in rescue._core.generator_kinds()}
    assert set(rescue.graph.CATALOGUE_NAMES.values()) == catalogue
    assert set(rescue.graph.kinds()) == set(rescue.graph.CATALOGUE_NAMES)
    assert rescue.graph.DEPRECATED_NAMES == EARLIER


@pytest.mark.parametrize("kind", SCENARIO_KINDS)
def test_a_kind_gives_the_graph_a_scenario_mode_of_that_kind_gives(kind):
    mode, extra = SCENARIO_KINDS[kind]
    sc = rescue.Scenario.from_dict(scenario({"kind": kind, **mode}))
    # one mode for the whole horizon: the PE graph over one window is the mode's graph
    in_scenario = sorted(tuple(sorted(e)) for e in rescue.pe(sc, window=1.0).pe_graph.edges())
    params = {name: v for name, v in mode.items() if name != "seed"}
    nodes = {} if kind == "complete_bipartite" else {"nodes": AGENTS}
    g = rescue.graph.generate(kind, seed=mode.get("seed", 0), **nodes, **params, **extra)
    assert rescue.graph.edges(g) == in_scenario and in_scenario


@pytest.mark.parametrize("old, new", sorted(EARLIER.items()))
def test_an_earlier_name_still_works_and_warns_naming_the_canonical_one(old, new):
    takes = rescue.graph.kinds()[new][2]
    values = {"nodes": 12, "p": 0.3, "radius": 0.4, "k": 4, "r": 2, "a": 3, "b": 4}
    kwargs = {name: values[name] for name in takes}
    if old == "regular":  # with the parameter it had then
        kwargs = {"nodes": 12, "degree": 4}
    with pytest.warns(DeprecationWarning, match=f"kind '{old}' is deprecated: use '{new}'"):
        g = rescue.graph.generate(old, seed=3, **kwargs)
    expected = rescue.graph.generate(new, seed=3, **{name: values[name] for name in takes})
    assert rescue.graph.edges(g) == rescue.graph.edges(expected)


def test_degree_is_random_regulars_k_and_deprecated():
    with pytest.warns(DeprecationWarning, match="degree= is deprecated: use k="):
        g = rescue.graph.generate("random_regular", nodes=12, degree=4, seed=2)
    assert rescue.graph.edges(g) == rescue.graph.edges(rescue.graph.generate("random_regular", nodes=12, k=4, seed=2))
    with pytest.raises(rescue.InputError, match="a circulant graph takes nodes, k, not degree="):
        rescue.graph.generate("circulant", nodes=12, degree=2)


def test_docs_python_md_has_one_row_per_kind_with_its_other_names():
    rows = {}
    for line in open(os.path.join(ROOT, "docs", "python.md"), encoding="utf-8"):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[0].strip("`") in rescue.graph.CATALOGUE_NAMES:
            rows[cells[0].strip("`")] = cells
    assert set(rows) == set(rescue.graph.CATALOGUE_NAMES)
    old = {new: old for old, new in EARLIER.items()}
    for kind, (_, python, _, command, deprecated) in rows.items():
        assert python == (", ".join(f"`{p}`" for p in rescue.graph.kinds()[kind][2]) or "none"), kind
        assert command == f"`{rescue.graph.CATALOGUE_NAMES[kind]}`", kind
        assert deprecated.split(" (")[0] == (f"`{old[kind]}`" if kind in old else "—"), kind
