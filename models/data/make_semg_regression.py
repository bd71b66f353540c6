#!/usr/bin/env python3
"""Write models/tables/semg_regression.toml: placeholder weights for the three sEMG
regression methods of seed 003 (NMF pseudo-inverse, autoencoder encoder, soft-DTW
feed-forward network).

The paper publishes no weights (they are fitted per subject to a recording). These are
deterministic, plausibly shaped stand-ins so the model compiles and behaves sensibly on
synthetic data: channels 0-3 are taken to lie over the finger extensors, 4-7 over the
flexors (the armband sits over Extensor Digitorum Communis and Flexor Digitorum
Superficialis, Sec. 3.2). Re-run after editing; a training step fitted to a real
recording should replace the output.

Standard library only:  python3 models/data/make_semg_regression.py
"""
import math
import os

SEED = 20240503
N_CH = 8
N_HIDDEN = 5


class Lcg:
    """Numerical Recipes LCG: deterministic on every platform and Python version."""

    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFF

    def uniform(self, lo, hi):
        self.s = (1664525 * self.s + 1013904223) & 0xFFFFFFFF
        return lo + (hi - lo) * self.s / 2**32


def r(x):
    return float(f"{x:.4f}")


def fmt_vec(v):
    return "[" + ", ".join(f"{r(x):.4f}" for x in v) + "]"


def fmt_mat(m, indent="    "):
    return "[\n" + "".join(f"{indent}{fmt_vec(row)},\n" for row in m) + "]"


def main():
    rng = Lcg(SEED)
    # Muscular synergy matrix S_M = [s_Me s_Mf] (8x2, non-negative), eq. (2).
    ext = [0.80, 0.90, 0.70, 0.40, 0.15, 0.10, 0.20, 0.35]
    flx = [0.20, 0.10, 0.15, 0.30, 0.80, 0.95, 0.85, 0.50]
    s_me = [max(0.0, e + rng.uniform(-0.05, 0.05)) for e in ext]
    s_mf = [max(0.0, f + rng.uniform(-0.05, 0.05)) for f in flx]
    # Pseudo-inverse (S^T S)^-1 S^T, 2x8: U = pinv(S_M) E.
    a = sum(x * x for x in s_me)
    b = sum(x * y for x, y in zip(s_me, s_mf))
    d = sum(y * y for y in s_mf)
    det = a * d - b * b
    inv = [[d / det, -b / det], [-b / det, a / det]]
    pinv = [[inv[i][0] * s_me[c] + inv[i][1] * s_mf[c] for c in range(N_CH)] for i in range(2)]

    # Autoencoder encoder A = logsig(W_I E + B_I), eq. (3); rows: extension, flexion.
    w_i = [
        [2.5 * s_me[c] - 1.5 * s_mf[c] + rng.uniform(-0.1, 0.1) for c in range(N_CH)],
        [2.5 * s_mf[c] - 1.5 * s_me[c] + rng.uniform(-0.1, 0.1) for c in range(N_CH)],
    ]
    b_i = [-1.0 + rng.uniform(-0.1, 0.1), -1.0 + rng.uniform(-0.1, 0.1)]

    # Soft-DTW network, eqs. (5)-(6): one tanh hidden layer of N_HIDDEN units, linear
    # output rho. Units 0 and 1 follow the flexor and extensor drives, the rest are small.
    w1 = []
    for k in range(N_HIDDEN):
        if k == 0:
            row = [1.6 * s_mf[c] - 0.8 * s_me[c] for c in range(N_CH)]
        elif k == 1:
            row = [1.6 * s_me[c] - 0.8 * s_mf[c] for c in range(N_CH)]
        else:
            row = [rng.uniform(-0.6, 0.6) for _ in range(N_CH)]
        w1.append(row)
    b1 = [rng.uniform(-0.2, 0.2) for _ in range(N_HIDDEN)]
    w2 = [0.9, -0.6] + [rng.uniform(-0.15, 0.15) for _ in range(N_HIDDEN - 2)]
    b2 = 0.3

    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tables", "semg_regression.toml")
    with open(out, "w") as f:
        f.write(f"""# sEMG regression of seed 003 (Meattini et al.): 8-channel sEMG at 1 kHz -> 50 Hz notch
# -> 20 Hz highpass -> RMS over a 200 ms window (Sec. 3.2) -> E(t), normalised per channel
# by `mvc` -> one of three regressions -> hand closure rho in [0, 1] -> theta = S_G rho
# (ub_hand.toml).
#
# PLACEHOLDER WEIGHTS. The paper gives no numbers (every matrix is fitted per subject to a
# recording). Everything below except the filter chain was generated deterministically by
# models/data/make_semg_regression.py (seed {SEED}); it is shaped plausibly (channels 0-3
# over extensors, 4-7 over flexors) but fitted to nothing. Replace it with the result of a
# training step on a real recording before using the model on a person.

# Which regression drives rho: "nmf", "ae" or "softdtw".
method = "softdtw"

[filter]
notch = 50.0        # Hz, powerline (Sec. 3.2)
notch_q = 30.0      # quality factor, chosen
highpass = 20.0     # Hz (Sec. 3.2)
highpass_order = 2  # Butterworth order, chosen
rms_window = 0.2    # s (Sec. 3.2)

[normalise]
# RMS at maximum voluntary contraction per channel, in the armband's units (placeholder);
# E = RMS / mvc is about 0..1.
mvc = [0.42, 0.38, 0.45, 0.40, 0.50, 0.55, 0.48, 0.44]

[nmf]
# Muscular synergy matrix S_M (8x2), columns s_Me (extension) and s_Mf (flexion), eq. (2).
s_m = {fmt_mat([[s_me[c], s_mf[c]] for c in range(N_CH)])}
# Its pseudo-inverse (2x8), U = [u_e, u_f] = pinv(S_M) E.
pinv = {fmt_mat(pinv)}
# rho = clamp(gain_f u_f - gain_e u_e, 0, 1): flexor drive closes, extensor drive opens.
gain_f = 1.0
gain_e = 0.5

[ae]
# Encoder A = [a_e, a_f] = logsig(W_I E + B_I), eq. (3).
w_i = {fmt_mat(w_i)}
b_i = {fmt_vec(b_i)}
# rho = clamp(gain (a_f - a_e) + offset, 0, 1)
gain = 1.6
offset = 0.1

[mlp]
# Soft-DTW-trained network, eqs. (5)-(6): h = tanh(W1 E + b1) ({N_HIDDEN} units), rho = W2 h + b2.
w1 = {fmt_mat(w1)}
b1 = {fmt_vec(b1)}
w2 = {fmt_vec(w2)}
b2 = {b2}
""")
    print("wrote", os.path.normpath(out))


if __name__ == "__main__":
    main()
