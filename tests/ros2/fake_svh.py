#!/usr/bin/env python3
"""A fake Schunk SVH hand driver to close the loop with the controller node.

Subscribes JointTrajectory commands, moves 9 simulated joints toward the
latest commanded positions (rate-limited, optionally blocked by an "object"),
publishes JointState like the real driver (velocity all NaN), and from
--activate-at on publishes the activation vector as Float64MultiArray (zeros from
--activate-until on: the grasp is held while the activation stays on). With --emg
it also plays a recorded Myo stream (a CSV with t and emg[0..7] columns, as
snnc simulate reads) as Int8MultiArray at the recording's times from --emg-at on,
as the Myo's ROS driver publishes /myo_raw/emg at 200 Hz.
Writes a summary JSON at the end.  Exit 0 normally, 3 outside an isolated
network namespace.
"""

import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)

MAX_SPEED = 1.5          # rad/s
ACTIVATE_PERIOD = 1 / 20
TRACE_PERIOD = 1 / 10
START = {"Thumb_Opposition": 0.25, "Finger_Spread": 0.2}   # others start at 0.1
EFFORT_LIMIT = {
    "Thumb_Flexion": 6.0, "Index_Finger_Distal": 4.1, "Index_Finger_Proximal": 5.5,
    "Middle_Finger_Distal": 4.1, "Middle_Finger_Proximal": 5.5, "Ring_Finger": 2.0, "Pinky": 1.6,
}
# The object only stops flexion; Opposition and Spread move freely and report no effort.
FLEXION = set(EFFORT_LIMIT)


class Hand:
    def __init__(self, prefix, object_stop):
        self.names = [prefix + j for j in m.SVH_JOINTS]
        self.joint = dict(zip(self.names, m.SVH_JOINTS))   # wire name -> driver joint
        self.pos = {n: START.get(self.joint[n], 0.1) for n in self.names}
        self.cmd = {}                                      # only joints ever commanded
        self.vel = {n: 0.0 for n in self.names}
        self.effort = {n: 0.0 for n in self.names}
        self.max_effort = {n: 0.0 for n in self.names}
        self.stop = object_stop if object_stop > 0 else None

    def command(self, names, positions):
        """Apply one command, matching by name; unknown names and non-finite values are ignored."""
        for name, value in zip(names, positions):
            if name in self.pos and math.isfinite(value):
                self.cmd[name] = value

    def step(self, dt):
        for n in self.names:
            joint = self.joint[n]
            cmd = self.cmd.get(n, self.pos[n])
            stop = self.stop if joint in FLEXION else None
            target = min(cmd, stop) if stop is not None else cmd
            move = max(-MAX_SPEED * dt, min(MAX_SPEED * dt, target - self.pos[n]))
            self.pos[n] += move
            self.vel[n] = move / dt if dt > 0 else 0.0
            if joint not in EFFORT_LIMIT:
                effort = 0.0
            elif stop is not None and cmd > stop and self.pos[n] >= stop - 1e-9:
                effort = min(EFFORT_LIMIT[joint], 0.2 + 12 * (cmd - stop))   # pressing on the object
            else:
                effort = min(EFFORT_LIMIT[joint], 0.1 * abs(self.vel[n]))
            self.effort[n] = effort
            self.max_effort[n] = max(self.max_effort[n], effort)

    def state_msg(self):
        return m.JointState(
            header=m.Header(stamp=m.now_stamp(), frame_id=""),
            name=list(self.names),
            position=[self.pos[n] for n in self.names],
            velocity=[math.nan] * len(self.names),   # the real SVH driver reports no velocity
            effort=[self.effort[n] for n in self.names],
        )


