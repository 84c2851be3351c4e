"""A child forked (multiprocessing "fork") after the parent ran on several threads runs too:
GNU OpenMP's thread pool does not survive fork(), so the child's loops fall back to one
thread (core::usable_threads) and give the same bits. Each child has a deadline, so a
hang fails the test instead of stalling CI."""
import multiprocessing

import rescue
from conftest import cli

# Large enough that threads=2 starts a team (per-agent work from 512 agents, core/parallel.hpp).
SCALE = ["scenario", "generate", "--agents", "520", "--degree", "4", "--horizon", "0.05", "--events", "4",
         "--adversaries", "2"]


def _child(path, queue):
    queue.put(rescue.run(path, threads=2).fingerprint)


def test_a_forked_child_runs_on_threads_after_its_parent_did(tmp_path):
    path = str(tmp_path / "team.json")
    r = cli(*SCALE, "-o", path)
    assert r.status == 0, r.err
    parent = rescue.run(path, threads=2).fingerprint  # the parent's OpenMP pool now exists
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_child, args=(path, queue))
    child.start()
    child.join(60)
    if child.is_alive():
        child.kill()
        child.join()
        raise AssertionError("the forked child hung in rescue.run(threads=2)")
    assert child.exitcode == 0
    assert queue.get(timeout=10) == parent
    assert rescue.run(path, threads=2).fingerprint == parent  # the parent keeps its threads

