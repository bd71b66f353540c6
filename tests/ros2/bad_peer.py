#!/usr/bin/env python3
"""Feed the controller node malformed and stale JointState to exercise its safety guard.

Publishes JointState for the 9 SVH joints (position 0.3, effort 0.5, velocity
NaN) at --rate Hz through a fixed schedule of good and bad phases, and records
every JointTrajectory and hold Bool the node sends back, with receive times.
Output JSON (times in s from start; non-finite floats written as null):
  {"phases": [{"kind", "start", "end", "sent"}], "commands": [[t, names, positions]],
   "hold": [[t, bool]]}
Exit 0; 3 outside an isolated network namespace.
"""

import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_msgs as m  # noqa: E402  (runs the namespace guard)
from dataclasses import dataclass, field  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
import cyclonedds.idl.types as t  # noqa: E402

# (kind, start, end) in seconds at --time-scale 1
SCHEDULE = [
    ("good", 0.0, 2.0),
    ("missing_joint", 2.0, 2.5),
    ("good", 2.5, 3.0),
    ("nan", 3.0, 3.5),
    ("good", 3.5, 4.0),
    ("inf", 4.0, 4.5),
    ("good", 4.5, 5.0),
    ("length_mismatch", 5.0, 5.5),
    ("good", 5.5, 6.0),
    ("stale", 6.0, 7.0),
    ("good", 7.0, 8.0),
    ("undecodable", 8.0, 8.5),
    ("good", 8.5, 9.0),
]


@dataclass
class TruncatedJointState(IdlStruct, typename="sensor_msgs::msg::dds_::JointState_"):
    """Same type name, but the sample ends after `name`: a reader of the real
    JointState cannot decode it (a broken or mismatched peer)."""
    header: m.Header = field(default_factory=m.Header)
    name: t.sequence[str] = field(default_factory=list)


def state_for(kind, prefix):
    """The JointState a phase publishes, or None (stale: publish nothing)."""
    if kind == "stale":
        return None
    if kind == "undecodable":
        return TruncatedJointState(header=m.Header(stamp=m.now_stamp(), frame_id=""),
                                   name=[prefix + j for j in m.SVH_JOINTS])
    names = [prefix + j for j in m.SVH_JOINTS]
    pos = [0.3] * 9
    vel = [math.nan] * 9
    eff = [0.5] * 9
    if kind == "missing_joint":
        # Dropped from every array, so this is only a missing joint, not also a length mismatch.
        i = m.SVH_JOINTS.index("Index_Finger_Proximal")
        for arr in (names, pos, vel, eff):
            del arr[i]
    elif kind == "nan":
        pos[m.SVH_JOINTS.index("Thumb_Flexion")] = math.nan
    elif kind == "inf":
        eff[m.SVH_JOINTS.index("Pinky")] = math.inf
    elif kind == "length_mismatch":
        pos = pos[:8]
    elif kind != "good":
        raise ValueError(kind)
    return m.JointState(header=m.Header(stamp=m.now_stamp(), frame_id=""),
                        name=names, position=pos, velocity=vel, effort=eff)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="bad.json")
    ap.add_argument("--rate", type=float, default=125.0)
    ap.add_argument("--time-scale", type=float, default=1.0, help="multiply every phase boundary by this")
    ap.add_argument("--prefix", default="Right_Hand_")
    ap.add_argument("--state-topic", default="/joint_states")
    ap.add_argument("--command-topic", default="/right_hand/joint_trajectory")
    ap.add_argument("--hold-topic", default="/softgrasp/hold")
    ap.add_argument("--domain", type=int, default=0)
    args = ap.parse_args()

    phases = [{"kind": k, "start": s * args.time_scale, "end": e * args.time_scale, "sent": 0}
              for k, s, e in SCHEDULE]
    dp = m.participant(args.domain)
    state_w = m.make_writer(dp, args.state_topic, m.JointState)
    # A second participant: one participant cannot hold two types under one topic name.
    garbage_dp = m.participant(args.domain)
    garbage_w = m.make_writer(garbage_dp, args.state_topic, TruncatedJointState)
    readers = {"command": m.make_reader(dp, args.command_topic, m.JointTrajectory),
               "hold": m.make_reader(dp, args.hold_topic, m.Bool)}

    commands, hold = [], []
    t0_real = None   # set just before the first publish, so receive times share its origin

    def on_sample(kind, sample, recv_ns):
        t = (recv_ns - t0_real) / 1e9
        if kind == "command":
            pos = list(sample.points[0].positions) if sample.points else []
            commands.append([t, list(sample.joint_names), pos])
        else:
            hold.append([t, bool(sample.data)])

    period = 1.0 / args.rate
    t0_real = time.clock_gettime_ns(time.CLOCK_REALTIME)
    t0 = time.perf_counter()
    rx = m.ReceiverThread(dp, readers, on_sample)
    rx.start()
    tick = 0
    for phase in phases:
        while True:
            due = t0 + tick * period
            if due - t0 >= phase["end"]:
                break
            m.sleep_until(due)
            msg = state_for(phase["kind"], args.prefix)
            if msg is not None:
                (garbage_w if phase["kind"] == "undecodable" else state_w).write(msg)
                phase["sent"] += 1
            tick += 1
    rx.stop()

    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(m.json_safe({"phases": phases, "commands": commands, "hold": hold}), f)
    print(f"bad_peer: sent {sum(p['sent'] for p in phases)} states, got {len(commands)} commands, "
          f"{len(hold)} hold; wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
