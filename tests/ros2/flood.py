#!/usr/bin/env python3
"""Load test: JointState at a fixed high rate, measuring the node's command replies.

Waits until the state writer is matched (up to --match-timeout s), then sends
--count JointState messages on absolute deadlines (no drift), header.stamp =
CLOCK_REALTIME at send and header.frame_id = sequence number from 0.  Every
JointTrajectory received meanwhile (and for --linger s after) counts, with
latency = receive CLOCK_REALTIME - its header.stamp: the one-way publish-to-receive
time when the node stamps its commands with the wall clock (`command_stamp = "now"`).
Output JSON: {"sent", "send_seconds", "achieved_rate_hz", "received", "joint_names",
"latency_us": {"p50", "p99", "max"}, ...}.  Exit 0; 3 outside a namespace.
"""

import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)


def percentile(sorted_values, q):
    if not sorted_values:
        return None
    return sorted_values[min(len(sorted_values) - 1, int(round(q * (len(sorted_values) - 1))))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=3000)
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--out", default="flood.json")
    ap.add_argument("--prefix", default="Right_Hand_")
    ap.add_argument("--state-topic", default="/joint_states")
    ap.add_argument("--command-topic", default="/right_hand/joint_trajectory")
    ap.add_argument("--match-timeout", type=float, default=10.0)
    ap.add_argument("--linger", type=float, default=1.0, help="keep receiving this long after the last send")
    ap.add_argument("--depth", type=int, default=100)
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()

    dp = m.participant(args.domain)
    state_w = m.make_writer(dp, args.state_topic, m.JointState, depth=args.depth)
    cmd_r = m.make_reader(dp, args.command_topic, m.JointTrajectory, depth=args.depth)

    latencies_ns = []

    joint_names = set()

    def on_command(_, traj, recv_ns):
        latencies_ns.append(recv_ns - m.stamp_ns(traj.header.stamp))
        joint_names.update(traj.joint_names)

    rx = m.ReceiverThread(dp, {"command": cmd_r}, on_command)
    rx.start()

    matched = m.wait_matched(state_w, 1, args.match_timeout)
    # The reply path too: every command the node publishes from its first step counts.
    deadline = time.monotonic() + args.match_timeout
    while cmd_r.get_subscription_matched_status().current_count < 1 and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.2 if matched else 0)
    print(f"flood: {matched} subscriber(s) matched; sending {args.count} at {args.rate} Hz", file=sys.stderr)

    names = [args.prefix + j for j in m.SVH_JOINTS]
    period = 1.0 / args.rate
    lateness = []
    t0 = time.perf_counter()
    first = last = None
    for i in range(args.count):
        due = t0 + i * period
        m.sleep_until(due)
        sent_at = time.perf_counter()
        lateness.append(sent_at - due)
        x = 0.1 + 0.4 * ((i % 500) / 500)   # a finite, slowly ramping value
        state_w.write(m.JointState(
            header=m.Header(stamp=m.now_stamp(), frame_id=str(i)),
            name=list(names), position=[x] * 9, velocity=[0.0] * 9, effort=[0.5] * 9))
        if first is None:
            first = sent_at
        last = sent_at
    time.sleep(args.linger)
    rx.stop()

    send_seconds = (last - first) if args.count > 1 else 0.0
    lat = sorted(latencies_ns)
    lateness.sort()
    result = {
        "sent": args.count,
        "matched_subscribers": matched,
        "send_seconds": send_seconds,
        "achieved_rate_hz": (args.count - 1) / send_seconds if send_seconds > 0 else None,
        "send_lateness_us": {"p50": percentile(lateness, 0.5) * 1e6, "p99": percentile(lateness, 0.99) * 1e6,
                             "max": lateness[-1] * 1e6} if lateness else None,
        "received": len(lat),
        "joint_names": sorted(joint_names),
        "latency_us": {"p50": None if not lat else percentile(lat, 0.5) / 1e3,
                       "p99": None if not lat else percentile(lat, 0.99) / 1e3,
                       "max": None if not lat else lat[-1] / 1e3},
    }
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
