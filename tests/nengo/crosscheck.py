"""Cross-check snnc's NEF build and reference simulator against Nengo 4.1.

Usage: python3 crosscheck.py CASE.json [CASE.json ...] > result.json
       python3 crosscheck.py --stats SPEC_JSON > stats.json

Each CASE.json is written by `tests/tests/nengo.rs`: the snnc IR of a test network, every
built parameter (gains, biases, encoders, evaluation points, weights, probe decoders,
initial voltages), and what snnc's simulator produced (probe traces, spikes of every
ensemble) over `steps` steps. This script builds the same network in Nengo twice:

1. "solve": Nengo solves every decoded connection itself with LstsqL2 from the same
   encoders, gains, biases and evaluation points; its weights are compared with snnc's.
2. "simulate": Nengo runs with snnc's weights (NoSolver), initial voltages and synapse
   coefficients (a discrete LinearFilter with snnc's a and b); spikes must be identical
   and probes equal to rounding.

It prints one JSON object per case with the largest differences found.

With --stats it measures Nengo with its *own* sampling, for comparing statistics with
snnc's own sampling: decoding RMSE of f(u) = sin(uπ − π/2)/2 + 1/2 on a grid, averaged
over seeds, per neuron count; and the frequency of a 2-D NEF oscillator.
"""

import json
import math
import sys

import numpy as np
import nengo
from nengo.solvers import LstsqL2, NoSolver

FUNCS = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos,
    "atan": math.atan, "atan2": math.atan2, "sinh": math.sinh, "cosh": math.cosh,
    "tanh": math.tanh, "exp": math.exp, "ln": math.log, "log10": math.log10,
    "sqrt": math.sqrt, "abs": abs, "min": min, "max": max,
    "clamp": lambda x, lo, hi: min(max(x, lo), hi), "floor": math.floor, "ceil": math.ceil,
    "round": lambda x: math.floor(x + 0.5) if x >= 0 else -math.floor(-x + 0.5),
    "sign": lambda x: (x > 0) - (x < 0),
}
OPS = {
    "add": lambda a, b: a + b, "sub": lambda a, b: a - b, "mul": lambda a, b: a * b,
    "div": lambda a, b: a / b, "rem": math.fmod, "pow": lambda a, b: a ** b,
    "lt": lambda a, b: float(a < b), "le": lambda a, b: float(a <= b),
    "gt": lambda a, b: float(a > b), "ge": lambda a, b: float(a >= b),
    "eq": lambda a, b: float(a == b), "ne": lambda a, b: float(a != b),
}


def ev(e, t, x, params):
    """Evaluate one snnc ScalarExpr (as serialised) at time t and input x."""
    op = e["op"]
    if op == "const":
        return e["value"]
    if op == "input":
        return x[e["index"]]
    if op == "time":
        return t
    if op == "param":
        return params[e["id"]]
    if op == "neg":
        return -ev(e["arg"], t, x, params)
    if op == "not":
        return float(ev(e["arg"], t, x, params) == 0.0)
    if op == "binary":
        k = e["kind"]
        a = ev(e["lhs"], t, x, params)
        if k == "and":
            return float(a != 0.0 and ev(e["rhs"], t, x, params) != 0.0)
        if k == "or":
            return float(a != 0.0 or ev(e["rhs"], t, x, params) != 0.0)
        return OPS[k](a, ev(e["rhs"], t, x, params))
    if op == "call":
        return FUNCS[e["builtin"]](*[ev(a, t, x, params) for a in e["args"]])
    if op == "select":
        if ev(e["cond"], t, x, params) != 0.0:
            return ev(e["then"], t, x, params)
        return ev(e["otherwise"], t, x, params)
    raise ValueError(op)


def function(f, params):
    outs = f["outputs"]
    return lambda x: [ev(o, 0.0, x, params) for o in outs]


def node_output(f, size_in, params):
    outs = f["outputs"]
    if size_in == 0:
        return lambda t: [ev(o, t, [], params) for o in outs]
    return lambda t, x: [ev(o, t, x, params) for o in outs]


def matrix(m):
    return np.array(m["data"], dtype=float).reshape(m["rows"], m["cols"])


def synapse(s, dt):
    """snnc's discrete synapse as a Nengo filter with the same coefficients."""
    if s["kind"] == "none":
        return None
    if s["kind"] == "lowpass":
        a = math.exp(-dt / s["tau"])
        b = -math.expm1(-dt / s["tau"])
        return nengo.LinearFilter([b], [1.0, -a], analog=False)
    raise ValueError("cross-check supports lowpass synapses only")


class DelayLine:
    """Outputs what came in `steps` steps before (snnc's `delay` after the synapse)."""

    def __init__(self, steps, size):
        self.buf = [np.zeros(size) for _ in range(steps)]

    def __call__(self, t, x):
        self.buf.append(np.array(x, dtype=float))
        return self.buf.pop(0)


def obj_ref(objs, r):
    return objs[r["kind"]][r["id"]]


