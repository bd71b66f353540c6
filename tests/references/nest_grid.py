#!/usr/bin/env python3
"""Seed 002's motor-cortex grid in NEST, as an independent check of snnc's simulation.

Reads the trained grid that tests/tests/pointing.rs exports (JSON: the populations'
LIF parameters, every synapse with its weight and delay, the synapse time constants, the
go-cue), builds it in NEST 3.10 with `iaf_psc_exp` neurons, and runs the protocol of
seed 002 Sec. 2.1 on the go-neurons the export names:

- propagation: a go-cue into the neuron, MG^I on; the time from the cue's onset to the
  last grid spike before `silence` without any, or `limit`;
- windows: a go-cue with MG^I off (as normalisation runs it); the grid's spikes per
  window.

Mapping of snnc's (Nengo's) LIF to NEST: tau_rc dv/dt = -v + J with threshold 1 and
reset 0 is iaf_psc_exp with E_L = V_reset = 0 mV, V_th = 1 mV, tau_m = tau_rc, t_ref =
tau_ref and C_m = tau_m x 1 pF/ms, so that a current J is J pA. A synapse of weight w
through a lowpass of tau_s delivers the charge w: a NEST weight of w / tau_s pA with
tau_syn = tau_s (excitatory and inhibitory time constants per neuron: the grid's 2 ms and
5 ms rules, MG^I's 5 s input). snnc's delay of d steps acts after d + 1 steps (Nengo's
synapse step). The go-cue is a step current.

Prints one JSON object on stdout: {"propagation": [[neuron, seconds, ended], ...],
"windows": [[neuron, [counts...]], ...]}.
"""

import json
import sys

import nest
import numpy as np


def build(g, mgi):
    """The grid (and MG^I when `mgi`) in a fresh kernel; the populations by name."""
    nest.ResetKernel()
    nest.verbosity = nest.VerbosityLevel.ERROR
    nest.SetKernelStatus({"resolution": g["resolution_ms"], "local_num_threads": 1, "print_time": False})
    pops = {}
    for name, p in g["populations"].items():
        params = {
            "E_L": 0.0,
            "V_reset": 0.0,
            "V_th": 1.0,
            "V_m": 0.0,
            "tau_m": p["tau_rc_ms"],
            "C_m": p["tau_rc_ms"],
            "t_ref": p["tau_ref_ms"],
            "tau_syn_ex": p["tau_syn_ex_ms"],
            "tau_syn_in": p["tau_syn_in_ms"],
            "I_e": 0.0,
        }
        pops[name] = nest.Create("iaf_psc_exp", p["size"], params=params)
    for s in g["synapses"]:
        if not mgi and s["mgi"]:
            continue
        pre, post = np.array(pops[s["pre"]].tolist()), np.array(pops[s["post"]].tolist())
        tau = s["tau_ms"]
        nest.Connect(
            pre[np.array(s["pre_index"], dtype=int)],
            post[np.array(s["post_index"], dtype=int)],
            "one_to_one",
            {
                "synapse_model": "static_synapse",
                "weight": [w / (tau * 1e-3) for w in s["weight"]],
                "delay": [d * g["dt_ms"] for d in s["delay_steps"]],
            },
        )
    rec = nest.Create("spike_recorder")
    nest.Connect(pops[g["grid"]], rec)
    return pops, rec


def go_cue(g, pops, neuron):
    c = g["cue"]
    gen = nest.Create("step_current_generator", params={
        "amplitude_times": [c["onset_ms"], c["onset_ms"] + c["length_ms"]],
        "amplitude_values": [c["current"], 0.0],
    })
    nest.Connect(gen, pops[g["grid"]][neuron])


def propagation(g, neuron):
    pops, rec = build(g, True)
    go_cue(g, pops, neuron)
    onset = g["cue"]["onset_ms"]
    limit, silence, chunk = g["limit_ms"], g["silence_ms"], 50.0
    t, last = 0.0, onset
    while t < onset + limit:
        nest.Simulate(chunk)
        t += chunk
        times = nest.GetStatus(rec, "events")[0]["times"]
        if len(times):
            last = max(last, float(max(times)))
        # No grid spike since `last` for `silence`: nothing can start it again.
        if t - last >= silence:
            return [neuron, (last - onset) * 1e-3, True]
    return [neuron, limit * 1e-3, False]


def windows(g, neuron):
    pops, rec = build(g, False)
    go_cue(g, pops, neuron)
    onset, w = g["cue"]["onset_ms"], g["window_ms"]
    nest.Simulate(onset + w * g["windows"])
    times = nest.GetStatus(rec, "events")[0]["times"]
    counts = [0] * g["windows"]
    for x in times:
        k = int((x - onset) // w)
        if 0 <= k < len(counts):
            counts[k] += 1
    return [neuron, counts]


def main():
    g = json.load(open(sys.argv[1], encoding="utf-8"))
    out = {
        "propagation": [propagation(g, n) for n in g["propagation_neurons"]],
        "windows": [windows(g, n) for n in g["window_neurons"]],
    }
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
