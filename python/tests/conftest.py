"""Shared fixtures: the repository, the `rescue` command line built beside the package, and
a helper that runs it."""
import json
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("RESCUE_CLI", os.path.join(ROOT, "build", "tools", "rescue"))
PAPER = os.path.join(ROOT, "experiments", "paper")
EXAMPLES = sorted(f for f in os.listdir(PAPER) if f.endswith(".json"))


class Command:
    def __init__(self, status, out, err):
        self.status, self.out, self.err = status, out, err


def cli(*args, cwd=None):
    """Runs `rescue ARGS` and returns its status, stdout and stderr."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return Command(p.returncode, p.stdout, p.stderr)


def cli_json(*args):
    r = cli(*args)
    assert r.status == 0, r.err
    return json.loads(r.out)


def without_wall_time(summary):
    return {k: v for k, v in summary.items() if k != "wall_time_s"}


@pytest.fixture(scope="session", autouse=True)
def the_command_line_is_built():
    assert os.access(CLI, os.X_OK), f"{CLI}: the rescue command line is not built (set RESCUE_CLI)"