def build(case, mode):
    m, b = case["model"], case["built"]
    dt = m["dt"]
    params = [p["default"] for p in m["params"]]
    net = nengo.Network(seed=0)
    objs = {"ensemble": [], "node": [], "population": []}
    conns = []
    with net:
        for e, be in zip(m["ensembles"], b["ensembles"]):
            n = e["neuron"]
            assert n["kind"] == "lif", "cross-check supports LIF ensembles only"
            lif = nengo.LIF(
                tau_rc=n["tau_rc"], tau_ref=n["tau_ref"], min_voltage=n["min_voltage"],
                amplitude=n["amplitude"],
                initial_state={"voltage": np.array(be["initial_voltage"])},
            )
            objs["ensemble"].append(nengo.Ensemble(
                e["n_neurons"], e["dims"], radius=e["radius"], neuron_type=lif,
                encoders=matrix(be["encoders"]), normalize_encoders=False,
                gain=np.array(be["gain"]), bias=np.array(be["bias"]),
                eval_points=matrix(be["eval_points"]) / e["radius"],
            ))
        for nd in m["nodes"]:
            k = nd["kind"]["kind"]
            if k == "function":
                f = nd["kind"]["function"]
                objs["node"].append(nengo.Node(node_output(f, nd["size_in"], params),
                                               size_in=nd["size_in"], size_out=nd["size_out"]))
            elif k in ("passthrough", "output"):
                objs["node"].append(nengo.Node(size_in=nd["size_in"]))
            elif k == "input":
                objs["node"].append(nengo.Node(np.zeros(nd["size_out"])))
            else:
                # Filter nodes have no Nengo counterpart; a pass-through keeps the shape
                # (only build timing uses models with them).
                objs["node"].append(nengo.Node(size_in=nd["size_in"]))
        for ci, (c, bc) in enumerate(zip(m["connections"], b["connections"])):
            conns.append(None)
        # Learned connections first, so error connections can reach their rules.
        order = sorted(range(len(m["connections"])),
                       key=lambda i: m["connections"][i]["post"]["kind"] == "learning")
        for ci in order:
            c, bc = m["connections"][ci], b["connections"][ci]
            pre_obj = obj_ref(objs, c["pre"]["obj"])
            decoded = c["pre"]["obj"]["kind"] == "ensemble" and c["pre"]["port"] == "value"
            pre = pre_obj if c["pre"]["port"] == "value" else pre_obj.neurons
            if c["pre"]["select"] is not None:
                pre = pre[c["pre"]["select"]]
            if c["post"]["kind"] == "learning":
                post = conns[c["post"]["connection"]].learning_rule
            else:
                pe = c["post"]
                post_obj = obj_ref(objs, pe["obj"])
                post = post_obj if pe["port"] == "value" else post_obj.neurons
                if pe["select"] is not None:
                    post = post[pe["select"]]
            syn = synapse(c["synapse"], dt)
            kw = {}
            if c["learning"] is not None:
                l = c["learning"]
                kw["learning_rule_type"] = nengo.PES(
                    learning_rate=l["rate"], pre_synapse=synapse(l["pre_synapse"], dt))
            if decoded:
                f = function(c["function"], params) if c["function"] else None
                if mode == "solve":
                    kw.update(function=f, solver=LstsqL2(reg=c["solver"]["reg"]),
                              transform=transform(c))
                else:
                    # snnc's weights already include the transform.
                    # snnc's weights already include the transform; the function only
                    # sets the size Nengo expects (NoSolver never evaluates it).
                    rows = bc["weights"]["rows"]
                    kw.update(function=lambda x, rows=rows: np.zeros(rows),
                              solver=NoSolver(matrix(bc["weights"]).T), transform=np.eye(rows))
            else:
                if c["function"]:
                    kw["function"] = function(c["function"], params)
                kw["transform"] = matrix(bc["weights"])
            if c["delay_steps"] > 0:
                size = bc["weights"]["rows"]
                line = nengo.Node(DelayLine(c["delay_steps"], size), size_in=size)
                first = nengo.Connection(pre, line, synapse=syn, **kw)
                nengo.Connection(line, post, synapse=None)
                conns[ci] = first
            else:
                conns[ci] = nengo.Connection(pre, post, synapse=syn, **kw)
        probes = []
        for p, bp in zip(m["probes"], b["probes"]):
            dec = bp["decoders"]
            o = obj_ref(objs, p["obj"])
            syn = synapse(p["synapse"], dt)
            what = p["what"]
            if what == "value" and p["obj"]["kind"] == "ensemble":
                target = o if p["select"] is None else o[p["select"]]
                probes.append(nengo.Probe(target, synapse=syn, solver=NoSolver(matrix(dec).T)))
            elif what == "value":
                target = o if p["select"] is None else o[p["select"]]
                probes.append(nengo.Probe(target, synapse=syn))
            else:
                attr = {"spikes": "output", "voltage": "voltage", "activities": "output"}[what]
                probes.append(nengo.Probe(o.neurons, attr, synapse=syn))
        spikes = [nengo.Probe(e.neurons, "output") for e in objs["ensemble"]]
    return net, conns, probes, spikes


