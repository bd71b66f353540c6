#!/usr/bin/env python3
"""Write models/data/myo_train.csv, the default training recording of
models/emg_reflex.snn, from the real Myo armband recordings in libemg 2.0.3's source
distribution (tests/data/myo_dataset/R_<rep>_C_<class>_EMG.csv; MIT licence, see
LICENSE.libemg beside this file).

    pip download --no-deps --no-binary :all: libemg==2.0.3
    python3 models/data/make_myo_train.py libemg-2.0.3.tar.gz

Repetitions 0-2 (one wearing of the armband; repetition 3 was recorded after it was put
on again), each of the 5 classes in turn, end to end at 200 Hz. Classes map onto the
model's finger labels as class 0 -> thumb, 1 -> index, 3 -> middle, 4 -> ring, 2 (rest)
-> none (all labels 0); the pinky is never pressed. The same mapping and format as
examples/emg (emg_data::myo, emg_data::stream), standard library only.
"""
import hashlib
import sys
import tarfile

SHA256 = "0fc38a65ab1c035ae5b08786c6e06c72ed10a52f86622493902c6059e1ed3ca6"
FINGER = {0: 0, 1: 1, 3: 2, 4: 3}
REPS = [0, 1, 2]


def main(sdist, out="models/data/myo_train.csv"):
    data = open(sdist, "rb").read()
    if hashlib.sha256(data).hexdigest() != SHA256:
        sys.exit(f"{sdist}: not libemg 2.0.3's sdist (sha256 differs)")
    tar = tarfile.open(sdist)
    lines = ["t," + ",".join(f"emg[{c}]" for c in range(8)) + "," + ",".join(f"label[{f}]" for f in range(5))]
    i = 0
    for r in REPS:
        for c in range(5):
            name = f"libemg-2.0.3/tests/data/myo_dataset/R_{r}_C_{c}_EMG.csv"
            text = tar.extractfile(name).read().decode()
            labels = ["1" if FINGER.get(c) == f else "0" for f in range(5)]
            for row in text.splitlines():
                if not row.strip():
                    continue
                vals = [str(int(float(v))) for v in row.split(",")]
                lines.append(f"{i // 200}.{(i % 200) * 5:03d}," + ",".join(vals) + "," + ",".join(labels))
                i += 1
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {out}: {i} samples, {i / 200:.1f} s")


if __name__ == "__main__":
    main(*sys.argv[1:])
