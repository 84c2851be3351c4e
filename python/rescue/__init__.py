"""rescue-sim from Python: exact event-driven simulation of resilient multi-robot
consensus (Bahrami & Jafarnejadsani, RESCUE), over the same C++ libraries as the
``rescue`` command line.

A tour (docs/python.md has more)::

    import rescue
    sc = rescue.Scenario.load(rescue.examples.path("example1"))  # shipped: any directory
    r = rescue.run(sc, samples=0.01, residuals=True, trace=True)
    r.summary["detections"]; r.samples; r.residuals; r.fingerprint
    rescue.plot.run(r, agent=6, pe=rescue.pe(sc, window=1.0))
    rescue.check(sc)                       # the paper's theorem checks
    rescue.graph.metrics(networkx_graph)   # lambda2, kappa, exact r-robustness
    rescue.campaign.run("C.json", "out/", jobs=2); rescue.campaign.load("out/")

Bad input raises rescue.InputError with the command line's message; a numerical
failure raises rescue.RunError. Long calls release the GIL (Python threads run
simulations in parallel) and stop on Ctrl-C (KeyboardInterrupt).
"""
from . import _core
from .errors import InputError, RunError, ScenarioWarning
from .scenario import Scenario
from .participants import Detector, Protocol
from .runs import RunResult, metrics, run
from .analysis import PeResult, check, pe, reach
from . import graph, campaign, examples

__version__ = _core.version
__all__ = ["Scenario", "run", "RunResult", "Protocol", "Detector", "pe", "PeResult", "check", "reach", "graph",
           "campaign", "examples", "metrics", "plot", "InputError", "RunError", "ScenarioWarning"]


def __getattr__(name):
    if name in ("plot", "figures"):  # matplotlib is imported only when a figure is asked for
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'rescue' has no attribute {name!r}")
