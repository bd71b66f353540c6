"""ROS 2 message types as Cyclone DDS IDL structs, plus the QoS and naming the tests share.

Importing this module runs the network-namespace guard (exit 3 outside a
lo-only namespace) and sets CYCLONEDDS_URI, so every script gets both.

The typenames are the ones rmw gives ROS 2 messages on the wire
(`pkg::msg::dds_::Name_`); a reader and writer only match when these agree
exactly.  Field order is the .msg order, which is the CDR order.
"""

import collections.abc
import math
import os
import struct
import sys
import threading
import time
import typing
from dataclasses import dataclass, field, fields

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dds_env  # noqa: E402

dds_env.prepare()

from cyclonedds.core import InstanceState, Policy, Qos, ReadCondition, SampleState, ViewState, WaitSet  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl import types as t  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402


# --- message types ----------------------------------------------------------

@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Duration(IdlStruct, typename="builtin_interfaces::msg::dds_::Duration_"):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
class JointState(IdlStruct, typename="sensor_msgs::msg::dds_::JointState_"):
    header: Header = field(default_factory=Header)
    name: t.sequence[str] = field(default_factory=list)
    position: t.sequence[t.float64] = field(default_factory=list)
    velocity: t.sequence[t.float64] = field(default_factory=list)
    effort: t.sequence[t.float64] = field(default_factory=list)


@dataclass
class JointTrajectoryPoint(IdlStruct, typename="trajectory_msgs::msg::dds_::JointTrajectoryPoint_"):
    positions: t.sequence[t.float64] = field(default_factory=list)
    velocities: t.sequence[t.float64] = field(default_factory=list)
    accelerations: t.sequence[t.float64] = field(default_factory=list)
    effort: t.sequence[t.float64] = field(default_factory=list)
    time_from_start: Duration = field(default_factory=Duration)


@dataclass
class JointTrajectory(IdlStruct, typename="trajectory_msgs::msg::dds_::JointTrajectory_"):
    header: Header = field(default_factory=Header)
    joint_names: t.sequence[str] = field(default_factory=list)
    points: t.sequence[JointTrajectoryPoint] = field(default_factory=list)


@dataclass
class MultiArrayDimension(IdlStruct, typename="std_msgs::msg::dds_::MultiArrayDimension_"):
    label: str = ""
    size: t.uint32 = 0
    stride: t.uint32 = 0


@dataclass
class MultiArrayLayout(IdlStruct, typename="std_msgs::msg::dds_::MultiArrayLayout_"):
    dim: t.sequence[MultiArrayDimension] = field(default_factory=list)
    data_offset: t.uint32 = 0


@dataclass
class Float64MultiArray(IdlStruct, typename="std_msgs::msg::dds_::Float64MultiArray_"):
    layout: MultiArrayLayout = field(default_factory=MultiArrayLayout)
    data: t.sequence[t.float64] = field(default_factory=list)


@dataclass
class Int8MultiArray(IdlStruct, typename="std_msgs::msg::dds_::Int8MultiArray_"):
    layout: MultiArrayLayout = field(default_factory=MultiArrayLayout)
    data: t.sequence[t.int8] = field(default_factory=list)


@dataclass
class Bool(IdlStruct, typename="std_msgs::msg::dds_::Bool_"):
    data: bool = False


# Schunk SVH joints in driver order (names on the wire are a prefix + these).
SVH_JOINTS = [
    "Thumb_Flexion", "Thumb_Opposition", "Index_Finger_Distal", "Index_Finger_Proximal",
    "Middle_Finger_Distal", "Middle_Finger_Proximal", "Ring_Finger", "Pinky", "Finger_Spread",
]


# fixture key -> message type (conformance.py)
FIXTURE_TYPES = {
    "joint_state": JointState,
    "joint_trajectory": JointTrajectory,
    "float64_multi_array": Float64MultiArray,
    "int8_multi_array": Int8MultiArray,
    "bool": Bool,
    "time": Time,
    "duration": Duration,
}


# --- dict conversion ----------------------------------------------------------
# Keys are the ROS field names; nested messages are nested dicts, sequences lists.

def _field_kind(annotation):
    """Reduce a cyclonedds annotation to int/float/str/bool, ('seq', kind) or a struct class."""
    if typing.get_origin(annotation) is typing.Annotated:
        base = typing.get_args(annotation)[0]
        if typing.get_origin(base) in (list, collections.abc.Sequence):
            return ("seq", _field_kind(typing.get_args(base)[0]))
        return base
    return annotation


def _hints(cls):
    return typing.get_type_hints(cls, include_extras=True)


def to_dict(msg):
    out = {}
    hints = _hints(type(msg))
    for f in fields(msg):
        out[f.name] = _value_to_plain(_field_kind(hints[f.name]), getattr(msg, f.name))
    return out


def _value_to_plain(kind, value):
    if isinstance(kind, tuple):
        return [_value_to_plain(kind[1], v) for v in value]
    if isinstance(kind, type) and issubclass(kind, IdlStruct):
        return to_dict(value)
    if kind is float:
        return float(value)
    return value


