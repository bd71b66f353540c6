//! `snnc graph`: the model as a Graphviz DOT diagram, drawn from the checked IR.
//!
//! Groups and template instances (`net`) become `subgraph cluster_…` clusters, nested as
//! in the model; ensembles, populations and nodes become boxes; connections and synapse
//! groups become arrows labelled with their function or transform and their synapse.
//!
//! Table-driven repetitions (`ensemble finger[p]`, `net contact[c]`, `group
//! primitive[k]`, connections made in `for` loops) are drawn once and marked `×N`, unless
//! [`Options::expand`] is set: every path is taken with the keys inside `[…]` dropped
//! (`reflexes.contact[thumb].inter` → `reflexes.contact[…].inter`), objects and
//! sub-networks whose paths then agree are one box or one cluster, and connections of
//! the same kind between the same boxes are one arrow.
//!
//! The text depends only on the model: clusters, boxes and arrows are written in IR
//! (arena) order, labels name only things of the model (never a file path), and every
//! label and identifier is escaped as a DOT quoted string.

use crate::ir::expr::ScalarOp;
use crate::ir::{
    Builtin, Connection, Filter, Function, Graph, Model, NodeKind, ObjRef, Port, ScalarExpr, Synapse, Target, Transform,
};
use std::collections::HashMap;
use std::fmt::Write;

/// Longest label line, in characters, before it is cut with `…`.
pub const MAX_LABEL: usize = 40;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// Draw every instance of a table-driven repetition instead of one marked `×N`.
    pub expand: bool,
}

/// The diagram of `m` as DOT text.
pub fn dot(m: &Model, g: &Graph, opts: Options) -> String {
    Drawing::new(m, g, opts).render()
}

/// The legend, written as a comment at the top of every diagram.
const LEGEND: &str = "\
// Legend
//   cluster (rounded)         group; a template instance is labelled `name : template`
//   blue rounded box          ensemble: name, neurons, dimensions
//   orange box                population (explicit spiking neurons): name, neurons, grid
//   green box                 model input, with its size
//   yellow box                model output, with its size
//   dashed box                template port (passes its input through)
//   grey box                  node computing a function or filters: size_in -> size_out
//   arrow                     connection: function (x => …) and/or transform (× gain),
//                             synapse (τ = lowpass time constant, α = alpha synapse)
//   red arrow, tee head       inhibition: negative transform into neurons (.neurons)
//   blue bold arrow           PES-learned connection (η = learning rate; online, or
//                             trained offline by a `train` step)
//   blue dashed, diamond      error signal of a PES connection, drawn into its post object
//   purple arrow              synapse rule between populations (count of synapses)
//   ×N                        N instances of a table-driven repetition drawn as one
//                             (`snnc graph --expand` draws each)
";

/// A box: one object, or (collapsed) every object whose path agrees with its key.
struct Boxed {
    key: String,
    /// Objects drawn by this box, in IR order.
    members: Vec<ObjRef>,
}

/// A cluster: a sub-network, or (collapsed) every instance of one.
struct Cluster {
    key: String,
    template: Option<String>,
    /// Distinct keys in the last `[…]` of the members' paths.
    instances: Vec<String>,
    children: Vec<usize>,
    boxes: Vec<usize>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum EdgeKind {
    Normal,
    /// Into neurons with a negative transform (or only negative synapse weights).
    Inhibitory,
    /// A PES-learned connection.
    Learned,
    /// The error signal of a PES connection, drawn into that connection's post object.
    Error,
    /// A synapse rule between populations.
    Synapses,
}

struct Edge {
    from: usize,
    to: usize,
    kind: EdgeKind,
    /// Label lines of each instance, in IR order.
    labels: Vec<Vec<String>>,
}

struct Drawing<'a> {
    m: &'a Model,
    g: &'a Graph,
    opts: Options,
    clusters: Vec<Cluster>,
    boxes: Vec<Boxed>,
    /// Box of each object, by the graph's dense slot.
    box_of: Vec<usize>,
    edges: Vec<Edge>,
}

