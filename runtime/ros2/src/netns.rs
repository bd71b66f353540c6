//! The guard against sending DDS traffic on the machine's own network: RustDDS sends
//! discovery multicast on every interface, so tests and demos run in a private network
//! namespace with only loopback, and the node refuses to start elsewhere unless told.

/// Network interfaces other than loopback in this process's network namespace. Read
/// from /proc/self/net/dev: /sys/class/net keeps showing the host's interfaces after
/// `unshare --net` unless sysfs is remounted. Unreadable counts as unsafe.
pub fn foreign_interfaces() -> Vec<String> {
    match std::fs::read_to_string("/proc/self/net/dev") {
        Ok(text) => interfaces(&text).into_iter().filter(|n| n != "lo").collect(),
        Err(e) => vec![format!("(cannot read /proc/self/net/dev: {e})")],
    }
}

/// Interface names of a /proc/net/dev listing (two header lines, then `name: counters`).
fn interfaces(text: &str) -> Vec<String> {
    text.lines().skip(2).filter_map(|l| l.split_once(':')).map(|(n, _)| n.trim().to_string()).collect()
}

/// Ok when only loopback is present; else why the node will not start.
pub fn check_loopback_only() -> Result<(), String> {
    let others = foreign_interfaces();
    if others.is_empty() {
        return Ok(());
    }
    Err(format!(
        "network interfaces other than loopback are present ({}): DDS discovery would reach them. \
         Run inside a private namespace (`unshare --net sh -c 'ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && …'`) \
         or pass --allow-network on a robot's own network",
        others.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    #[test]
    fn parses_proc_net_dev() {
        let text = "Inter-|   Receive\n face |bytes\n    lo: 0 0 0\n  eth0: 1 2 3\n";
        assert_eq!(super::interfaces(text), ["lo", "eth0"]);
    }
}
