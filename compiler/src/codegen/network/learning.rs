//! Emitter for PES learning that continues in the generated code: the error summed from
//! its connections, the pre activities filtered as the simulator filters them, and
//! `delta = −κ·dt/n · error ⊗ â`, applied at the start of the next step.

use super::connections::alpha_tokens;
use super::emitter::{lit, Emitter};
use super::place::Place;
use crate::build::DiscreteSynapse;
use crate::codegen::live;
use crate::codegen::pool::{float_lit, Emit};
use quote::{format_ident, quote};

impl<F: Emit> Emitter<'_, '_, F> {
    /// The PES rule of every connection that keeps learning online: its error, its pre
    /// activities through the rule's filter, and the delta applied at the next step.
    pub(super) fn learning(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !self.p.live.connections[i] || !live::learns(m, i) {
                continue;
            }
            let l = c.learning.as_ref().expect("learned");
            let pre = c.pre.obj;
            let n = m.neuron_count(pre);
            let rows = self.b.connections[i].weights.rows;
            let (err, delta) = (format_ident!("c{}_err", i), format_ident!("c{}_delta", i));
            self.zeros(&err, rows, format!("PES error of {}", c.path));
            let rl = lit(rows);
            let mut code = vec![quote!(self.#err = [0.0; #rl];)];
            for e in self.p.errors[i].clone() {
                let src = self.p.reads[e].clone().expect("live error connection");
                code.push(self.add_into(&Place::field(&err, rows), &src, None, None));
            }
            let out = self.p.name(pre, "out");
            let acts = match self.b.connections[i].pes_synapse.expect("a learned connection's PES filter") {
                DiscreteSynapse::None => quote!(self.#out),
                DiscreteSynapse::Lowpass { a, b } => {
                    let (a, b) = (F::from_f64(a).lit(), F::from_f64(b).lit());
                    let x = format_ident!("c{}_acts", i);
                    self.zeros(&x, n, format!("filtered pre activities of {} (PES)", c.path));
                    code.push(quote!(::snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &self.#out);));
                    quote!(self.#x)
                }
                DiscreteSynapse::Alpha { a, b } => {
                    let ab = alpha_tokens::<F>(a, b);
                    let (x1, x2) = (format_ident!("c{}_acts1", i), format_ident!("c{}_acts", i));
                    self.zeros(&x1, n, format!("PES pre filter state 1 of {}", c.path));
                    self.zeros(&x2, n, format!("filtered pre activities of {} (PES)", c.path));
                    code.push(quote! {
                        let (a, b) = #ab;
                        ::snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &self.#out);
                    });
                    quote!(self.#x2)
                }
            };
            let rate = match l.rate_param {
                Some(p) => {
                    let p = &self.p.params[p.index()];
                    quote!(self.params.#p)
                }
                None => float_lit(l.rate, "f64"),
            };
            let (dt, nf) = (float_lit(m.dt, "f64"), float_lit(n as f64, "f64"));
            code.push(quote! {
                let alpha = <F as ::snnc_runtime::Real>::from_f64(-#rate * #dt / #nf);
                for (col, a) in self.#delta.iter_mut().zip(&#acts) {
                    for (d, e) in col.iter_mut().zip(&self.#err) { *d = alpha * *e * *a; }
                }
            });
            let doc = format!("@ PES of {}", c.path);
            self.code.learn.push(quote!(#[doc = #doc] { #(#code)* }));
        }
    }
}
