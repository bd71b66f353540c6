//! `snnc inspect`: what a model builds, in total and per sub-network.
//!
//! The JSON form (`--json`) is a stable interface; its keys are documented in
//! `docs/inspect.md` and produced by [`Report`]'s serde derive.

use crate::ir::{Model, NodeKind, ObjRef, SubnetId};
use serde::Serialize;
use std::fmt::Write;

#[derive(Debug, Clone, Default, Serialize, PartialEq, Eq)]
pub struct Counts {
    pub ensembles: usize,
    /// Neurons in ensembles.
    pub neurons: usize,
    pub populations: usize,
    pub population_neurons: usize,
    pub nodes: usize,
    pub connections: usize,
    pub learning_connections: usize,
    pub synapse_groups: usize,
    pub synapses: usize,
    /// Decoder weights the NEF build will solve for: Σ neurons × function outputs over
    /// connections decoded from an ensemble.
    pub decoder_weights: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct SubnetReport {
    pub path: String,
    pub template: Option<String>,
    pub depth: usize,
    /// Counts include everything nested inside.
    pub counts: Counts,
}

#[derive(Debug, Clone, Serialize)]
pub struct PortReport {
    pub name: String,
    pub size: usize,
    pub labels: Option<Vec<String>>,
    pub meta: std::collections::BTreeMap<String, String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct EnsembleReport {
    pub path: String,
    pub neurons: usize,
    pub dims: usize,
    pub neuron: &'static str,
}

#[derive(Debug, Clone, Serialize)]
pub struct ParamReport {
    pub path: String,
    pub default: f64,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct DatasetReport {
    pub name: String,
    /// The file read (after any `--dataset NAME=PATH`).
    pub path: String,
    /// Header columns, in order.
    pub columns: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub model: String,
    pub dt: f64,
    pub seed: u64,
    pub totals: Counts,
    pub inputs: Vec<PortReport>,
    pub outputs: Vec<PortReport>,
    pub probes: Vec<String>,
    pub params: Vec<ParamReport>,
    pub trainings: Vec<String>,
    pub datasets: Vec<DatasetReport>,
    pub subnets: Vec<SubnetReport>,
    pub ensembles: Vec<EnsembleReport>,
}

pub fn report(m: &Model) -> Report {
    let mut per: Vec<Counts> = vec![Counts::default(); m.subnets.len()];
    // Credit each object to its sub-network and every ancestor.
    let mut credit = |sub: SubnetId, f: &dyn Fn(&mut Counts)| {
        let mut s = Some(sub);
        while let Some(id) = s {
            f(&mut per[id.index()]);
            s = m.subnets[id].parent;
        }
    };
    for e in m.ensembles.values() {
        let n = e.n_neurons;
        credit(e.subnet, &|c| {
            c.ensembles += 1;
            c.neurons += n;
        });
    }
    for p in m.populations.values() {
        let n = p.size;
        credit(p.subnet, &|c| {
            c.populations += 1;
            c.population_neurons += n;
        });
    }
    for n in m.nodes.values() {
        credit(n.subnet, &|c| c.nodes += 1);
    }
    for c in m.connections.values() {
        let learning = c.learning.is_some();
        let weights = match c.pre.obj {
            ObjRef::Ensemble(id) if c.pre.port == crate::ir::Port::Value => m.ensembles[id].n_neurons * c.size_mid,
            _ => 0,
        };
        credit(c.subnet, &|k| {
            k.connections += 1;
            k.learning_connections += usize::from(learning);
            k.decoder_weights += weights;
        });
    }
    for g in m.synapse_groups.values() {
        let n = g.synapses.len();
        credit(g.subnet, &|c| {
            c.synapse_groups += 1;
            c.synapses += n;
        });
    }
    let root = per[0].clone();
    let subnets = m
        .subnets
        .iter()
        .skip(1)
        .map(|(id, s)| {
            let mut depth = 0;
            let mut p = s.parent;
            while let Some(q) = p {
                depth += 1;
                p = m.subnets[q].parent;
            }
            SubnetReport {
                path: s.path.clone(),
                template: s.template.clone(),
                depth: depth - 1,
                counts: per[id.index()].clone(),
            }
        })
        .collect();
    let port = |n: &crate::ir::Node| {
        let (labels, meta) = match &n.kind {
            NodeKind::Input { labels, meta } | NodeKind::Output { labels, meta } => {
                (labels.clone(), meta.iter().cloned().collect())
            }
            _ => (None, Default::default()),
        };
        PortReport { name: n.path.clone(), size: n.size_out.max(n.size_in), labels, meta }
    };
    Report {
        model: m.name.clone(),
        dt: m.dt,
        seed: m.seed,
        totals: root,
        inputs: m.inputs().map(|(_, n)| port(n)).collect(),
        outputs: m.outputs().map(|(_, n)| port(n)).collect(),
        probes: m.probes.iter().map(|p| p.name.clone()).collect(),
        params: m
            .params
            .values()
            .map(|p| ParamReport { path: p.path.clone(), default: p.default, min: p.min, max: p.max })
            .collect(),
        trainings: m.trainings.iter().map(|t| t.name.clone()).collect(),
        datasets: m
            .datasets
            .iter()
            .map(|d| DatasetReport {
                name: d.name.clone(),
                path: d.path.display().to_string(),
                columns: d.columns.iter().map(|(c, _)| c.clone()).collect(),
            })
            .collect(),
        subnets,
        ensembles: m
            .ensembles
            .values()
            .map(|e| EnsembleReport {
                path: e.path.clone(),
                neurons: e.n_neurons,
                dims: e.dims,
                neuron: match e.neuron {
                    crate::ir::NeuronType::Lif { .. } => "lif",
                    crate::ir::NeuronType::LifRate { .. } => "lif_rate",
                    crate::ir::NeuronType::Relu { .. } => "relu",
                },
            })
            .collect(),
    }
}

/// The human-readable report.
pub fn render_text(r: &Report) -> String {
    let mut s = String::new();
    let t = &r.totals;
    let _ = writeln!(s, "model {} (dt = {} ms, seed = {})", r.model, r.dt * 1e3, r.seed);
    let _ = writeln!(s, "  ensembles            {:>8}   neurons {:>9}", t.ensembles, t.neurons);
    if t.populations > 0 {
        let _ = writeln!(s, "  populations          {:>8}   neurons {:>9}", t.populations, t.population_neurons);
    }
    let _ = writeln!(s, "  nodes                {:>8}", t.nodes);
    let _ = writeln!(s, "  connections          {:>8}   learning {:>8}", t.connections, t.learning_connections);
    if t.synapse_groups > 0 {
        let _ = writeln!(s, "  synapse rules        {:>8}   synapses {:>8}", t.synapse_groups, t.synapses);
    }
    let _ = writeln!(s, "  decoder weights      {:>8}", t.decoder_weights);
    let _ = writeln!(s, "  probes               {:>8}", r.probes.len());
    let ports = |s: &mut String, what: &str, ps: &[PortReport]| {
        for p in ps {
            let labels = p.labels.as_ref().map(|l| format!(" [{}]", l.join(", "))).unwrap_or_default();
            let _ = writeln!(s, "  {what} {}[{}]{labels}", p.name, p.size);
        }
    };
    ports(&mut s, "input ", &r.inputs);
    ports(&mut s, "output", &r.outputs);
    for p in &r.params {
        let _ = writeln!(s, "  param  {} = {}", p.path, p.default);
    }
    for t in &r.trainings {
        let _ = writeln!(s, "  train  {t}");
    }
    if !r.subnets.is_empty() {
        let _ = writeln!(s, "\nsub-networks (counts include nested ones):");
        let _ = writeln!(
            s,
            "  {:<44} {:>9} {:>9} {:>7} {:>8} {:>9}",
            "path", "ensembles", "neurons", "nodes", "conns", "synapses"
        );
        for sub in &r.subnets {
            let c = &sub.counts;
            let name = format!("{}{}", "  ".repeat(sub.depth), sub.path.rsplit('.').next().unwrap_or(&sub.path));
            let name = match &sub.template {
                Some(t) => format!("{name} ({t})"),
                None => name,
            };
            let _ = writeln!(
                s,
                "  {:<44} {:>9} {:>9} {:>7} {:>8} {:>9}",
                name,
                c.ensembles,
                c.neurons + c.population_neurons,
                c.nodes,
                c.connections,
                c.synapses
            );
        }
    }
    s
}
