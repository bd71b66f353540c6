//! Emitter for probes: each probe's value this step, as the simulator records it.

use super::connections::alpha_tokens;
use super::emitter::Emitter;
use super::ident_from;
use super::place::Place;
use crate::build::DiscreteSynapse;
use crate::codegen::pool::Emit;
use crate::ir::{ObjRef, ProbeWhat};
use quote::{format_ident, quote};

impl<F: Emit> Emitter<'_, '_, F> {
    /// Every probe: its raw value (from fused columns, voltages or outputs, selected),
    /// through its synapse as Nengo does (the previous output, then the update).
    pub(super) fn probes(&mut self) {
        let m = self.m;
        for (i, p) in m.probes.iter().enumerate() {
            let val = format_ident!("probe{}_{}", i, ident_from(&p.name));
            self.zeros(&val, p.size, format!("value of probe `{}` this step", p.name));
            let raw = format_ident!("raw");
            let mut code = Vec::new();
            if let Some(f) = self.p.fused_probes.get(&i) {
                let acc = self.p.name(p.obj, "acc");
                let src = Place::new(quote!(self.#acc), f.offset, f.rows);
                code.push(self.selected(&raw, &src, &None));
            } else {
                let src = match (p.obj, p.what) {
                    (ObjRef::Node(_), _) => self.p.full(p.obj),
                    (obj, ProbeWhat::Voltage) if self.p.spike_height(obj).is_some() => {
                        Place::field(&self.p.name(obj, "v"), m.neuron_count(obj))
                    }
                    (obj, _) => self.p.full(obj),
                };
                code.push(self.selected(&raw, &src, &p.select));
            }
            match self.b.probes[i].synapse {
                DiscreteSynapse::None => code.push(quote!(self.#val = raw;)),
                DiscreteSynapse::Lowpass { a, b } => {
                    let (a, b) = (F::from_f64(a).lit(), F::from_f64(b).lit());
                    let x = format_ident!("probe{}_x", i);
                    self.zeros(&x, p.size, format!("synapse of probe `{}`", p.name));
                    // As Nengo: the filter's previous output, then the update.
                    code.push(quote! {
                        self.#val = self.#x;
                        ::snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &raw);
                    });
                }
                DiscreteSynapse::Alpha { a, b } => {
                    let ab = alpha_tokens::<F>(a, b);
                    let (x1, x2) = (format_ident!("probe{}_x1", i), format_ident!("probe{}_x2", i));
                    self.zeros(&x1, p.size, format!("synapse state 1 of probe `{}`", p.name));
                    self.zeros(&x2, p.size, format!("synapse state 2 of probe `{}`", p.name));
                    code.push(quote! {
                        self.#val = self.#x2;
                        let (a, b) = #ab;
                        ::snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &raw);
                    });
                }
            }
            let doc = format!("@ probe `{}`", p.name);
            self.code.record.push(quote!(#[doc = #doc] { #(#code)* }));
        }
    }
}
