"""rescue.examples ships the repository's example scenarios and campaigns inside the
package: the build tree's copy and an installed copy (cmake --install) find them from any
directory."""
import filecmp
import os
import subprocess
import sys

import pytest

import rescue
from conftest import ROOT

SOURCES = {"paper": "experiments/paper", "planar": "experiments/planar", "zda": "experiments/zda",
           "campaigns": "experiments/campaigns", "compare": "experiments/compare", "docs": "docs/examples"}


def repository_examples():
    return {f[:-len(".json")]: os.path.join(ROOT, d, f)
            for d in SOURCES.values() for f in os.listdir(os.path.join(ROOT, d)) if f.endswith(".json")}


def test_every_example_of_the_repository_is_shipped_under_its_name():
    files = repository_examples()
    assert sorted(files) == rescue.examples.names()
    assert len(files) == sum(f.endswith(".json") for d in SOURCES.values() for f in os.listdir(os.path.join(ROOT, d)))
    for name, source in files.items():
        shipped = rescue.examples.path(name)
        assert filecmp.cmp(shipped, source, shallow=False), name
        assert os.path.commonpath([shipped, rescue.__path__[0]]) == rescue.__path__[0]
    assert os.path.exists(os.path.join(os.path.dirname(rescue.examples.path("full")), "attack.csv"))


def test_an_unknown_name_is_an_input_error_listing_the_names():
    with pytest.raises(rescue.InputError) as e:
        rescue.examples.path("example3")
    assert (e.value.file, e.value.path) == ("rescue.examples.path", "name")
    assert "expected one of " in e.value.expected and "example1, example1_additive" in e.value.expected
    assert e.value.expected.endswith("got 'example3'")


def test_an_installed_package_finds_its_examples_from_any_directory(tmp_path):
    build = os.path.dirname(os.path.dirname(rescue.__path__[0]))  # BUILD/python/rescue
    if not os.path.exists(os.path.join(build, "cmake_install.cmake")):
        pytest.skip("rescue is not imported from a build tree")
    root = tmp_path / "root"
    done = subprocess.run(["cmake", "--install", build, "--component", "python"], capture_output=True, text=True,
                          env={**os.environ, "DESTDIR": str(root)})
    assert done.returncode == 0, done.stderr
    (package,) = [d for d, _, files in os.walk(root) if os.path.basename(d) == "rescue" and "__init__.py" in files]
    code = ("import os, rescue; p = rescue.examples.path('example1'); print(p); "
            "print(rescue.Scenario.load(p)); "
            "c = rescue.campaign.run(rescue.examples.path('first_campaign'), 'out', progress=False); print(c); "
            "print(os.path.exists(os.path.join(os.path.dirname(rescue.examples.path('example1_roc')), "
            "'../paper/example1.json')))")
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=work,
                          env={**env, "PYTHONPATH": os.path.dirname(package)})
    assert done.returncode == 0, done.stderr
    shipped, scenario, campaign, relative = done.stdout.splitlines()
    assert shipped == os.path.join(package, "examples", "paper", "example1.json")
    assert scenario.startswith("<rescue.Scenario 'example1'")
    assert campaign.endswith("15 of 15 runs, 0 failed>") and relative == "True"
