"""Time Nengo 4.1's reference simulator on a network snnc exported (same parameters).

Usage: python3 time_sim.py CASE.json STEPS  → prints µs per step (median of 5 runs).
Used by `cargo bench -p snnc-tests --bench step` for the side-by-side ratio.
"""

import json
import sys
import time
import warnings

import nengo

sys.path.insert(0, __file__.rsplit("/", 1)[0])
import crosscheck  # noqa: E402

warnings.simplefilter("ignore")
case = json.load(open(sys.argv[1]))
steps = int(sys.argv[2])
net, *_ = crosscheck.build(case, "given")
with nengo.Simulator(net, dt=case["model"]["dt"], progress_bar=False) as sim:
    sim.run_steps(50)
    times = []
    for _ in range(5):
        start = time.perf_counter()
        sim.run_steps(steps)
        times.append((time.perf_counter() - start) / steps)
print(sorted(times)[2] * 1e6)
