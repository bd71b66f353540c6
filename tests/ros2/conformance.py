#!/usr/bin/env python3
"""Wire conformance between two peers for the message types in fixtures.json.

Role `py` publishes every fixture of each key on /snnc_check/py/<key> and
expects to receive them all back on /snnc_check/rs/<key>; role `rs` is the
mirror image, so two Python processes can check each other and the Rust test
plays `rs`.

Exit codes: 0 all fixtures received (JSON summary on stdout), 1 a received
message equals no fixture (diff on stderr), 2 timeout (missing on stderr),
3 not in an isolated network namespace.
"""

import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)

PUBLISH_PERIOD = 0.25   # the whole set again; discovery may eat the first rounds
LINGER = 1.5            # keep publishing after completion so the peer completes too
POLL = 0.01


def load_fixtures(path):
    with open(path, encoding="utf-8") as f:
        raw = json.load(f)
    fixtures = {}
    for key, msg_type in m.FIXTURE_TYPES.items():
        if key not in raw:
            raise SystemExit(f"fixtures file {path} lacks key {key!r}")
        msgs = [m.from_dict(msg_type, d) for d in raw[key]]
        # Canonical dicts (defaults filled in) are what received messages are compared to.
        fixtures[key] = [(msg, m.to_dict(msg)) for msg in msgs]
    return fixtures


def diff(expected, got, path=""):
    """Leaf-level differences as (path, expected, got); doubles compare bit for bit."""
    if isinstance(expected, dict):
        out = []
        for k in expected:
            out += diff(expected[k], got.get(k), f"{path}.{k}" if path else k)
        return out
    if isinstance(expected, list):
        out = []
        if len(expected) != len(got):
            out.append((f"{path}.length", len(expected), len(got)))
        for i, (e, g) in enumerate(zip(expected, got)):
            out += diff(e, g, f"{path}[{i}]")
        return out
    if isinstance(expected, float):
        same = isinstance(got, float) and m.float_bits(expected) == m.float_bits(got)
    else:
        same = type(expected) is type(got) and expected == got
    return [] if same else [(path, expected, got)]


def show(v):
    if isinstance(v, float):
        # repr is the shortest exact form; add the bits when repr cannot tell values apart
        return f"{v!r} (0x{m.float_bits(v):016x})" if math.isnan(v) or v == 0.0 else repr(v)
    return json.dumps(v, ensure_ascii=False)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--role", choices=["py", "rs"], required=True)
    ap.add_argument("--fixtures", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "fixtures.json"))
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()

    fixtures = load_fixtures(args.fixtures)
    peer = "rs" if args.role == "py" else "py"
    dp = m.participant(args.domain)
    writers = {k: m.make_writer(dp, f"/snnc_check/{args.role}/{k}", t) for k, t in m.FIXTURE_TYPES.items()}
    readers = {k: m.make_reader(dp, f"/snnc_check/{peer}/{k}", t) for k, t in m.FIXTURE_TYPES.items()}

    seen = {k: [0] * len(v) for k, v in fixtures.items()}
    counts = {k: 0 for k in fixtures}
    start = time.monotonic()
    next_pub = start
    done_at = None

    while True:
        now = time.monotonic()
        if now >= next_pub:
            for key, writer in writers.items():
                for msg, _ in fixtures[key]:
                    writer.write(msg)
            next_pub += PUBLISH_PERIOD

        for key, reader in readers.items():
            for sample in m.take_all(reader):
                got = m.to_dict(sample)
                diffs = [diff(want, got) for _, want in fixtures[key]]
                match = next((i for i, d in enumerate(diffs) if not d), None)
                if match is None:
                    best = min(range(len(diffs)), key=lambda i: len(diffs[i]))
                    print(f"MISMATCH on key {key!r} (topic /snnc_check/{peer}/{key})", file=sys.stderr)
                    print(f"received: {json.dumps(got, ensure_ascii=False)}", file=sys.stderr)
                    print(f"closest fixture: #{best}; differing fields:", file=sys.stderr)
                    for path, want, have in diffs[best]:
                        print(f"  {path}: expected {show(want)}, received {show(have)}", file=sys.stderr)
                    return 1
                seen[key][match] += 1
                counts[key] += 1

        if done_at is None and all(all(c > 0 for c in v) for v in seen.values()):
            done_at = time.monotonic()
            print(f"[{args.role}] all fixtures received after {done_at - start:.2f} s; lingering {LINGER} s",
                  file=sys.stderr)
        if done_at is not None and time.monotonic() - done_at >= LINGER:
            print(json.dumps({"ok": True, "received": counts}))
            return 0
        if done_at is None and time.monotonic() - start >= args.timeout:
            print(f"[{args.role}] TIMEOUT after {args.timeout} s; missing (key: fixture indices):", file=sys.stderr)
            for key, v in seen.items():
                missing = [i for i, c in enumerate(v) if c == 0]
                if missing:
                    print(f"  {key}: {missing} of {len(v)} (received {counts[key]} messages on this key)",
                          file=sys.stderr)
            return 2
        time.sleep(POLL)


if __name__ == "__main__":
    sys.exit(main())
