#!/usr/bin/env python3
"""Python stand-in for the controller node's ROS I/O, for checking the other scripts.

For every JointState received on --state-topic it publishes one JointTrajectory
on --command-topic with the same header (so flood.py can measure latency) and
joint names, and points[0].positions either echoing the state positions or set
to --value.  It only exercises transport (no hold/affordance topics, no
control).  Writes counts and frame_id sequence gaps to --out.
Exit 0; 3 outside an isolated network namespace.
"""

import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--state-topic", default="/joint_states")
    ap.add_argument("--command-topic", default="/right_hand/joint_trajectory")
    ap.add_argument("--value", type=float, default=None, help="command this position for every joint (default: echo)")
    ap.add_argument("--duration", type=float, default=10.0, help="stop after this many seconds")
    ap.add_argument("--idle", type=float, default=2.0, help="stop this long after the last state, once any came")
    ap.add_argument("--depth", type=int, default=100)
    ap.add_argument("--out", default=None)
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()

    dp = m.participant(args.domain)
    reader = m.make_reader(dp, args.state_topic, m.JointState, depth=args.depth)
    writer = m.make_writer(dp, args.command_topic, m.JointTrajectory, depth=args.depth)

    seqs = []
    count = [0]
    last_rx = [None]

    def on_state(_, js, _recv_ns):
        # Answer from the receive thread at once, so flood.py's latency is transport, not polling.
        count[0] += 1
        last_rx[0] = time.monotonic()
        if js.header.frame_id.isdigit():
            seqs.append(int(js.header.frame_id))
        positions = list(js.position) if args.value is None else [args.value] * len(js.name)
        writer.write(m.JointTrajectory(
            header=js.header, joint_names=list(js.name),
            points=[m.JointTrajectoryPoint(positions=positions)]))

    rx = m.ReceiverThread(dp, {"state": reader}, on_state)
    rx.start()
    start = time.monotonic()
    while True:
        now = time.monotonic()
        if now - start >= args.duration or (last_rx[0] is not None and now - last_rx[0] >= args.idle):
            break
        time.sleep(0.05)
    rx.stop()
    received = count[0]

    # frame_ids are flood.py's sequence numbers: any hole means a lost sample.
    missing = 0
    if seqs:
        missing = (max(seqs) - min(seqs) + 1) - len(set(seqs))
    result = {"received": received, "first_seq": min(seqs) if seqs else None,
              "last_seq": max(seqs) if seqs else None, "missing_in_range": missing,
              "out_of_order": sum(1 for a, b in zip(seqs, seqs[1:]) if b <= a)}
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            json.dump(result, f)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
