//! The generated network: a struct that holds only state, every table a `static` view
//! into the constant pool, and a `step` that does what `sim::Simulator::step` does, in
//! the same order and with the same floating-point operations (see that module's
//! header), specialised to the shapes of one model:
//!
//! - all outgoing weights of a neuron object (decoders with the transform folded in,
//!   neuron-level weights, decoded probes) are fused into one column per neuron, and a
//!   spiking object adds the columns of the neurons that spiked (spike height folded in);
//! - lowpass synapses with equal coefficients share one state vector and one loop;
//! - a connection into neurons whose weight rows are all bit-identical (a uniform
//!   inhibition such as `reset -> state.neurons`) carries one row: every post neuron's
//!   row would hold the same sum and the same synapse state, so one is kept and read
//!   by all (exact, not an approximation);
//! - a LIF ensemble whose input currents are its encoded input plus inputs into its
//!   neurons that carry one row (broadcast) gets them computed inside the LIF kernel
//!   (`Lif::step_encoded`: `bias + enc·x + gain·s…`), not through an array, and a
//!   spiking object whose output array nothing reads has none;
//! - objects that reach no output or probe are dropped.
//!
//! It is built in two steps: a [`plan::Plan`] makes every decision (liveness, names,
//! broadcast rows, fused columns, lowpass groups, where each connection's values live),
//! then one emitter per object kind writes the code, state fields and constants
//! following it: [`neurons`], [`nodes`], [`connections`] (and synapse groups),
//! [`learning`], [`probes`]; [`api`] wraps them in the public items.

mod api;
mod connections;
pub mod docs;
mod emitter;
mod learning;
mod neurons;
mod nodes;
mod place;
mod plan;
mod ports;
mod probes;

use super::pool::Emit;
use crate::build::BuiltModel;
use crate::ir::{Graph, Model, NodeKind, ObjRef};
use emitter::Emitter;
use plan::Plan;
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

/// What the compiler reports about one generated network.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Report {
    pub neurons: usize,
    pub state_bytes: usize,
    pub constant_bytes: usize,
    pub dropped_objects: Vec<String>,
    pub dropped_neurons: usize,
    pub event_driven_objects: usize,
    pub dense_objects: usize,
    pub fused_columns: usize,
    pub lowpass_groups: usize,
    pub lowpass_filters: usize,
    /// Connections into neurons with identical weight rows, carried as one row.
    pub broadcast_connections: usize,
    /// Rows (weighted sums, synapse states) those connections no longer carry.
    pub broadcast_rows_saved: usize,
}

/// Where the generated items will live.
#[derive(Debug, Clone)]
pub struct Layout {
    /// File name of the constant pool, beside the items' file (`include_bytes!`).
    pub blob_file: String,
    /// Gate `Network::boxed` behind the crate's `std` feature (a generated crate); a
    /// build-script module lives in a std crate and always has it.
    pub std_feature: bool,
}

pub struct Network {
    /// Items of the network module (no inner attributes).
    pub items: TokenStream,
    pub blob: Vec<u8>,
    pub report: Report,
}

/// See [`crate::ir::names::rust_ident`]: the checks of `check` use the same function.
pub use crate::ir::names::rust_ident as ident_from;

pub(super) fn unique_idents<'p>(paths: impl Iterator<Item = &'p str>) -> Vec<Ident> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    paths
        .map(|p| {
            let base = ident_from(p);
            let n = seen.entry(base.clone()).or_insert(0);
            *n += 1;
            if *n == 1 {
                format_ident!("{}", base)
            } else {
                format_ident!("{}_{}", base, *n)
            }
        })
        .collect()
}

pub fn generate<F: Emit>(m: &Model, graph: &Graph, b: &BuiltModel, layout: &Layout) -> Network {
    let plan = Plan::<F>::new(m, graph, b, layout);
    let mut e = Emitter::new(&plan);
    e.connection_state();
    e.fused_columns();
    for &obj in &graph.order {
        if plan.live.objects.contains(&obj) {
            e.object(obj);
        } else if !matches!(obj, ObjRef::Node(id) if matches!(m.nodes[id].kind, NodeKind::Input { .. })) {
            e.report.dropped_objects.push(m.obj_path(obj).to_string());
            e.report.dropped_neurons += m.neuron_count(obj);
        }
    }
    e.learning();
    e.synapse_updates();
    e.delay_writes();
    e.probes();
    plan.count(&mut e.report);
    e.finish()
}

