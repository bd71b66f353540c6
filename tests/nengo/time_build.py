"""Time Nengo 4.1 building a network snnc exported (solving every decoder itself).

Usage: python3 time_build.py CASE.json  → prints seconds (median of 3 builds).
Used by `cargo bench -p snnc --bench build_and_sim` for the side-by-side ratio.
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
times = []
for _ in range(3):
    net, *_ = crosscheck.build(case, "solve")
    start = time.perf_counter()
    with nengo.Simulator(net, dt=case["model"]["dt"], progress_bar=False, optimize=False):
        pass
    times.append(time.perf_counter() - start)
print(sorted(times)[1])