impl<'a> Drawing<'a> {
    fn new(m: &'a Model, g: &'a Graph, opts: Options) -> Drawing<'a> {
        let mut d =
            Drawing { m, g, opts, clusters: Vec::new(), boxes: Vec::new(), box_of: Vec::new(), edges: Vec::new() };
        let subnet_cluster = d.collect_clusters();
        d.collect_boxes(&subnet_cluster);
        d.collect_edges();
        d
    }

    fn key(&self, path: &str) -> String {
        if self.opts.expand {
            path.to_string()
        } else {
            collapse(path)
        }
    }

    /// The cluster tree; returns the cluster of each sub-network.
    fn collect_clusters(&mut self) -> Vec<usize> {
        let mut by_key: HashMap<String, usize> = HashMap::new();
        let mut of_subnet: Vec<usize> = Vec::with_capacity(self.m.subnets.len());
        for s in self.m.subnets.values() {
            let c = match s.parent {
                // The root is the top-level graph.
                None => {
                    self.clusters.push(Cluster {
                        key: String::new(),
                        template: None,
                        instances: Vec::new(),
                        children: Vec::new(),
                        boxes: Vec::new(),
                    });
                    self.clusters.len() - 1
                }
                Some(parent) => {
                    let key = self.key(&s.path);
                    match by_key.get(&key) {
                        Some(&c) => c,
                        None => {
                            let c = self.clusters.len();
                            let parent = of_subnet[parent.index()];
                            self.clusters.push(Cluster {
                                key: key.clone(),
                                template: s.template.clone(),
                                instances: Vec::new(),
                                children: Vec::new(),
                                boxes: Vec::new(),
                            });
                            self.clusters[parent].children.push(c);
                            by_key.insert(key, c);
                            c
                        }
                    }
                }
            };
            if let Some(k) = last_keys(&s.path) {
                if !self.clusters[c].instances.iter().any(|i| i == k) {
                    self.clusters[c].instances.push(k.to_string());
                }
            }
            of_subnet.push(c);
        }
        of_subnet
    }

    fn collect_boxes(&mut self, subnet_cluster: &[usize]) {
        self.box_of = vec![usize::MAX; self.g.objects()];
        let mut by_key: HashMap<String, usize> = HashMap::new();
        let objects = (0..self.g.objects()).map(|slot| self.g.object(slot));
        for obj in objects {
            let key = self.key(self.m.obj_path(obj));
            let b = match by_key.get(&key) {
                Some(&b) => b,
                None => {
                    let b = self.boxes.len();
                    self.boxes.push(Boxed { key: key.clone(), members: Vec::new() });
                    self.clusters[subnet_cluster[self.m.obj_subnet(obj).index()]].boxes.push(b);
                    by_key.insert(key, b);
                    b
                }
            };
            self.boxes[b].members.push(obj);
            self.box_of[self.g.slot(obj)] = b;
        }
    }

    fn collect_edges(&mut self) {
        // Collapsed: one arrow per kind and label shape (the label with its numbers
        // masked) between two boxes; expanded: one arrow per connection.
        type Key = (usize, usize, EdgeKind, Vec<String>, usize);
        let expand = self.opts.expand;
        let mut by_key: HashMap<Key, usize> = HashMap::new();
        let mut edges: Vec<Edge> = Vec::new();
        let mut add = |from: usize, to: usize, kind: EdgeKind, label: Vec<String>| {
            let shape = label.iter().map(|l| mask(l).0).collect();
            let key = (from, to, kind, shape, if expand { edges.len() } else { 0 });
            match by_key.get(&key) {
                Some(&e) => edges[e].labels.push(label),
                None => {
                    by_key.insert(key, edges.len());
                    edges.push(Edge { from, to, kind, labels: vec![label] });
                }
            }
        };
        for (id, c) in self.m.connections.iter() {
            let from = self.box_of[self.g.slot(c.pre.obj)];
            let (to, kind, label) = match &c.post {
                Target::Object(e) => {
                    let kind = if c.learning.is_some() {
                        EdgeKind::Learned
                    } else if e.port == Port::Neurons && is_negative(&c.transform) {
                        EdgeKind::Inhibitory
                    } else {
                        EdgeKind::Normal
                    };
                    let mut label = self.connection_label(c);
                    if let Some(p) = &c.learning {
                        let mut pes = format!("PES η={}", num(p.rate));
                        if let Some(r) = p.rate_param {
                            let _ = write!(pes, " ({})", last_segment(&self.key(&self.m.params[r].path)));
                        }
                        pes.push_str(if p.online { ", online" } else { ", trained" });
                        let errors = self.g.errors(id).len();
                        if errors != 1 {
                            let _ = write!(pes, ", {errors} errors");
                        }
                        label.insert(0, pes);
                    }
                    (self.box_of[self.g.slot(e.obj)], kind, label)
                }
                Target::Learning { connection, .. } => {
                    let learned = &self.m.connections[*connection];
                    let Target::Object(e) = &learned.post else { continue };
                    let name = self.key(&learned.path);
                    // A `conn name = …` label is a plain name; an unnamed connection's
                    // path is `pre -> post`.
                    let name = if name.contains(" -> ") { name } else { last_segment(&name).to_string() };
                    let mut label = vec![format!("error of {name}")];
                    label.extend(self.connection_label(c));
                    (self.box_of[self.g.slot(e.obj)], EdgeKind::Error, label)
                }
            };
            add(from, to, kind, label);
        }
        for s in self.m.synapse_groups.values() {
            let from = self.box_of[self.g.slot(s.pre)];
            let to = self.box_of[self.g.slot(s.post)];
            let kind = if s.synapses.iter().all(|y| y.weight <= 0.0) && s.synapses.iter().any(|y| y.weight < 0.0) {
                EdgeKind::Inhibitory
            } else {
                EdgeKind::Synapses
            };
            let mut label = vec![format!("{} synapses", s.synapses.len())];
            let delays = s.synapses.iter().map(|y| y.delay_steps).max().unwrap_or(0);
            label.extend(synapse_label(s.synapse, delays as usize, self.m.dt));
            add(from, to, kind, label);
        }
        self.edges = edges;
    }

    /// The function, then the transform (and the neurons it reaches), then the synapse
    /// and delay: one line each, where there is something to say.
    fn connection_label(&self, c: &Connection) -> Vec<String> {
        let mut lines = Vec::new();
        // Populations have only neurons; `.neurons` says something of ensembles and nodes.
        let neurons_of = |obj: ObjRef, port: Port| port == Port::Neurons && !matches!(obj, ObjRef::Population(_));
        let mut first = String::new();
        if neurons_of(c.pre.obj, c.pre.port) {
            first.push_str(".neurons");
        }
        if let Some(f) = &c.function {
            if !first.is_empty() {
                first.push(' ');
            }
            first.push_str(&self.function_label("x", f));
        }
        if !first.is_empty() {
            lines.push(first);
        }
        let mut second = transform_label(&c.transform).unwrap_or_default();
        if let Some(p) = c.gain_param {
            let _ = write!(second, " · {}", last_segment(&self.key(&self.m.params[p].path)));
        }
        if let Target::Object(e) = &c.post {
            if neurons_of(e.obj, e.port) {
                second.push_str(" → .neurons");
            }
        }
        let second = second.trim();
        if !second.is_empty() {
            lines.push(second.to_string());
        }
        lines.extend(synapse_label(c.synapse, c.delay_steps, self.m.dt));
        lines
    }

    fn function_label(&self, var: &str, f: &Function) -> String {
        let p = Printer { m: self.m, var, size_in: f.size_in, key: |p: &str| self.key(p) };
        let identity = f.size_in == f.outputs.len()
            && f.outputs.iter().enumerate().all(|(i, e)| matches!(e, ScalarExpr::Input { index } if *index == i));
        if identity && f.size_in > 0 {
            return format!("{var} => {var}");
        }
        let body = match f.outputs.as_slice() {
            [one] => p.expr(one, 0),
            many => format!("[{}]", many.iter().map(|e| p.expr(e, 0)).collect::<Vec<_>>().join(", ")),
        };
        format!("{var} => {body}")
    }

    fn box_label(&self, b: &Boxed) -> Vec<String> {
        let first = b.members[0];
        let mut name = last_segment(&b.key).to_string();
        if !self.opts.expand && b.key.ends_with(']') {
            let mut keys: Vec<&str> = Vec::new();
            for &o in &b.members {
                if let Some(k) = last_keys(self.m.obj_path(o)) {
                    if !keys.contains(&k) {
                        keys.push(k);
                    }
                }
            }
            let _ = write!(name, " ×{}", keys.len());
        }
        let sizes = |f: &dyn Fn(ObjRef) -> usize| -> String {
            let lo = b.members.iter().map(|&o| f(o)).min().unwrap_or(0);
            let hi = b.members.iter().map(|&o| f(o)).max().unwrap_or(0);
            if lo == hi {
                lo.to_string()
            } else {
                format!("{lo}–{hi}")
            }
        };
        let m = self.m;
        let detail = match first {
            ObjRef::Ensemble(_) => {
                let dims = sizes(&|o| m.value_size(o));
                format!("{} neurons, {dims}-D", sizes(&|o| m.neuron_count(o)))
            }
            ObjRef::Population(id) => {
                let p = &m.populations[id];
                let shape = if p.shape.len() > 1 {
                    format!(" ({})", p.shape.iter().map(|s| s.to_string()).collect::<Vec<_>>().join("×"))
                } else {
                    String::new()
                };
                format!("{} neurons{shape}", sizes(&|o| m.neuron_count(o)))
            }
            ObjRef::Node(id) => {
                let size_in = sizes(&|o| m.input_size(o));
                let size_out = sizes(&|o| m.value_size(o));
                match &m.nodes[id].kind {
                    NodeKind::Input { .. } => format!("input [{size_out}]"),
                    NodeKind::Output { .. } => format!("output [{size_in}]"),
                    NodeKind::Passthrough => format!("port [{size_out}]"),
                    NodeKind::Function { .. } => {
                        let labels: Vec<Vec<String>> = b
                            .members
                            .iter()
                            .map(|&o| match o {
                                ObjRef::Node(id) => match &m.nodes[id].kind {
                                    NodeKind::Function { function } => {
                                        let var = if function.uses_input() { "x" } else { "t" };
                                        vec![self.function_label(var, function)]
                                    }
                                    _ => Vec::new(),
                                },
                                _ => Vec::new(),
                            })
                            .collect();
                        let mut lines = vec![name];
                        lines.extend(merge_labels(&labels));
                        lines.push(format!("{size_in} → {size_out}"));
                        return lines;
                    }
                    NodeKind::Filters { chain, stride } => {
                        let names: Vec<&str> = chain.iter().map(filter_name).collect();
                        let mut lines = vec![name, names.join(", "), format!("{size_in} → {size_out}")];
                        if *stride > 1 {
                            lines.push(format!("every {stride} steps"));
                        }
                        return lines;
                    }
                }
            }
        };
        vec![name, detail]
    }

    fn render(&self) -> String {
        let mut s = String::new();
        let how = if self.opts.expand {
            "every instance drawn"
        } else {
            "repetitions collapsed; `snnc graph --expand` draws every instance"
        };
        let _ = writeln!(s, "// snnc graph: model {} ({how})", self.m.name);
        s.push_str(LEGEND);
        let _ = writeln!(s, "digraph {} {{", quote(&self.m.name));
        s.push_str(
            "    graph [rankdir=LR, compound=true, newrank=true, fontname=\"Helvetica\", fontsize=12, labelloc=t];\n",
        );
        let _ = writeln!(s, "    label={};", quote(&format!("model {}", self.m.name)));
        s.push_str("    node [shape=box, fontname=\"Helvetica\", fontsize=10];\n");
        s.push_str("    edge [fontname=\"Helvetica\", fontsize=9];\n");
        self.render_cluster(&mut s, 0, 1);
        for e in &self.edges {
            let label = edge_label(e);
            let mut attrs = if label.is_empty() { String::new() } else { format!("label={}", quote_lines(&label)) };
            let style = edge_style(e.kind);
            attrs.push_str(if attrs.is_empty() { style.trim_start_matches(", ") } else { style });
            let attrs = if attrs.is_empty() { String::new() } else { format!(" [{attrs}]") };
            let _ = writeln!(s, "    {} -> {}{attrs};", quote(&self.boxes[e.from].key), quote(&self.boxes[e.to].key));
        }
        s.push_str("}\n");
        s
    }

    fn render_cluster(&self, s: &mut String, c: usize, depth: usize) {
        let ind = "    ".repeat(depth);
        let cl = &self.clusters[c];
        for &b in &cl.boxes {
            let bx = &self.boxes[b];
            let _ = writeln!(
                s,
                "{ind}{} [label={}{}];",
                quote(&bx.key),
                quote_lines(&self.box_label(bx)),
                self.box_style(bx)
            );
        }
        for &child in &cl.children {
            let ch = &self.clusters[child];
            let mut label = last_segment(&ch.key).to_string();
            if let Some(t) = &ch.template {
                let _ = write!(label, " : {t}");
            }
            if !self.opts.expand && ch.key.ends_with(']') {
                let _ = write!(label, " ×{}", ch.instances.len());
            }
            let _ = writeln!(s, "{ind}subgraph {} {{", quote(&format!("cluster_{}", ch.key)));
            let style = if ch.template.is_some() {
                "style=\"rounded,filled\", fillcolor=\"#f4f4f4\", color=\"#888888\""
            } else {
                "style=\"rounded,dashed\", color=\"#555555\""
            };
            let _ = writeln!(s, "{ind}    graph [label={}, {style}];", quote_lines(&[label]));
            self.render_cluster(s, child, depth + 1);
            let _ = writeln!(s, "{ind}}}");
        }
    }

    fn box_style(&self, b: &Boxed) -> String {
        let m = self.m;
        let mut style = match b.members[0] {
            ObjRef::Ensemble(_) => ", style=\"rounded,filled\", fillcolor=\"#dbe8f8\"".to_string(),
            ObjRef::Population(_) => ", style=filled, fillcolor=\"#fbe3cc\"".to_string(),
            ObjRef::Node(id) => match &m.nodes[id].kind {
                NodeKind::Input { .. } => ", style=filled, fillcolor=\"#d9f0d3\"".to_string(),
                NodeKind::Output { .. } => ", style=filled, fillcolor=\"#fff2b3\"".to_string(),
                NodeKind::Passthrough => ", style=dashed".to_string(),
                NodeKind::Function { .. } | NodeKind::Filters { .. } => {
                    ", style=filled, fillcolor=\"#eeeeee\"".to_string()
                }
            },
        };
        if let ObjRef::Node(id) = b.members[0] {
            if let NodeKind::Input { meta, .. } | NodeKind::Output { meta, .. } = &m.nodes[id].kind {
                if let Some((_, d)) = meta.iter().find(|(k, _)| k == "description") {
                    let _ = write!(style, ", tooltip={}", quote(d));
                }
            }
        }
        style
    }
}

