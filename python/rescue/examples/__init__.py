"""rescue.examples: the example scenarios and campaigns shipped inside the package (the
paper's Examples 1 and 2 and their variants, the planar and zero-dynamics examples, the
campaigns of experiments/campaigns and experiments/compare, and the documentation's examples), so that a notebook
or a script finds them from any directory::

    sc = rescue.Scenario.load(rescue.examples.path("example1"))
    rescue.campaign.run(rescue.examples.path("first_campaign"), "out")

Each is named by its file name without ".json". They keep the repository's folders
(paper/, planar/, zda/, campaigns/, compare/, docs/), so the names inside them still resolve."""
from __future__ import annotations

import os

from ..errors import input_error

_FOLDER = os.path.dirname(os.path.abspath(__file__))


def _files() -> dict:
    out = {}
    for folder in sorted(os.listdir(_FOLDER)):
        inside = os.path.join(_FOLDER, folder)
        if os.path.isdir(inside) and not folder.startswith("__"):
            for name in sorted(os.listdir(inside)):
                if name.endswith(".json"):
                    out[name[:-len(".json")]] = os.path.join(inside, name)
    return out


def names() -> list:
    """The names of the shipped examples, sorted."""
    return sorted(_files())


def path(name: str) -> str:
    """The path of the shipped example file `name` (a scenario, a campaign or a graph
    file): ``path("example1")`` is the paper's Example 1. An unknown name is a
    rescue.InputError listing the names."""
    files = _files()
    if not isinstance(name, str) or name not in files:
        raise input_error("rescue.examples.path", "name", f"expected one of {', '.join(sorted(files))}, got {name!r}")
    return files[name]
