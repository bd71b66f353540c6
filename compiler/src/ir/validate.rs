//! Whole-model checks that no single declaration can make: loops of connections with no
//! delay between nodes (they have no step order), outputs nothing drives, inputs nothing
//! reads.

use super::{Graph, Model, NodeKind, ObjRef};
use crate::diag::{Diagnostic, Diagnostics};

/// Check the whole model and return its [`Graph`], the analysis later stages read.
pub fn validate(m: &Model, diags: &mut Diagnostics) -> Graph {
    let graph = Graph::new(m);
    zero_delay_cycles(m, &graph, diags);
    unconnected_ports(m, &graph, diags);
    rust_field_names(m, diags);
    graph
}

/// Inputs (and outputs) become fields of the generated `Inputs` (`Outputs`) struct: two
/// whose names give one identifier (`Go` and `go`) would make a crate rustc rejects.
fn rust_field_names(m: &Model, diags: &mut Diagnostics) {
    for outputs in [false, true] {
        let mut fields: std::collections::HashMap<String, &super::Node> = std::collections::HashMap::new();
        for (_, n) in m.nodes.iter() {
            if !matches!((&n.kind, outputs), (NodeKind::Input { .. }, false) | (NodeKind::Output { .. }, true)) {
                continue;
            }
            let field = super::names::rust_ident(&n.path);
            if let Some(first) = fields.insert(field.clone(), n) {
                let kind = if outputs { "output" } else { "input" };
                diags.push(
                    Diagnostic::error(
                        "E0302",
                        format!(
                            "{kind}s `{}` and `{}` both become the field `{field}` of the generated crate",
                            first.path, n.path
                        ),
                    )
                    .at(n.span, "second")
                    .also(first.span, "first")
                    .help("rename one of them"),
                );
                fields.insert(field, first);
            }
        }
    }
}

/// A connection without synapse or delay passes its value on within the step, so a cycle
/// of them (through nodes, ensembles or populations, or an object onto itself) has no
/// order to compute it in; Nengo refuses such cycles too. A synapse or delay anywhere on
/// the cycle makes it a recurrence, which is fine.
fn zero_delay_cycles(m: &Model, graph: &Graph, diags: &mut Diagnostics) {
    if let Some((span, through)) = graph.instant_cycle() {
        diags.push(
            Diagnostic::error("E0701", "connections form a loop with no synapse or delay")
                .at(span, "closes the loop")
                .note(format!("the loop runs through `{}`", m.obj_path(through)))
                .help("give one connection in the loop a `synapse` or a `delay`"),
        );
    }
}

fn unconnected_ports(m: &Model, graph: &Graph, diags: &mut Diagnostics) {
    let probed: std::collections::HashSet<ObjRef> = m.probes.iter().map(|p| p.obj).collect();
    // An input that only holds a training step's targets is read by that step.
    let targets: Vec<ObjRef> = m
        .trainings
        .iter()
        .filter_map(|t| match t.kind {
            crate::ir::TrainingKind::Decoders { targets, .. }
            | crate::ir::TrainingKind::MotorPrimitives { targets, .. }
            | crate::ir::TrainingKind::Fit { method: crate::ir::FitMethod::Regression { targets, .. }, .. } => {
                Some(ObjRef::Node(targets))
            }
            _ => None,
        })
        .collect();
    for (id, n) in m.nodes.iter() {
        let obj = ObjRef::Node(id);
        match n.kind {
            NodeKind::Input { .. }
                if graph.outgoing(obj).is_empty() && !probed.contains(&obj) && !targets.contains(&obj) =>
            {
                diags.push(
                    Diagnostic::warning("W0001", format!("input `{}` is never used", n.path))
                        .at(n.span, "nothing reads it"),
                )
            }
            NodeKind::Output { .. } if graph.incoming(obj).is_empty() => diags.push(
                Diagnostic::warning("W0002", format!("output `{}` is never driven", n.path))
                    .at(n.span, "it will always be 0"),
            ),
            _ => {}
        }
    }
}