fn edge_style(kind: EdgeKind) -> &'static str {
    match kind {
        EdgeKind::Normal => "",
        EdgeKind::Inhibitory => ", color=\"#c0392b\", fontcolor=\"#c0392b\", arrowhead=tee",
        EdgeKind::Learned => ", color=\"#1f5fbf\", fontcolor=\"#1f5fbf\", penwidth=2",
        EdgeKind::Error => ", color=\"#1f5fbf\", fontcolor=\"#1f5fbf\", style=dashed, arrowhead=odiamond",
        EdgeKind::Synapses => ", color=\"#7d3c98\", fontcolor=\"#7d3c98\"",
    }
}

/// The label of a (possibly collapsed) edge: its instances' labels merged, and `×N`.
fn edge_label(e: &Edge) -> Vec<String> {
    let mut lines = merge_labels(&e.labels);
    if e.labels.len() > 1 {
        let n = format!("×{}", e.labels.len());
        match lines.last_mut() {
            Some(l) => {
                l.push(' ');
                l.push_str(&n);
            }
            None => lines.push(n),
        }
    }
    lines
}

/// One label for several instances: lines that agree are kept; in lines of the same
/// shape (equal but for their numbers) the numbers that differ become `·`; other lines
/// say that they differ.
fn merge_labels(labels: &[Vec<String>]) -> Vec<String> {
    let Some(first) = labels.first() else { return Vec::new() };
    let n = labels.iter().map(Vec::len).max().unwrap_or(0);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let line = first.get(i);
        if labels.iter().all(|l| l.get(i) == line) {
            out.push(line.cloned().unwrap_or_default());
            continue;
        }
        let masked: Option<Vec<(String, Vec<String>)>> = labels.iter().map(|l| l.get(i).map(|s| mask(s))).collect();
        let merged = masked.and_then(|masked| {
            let (shape, nums) = &masked[0];
            if !masked.iter().all(|(s, v)| s == shape && v.len() == nums.len()) {
                return None;
            }
            let mut text = String::new();
            let mut k = 0;
            for ch in shape.chars() {
                if ch == HOLE {
                    let same = masked.iter().all(|(_, v)| v[k] == nums[k]);
                    text.push_str(if same { &nums[k] } else { "·" });
                    k += 1;
                } else {
                    text.push(ch);
                }
            }
            Some(text)
        });
        out.push(merged.unwrap_or_else(|| "(differs per instance)".to_string()));
    }
    out
}