impl<F: Emit> Emitter<'_, '_, F> {
    /// One object's part of the step: gather its input, compute, send its outputs on.
    fn object(&mut self, obj: ObjRef) {
        let m = self.m;
        let label = match obj {
            ObjRef::Ensemble(id) => {
                format!("{} (ensemble, {} neurons)", m.ensembles[id].path, m.ensembles[id].n_neurons)
            }
            ObjRef::Population(id) => {
                format!("{} (population, {} neurons)", m.populations[id].path, m.populations[id].size)
            }
            ObjRef::Node(id) => format!("{} (node)", m.nodes[id].path),
        };
        let code = match obj {
            ObjRef::Ensemble(_) => [self.gather_ensemble(obj), self.neurons_step(obj), self.emit_outgoing(obj)],
            ObjRef::Population(_) => [self.gather_population(obj), self.neurons_step(obj), self.emit_outgoing(obj)],
            ObjRef::Node(_) => [self.gather_node(obj), self.compute_node(obj), self.emit_outgoing(obj)],
        };
        let doc = format!("@ {label}");
        self.code.objects.push(quote! {
            #[doc = #doc]
            { #(#code)* }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn network(name: &str, text: &str) -> Network {
        let dir = std::env::temp_dir().join(format!("snnc-network-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join(format!("{name}.snn"));
        std::fs::write(&file, text).unwrap();
        let l = crate::Compiler::new().load(&file).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        let layout = Layout { blob_file: format!("{name}.constants.bin"), std_feature: true };
        generate::<f64>(&l.model, &l.graph, &l.built, &layout)
    }

    fn report(name: &str, text: &str) -> Report {
        network(name, text).report
    }

    #[test]
    fn refractory_counts_are_the_narrowest_type_that_holds_the_period() {
        let state = |tau_rc: &str, tau_ref: &str, rates: &str| {
            let text = format!(
                "model counts {{ dt = 1 ms, seed = 3 }}\n\
                 node u {{ function = t => sin(2 * pi * t / 1 s) }}\n\
                 ensemble a {{ neurons = 20, neuron = lif(tau_rc = {tau_rc}, tau_ref = {tau_ref}), max_rates = {rates} }}\n\
                 u -> a\nprobe pa = a {{ synapse = 10 ms }}\n"
            );
            network("counts", &text).items.to_string()
        };
        // 2 ms: 5 steps; 260 ms: 263; 70 s: 70 003 (countdown = steps of τ_ref + dt, + 2).
        assert!(state("20 ms", "2 ms", "uniform(200 Hz, 400 Hz)").contains("a_r : [u8 ; 20]"));
        assert!(state("20 ms", "260 ms", "uniform(1 Hz, 3 Hz)").contains("a_r : [u16 ; 20]"));
        assert!(state("20 s", "70 s", "uniform(0.0125 Hz, 0.013 Hz)").contains("a_r : [u32 ; 20]"));
    }

    #[test]
    fn only_connections_with_identical_rows_into_neurons_are_broadcast() {
        let r = report(
            "broadcast",
            "model broadcast { dt = 1 ms, seed = 3 }\n\
             node u { function = t => sin(2 * pi * t / 1 s) }\n\
             ensemble a { neurons = 20 }\n\
             ensemble b { neurons = 30 }\n\
             ensemble c { neurons = 3 }\n\
             u -> a\n\
             u -> b.neurons { transform = -2 }\n\
             a -> b.neurons : x => x * x { transform = -3 }\n\
             u -> c.neurons { transform = [[1], [2], [3]] }\n\
             probe pb = b { synapse = 10 ms }\n\
             probe pc = c { synapse = 10 ms }\n",
        );
        // u and a into b's 30 neurons (uniform); not u into c (three different rows).
        assert_eq!(r.broadcast_connections, 2);
        assert_eq!(r.broadcast_rows_saved, 2 * 29);
    }
}
