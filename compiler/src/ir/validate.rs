//! Whole-model checks that no single declaration can make: loops of connections with no
//! delay between nodes (they have no step order), outputs nothing drives, inputs nothing
//! reads.

use super::{Model, NodeKind, ObjRef, Synapse, Target};
use crate::diag::{Diagnostic, Diagnostics};
use std::collections::HashMap;

pub fn validate(m: &Model, diags: &mut Diagnostics) {
    zero_delay_cycles(m, diags);
    unconnected_ports(m, diags);
}

/// A connection without synapse or delay passes its value on within the step, so a cycle
/// of them (through nodes, ensembles or populations, or an object onto itself) has no
/// order to compute it in; Nengo refuses such cycles too. A synapse or delay anywhere on
/// the cycle makes it a recurrence, which is fine.
fn zero_delay_cycles(m: &Model, diags: &mut Diagnostics) {
    let mut index: HashMap<ObjRef, usize> = HashMap::new();
    let objs: Vec<ObjRef> = m
        .nodes
        .iter()
        .map(|(id, _)| ObjRef::Node(id))
        .chain(m.ensembles.iter().map(|(id, _)| ObjRef::Ensemble(id)))
        .chain(m.populations.iter().map(|(id, _)| ObjRef::Population(id)))
        .collect();
    for (i, o) in objs.iter().enumerate() {
        index.insert(*o, i);
    }
    // Edges pre → post, each with the span that closes a cycle through it.
    let mut edges: Vec<Vec<(usize, crate::source::Span)>> = vec![Vec::new(); objs.len()];
    for c in m.connections.values() {
        if let Target::Object(post) = &c.post {
            if c.synapse == Synapse::None && c.delay_steps == 0 {
                edges[index[&c.pre.obj]].push((index[&post.obj], c.span));
            }
        }
    }
    for g in m.synapse_groups.values() {
        if g.synapse == Synapse::None && g.synapses.iter().all(|s| s.delay_steps == 0) && !g.synapses.is_empty() {
            edges[index[&g.pre]].push((index[&g.post], g.span));
        }
    }
    // Iterative DFS with colours: 0 unseen, 1 on the stack, 2 done.
    let mut colour = vec![0u8; objs.len()];
    for start in 0..objs.len() {
        if colour[start] != 0 {
            continue;
        }
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        colour[start] = 1;
        while let Some(&mut (n, ref mut next)) = stack.last_mut() {
            if *next < edges[n].len() {
                let (to, span) = edges[n][*next];
                *next += 1;
                match colour[to] {
                    0 => {
                        colour[to] = 1;
                        stack.push((to, 0));
                    }
                    1 => {
                        diags.push(
                            Diagnostic::error("E0701", "connections form a loop with no synapse or delay")
                                .at(span, "closes the loop")
                                .note(format!("the loop runs through `{}`", m.obj_path(objs[to])))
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
