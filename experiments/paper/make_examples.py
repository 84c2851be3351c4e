#!/usr/bin/env python3
"""Builds the paper's example scenarios from the reference export.

usage: make_examples.py REFERENCE_DIR   (the folder holding example1.json / example2.json
exported from github.com/SASLabStevens/rescue at commit 8574623; see README "Paper examples").
Writes the scenario files beside this script. Attack inputs use mode "replace" (the
attacker's whole input is u^a, as in the notebooks that produced the paper's figures);
the *_additive variants follow the paper's eq. ctrl_proto instead.
"""
import json, math, os, sys

ref = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
e1 = json.load(open(os.path.join(ref, "example1.json")))
e2 = json.load(open(os.path.join(ref, "example2.json")))


def write(name, sc):
    with open(os.path.join(here, name), "w") as f:
        json.dump(sc, f, indent=1)
        f.write("\n")


def ramp(agent, slope):
    return {"agent": agent, "mode": "replace", "start": 0.0, "signal": {"kind": "ramp", "slope": slope}}


two_hop_1 = {"kind": "two_hop", "hv": 2.0, "sample_period": 0.01,
             "threshold": {"kind": "constant", "value": 0.95}, "isolate": True}
ex1 = {
    "name": "example1",
    "description": "Paper Example 1: 8 agents, modes Adj_1/Adj_2 (0.5 s dwell), the reference's DoS windows, "
                   "adversaries 4 (u = 0.3 t) and 5 (u = 0.5 t), 2-hop detection, threshold 0.95.",
    "horizon": e1["T_end"],
    "seed": 0,
    "agents": {"count": e1["N"], "position": e1["initial_positions"], "velocity": e1["initial_velocities"]},
    "control": {"alpha": e1["alpha"], "gamma": e1["gamma"]},
    "network": {
        "modes": [{"edges": m["edges"]} for m in e1["modes"]],
        "schedule": {"kind": "periodic", "dwell": e1["dwell_times"]},
        "dos": {"windows": e1["DoS"]["windows_s"]},
    },
    "attacks": [ramp(4, 0.3), ramp(5, 0.5)],
    "detector": two_hop_1,
}
write("example1.json", ex1)
free = dict(ex1, name="example1_free", description="Paper Example 1 without adversaries (observers on).")
free.pop("attacks")
write("example1_free.json", free)
write("example1_one_hop.json", dict(ex1, name="example1_one_hop",
                                    description="Paper Example 1 with the 1-hop detector (Fig. 3(b)).",
                                    detector=dict(two_hop_1, kind="one_hop")))
write("example1_none.json", dict(ex1, name="example1_none", description="Paper Example 1, no defence.",
                                 detector={"kind": "none"}))
overlay = {"edges": e1["overlay"]["edges"]}
write("example1_dpmsr.json", dict(
    ex1, name="example1_dpmsr",
    description="Paper Example 1 under DP-MSR (F = 1) on the overlay graph, same DoS windows, "
                "0.01 s zero-order hold, as the reference ran it (Fig. 3(c)).",
    network={"modes": [overlay], "schedule": {"kind": "periodic", "dwell": [e1["T_end"]]},
             "dos": {"windows": e1["DoS"]["windows_s"]}},
    detector={"kind": "dp_msr", "F": 1, "period": 0.01}))
add = json.loads(json.dumps(ex1))
for a in add["attacks"]:
    a["mode"] = "additive"
add.update(name="example1_additive", description="Paper Example 1 with additive attacks (eq. ctrl_proto).")
write("example1_additive.json", add)

# ---- Example 2 ---------------------------------------------------------------
N = e2["N"]
two_pi = 2 * math.pi


def sinus(amplitude, phase=0.0):
    return {"kind": "sinusoid", "amplitude": amplitude, "frequency": 0.1, "phase": phase}


attacks2 = []
for a in e2["attack_signals"]:
    i = a["agent"]
    if "slope" in a:
        sig = {"kind": "ramp", "slope": a["slope"]}
    elif i == 3:
        sig = {"kind": "polynomial", "coefficients": [0.0, 0.0, 0.003]}
    elif i == 18:  # u = ff - (p - 7 sin(0.2 pi t) - p(0)) - (v - 2 pi cos(0.2 pi t))
        sig = {"kind": "feedback", "kp": 1.0, "kv": 1.0, "position": sinus(7.0),
               "velocity": sinus(10 * math.pi / 5, math.pi / 2),
               "feedforward": sinus(-10 * (math.pi / 5) ** 2)}
    elif i == 28:
        sig = {"kind": "exponential", "amplitude": 0.001, "rate": 1.0}
    elif i == 72:
        sig = {"kind": "constant", "value": 0.0}
    else:
        raise SystemExit(f"unhandled attack on agent {i}")
    attacks2.append({"agent": i, "mode": "replace", "start": 0.0, "signal": sig})

two_hop_2 = {"kind": "two_hop", "hv": 2.0, "sample_period": 0.01,
             "threshold": {"kind": "exponential", "k": 10.0, "rate": 1.0, "floor": 0.95, "since": "start"},
             "isolate": True}
ex2 = {
    "name": "example2",
    "description": "Paper Example 2: 84 agents on the single graph Adj_84 (as the reference ran it), "
                   "the reference's DoS windows, 9 adversaries, threshold 10 e^{-t} + 0.95.",
    "horizon": e2["T_end"],
    "seed": 0,
    "agents": {"count": N, "position": [float(i + 1) for i in range(N)], "velocity": [0.0] * N},
    "control": {"alpha": e2["alpha"], "gamma": e2["gamma"]},
    "network": {
        "modes": [{"edges": e2["topology_actually_used"]["edges"]}],
        "schedule": {"kind": "periodic", "dwell": [e2["T_end"]]},
        "dos": {"windows": e2["DoS"]["windows_s"]},
    },
    "attacks": attacks2,
    "detector": two_hop_2,
}
write("example2.json", ex2)
free2 = dict(ex2, name="example2_free", description="Paper Example 2 without adversaries (observers on).")
free2.pop("attacks")
write("example2_free.json", free2)
write("example2_one_hop.json", dict(
    ex2, name="example2_one_hop", description="Paper Example 2, 1-hop detector, threshold 30 e^{-0.1 t} + 1.5 (Fig. 5(c)).",
    detector=dict(two_hop_2, kind="one_hop",
                  threshold={"kind": "exponential", "k": 30.0, "rate": 0.1, "floor": 1.5, "since": "start"})))
parts = e2["unused_mode_files"]
cancel = {(i, j) for i, j, w in parts["Adj_84_part1"] + parts["Adj_84_part2"] if w < 0}
modes = []
for key in ("Adj_84_part1", "Adj_84_part2"):
    modes.append({"edges": [[i, j] for i, j, w in parts[key] if w > 0 and (i, j) not in cancel]})
union = {tuple(e) for m in modes for e in m["edges"]}
assert union == {tuple(e) for e in e2["topology_actually_used"]["edges"]}, "two-mode union must equal Adj_84"
write("example2_two_mode.json", dict(
    ex2, name="example2_two_mode",
    description="Paper Example 2 with the two switching modes of the part files (0.5 s dwell); the two "
                "cancelling edges (68, 69) and (33, 41) are in neither mode, so the union is Adj_84.",
    network={"modes": modes, "schedule": {"kind": "periodic", "dwell": e2["dwell_times_in_config"]},
             "dos": {"windows": e2["DoS"]["windows_s"]}}))
print("cancelling edges:", sorted(cancel))
