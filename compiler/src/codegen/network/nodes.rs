//! Emitter for nodes: gathering a node's input, and computing its output — outputs and
//! template ports pass it on, function nodes evaluate their expressions (in f64, as the
//! simulator does), filter nodes run their designed filters channel by channel.

use super::emitter::{lit, Emitter};
use super::place::Place;
use super::plan::io_field;
use crate::build::filters::Design;
use crate::codegen::expr::{self, Vars};
use crate::codegen::pool::Emit;
use crate::ir::{NodeKind, ObjRef};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

impl<F: Emit> Emitter<'_, '_, F> {
    /// Sum what a node's incoming connections deliver into its input (inputs have none:
    /// the caller sets them).
    pub(super) fn gather_node(&mut self, obj: ObjRef) -> TokenStream {
        let ObjRef::Node(id) = obj else { unreachable!("a node") };
        let (m, p) = (self.m, self.p);
        let node = &m.nodes[id];
        if matches!(node.kind, NodeKind::Input { .. }) {
            return quote!();
        }
        let mut out = Vec::new();
        let input = p.name(obj, "in");
        self.zeros(&input, node.size_in, format!("input of {}", node.path));
        let l = lit(node.size_in);
        out.push(quote!(self.#input = [0.0; #l];));
        for &c in p.incoming(obj) {
            let Some(post) = p.conn_post(c) else { continue };
            let src = p.reads[c].clone().expect("live connection");
            out.push(self.add_into(&Place::field(&input, node.size_in), &src, post.select.as_deref(), None));
        }
        quote!(#(#out)*)
    }

    pub(super) fn compute_node(&mut self, obj: ObjRef) -> TokenStream {
        let ObjRef::Node(id) = obj else { unreachable!("a node") };
        let (m, p) = (self.m, self.p);
        let node = &m.nodes[id];
        let input = p.name(obj, "in");
        match &node.kind {
            NodeKind::Input { .. } => quote!(),
            NodeKind::Output { .. } => {
                let f = format_ident!("{}", io_field(m, id));
                quote!(self.outputs.#f = self.#input;)
            }
            NodeKind::Passthrough => {
                let out = p.name(obj, "out");
                self.zeros(&out, node.size_out, format!("output of {}", node.path));
                quote!(self.#out = self.#input;)
            }
            NodeKind::Function { function } => {
                let out = p.name(obj, "out");
                self.zeros(&out, node.size_out, format!("output of {}", node.path));
                let vars = Vars { input: quote!(x), time: quote!(t), params: &p.params };
                let stmts = function.outputs.iter().enumerate().map(|(k, e)| {
                    let k = lit(k);
                    let e = expr::emit_value(e, &vars);
                    quote!(self.#out[#k] = <F as ::snnc_runtime::Real>::from_f64(#e);)
                });
                let n = lit(node.size_in);
                self.uses_time |= function.uses_time();
                let x = function.uses_input().then(|| {
                    quote!(let x: [f64; #n] = core::array::from_fn(|i| ::snnc_runtime::Real::to_f64(self.#input[i]));)
                });
                quote! {
                    #x
                    #(#stmts)*
                }
            }
            NodeKind::Filters { .. } => self.filter_node(obj),
        }
    }

    /// Each channel through the node's filters in order: biquad sections (transposed
    /// direct form II), windows, integrators.
    fn filter_node(&mut self, obj: ObjRef) -> TokenStream {
        let (m, p) = (self.m, self.p);
        let ObjRef::Node(id) = obj else { unreachable!("a node") };
        let node = &m.nodes[id];
        let NodeKind::Filters { stride, .. } = node.kind else { unreachable!("a filter node") };
        let ch = node.size_in;
        let chl = lit(ch);
        let (input, out) = (p.name(obj, "in"), p.name(obj, "out"));
        self.zeros(&out, node.size_out, format!("output of {}", node.path));
        // Per filter: its state field (and coefficients), and its step on channel `c`.
        let mut body = Vec::new();
        for (k, d) in self.b.nodes[id.index()].filters.iter().enumerate() {
            match d {
                Design::Sections { sections: s } => {
                    let name = p.static_name(obj, &format!("BQ{k}"));
                    let z = p.name(obj, &format!("z{k}"));
                    let secs = s.iter().map(|q| {
                        let b = q.b.map(|x| F::from_f64(x).lit());
                        let a = q.a.map(|x| F::from_f64(x).lit());
                        let [b0, b1, b2] = b;
                        let [a0, a1] = a;
                        quote!(::snnc_runtime::filters::Biquad { b: [#b0, #b1, #b2], a: [#a0, #a1] })
                    });
                    let ns = lit(s.len());
                    self.pool.statics.push(quote! {
                        const #name: [::snnc_runtime::filters::Biquad<F>; #ns] = [#(#secs),*];
                    });
                    self.field(
                        &z,
                        quote!([[[F; 2]; #ns]; #chl]),
                        quote!([[[0.0; 2]; #ns]; #chl]),
                        ch * s.len() * 2 * Self::fsize(),
                        format!("biquad states of {} (filter {k})", node.path),
                    );
                    body.push(quote! {
                        if let Some(zs) = self.#z.get_mut(c) {
                            for (s, z) in #name.iter().zip(zs.iter_mut()) { v = s.step(z, v); }
                        }
                    });
                }
                &Design::Window { len, rms } => {
                    let w = p.name(obj, &format!("w{k}"));
                    let l = lit(len);
                    self.field(
                        &w,
                        quote!([::snnc_runtime::filters::Window<F, #l>; #chl]),
                        quote!([::snnc_runtime::filters::Window::new(); #chl]),
                        ch * (len * Self::fsize() + 8),
                        format!("window of {} (filter {k})", node.path),
                    );
                    body.push(quote! {
                        if let Some(w) = self.#w.get_mut(c) { v = w.step(v, #rms); }
                    });
                }
                Design::Integrate => {
                    let a = p.name(obj, &format!("acc{k}"));
                    self.zeros(&a, ch, format!("integrator of {} (filter {k})", node.path));
                    let dt = F::from_f64(m.dt * stride as f64).lit();
                    body.push(quote! {
                        if let Some(a) = self.#a.get_mut(c) { v = ::snnc_runtime::filters::integrate(a, #dt, v); }
                    });
                }
            }
        }
        let chain = quote! {
            for c in 0..#chl {
                let mut v = self.#input[c];
                #(#body)*
                self.#out[c] = v;
            }
        };
        if stride == 1 {
            return chain;
        }
        // One sample every `stride` steps, the first at step 1 (`steps` is already
        // counted); the output is held between samples.
        let stride = stride as u64;
        quote! {
            if (self.steps - 1).is_multiple_of(#stride) {
                #chain
            }
        }
    }
}
