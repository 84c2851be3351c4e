"""A seed is read from a JSON integer or from the string of its decimal digits (what
`rescue campaign show` and `rescue scenario generate` write, so that readers of doubles
such as jq keep it whole), in Python as on the command line; anything else is refused
at its path."""
import json
import os

import pytest

import rescue
from conftest import ROOT

PROXIMITY = os.path.join(ROOT, "docs", "examples", "proximity.json")  # its DoS and losses follow the seed


def with_seed(seed):
    d = json.load(open(PROXIMITY))
    d["seed"] = seed
    return rescue.Scenario.from_dict(d, base_dir=os.path.dirname(PROXIMITY))


def test_a_string_seed_is_the_same_seed_as_the_integer():
    big = 2 ** 64 - 1
    assert rescue.run(with_seed(str(big))).fingerprint == rescue.run(with_seed(big)).fingerprint
    assert rescue.run(with_seed("7")).fingerprint == rescue.run(with_seed(7)).fingerprint
    assert rescue.run(with_seed("7")).fingerprint != rescue.run(with_seed(8)).fingerprint  # the seed matters


@pytest.mark.parametrize("bad", ["-5x", "", "-1", str(2 ** 64), "007"])
def test_a_string_that_is_no_seed_is_refused_at_its_path(bad):
    with pytest.raises(rescue.InputError) as e:
        with_seed(bad)
    assert e.value.path == "seed", str(e.value)
