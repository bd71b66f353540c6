#!/usr/bin/env python3
"""Write models/data/emg_train.csv: a SYNTHETIC 8-channel sEMG training recording for
models/emg_reflex.snn (seed 000). It is not a human recording.

It imitates the protocol of seed 000, Sec. 3.4, shortened to one cycle: after a rest,
each finger from thumb to pinky is pressed for 400 ms (the paper: 300-500 ms), followed
by 350 ms of rest. Like the Myo armband (Sec. 2.1) it is sampled at 200 Hz and the eight
channels are raw int8 values around 0. Each finger has its own fixed activation pattern
over the eight channels (the paper: all channels are active for every finger, the
combination identifies it), modulated by a smooth envelope and zero-mean noise.

Columns: t (s), emg[0]..emg[7] (int8), label[0]..label[4] (1 while that finger — thumb,
index, middle, ring, pinky — is pressed, else 0; one-hot or all zero).

Deterministic (own LCG, standard library only):  python3 models/data/make_emg_train.py
"""
import math
import os

RATE = 200.0          # Hz (Myo)
DURATION = 4.0        # s
T_FIRST = 0.2         # s of rest before the first press
PRESS = 0.4           # s
REST = 0.35           # s
RAMP = 0.05           # s, envelope rise and fall
NOISE_FLOOR = 3.0     # int8 units of baseline noise
SEED = 7

# Relative activation of each channel (0..1) per finger; peak amplitude AMP int8 units.
AMP = 90.0
PATTERN = [
    [0.9, 0.6, 0.2, 0.1, 0.1, 0.2, 0.5, 0.8],   # thumb
    [0.3, 0.9, 0.8, 0.3, 0.1, 0.1, 0.2, 0.3],   # index
    [0.2, 0.4, 0.9, 0.8, 0.3, 0.1, 0.1, 0.2],   # middle
    [0.1, 0.2, 0.4, 0.9, 0.8, 0.4, 0.1, 0.1],   # ring
    [0.1, 0.1, 0.2, 0.4, 0.8, 0.9, 0.6, 0.2],   # pinky
]


class Lcg:
    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFF

    def uniform(self):
        self.s = (1664525 * self.s + 1013904223) & 0xFFFFFFFF
        return self.s / 2**32

    def gauss(self):
        # Box-Muller with the LCG: platform independent.
        u1 = max(self.uniform(), 1e-12)
        u2 = self.uniform()
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


def envelope(t, start):
    """Smooth 0 -> 1 -> 0 over one press (raised-cosine ramps)."""
    x = t - start
    if x < 0.0 or x > PRESS:
        return 0.0
    if x < RAMP:
        return 0.5 - 0.5 * math.cos(math.pi * x / RAMP)
    if x > PRESS - RAMP:
        return 0.5 - 0.5 * math.cos(math.pi * (PRESS - x) / RAMP)
    return 1.0


def main():
    rng = Lcg(SEED)
    starts = [T_FIRST + k * (PRESS + REST) for k in range(5)]
    n = int(round(DURATION * RATE))
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "emg_train.csv")
    with open(out, "w", newline="\n") as f:
        f.write("t," + ",".join(f"emg[{c}]" for c in range(8)) + "," + ",".join(f"label[{k}]" for k in range(5)) + "\n")
        for i in range(n):
            t = i / RATE
            env = [envelope(t, s) for s in starts]
            labels = [1 if starts[k] <= t < starts[k] + PRESS else 0 for k in range(5)]
            row = []
            for c in range(8):
                drive = sum(env[k] * PATTERN[k][c] for k in range(5))
                v = NOISE_FLOOR * rng.gauss() + AMP * drive * rng.gauss() * 0.5
                row.append(max(-128, min(127, int(round(v)))))
            f.write(f"{t:.3f}," + ",".join(str(v) for v in row) + "," + ",".join(str(l) for l in labels) + "\n")
    print("wrote", os.path.normpath(out), n, "rows")


if __name__ == "__main__":
    main()
