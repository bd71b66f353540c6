//! The generated crate's own documentation (its `//!` lines): what the model is, its
//! sizes, every input and output with its table rows and attributes, every parameter
//! with its range, the probes, and a usage example that runs as a doctest.

use super::plan::io_field;
use super::{ident_from, unique_idents, Report};
use crate::ir::{Model, NodeKind};

/// `//!` lines for the crate root of `crate_name` (the Rust name, `softgrasp_adaptive`).
pub fn crate_doc(m: &Model, report: &Report, crate_name: &str) -> Vec<String> {
    let mut d = Vec::new();
    d.push(format!(
        "{} neurons ({} objects dropped: they reach no output or probe); state {} bytes, \
         constants {} bytes; one `step()` is `DT` = {} s of network time.",
        report.neurons,
        report.dropped_objects.len(),
        report.state_bytes,
        report.constant_bytes,
        m.dt
    ));
    let io = |outputs: bool| {
        let mut rows = Vec::new();
        for (id, n) in m.nodes.iter() {
            let (labels, meta) = match (&n.kind, outputs) {
                (NodeKind::Input { labels, meta }, false) | (NodeKind::Output { labels, meta }, true) => (labels, meta),
                _ => continue,
            };
            let field = io_field(m, id);
            let rows_text = match labels {
                Some(l) => format!("{} (`{}_ROWS`)", cell(&l.join(", ")), field.to_uppercase()),
                None => "—".into(),
            };
            let attrs: Vec<String> = meta.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            rows.push(format!("| `{field}` | {} | {rows_text} | {} |", n.size_out, cell(&attrs.join("; "))));
        }
        rows
    };
    for (outputs, title) in [
        (false, "Inputs: `Network::inputs`, set before each `step()`"),
        (true, "Outputs: `Network::outputs`, read after each `step()`"),
    ] {
        let rows = io(outputs);
        d.push(String::new());
        d.push(format!("# {title}"));
        d.push(String::new());
        if rows.is_empty() {
            d.push("None.".into());
            continue;
        }
        d.push("| field | channels | table rows (channel order) | attributes |".into());
        d.push("|---|---|---|---|".into());
        d.extend(rows);
    }
    if !m.params.is_empty() {
        d.push(String::new());
        d.push(
            "# Parameters: `Network::params`, changeable between steps (`Model::set_param` keeps them in range)".into(),
        );
        d.push(String::new());
        d.push("| field | model path | default | range |".into());
        d.push("|---|---|---|---|".into());
        let ids = unique_idents(m.params.values().map(|p| p.path.as_str()));
        for (p, id) in m.params.values().zip(ids) {
            let unit = match p.unit {
                1 => " s",
                -1 => " Hz",
                _ => "",
            };
            let bound = |b: Option<f64>| b.map_or("unbounded".to_string(), |x| format!("{x}{unit}"));
            let range = format!("{} … {}", bound(p.min), bound(p.max));
            d.push(format!("| `{id}` | `{}` | {}{unit} | {range} |", cell(&p.path), p.default));
        }
    }
    if !m.probes.is_empty() {
        d.push(String::new());
        d.push("# Probes".into());
        d.push(String::new());
        d.push(
            "Each step's probe values: `probe_<name>()`, or all in `PROBE_COLUMNS` order through `probe_values`."
                .into(),
        );
        d.push(String::new());
        let mut seen = std::collections::HashSet::new();
        for p in m.probes.iter().filter(|p| seen.insert(ident_from(&p.name))) {
            d.push(format!(
                "- `probe_{}()`: {} value{} of `{}`",
                ident_from(&p.name),
                p.size,
                if p.size == 1 { "" } else { "s" },
                cell(m.obj_path(p.obj))
            ));
        }
    }
    d.push(String::new());
    d.push("# Usage".into());
    d.push(String::new());
    d.push("```".into());
    d.push(format!("let mut net = {crate_name}::Network::boxed(); // on the heap: the state is large"));
    if let Some((id, n)) = m.nodes.iter().find(|(_, n)| matches!(n.kind, NodeKind::Input { .. })) {
        d.push(format!("net.inputs.{}[0] = 0.5; // channel 0 of `{}`", io_field(m, id), n.path));
    }
    d.push("for _ in 0..10 {".into());
    d.push("    net.step(); // once per DT, in real time on a robot".into());
    d.push("}".into());
    if let Some((id, _)) = m.nodes.iter().find(|(_, n)| matches!(n.kind, NodeKind::Output { .. })) {
        d.push(format!("let out = net.outputs.{};", io_field(m, id)));
        d.push("assert!(out.iter().all(|v| v.is_finite()));".into());
    }
    d.push("assert_eq!(net.steps(), 10);".into());
    d.push("```".into());
    d
}

/// A markdown table cell: one line, `|` escaped.
fn cell(s: &str) -> String {
    s.replace('\n', " ").replace('|', "\\|")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crate_doc_lists_the_boundary_and_shows_a_step() {
        let (m, _, _) = crate::testing::built(
            "model m { dt = 1 ms }\ninput sense[2] { ros_topic = \"/s\", description = \"left|right\" }\noutput act\n\
             param gain = 2 { min = 0, max = 5 }\nensemble e { neurons = 20 }\nsense[0] -> e\ne -> act : x => x * gain\n\
             probe held = e { synapse = 10 ms }\n",
        );
        let report = Report { neurons: 20, ..Report::default() };
        let doc = crate_doc(&m, &report, "m").join("\n");
        assert!(doc.starts_with("20 neurons"), "{doc}");
        assert!(doc.contains("| `sense` | 2 | — | ros_topic = /s; description = left\\|right |"), "{doc}");
        assert!(doc.contains("| `act` | 1 | — |"), "{doc}");
        assert!(doc.contains("| `gain` | `gain` | 2 | 0 … 5 |"), "{doc}");
        assert!(doc.contains("- `probe_held()`: 1 value of `e`"), "{doc}");
        assert!(doc.contains("let mut net = m::Network::boxed();") && doc.contains("net.inputs.sense[0] = 0.5;"));
        assert!(doc.contains("let out = net.outputs.act;"), "{doc}");
        assert_eq!(cell("a|b\nc"), "a\\|b c");
    }
}