def transform(c):
    t = c["transform"]
    if t["kind"] == "scalar":
        return t["value"]
    if t["kind"] == "diagonal":
        return np.diag(t["values"])
    return np.array(t["values"]).reshape(t["rows"], t["cols"])


def check(case):
    m, b = case["model"], case["built"]
    out = {"name": m["name"]}
    # 1. Decoders solved by Nengo from the same activities.
    net, conns, _, _ = build(case, "solve")
    with nengo.Simulator(net, dt=m["dt"], progress_bar=False) as sim:
        worst = 0.0
        for c, bc, nc in zip(m["connections"], b["connections"], conns):
            if c["pre"]["obj"]["kind"] != "ensemble" or c["pre"]["port"] != "value":
                continue
            ours = matrix(bc["weights"])
            theirs = np.atleast_2d(sim.data[nc].weights)
            scale = max(np.abs(ours).max(), 1e-300)
            worst = max(worst, float(np.abs(ours - theirs).max() / scale))
        out["decoder_rel_diff"] = worst
    # 2. Simulation with snnc's parameters.
    net, conns, probes, spikes = build(case, "simulate")
    steps = case["steps"]
    with nengo.Simulator(net, dt=m["dt"], progress_bar=False) as sim:
        sim.run_steps(steps)
        mismatched, total = 0, 0
        for i, p in enumerate(spikes):
            theirs = sim.data[p]
            ours = np.array(case["ours"]["spikes"][i]).reshape(theirs.shape)
            mismatched += int(np.count_nonzero(theirs != ours))
            total += theirs.size
        out["spike_mismatches"] = mismatched
        out["spike_entries"] = total
        worst, worst_rel = 0.0, 0.0
        for i, p in enumerate(probes):
            theirs = sim.data[p]
            ours = np.array(case["ours"]["probes"][i]).reshape(theirs.shape)
            if m["probes"][i]["what"] == "spikes":
                continue
            d = float(np.abs(theirs - ours).max()) if theirs.size else 0.0
            worst = max(worst, d)
            worst_rel = max(worst_rel, d / max(float(np.abs(theirs).max()), 1.0))
        out["probe_abs_diff"] = worst
        out["probe_rel_diff"] = worst_rel
    return out




# ---- statistics with each side's own sampling -----------------------------------------

def f_target(u):
    return np.sin(u * np.pi - np.pi / 2) / 2 + 0.5


def nengo_rmse(n, seed, grid):
    with nengo.Network(seed=seed) as net:
        a = nengo.Ensemble(n, 1)
        b = nengo.Node(size_in=1)
        c = nengo.Connection(a, b, function=f_target)
    with nengo.Simulator(net, progress_bar=False) as sim:
        acts = nengo.builder.ensemble.get_activities(sim.data[a], a, grid[:, None])
        dec = sim.data[c].weights
    return float(np.sqrt(np.mean((acts @ dec.T - f_target(grid)[:, None]) ** 2)))


def frequency(t, xy):
    """Mean rotation rate of (x, y) in Hz: the slope of the unwrapped phase (robust to
    the noise that makes zero crossings jitter)."""
    phase = np.unwrap(np.arctan2(xy[:, 1], xy[:, 0]))
    return float((phase[-1] - phase[0]) / (2 * np.pi * (t[-1] - t[0])))


def nengo_oscillator(seed, hz, tau, seconds):
    w = 2 * np.pi * hz
    with nengo.Network(seed=seed) as net:
        kick = nengo.Node(lambda t: [1.0, 0.0] if t < 0.1 else [0.0, 0.0])
        osc = nengo.Ensemble(200, 2)
        nengo.Connection(kick, osc)
        nengo.Connection(osc, osc, synapse=tau,
                         function=lambda x: [x[0] - w * tau * x[1], x[1] + w * tau * x[0]])
        p = nengo.Probe(osc, synapse=0.01)
    with nengo.Simulator(net, progress_bar=False) as sim:
        sim.run(seconds)
    keep = sim.trange() > 1.0
    return frequency(sim.trange()[keep], sim.data[p][keep])


def stats(spec):
    grid = np.linspace(-1, 1, spec["grid"])
    rmse = {str(n): float(np.mean([nengo_rmse(n, s, grid) for s in range(spec["seeds"])])) for n in spec["ns"]}
    o = spec["oscillator"]
    freqs = [nengo_oscillator(s, o["hz"], o["tau"], o["seconds"]) for s in range(o["seeds"])]
    return {"rmse": rmse, "oscillator_hz": float(np.mean(freqs))}


def main():
    if sys.argv[1:2] == ["--stats"]:
        json.dump(stats(json.loads(sys.argv[2])), sys.stdout, indent=1)
        return
    results = []
    for path in sys.argv[1:]:
        with open(path) as f:
            results.append(check(json.load(f)))
    json.dump(results, sys.stdout, indent=1)


if __name__ == "__main__":
    main()
