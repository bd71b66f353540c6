"""Network-namespace guard and Cyclone DDS configuration shared by every script here.

Import this (directly or through ros_msgs) before cyclonedds: it refuses to run
unless the process sits in a network namespace whose only interface is `lo`,
and it points Cyclone at `lo` with multicast enabled.

Why two interface sources: `/sys/class/net` shows the interfaces of the
namespace that *mounted* sysfs, so after a plain `unshare --net` it still lists
the host's eth0.  The kernel's per-process view (`/proc/self/net/dev`) is the
authority for where our sockets go, so we refuse if it has anything but `lo`.
(A `/sys/class/net` listing extra interfaces is then known to be a stale
mount from the parent namespace and is reported, not trusted.)  Run through
`netns_run.sh`, which also remounts sysfs, to make both views show only `lo`.
"""

import os
import sys

EXIT_NOT_ISOLATED = 3

# Cyclone picks a non-loopback interface by default and treats loopback as
# unable to multicast; in a lo-only namespace we pin lo and force multicast so
# SPDP (239.255.0.1:7400, which RustDDS also uses) works.  The unicast peer
# 127.0.0.1 lets Cyclone also send SPDP to the well-known unicast ports of
# participant indices 0..MaxAutoParticipantIndex, in case a peer's multicast
# receive on lo is broken.
DEFAULT_CYCLONEDDS_URI = (
    "<CycloneDDS><Domain id=\"any\">"
    "<General>"
    "<Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces>"
    "<AllowMulticast>true</AllowMulticast>"
    "</General>"
    "<Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery>"
    "</Domain></CycloneDDS>"
)


def _kernel_interfaces():
    names = []
    with open("/proc/self/net/dev", encoding="ascii") as f:
        for line in f.readlines()[2:]:
            name = line.split(":", 1)[0].strip()
            if name:
                names.append(name)
    return sorted(names)


def _sysfs_interfaces():
    try:
        return sorted(os.listdir("/sys/class/net"))
    except OSError:
        return []


def ensure_isolated():
    """Exit with code 3 unless only `lo` is reachable from this process."""
    kernel = _kernel_interfaces()
    sysfs = _sysfs_interfaces()
    if [n for n in kernel if n != "lo"]:
        sys.stderr.write(
            "refusing to start DDS: this process can reach network interfaces other than lo "
            f"(kernel view: {kernel}, /sys/class/net: {sysfs}).\n"
            "Run inside a private network namespace, e.g.\n"
            "  tests/ros2/netns_run.sh python3 tests/ros2/<script>.py ...\n"
            "or\n"
            "  unshare --net bash -c 'ip link set lo up && ip link set lo multicast on && "
            "ip route add 224.0.0.0/4 dev lo && python3 tests/ros2/<script>.py ...'\n"
        )
        sys.exit(EXIT_NOT_ISOLATED)
    if "lo" not in kernel:
        sys.stderr.write("refusing to start DDS: no lo interface in this namespace\n")
        sys.exit(EXIT_NOT_ISOLATED)


def prepare():
    """Guard, then configure Cyclone unless the caller configured it already."""
    ensure_isolated()
    os.environ.setdefault("CYCLONEDDS_URI", DEFAULT_CYCLONEDDS_URI)
