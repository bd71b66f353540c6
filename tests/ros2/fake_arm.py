#!/usr/bin/env python3
"""A fake pointing arm to close the loop with the pointing node (seed 002).

Publishes the pointing target (std_msgs/Float64MultiArray, board coordinates: x right,
y up, 1 = one correction) at --rate Hz, as a target-representation layer would; the node
steps only while it is fresh. Subscribes the JointTrajectory commands and moves its
joints toward the latest commanded positions (rate-limited servos), matching joints by
name. Writes a summary JSON at the end: the commands received, the last command and
position of every joint, and a trace. Exit 0 normally, 3 outside an isolated network
namespace.
"""

import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)

MAX_SPEED = 0.8          # rad/s, the fastest of the simulated arm's servos (models/tables/arm_sim.toml)
TRACE_PERIOD = 1 / 10


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration", type=float, default=15.0, help="seconds to run")
    ap.add_argument("--rate", type=float, default=50.0, help="target rate, Hz")
    ap.add_argument("--target", default="0.5,0.5", help="X,Y in board coordinates")
    ap.add_argument("--joints", required=True, help="comma-separated joint names the arm has")
    ap.add_argument("--start", required=True, help="comma-separated start angles, rad")
    ap.add_argument("--target-topic", default="/pointing/target")
    ap.add_argument("--command-topic", default="/hollie/right_arm/joint_trajectory")
    ap.add_argument("--out", default="summary.json")
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()
    target = [float(x) for x in args.target.split(",")]
    names = args.joints.split(",")
    pos = dict(zip(names, (float(x) for x in args.start.split(","))))
    cmd = {}

    dp = m.participant(args.domain)
    target_w = m.make_writer(dp, args.target_topic, m.Float64MultiArray)
    cmd_r = m.make_reader(dp, args.command_topic, m.JointTrajectory)

    commands = unknown = 0
    first_command_at = None
    trace = []
    period = 1.0 / args.rate
    t0 = time.perf_counter()
    last = next_tick = next_trace = t0
    end = t0 + args.duration
    while True:
        now = time.perf_counter()
        if now >= end:
            break
        for traj in m.take_all(cmd_r):
            commands += 1
            if first_command_at is None:
                first_command_at = now - t0
            if not traj.points or len(traj.points[0].positions) != len(traj.joint_names):
                continue
            for name, value in zip(traj.joint_names, traj.points[0].positions):
                if name in pos and math.isfinite(value):
                    cmd[name] = value
                else:
                    unknown += 1
        dt = now - last
        last = now
        for n in names:
            move = cmd.get(n, pos[n]) - pos[n]
            pos[n] += max(-MAX_SPEED * dt, min(MAX_SPEED * dt, move))
        target_w.write(m.Float64MultiArray(data=list(target)))
        if now >= next_trace:
            trace.append([round(now - t0, 4), dict(cmd)])
            next_trace += TRACE_PERIOD
        next_tick += period
        if next_tick < time.perf_counter():
            next_tick = time.perf_counter()
        m.sleep_until(next_tick)

    summary = {
        "commands_received": commands,
        "unknown_joints": unknown,
        "first_command_at": first_command_at,
        "final_command": {n: cmd.get(n) for n in names},
        "final_position": pos,
        "trace": trace,
    }
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(m.json_safe(summary), f, indent=1)
    print(f"fake_arm: {commands} commands, first at {first_command_at}; wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
