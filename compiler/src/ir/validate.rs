//! Whole-model checks that no single declaration can make: loops of connections with no
//! delay between nodes (they have no step order), outputs nothing drives, inputs nothing
//! reads.

use super::{Model, NodeKind, ObjRef, Port, Synapse, Target};
use crate::diag::{Diagnostic, Diagnostics};
use std::collections::HashMap;

pub fn validate(m: &Model, diags: &mut Diagnostics) {
    zero_delay_cycles(m, diags);
    unconnected_ports(m, diags);
}

/// Nodes pass values on within a step, so a cycle of node → node connections without a
/// synapse or delay has no order to compute it in. Through an ensemble or a synapse a
/// cycle is a recurrence and fine.
fn zero_delay_cycles(m: &Model, diags: &mut Diagnostics) {
    let mut edges: HashMap<usize, Vec<(usize, usize)>> = HashMap::new();
    for (cid, c) in m.connections.iter() {
        let (ObjRef::Node(a), Target::Object(post)) = (c.pre.obj, &c.post) else { continue };
        let ObjRef::Node(b) = post.obj else { continue };
        if c.synapse == Synapse::None && c.delay_steps == 0 && post.port == Port::Value {
            edges.entry(a.index()).or_default().push((b.index(), cid.index()));
        }
    }
    // Iterative DFS with colours: 0 unseen, 1 on the stack, 2 done.
    let mut colour = vec![0u8; m.nodes.len()];
    for start in 0..m.nodes.len() {
        if colour[start] != 0 {
            continue;
        }
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        colour[start] = 1;
        while let Some(&mut (n, ref mut next)) = stack.last_mut() {
            let out = edges.get(&n).map(Vec::as_slice).unwrap_or(&[]);
            if *next < out.len() {
                let (to, conn) = out[*next];
                *next += 1;
                match colour[to] {
                    0 => {
                        colour[to] = 1;
                        stack.push((to, 0));
                    }
                    1 => {
                        let c = &m.connections[super::Id::new(conn)];
                        diags.push(
                            Diagnostic::error("E0701", "connections between nodes form a loop with no delay")
                                .at(c.span, "closes the loop")
                                .note(format!("the loop runs through `{}`", m.nodes[super::Id::new(to)].path))
                                .help("give one connection in the loop a `synapse` or a `delay`"),
                        );
                        return;
                    }
                    _ => {}
                }
            } else {
                colour[n] = 2;
                stack.pop();
            }
        }
    }
}

fn unconnected_ports(m: &Model, diags: &mut Diagnostics) {
    let mut read = vec![false; m.nodes.len()];
    let mut written = vec![false; m.nodes.len()];
    for c in m.connections.values() {
        if let ObjRef::Node(n) = c.pre.obj {
            read[n.index()] = true;
        }
        if let Target::Object(e) = &c.post {
            if let ObjRef::Node(n) = e.obj {
                written[n.index()] = true;
            }
        }
    }
    for p in &m.probes {
        if let ObjRef::Node(n) = p.obj {
            read[n.index()] = true;
        }
    }
    for (id, n) in m.nodes.iter() {
        match n.kind {
            NodeKind::Input { .. } if !read[id.index()] => diags.push(
                Diagnostic::warning("W0001", format!("input `{}` is never used", n.path))
                    .at(n.span, "nothing reads it"),
            ),
            NodeKind::Output { .. } if !written[id.index()] => diags.push(
                Diagnostic::warning("W0002", format!("output `{}` is never driven", n.path))
                    .at(n.span, "it will always be 0"),
            ),
            _ => {}
        }
    }
}