/// Stands for a number in a masked label.
const HOLE: char = '\u{1}';

/// A label with every number replaced by [`HOLE`], and the numbers in order. A number
/// starts with a digit not preceded by a letter, digit or `_` (so `log10` and `x2` are
/// names), or with a sign that cannot be an operator, and may have a fraction and an
/// exponent.
fn mask(s: &str) -> (String, Vec<String>) {
    let chars: Vec<char> = s.chars().collect();
    let mut shape = String::with_capacity(s.len());
    let mut nums = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let after_name = i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        // A sign belongs to the number where it cannot be an operator: `-0.5`, `(-2`, `×-4`.
        let signed = c == '-'
            && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())
            && (i == 0 || matches!(chars[i - 1], ' ' | '(' | '[' | ',' | '×'));
        if (c.is_ascii_digit() && !after_name) || signed {
            let start = i;
            if signed {
                i += 1;
            }
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            if i < chars.len() && chars[i] == 'e' {
                let sign = usize::from(chars.get(i + 1) == Some(&'-'));
                if chars.get(i + 1 + sign).is_some_and(|d| d.is_ascii_digit()) {
                    i += 1 + sign;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            nums.push(chars[start..i].iter().collect());
            shape.push(HOLE);
        } else {
            shape.push(c);
            i += 1;
        }
    }
    (shape, nums)
}

