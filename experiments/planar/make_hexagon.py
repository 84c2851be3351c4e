#!/usr/bin/python3
"""Writes hexagon12.json: 12 ground robots holding a two-ring hexagonal formation in the
plane, with range-based links, two DoS windows and two attackers (docs/planar.md).

Inner ring: 6 robots 1 m from the centre, 60 degrees apart; outer ring: 6 robots 2 m out,
between them (30 degrees off). With a 1.6 m radius an inner robot hears its two inner
neighbours and the two outer robots beside it (1.24 m), an outer robot its two inner ones.
Each robot starts within 0.25 m of its slot, at rest but for a small drift; the numbers
come from a fixed seed, so the file is the same on every machine.
"""
import json, math, os, random

rng = random.Random(12)
slots = [(math.cos(math.radians(60 * k)), math.sin(math.radians(60 * k))) for k in range(6)]
slots += [(2 * math.cos(math.radians(60 * k + 30)), 2 * math.sin(math.radians(60 * k + 30))) for k in range(6)]
r3 = lambda x: round(x, 3)
formation = [[r3(x), r3(y)] for x, y in slots]
position = [[r3(x + rng.uniform(-0.25, 0.25)), r3(y + rng.uniform(-0.25, 0.25))] for x, y in formation]
velocity = [[r3(rng.uniform(-0.1, 0.1)), r3(rng.uniform(-0.1, 0.1))] for _ in formation]
scenario = {
    "name": "hexagon12",
    "description": "12 ground robots in a two-ring hexagonal formation in the plane, range-based links (1.6 m), two DoS windows, two attackers; 2-hop detectors isolate them (experiments/planar/make_hexagon.py).",
    "horizon": 12.0,
    "seed": 12,
    "agents": {"count": 12, "dimension": 2, "position": position, "velocity": velocity, "formation": formation},
    "control": {"alpha": 1.0, "gamma": 2.0},
    "network": {
        "schedule": {"kind": "proximity", "radius": 1.6},
        "dos": {"windows": [{"start": 3.0, "end": 3.5}, {"start": 7.0, "end": 7.8}]},
    },
    "attacks": [
        {"agent": 2, "mode": "additive", "start": 2.0,
         "signal": [{"kind": "sinusoid", "amplitude": 0.6, "frequency": 0.25},
                    {"kind": "constant", "value": 0.3}]},
        {"agent": 9, "mode": "replace", "start": 5.0, "direction": [0.0, -1.0],
         "signal": {"kind": "constant", "value": 0.15}},
    ],
    "detector": {"kind": "two_hop", "hv": 1.0, "sample_period": 0.01,
                 "threshold": {"kind": "exponential", "k": 1.0, "rate": 1.0, "floor": 0.03},
                 "isolate": True},
}
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "hexagon12.json"), "w") as f:
    json.dump(scenario, f, indent=1)
    f.write("\n")
