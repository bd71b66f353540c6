#!/usr/bin/env python3
"""Independent references for seed 003's numerics, for tests/tests/references.rs.

Reads one JSON object on stdin with what snnc computed and prints one JSON object with
what the references compute from the same inputs:

- "filters": SciPy's iirnotch and butter designs run by lfilter on an impulse and a step,
  at each sample rate; the largest difference to snnc's responses relative to the
  largest response.
- "nmf": scikit-learn's NMF(init="nndsvda", solver="mu", beta_loss="frobenius") on the
  same matrix, its reconstruction error.
- "softdtw": tslearn's soft_dtw value and, from soft_dtw_alignment's expected
  alignment A, the gradient sum_j A_ij 2 (a_i - b_j).
"""
import json
import sys

import numpy as np
from scipy import signal
from sklearn.decomposition import NMF
from tslearn.metrics import soft_dtw, soft_dtw_alignment


def filters(cases):
    out = []
    for c in cases:
        fs, n = c["fs"], c["n"]
        if c["kind"] == "notch":
            b, a = signal.iirnotch(c["freq"], c["q"], fs=fs)
        else:
            b, a = signal.butter(c["order"], c["freq"], btype="highpass", fs=fs)
        imp = np.zeros(n)
        imp[0] = 1.0
        step = np.ones(n)
        worst = 0.0
        for x, ours in ((imp, c["impulse"]), (step, c["step"])):
            ref = signal.lfilter(b, a, x)
            worst = max(worst, float(np.max(np.abs(ref - np.array(ours))) / np.max(np.abs(ref))))
        out.append({"name": c["name"], "rel_diff": worst})
    return out


def nmf(case):
    x = np.array(case["x"]).reshape(case["m"], case["n"])
    model = NMF(
        n_components=case["k"],
        init="nndsvda",
        solver="mu",
        beta_loss="frobenius",
        tol=case["tol"],
        max_iter=case["max_iter"],
    )
    model.fit_transform(x)
    return {"error": float(model.reconstruction_err_), "iterations": int(model.n_iter_)}


def softdtw(cases):
    out = []
    for c in cases:
        a, b, g = np.array(c["a"]), np.array(c["b"]), c["gamma"]
        value = float(soft_dtw(a, b, gamma=g))
        al, _ = soft_dtw_alignment(a, b, gamma=g)
        grad = (al * 2.0 * (a[:, None] - b[None, :])).sum(axis=1)
        out.append({"value": value, "grad": grad.tolist()})
    return out


def main():
    req = json.load(sys.stdin)
    json.dump({"filters": filters(req["filters"]), "nmf": nmf(req["nmf"]), "softdtw": softdtw(req["softdtw"])}, sys.stdout)


if __name__ == "__main__":
    main()