def from_dict(cls, data):
    """Build a message from a dict; missing keys take the ROS default, unknown keys are an error."""
    hints = _hints(cls)
    names = {f.name for f in fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"{cls.__name__}: unknown field(s) {sorted(unknown)}")
    kwargs = {}
    for name in names:
        if name in data:
            kwargs[name] = _value_from_plain(_field_kind(hints[name]), data[name])
    return cls(**kwargs)


def _value_from_plain(kind, value):
    if isinstance(kind, tuple):
        return [_value_from_plain(kind[1], v) for v in value]
    if isinstance(kind, type) and issubclass(kind, IdlStruct):
        return from_dict(kind, value)
    if kind is float:
        # JSON has no NaN/inf; null stands for NaN so outputs stay parseable.
        return math.nan if value is None else float(value)
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"expected integer, got {value!r}")
        return value
    if kind is bool:
        if not isinstance(value, bool):
            raise ValueError(f"expected bool, got {value!r}")
        return value
    if kind is str:
        if not isinstance(value, str):
            raise ValueError(f"expected string, got {value!r}")
        return value
    return value


def json_safe(value):
    """Replace non-finite floats (which strict JSON parsers reject) by None, recursively."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


def float_bits(x):
    """Bit pattern of a double, so comparisons are exact (-0.0 != 0.0, NaN == same NaN)."""
    return struct.unpack("<Q", struct.pack("<d", x))[0]


# --- QoS, topics, time ----------------------------------------------------------

def ros_qos(depth=100):
    """The QoS ros2-client uses for ordinary topics here: Reliable, KeepLast(depth), Volatile.

    DataRepresentation is pinned to XCDR1 (plain CDR, encapsulation 0x0001):
    ROS 2 and ros2-client only speak that.  Our final, optional-free types
    already default to it in cyclonedds 11, but pinning keeps it so.
    """
    return Qos(
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
        Policy.History.KeepLast(depth),
        Policy.Durability.Volatile,
        Policy.DataRepresentation(use_cdrv0_representation=True),
    )


def dds_topic_name(ros_name):
    """ROS topic `/joint_states` travels as DDS topic `rt/joint_states`."""
    return "rt/" + ros_name.lstrip("/")


def participant(domain=0):
    return DomainParticipant(domain)


def make_writer(dp, ros_name, msg_type, depth=100):
    topic = Topic(dp, dds_topic_name(ros_name), msg_type, qos=ros_qos(depth))
    return DataWriter(dp, topic, qos=ros_qos(depth))


def make_reader(dp, ros_name, msg_type, depth=100):
    topic = Topic(dp, dds_topic_name(ros_name), msg_type, qos=ros_qos(depth))
    return DataReader(dp, topic, qos=ros_qos(depth))


def take_all(reader, batch=256):
    """All valid samples currently queued (drops the invalid/metadata-only ones)."""
    out = []
    while True:
        got = reader.take(batch)
        out.extend(s for s in got if isinstance(s, reader.topic.data_type))
        if len(got) < batch:
            return out


def now_stamp():
    """CLOCK_REALTIME as builtin_interfaces/Time."""
    ns = time.clock_gettime_ns(time.CLOCK_REALTIME)
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def wait_matched(writer, count=1, timeout=10.0):
    """Block until `writer` has `count` matched readers or `timeout` s pass; returns the count."""
    deadline = time.monotonic() + timeout
    while True:
        n = writer.get_publication_matched_status().current_count
        if n >= count or time.monotonic() >= deadline:
            return n
        time.sleep(0.01)


def sleep_until(deadline, spin=0.0005):
    """Wait for a time.perf_counter() deadline: sleep most of it, spin the last `spin` s.

    The spin yields (sleep(0)) so a ReceiverThread still gets the GIL.
    """
    while True:
        remaining = deadline - time.perf_counter()
        if remaining <= 0:
            return
        time.sleep(remaining - spin if remaining > spin else 0)


class ReceiverThread(threading.Thread):
    """Takes samples from several readers as they arrive and hands each to
    `on_sample(name, sample, recv_realtime_ns)`.

    Blocking on a WaitSet (the C call drops the GIL) stamps receive times far
    more tightly than polling from a periodic loop would.
    """

    def __init__(self, dp, readers, on_sample):
        super().__init__(daemon=True)
        self._readers = readers
        self._on_sample = on_sample
        self._halt = threading.Event()
        self._waitset = WaitSet(dp)
        mask = SampleState.Any | ViewState.Any | InstanceState.Any
        self._conditions = []
        for reader in readers.values():
            cond = ReadCondition(reader, mask)
            self._waitset.attach(cond)
            self._conditions.append(cond)

    def run(self):
        while not self._halt.is_set():
            self._waitset.wait(duration(milliseconds=50))
            for name, reader in self._readers.items():
                samples = take_all(reader)
                if samples:
                    now = time.clock_gettime_ns(time.CLOCK_REALTIME)
                    for s in samples:
                        self._on_sample(name, s, now)

    def stop(self):
        self._halt.set()
        self.join()