/// A transform in short form; `None` for the identity.
fn transform_label(t: &Transform) -> Option<String> {
    match t {
        Transform::Scalar { value } if *value == 1.0 => None,
        Transform::Scalar { value } => Some(format!("×{}", num(*value))),
        Transform::Diagonal { values } => {
            if values.iter().all(|v| *v == values[0]) && !values.is_empty() {
                if values[0] == 1.0 {
                    None
                } else {
                    Some(format!("×{}", num(values[0])))
                }
            } else {
                Some(format!("diag[{}]", values.iter().map(|v| num(*v)).collect::<Vec<_>>().join(", ")))
            }
        }
        // Into neurons: one value broadcast to each.
        Transform::Dense { cols: 1, values, .. } if values.iter().all(|v| *v == values[0]) && values.len() > 1 => {
            Some(format!("×{}", num(values[0])))
        }
        Transform::Dense { rows, cols, values } => {
            if rows * cols <= 6 {
                let rows: Vec<String> = values
                    .chunks(*cols.max(&1))
                    .map(|r| format!("[{}]", r.iter().map(|v| num(*v)).collect::<Vec<_>>().join(", ")))
                    .collect();
                Some(format!("[{}]", rows.join(", ")))
            } else {
                Some(format!("{rows}×{cols} matrix"))
            }
        }
    }
}

/// Does the transform only subtract (every gain ≤ 0, one < 0)?
fn is_negative(t: &Transform) -> bool {
    let values: &[f64] = match t {
        Transform::Scalar { value } => std::slice::from_ref(value),
        Transform::Diagonal { values } | Transform::Dense { values, .. } => values,
    };
    values.iter().all(|v| *v <= 0.0) && values.iter().any(|v| *v < 0.0)
}

fn synapse_label(s: Synapse, delay_steps: usize, dt: f64) -> Option<String> {
    let syn = match s {
        Synapse::None => None,
        Synapse::Lowpass { tau } => Some(format!("τ={}", time(tau))),
        Synapse::Alpha { tau } => Some(format!("α τ={}", time(tau))),
    };
    let delay = (delay_steps > 0).then(|| format!("delay {}", time(delay_steps as f64 * dt)));
    match (syn, delay) {
        (None, None) => None,
        (Some(a), None) | (None, Some(a)) => Some(a),
        (Some(a), Some(b)) => Some(format!("{a}, {b}")),
    }
}

fn filter_name(f: &Filter) -> &'static str {
    match f {
        Filter::Notch { .. } => "notch",
        Filter::Highpass { .. } => "highpass",
        Filter::Lowpass { .. } => "lowpass",
        Filter::Rms { .. } => "rms",
        Filter::MovingAverage { .. } => "moving_average",
        Filter::Integrate => "integrate",
    }
}

/// A time in seconds, in ms below one second.
fn time(seconds: f64) -> String {
    if seconds.abs() < 1.0 {
        format!("{}ms", num(seconds * 1e3))
    } else {
        format!("{}s", num(seconds))
    }
}

