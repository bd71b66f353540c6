#!/usr/bin/env bash
# Run a command in a fresh network namespace that has only loopback (with
# multicast), plus a private mount namespace so /sys/class/net shows that
# namespace and not the host's.  Needs root (or CAP_SYS_ADMIN).
#   tests/ros2/netns_run.sh python3 tests/ros2/conformance.py --role py
#   tests/ros2/netns_run.sh bash -c 'python3 a.py & python3 b.py; wait'
set -euo pipefail
if [ "$#" -eq 0 ]; then
    echo "usage: $0 COMMAND [ARGS...]" >&2
    exit 2
fi
exec unshare --net --mount --propagation private bash -c '
    set -e
    mount -t sysfs sysfs /sys
    ip link set lo up
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
    exec "$@"
' netns_run "$@"
