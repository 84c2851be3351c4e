"""Ctrl-C during a long run raises KeyboardInterrupt promptly and leaves nothing behind;
the GIL is released while a run goes (threads in Python run simulations side by side).
How fast two threads are is measured in bench/python/threads_bench.py, not here."""
import os
import signal
import subprocess
import sys
import threading
import time
import _thread

import pytest

import rescue
from conftest import PAPER

LONG = {"horizon": 5000.0}  # Example 2 (84 agents) for 5000 s instead of 150: about 15 s of simulation


def long_scenario():
    return rescue.Scenario.load(os.path.join(PAPER, "example2.json")).with_values(LONG)


class Stop(Exception):
    pass


def test_a_signal_handler_that_raises_stops_a_long_run_promptly():
    # A handler of our own (Ctrl-C's is KeyboardInterrupt: the subprocess test below), so
    # that a run that never polled fails this test instead of interrupting pytest later.
    sc = long_scenario()
    running, fired = [True], []

    def handler(signum, frame):
        if running[0]:
            raise Stop()

    def interrupt():
        fired.append(time.monotonic())
        _thread.interrupt_main(signal.SIGUSR1)

    previous = signal.signal(signal.SIGUSR1, handler)
    timer = threading.Timer(0.5, interrupt)
    try:
        timer.start()
        with pytest.raises(Stop):
            rescue.run(sc, samples=0.01, residuals=True, trace=True)
        stopped = time.monotonic()
    finally:
        running[0] = False
        timer.join()
        signal.signal(signal.SIGUSR1, previous)
    # Generous: the poll runs every 50 ms; this only shows the run did not go on to its end.
    assert stopped - fired[0] < 5.0
    # The module still works after an interrupted run.
    assert rescue.run(os.path.join(PAPER, "example1.json")).summary["fingerprint"]


SCRIPT = """
import sys, rescue
sc = rescue.Scenario.load(sys.argv[1]).with_values({"horizon": 5000.0})
print("started", flush=True)
rescue.run(sc, samples=0.01, residuals=True, trace=True)
print("finished", flush=True)
"""


def test_sigint_in_a_python_process_raises_keyboard_interrupt_and_writes_nothing(tmp_path):
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", SCRIPT, os.path.join(PAPER, "example2.json")], cwd=tmp_path,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "started"
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == -signal.SIGINT, err  # Python dies by SIGINT after an uncaught KeyboardInterrupt
    assert "KeyboardInterrupt" in err and "finished" not in out
    assert os.listdir(tmp_path) == []


def test_other_threads_run_while_a_simulation_holds_no_gil():
    ticks = []
    done = threading.Event()

    def runner():
        try:
            rescue.run(os.path.join(PAPER, "example2.json"))
        finally:
            done.set()

    t = threading.Thread(target=runner)
    t.start()
    while not done.is_set():  # pure Python: it advances only while the run has released the GIL
        ticks.append(time.monotonic())
        time.sleep(0.001)
    t.join()
    assert len(ticks) > 100
