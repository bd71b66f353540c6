#!/usr/bin/env python3
"""A recorded sEMG armband and a grasp selector for the sEMG regression node (seed 003).

Plays a recording (a CSV with t and emg[0..7] columns, as snnc simulate reads) as
std_msgs/Float64MultiArray on --emg-topic at the recording's times from --emg-at on, as an
armband driver publishes one message per sample; publishes the one-hot --grasp vector on
--grasp-topic every 100 ms; and records every JointTrajectory command (the first point's
positions by joint name) with its arrival time. Writes a summary JSON at the end. Exit 0
normally, 3 outside an isolated network namespace.
"""

import argparse
import csv
import json
import sys
import time

import ros_msgs as m  # noqa: E402  (runs the namespace guard)

GRASP_PERIOD = 0.1


def read_emg(path):
    """(t, [8 floats]) rows of a CSV whose header is t, emg[0], ..., emg[7]."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = [header.index(f"emg[{c}]") for c in range(8)]
    t = header.index("t")
    return [(float(r[t]), [float(r[c]) for c in cols]) for r in rows[1:] if r]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=8.0, help="seconds to run")
    ap.add_argument("--emg", required=True, help="CSV of samples to play (t, emg[0..7])")
    ap.add_argument("--emg-topic", default="/gforce/emg")
    ap.add_argument("--emg-at", type=float, default=1.0, help="s from start the recording begins")
    ap.add_argument("--grasp", default="1,0,0", help="comma-separated one-hot grasp vector")
    ap.add_argument("--grasp-topic", default="/semg_regression/grasp")
    ap.add_argument("--command-topic", default="/ub_hand/joint_trajectory")
    ap.add_argument("--out", default="summary.json")
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()

    dp = m.participant(args.domain)
    emg_w = m.make_writer(dp, args.emg_topic, m.Float64MultiArray)
    grasp_w = m.make_writer(dp, args.grasp_topic, m.Float64MultiArray)
    cmd_r = m.make_reader(dp, args.command_topic, m.JointTrajectory)
    emg = read_emg(args.emg)
    grasp = [float(x) for x in args.grasp.split(",")]

    sent = 0
    trace = []
    t0 = time.perf_counter()
    next_grasp = t0
    end = t0 + args.duration
    while True:
        now = time.perf_counter()
        if now >= end:
            break
        if now >= next_grasp:
            grasp_w.write(m.Float64MultiArray(data=grasp))
            next_grasp += GRASP_PERIOD
        # Every sample whose time has come, in order (a late tick sends the ones it owes).
        while sent < len(emg) and now - t0 >= args.emg_at + emg[sent][0]:
            emg_w.write(m.Float64MultiArray(data=emg[sent][1]))
            sent += 1
        for traj in m.take_all(cmd_r):
            if traj.points and len(traj.points[0].positions) == len(traj.joint_names):
                trace.append([round(now - t0, 4), dict(zip(traj.joint_names, traj.points[0].positions))])
        m.sleep_until(now + 0.001)

    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(m.json_safe({"emg_sent": sent, "trace": trace}), f, indent=1)
    print(f"emg_streamer: {sent} samples sent, {len(trace)} commands received; wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