/// A number in at most four significant digits, deterministic.
fn num(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == v.trunc() && v.abs() < 1e6 {
        return format!("{}", v as i64);
    }
    let rounded: f64 = format!("{v:.3e}").parse().unwrap_or(v);
    if rounded.abs() >= 1e-3 && rounded.abs() < 1e5 {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// Prints a scalar expression in the language's syntax.
struct Printer<'a, K: Fn(&str) -> String> {
    m: &'a Model,
    var: &'a str,
    size_in: usize,
    key: K,
}

impl<K: Fn(&str) -> String> Printer<'_, K> {
    /// `outer`: binding strength of the context; parenthesise weaker expressions.
    fn expr(&self, e: &ScalarExpr, outer: u8) -> String {
        let (text, strength) = match e {
            ScalarExpr::Const { value } => {
                let s = num(*value);
                let strength = if *value < 0.0 { 6 } else { 9 };
                (s, strength)
            }
            ScalarExpr::Input { index } => {
                if self.size_in == 1 {
                    (self.var.to_string(), 9)
                } else {
                    (format!("{}[{index}]", self.var), 9)
                }
            }
            ScalarExpr::Time => ("t".to_string(), 9),
            ScalarExpr::Param { id } => (last_segment(&(self.key)(&self.m.params[*id].path)).to_string(), 9),
            ScalarExpr::Neg { arg } => (format!("-{}", self.expr(arg, 7)), 6),
            ScalarExpr::Not { arg } => (format!("!{}", self.expr(arg, 7)), 6),
            // `x + -c` and `x + -c * y` read `x - c` and `x - c * y`.
            ScalarExpr::Binary { kind: ScalarOp::Add, lhs, rhs } if negated(rhs).is_some() => {
                let n = negated(rhs).unwrap_or(ScalarExpr::constant(0.0));
                (format!("{} - {}", self.expr(lhs, 4), self.expr(&n, 5)), 4)
            }
            ScalarExpr::Binary { kind, lhs, rhs } => {
                let (op, s) = op(*kind);
                // Left-associative, except `^`.
                let (l, r) = if *kind == ScalarOp::Pow { (s + 1, s) } else { (s, s + 1) };
                (format!("{} {op} {}", self.expr(lhs, l), self.expr(rhs, r)), s)
            }
            ScalarExpr::Call { builtin, args } => {
                let args: Vec<String> = args.iter().map(|a| self.expr(a, 0)).collect();
                (format!("{}({})", builtin_name(*builtin), args.join(", ")), 9)
            }
            ScalarExpr::Select { cond, then, otherwise } => {
                (format!("if {} then {} else {}", self.expr(cond, 0), self.expr(then, 0), self.expr(otherwise, 0)), 0)
            }
        };
        if strength < outer {
            format!("({text})")
        } else {
            text
        }
    }
}

/// `-e` without a sign, for a negative constant or a product starting with one.
fn negated(e: &ScalarExpr) -> Option<ScalarExpr> {
    match e {
        ScalarExpr::Const { value } if *value < 0.0 => Some(ScalarExpr::constant(-value)),
        ScalarExpr::Binary { kind: ScalarOp::Mul, lhs, rhs } => match lhs.as_const() {
            Some(c) if c < 0.0 => Some(ScalarExpr::Binary {
                kind: ScalarOp::Mul,
                lhs: Box::new(ScalarExpr::constant(-c)),
                rhs: rhs.clone(),
            }),
            _ => None,
        },
        _ => None,
    }
}

fn op(k: ScalarOp) -> (&'static str, u8) {
    match k {
        ScalarOp::Or => ("||", 1),
        ScalarOp::And => ("&&", 2),
        ScalarOp::Lt => ("<", 3),
        ScalarOp::Le => ("<=", 3),
        ScalarOp::Gt => (">", 3),
        ScalarOp::Ge => (">=", 3),
        ScalarOp::Eq => ("==", 3),
        ScalarOp::Ne => ("!=", 3),
        ScalarOp::Add => ("+", 4),
        ScalarOp::Sub => ("-", 4),
        ScalarOp::Mul => ("*", 5),
        ScalarOp::Div => ("/", 5),
        ScalarOp::Rem => ("%", 5),
        ScalarOp::Pow => ("^", 8),
    }
}

fn builtin_name(b: Builtin) -> &'static str {
    match b {
        Builtin::Sin => "sin",
        Builtin::Cos => "cos",
        Builtin::Tan => "tan",
        Builtin::Asin => "asin",
        Builtin::Acos => "acos",
        Builtin::Atan => "atan",
        Builtin::Atan2 => "atan2",
        Builtin::Sinh => "sinh",
        Builtin::Cosh => "cosh",
        Builtin::Tanh => "tanh",
        Builtin::Exp => "exp",
        Builtin::Ln => "ln",
        Builtin::Log10 => "log10",
        Builtin::Sqrt => "sqrt",
        Builtin::Abs => "abs",
        Builtin::Min => "min",
        Builtin::Max => "max",
        Builtin::Clamp => "clamp",
        Builtin::Floor => "floor",
        Builtin::Ceil => "ceil",
        Builtin::Round => "round",
        Builtin::Sign => "sign",
    }
}

/// The path with the keys inside every `[…]` replaced by `…`.
pub fn collapse(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut depth = 0usize;
    for ch in path.chars() {
        match ch {
            '[' => {
                if depth == 0 {
                    out.push_str("[…");
                }
                depth += 1;
            }
            ']' if depth > 0 => {
                depth -= 1;
                if depth == 0 {
                    out.push(']');
                }
            }
            _ if depth > 0 => {}
            _ => out.push(ch),
        }
    }
    out
}

/// The last dotted segment of a path (dots inside `[…]` do not split).
fn last_segment(path: &str) -> &str {
    let mut depth = 0usize;
    let mut start = 0;
    for (i, ch) in path.char_indices() {
        match ch {
            '[' => depth += 1,
            ']' => depth = depth.saturating_sub(1),
            '.' if depth == 0 => start = i + 1,
            _ => {}
        }
    }
    &path[start..]
}