def read_emg(path):
    """(t, [8 int8]) rows of a CSV whose header is t, emg[0], ..., emg[7]."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
        cols = [header.index(f"emg[{c}]") for c in range(8)]
        rows = []
        for line in f:
            v = line.strip().split(",")
            if len(v) == len(header):
                rows.append((float(v[0]), [max(-128, min(127, int(float(v[c])))) for c in cols]))
        return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration", type=float, default=8.0, help="seconds to run")
    ap.add_argument("--rate", type=float, default=125.0, help="JointState rate, Hz")
    ap.add_argument("--prefix", default="Right_Hand_")
    ap.add_argument("--command-topic", default="/right_hand/joint_trajectory")
    ap.add_argument("--state-topic", default="/joint_states")
    ap.add_argument("--activate-topic", default="/softgrasp/affordance")
    ap.add_argument("--activate", default="1,0,0,0", help="comma-separated activation vector ('' = none)")
    ap.add_argument("--activate-at", type=float, default=1.0, help="s from start; < 0 never")
    ap.add_argument("--activate-until", type=float, default=math.inf,
                    help="s from start the activation goes off (zeros are published): the hand reopens")
    ap.add_argument("--object-stop", type=float, default=0.55, help="flexion limit, rad; <= 0 disables")
    ap.add_argument("--emg", default="", help="CSV of Myo samples to play (t, emg[0..7])")
    ap.add_argument("--emg-topic", default="/myo_raw/emg")
    ap.add_argument("--emg-at", type=float, default=1.0, help="s from start the recording begins")
    ap.add_argument("--out", default="summary.json")
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()
    activation = [float(x) for x in args.activate.split(",") if x.strip()]

    hand = Hand(args.prefix, args.object_stop)
    dp = m.participant(args.domain)
    state_w = m.make_writer(dp, args.state_topic, m.JointState)
    act_w = m.make_writer(dp, args.activate_topic, m.Float64MultiArray)
    cmd_r = m.make_reader(dp, args.command_topic, m.JointTrajectory)
    emg = read_emg(args.emg) if args.emg else []
    emg_w = m.make_writer(dp, args.emg_topic, m.Int8MultiArray) if emg else None
    emg_sent = 0

    commands = 0
    ignored = 0
    first_command_at = None
    trace = []
    period = 1.0 / args.rate
    t0 = time.perf_counter()
    last = t0
    next_tick = t0
    next_act = t0 + args.activate_at
    next_trace = t0
    end = t0 + args.duration

    while True:
        now = time.perf_counter()
        if now >= end:
            break
        for traj in m.take_all(cmd_r):
            commands += 1
            if first_command_at is None:
                first_command_at = now - t0
            # A real driver executes points[0]; a point whose length disagrees with joint_names is unusable.
            if not traj.points or len(traj.points[0].positions) != len(traj.joint_names):
                ignored += 1
                continue
            hand.command(traj.joint_names, traj.points[0].positions)

        hand.step(now - last)
        last = now
        state_w.write(hand.state_msg())

        if activation and args.activate_at >= 0 and now >= next_act:
            on = now - t0 < args.activate_until
            act_w.write(m.Float64MultiArray(data=[v if on else 0.0 for v in activation]))
            next_act += ACTIVATE_PERIOD
        # Every sample whose time has come, in order (a late tick sends the ones it owes).
        while emg_sent < len(emg) and now - t0 >= args.emg_at + emg[emg_sent][0]:
            emg_w.write(m.Int8MultiArray(data=emg[emg_sent][1]))
            emg_sent += 1
        if now >= next_trace:
            trace.append([round(now - t0, 4), dict(hand.pos)])
            next_trace += TRACE_PERIOD

        next_tick += period
        if next_tick < time.perf_counter():          # fell behind: don't burst to catch up
            next_tick = time.perf_counter()
        m.sleep_until(next_tick)

    summary = {
        "commands_received": commands,
        "commands_ignored": ignored,
        "first_command_at": first_command_at,
        "final_position": dict(hand.pos),
        "final_command": {n: hand.cmd.get(n) for n in hand.names},
        "max_effort": hand.max_effort,
        "emg_sent": emg_sent,
        "trace": trace,
    }
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(m.json_safe(summary), f, indent=1)
    print(f"fake_svh: {commands} commands ({ignored} ignored), first at {first_command_at}; wrote {args.out}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