/// The keys of the last segment's `[…]`, if it has one.
fn last_keys(path: &str) -> Option<&str> {
    let seg = last_segment(path);
    let open = seg.find('[')?;
    seg.strip_suffix(']').map(|s| &s[open + 1..])
}

/// A DOT quoted string.
pub fn quote(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => {}
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Label lines, each cut to [`MAX_LABEL`] characters, as one DOT quoted string (centred
/// lines, `\n` between them).
fn quote_lines(lines: &[String]) -> String {
    let cut: Vec<String> = lines.iter().map(|l| truncate(l, MAX_LABEL)).collect();
    quote(&cut.join("\n"))
}

fn truncate(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(max - 1).collect();
        t.push('…');
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checked(src: &str) -> (Model, Graph) {
        let c = crate::front::check_text(std::path::Path::new("test.snn"), src);
        let errors: String = c.diagnostics.list.iter().map(|d| crate::diag::render(d, &c.sources)).collect();
        match (c.model, c.graph) {
            (Some(m), Some(g)) => (m, g),
            _ => panic!("{errors}"),
        }
    }

    fn draw(src: &str, expand: bool) -> String {
        let (m, g) = checked(src);
        dot(&m, &g, Options { expand })
    }

    /// The brace depth at the start of the first line containing `needle`.
    fn depth_of(text: &str, needle: &str) -> usize {
        let mut depth = 0usize;
        for line in text.lines() {
            if line.contains(needle) {
                return depth;
            }
            depth += line.matches('{').count();
            depth -= line.matches('}').count();
        }
        panic!("`{needle}` not in\n{text}")
    }

    /// The lines of edges (`a -> b [...]`).
    fn edges(text: &str) -> Vec<&str> {
        text.lines().filter(|l| l.contains("\" -> \"")).collect()
    }

    const TEMPLATE: &str = "
template relay(neurons = 50) {
    input u
    output y
    ensemble e { neurons = neurons }
    u -> e
    e -> y { synapse = 10 ms }
}
";

    #[test]
    fn clusters_nest_as_in_the_model() {
        let src = format!(
            "{TEMPLATE}
model nest
input go
group outer {{
    group inner {{
        net r = relay()
        ensemble a {{ neurons = 30, dims = 2 }}
    }}
}}
go -> outer.inner.r.u
"
        );
        let d = draw(&src, false);
        assert!(d.starts_with("// snnc graph: model nest"), "{d}");
        assert!(d.contains("\ndigraph \"nest\" {\n"), "{d}");
        assert_eq!(depth_of(&d, "subgraph \"cluster_outer\" {"), 1, "{d}");
        assert_eq!(depth_of(&d, "subgraph \"cluster_outer.inner\" {"), 2, "{d}");
        assert_eq!(depth_of(&d, "subgraph \"cluster_outer.inner.r\" {"), 3, "{d}");
        assert_eq!(depth_of(&d, "\"outer.inner.r.e\" [label="), 4, "{d}");
        assert_eq!(depth_of(&d, "\"outer.inner.a\" [label=\"a\\n30 neurons, 2-D\""), 3, "{d}");
        assert_eq!(depth_of(&d, "\"go\" [label=\"go\\ninput [1]\""), 1, "{d}");
        assert!(d.contains("label=\"r : relay\""), "a template instance names its template:\n{d}");
        assert!(d.contains("\"outer.inner.r.e\" -> \"outer.inner.r.y\" [label=\"τ=10ms\"];"), "{d}");
        assert_eq!(d.matches('{').count(), d.matches('}').count());
    }

    #[test]
    fn repetitions_collapse_into_one_box_and_expand_on_request() {
        let src = format!(
            "{TEMPLATE}
model rep
input u[3]
group g {{
    for i in 0..3 {{
        ensemble stage[i] {{ neurons = 40 }}
        net r[i] = relay(neurons = 20 + i)
        u[i] -> stage[i] : x => 2 * x
        stage[i] -> r[i].u
    }}
}}
"
        );
        let collapsed = draw(&src, false);
        assert_eq!(collapsed.matches("subgraph ").count(), 2, "g and one r[…]:\n{collapsed}");
        assert!(collapsed.contains("subgraph \"cluster_g.r[…]\" {"), "{collapsed}");
        assert!(collapsed.contains("label=\"r[…] : relay ×3\""), "{collapsed}");
        assert!(collapsed.contains("\"g.stage[…]\" [label=\"stage[…] ×3\\n40 neurons, 1-D\""), "{collapsed}");
        assert!(
            collapsed.contains("\"g.r[…].e\" [label=\"e\\n20–22 neurons, 1-D\""),
            "sizes that differ:\n{collapsed}"
        );
        assert!(collapsed.contains("\"u\" -> \"g.stage[…]\" [label=\"x => 2 * x\\nτ=5ms ×3\"];"), "{collapsed}");
        assert_eq!(edges(&collapsed).len(), 4, "{collapsed}");

        let expanded = draw(&src, true);
        assert_eq!(expanded.matches("subgraph ").count(), 4, "g and r[0], r[1], r[2]:\n{expanded}");
        for i in 0..3 {
            assert!(expanded.contains(&format!("subgraph \"cluster_g.r[{i}]\" {{")), "{expanded}");
            assert!(expanded.contains(&format!("\"g.stage[{i}]\" [label=\"stage[{i}]\\n40 neurons, 1-D\"")));
        }
        let body = &expanded[expanded.find("digraph").unwrap()..];
        assert!(!body.contains('…') && !body.contains("×3"), "{expanded}");
        assert_eq!(edges(&expanded).len(), 12, "{expanded}");
    }

    #[test]
    fn inhibitory_and_learning_edges_are_styled_apart() {
        let src = "
model styles
input u
input target
ensemble a { neurons = 50 }
ensemble b { neurons = 50 }
ensemble c { neurons = 50 }
node err { size_in = 1, function = x => x }
u -> a
a -> b.neurons { transform = -2 }
a -> c.neurons { transform = 2 }
a -> c { transform = -1 }
conn learned = a -> c : x => 0 { learn = pes(rate = 1e-4, error = err) }
c -> err
target -> err { transform = -1 }
";
        let d = draw(src, false);
        let line = |from: &str, to: &str| -> Vec<&str> {
            edges(&d).into_iter().filter(|l| l.trim_start().starts_with(&format!("\"{from}\" -> \"{to}\""))).collect()
        };
        let inhib = line("a", "b");
        assert_eq!(inhib.len(), 1, "{d}");
        assert!(inhib[0].contains("arrowhead=tee") && inhib[0].contains("×-2 → .neurons"), "{}", inhib[0]);
        let into_c = line("a", "c");
        assert_eq!(into_c.len(), 3, "excitation into neurons, subtraction, learning:\n{d}");
        assert!(into_c.iter().all(|l| !l.contains("tee")), "excitation and subtraction are not inhibition:\n{d}");
        assert!(into_c.iter().any(|l| l.contains("[label=\"×2 → .neurons\\nτ=5ms\"]")), "{d}");
        assert!(into_c.iter().any(|l| l.contains("[label=\"×-1\\nτ=5ms\"]")), "{d}");
        let pes = into_c.iter().find(|l| l.contains("PES")).unwrap();
        assert!(pes.contains("PES η=1e-4, online\\nx => 0") && pes.contains("penwidth=2"), "{pes}");
        let error = line("err", "c");
        assert_eq!(error.len(), 1, "the error is drawn into the learned connection's post:\n{d}");
        assert!(error[0].contains("style=dashed") && error[0].contains("error of learned"), "{}", error[0]);
    }

    #[test]
    fn labels_are_escaped_and_cut() {
        let src = r#"
model esc
input u { description = "say \"hi\" \\ bye" }
ensemble a { neurons = 10 }
u -> a : x => clamp(sin(x) * 0.25 + cos(x) * 0.5 - tanh(x) / 3 + exp(x) ^ 2, 0, 1)
"#;
        let d = draw(src, false);
        assert!(d.contains(r#"tooltip="say \"hi\" \\ bye""#), "{d}");
        let e = edges(&d)[0];
        let label = e.split("label=\"").nth(1).unwrap().split("\\n").next().unwrap();
        assert_eq!(label.chars().count(), MAX_LABEL, "{label}");
        assert!(label.starts_with("x => clamp(sin(x) * 0.25 + cos(x)") && label.ends_with('…'), "{label}");
        assert_eq!(quote("a\"b\\c\nd"), r#""a\"b\\c\nd""#);
        assert_eq!(collapse("g.contact[thumb].x[a,b]"), "g.contact[…].x[…]");
        assert_eq!(last_keys("g.contact[thumb].x[a,b]"), Some("a,b"));
        assert_eq!(num(0.17600000000000002), "0.176");
        assert_eq!(num(-3.0), "-3");
        assert_eq!(num(0.0001), "1e-4");
        let (m, _) = checked("model p\ninput u\nensemble a { neurons = 10 }\nu -> a : x => 1 + -2 * x + -0.5\n");
        let f = m.connections.values().next().unwrap().function.as_ref().unwrap();
        let p = Printer { m: &m, var: "x", size_in: 1, key: |s: &str| s.to_string() };
        assert_eq!(p.expr(&f.outputs[0], 0), "1 - 2 * x - 0.5");
    }

    #[test]
    fn the_same_model_draws_the_same_bytes() {
        let src =
            format!("{TEMPLATE}\nmodel same\ninput u[4]\nfor i in 0..4 {{\n net r[i] = relay()\n u[i] -> r[i].u\n}}\n");
        for expand in [false, true] {
            let a = draw(&src, expand);
            let b = draw(&src, expand);
            assert_eq!(a, b);
            assert!(!a.contains("test.snn"), "no file names:\n{a}");
        }
    }

    #[test]
    fn populations_and_synapse_rules() {
        let src = "
model pops
population p { shape = [2, 3], neuron = lif(tau_rc = 20 ms, tau_ref = 2 ms) }
population q { size = 4, neuron = lif(tau_rc = 20 ms, tau_ref = 2 ms) }
synapses exc: p -> q { rule = all_to_all, weight = 0.5, synapse = 2 ms }
synapses inh: q -> p { rule = all_to_all, weight = -1 }
";
        let d = draw(src, false);
        assert!(d.contains("\"p\" [label=\"p\\n6 neurons (2×3)\""), "{d}");
        assert!(d.contains("\"p\" -> \"q\" [label=\"24 synapses\\nτ=2ms\", color=\"#7d3c98\""), "{d}");
        let inh = edges(&d).into_iter().find(|l| l.contains("\"q\" -> \"p\"")).unwrap();
        assert!(inh.contains("arrowhead=tee"), "{inh}");
    }
}
