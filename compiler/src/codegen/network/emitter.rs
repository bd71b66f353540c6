//! What the emitters write into while they follow the [`Plan`]: the network's state
//! fields and constant pool in the order they are declared, the step's code sections,
//! and the report; plus the small code patterns every emitter uses (a zeroed field, a
//! sum into a place, a selection, a delivery into a connection's `weighted`).

use super::super::pool::{usize_lit, Emit, Pool};
use super::place::Place;
use super::plan::Plan;
use super::Report;
use crate::build::BuiltModel;
use crate::ir::{self, Model};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

/// One state field of `Network`.
pub(super) struct Field {
    pub name: Ident,
    pub ty: TokenStream,
    pub init: TokenStream,
    pub bytes: usize,
    pub doc: String,
}

/// The step's code, in the order the reference simulator runs it (see `sim`).
#[derive(Default)]
pub(super) struct Sections {
    /// 1. PES deltas of the previous step.
    pub pes_apply: Vec<TokenStream>,
    /// 2. Objects in step order.
    pub objects: Vec<TokenStream>,
    /// 3. Learning.
    pub learn: Vec<TokenStream>,
    /// 4. Synapse updates, then delay lines.
    pub update: Vec<TokenStream>,
    pub update_lines: Vec<TokenStream>,
    /// 5. Probes.
    pub record: Vec<TokenStream>,
}

pub(super) struct Emitter<'p, 'a, F: Emit> {
    pub p: &'p Plan<'a, F>,
    pub m: &'a Model,
    pub b: &'a BuiltModel,
    pub pool: Pool,
    pub fields: Vec<Field>,
    pub code: Sections,
    pub report: Report,
    /// Whether the step calls the shared LIF kernels `lif_step`, `lif_step_encoded`.
    pub uses_lif_step: bool,
    pub uses_lif_step_encoded: bool,
    /// Whether a node function reads the time (`t` in the step).
    pub uses_time: bool,
    /// The spike lists of the LIF objects, for `Model::spikes`.
    pub spike_lists: Vec<Ident>,
}

pub(super) fn lit(n: usize) -> Literal {
    usize_lit(n)
}

impl<'p, 'a, F: Emit> Emitter<'p, 'a, F> {
    pub fn new(p: &'p Plan<'a, F>) -> Self {
        Emitter {
            p,
            m: p.m,
            b: p.b,
            pool: Pool::default(),
            fields: Vec::new(),
            code: Sections::default(),
            report: Report { neurons: p.m.total_neurons(), ..Report::default() },
            uses_lif_step: false,
            uses_lif_step_encoded: false,
            uses_time: false,
            spike_lists: Vec::new(),
        }
    }

    pub fn field(&mut self, name: &Ident, ty: TokenStream, init: TokenStream, bytes: usize, doc: String) {
        self.report.state_bytes += bytes;
        self.fields.push(Field { name: name.clone(), ty, init, bytes, doc });
    }

    /// A `[F; n]` state field starting at zero.
    pub fn zeros(&mut self, name: &Ident, n: usize, doc: String) {
        let l = lit(n);
        self.field(name, quote!([F; #l]), quote!([0.0; #l]), n * size_of::<F>(), doc);
    }

    pub fn fsize() -> usize {
        size_of::<F>()
    }

    /// `dst[sel[r]] += scale[sel[r]] · src[r]` (or without selection / scale).
    pub fn add_into(&mut self, dst: &Place, src: &Place, sel: Option<&[usize]>, scale: Option<&Ident>) -> TokenStream {
        match sel {
            None if src.broadcast => {
                // One value for every row: read it once.
                let (n, d, s) = (lit(src.len), dst.at(quote!(r)), src.at_lit(0));
                match scale {
                    None => quote!({ let s = #s; for r in 0..#n { #d += s; } }),
                    Some(g) => quote!({ let s = #s; for r in 0..#n { #d += #g[r] * s; } }),
                }
            }
            None => {
                let n = lit(src.len);
                let (d, s) = (dst.at(quote!(r)), src.at(quote!(r)));
                match scale {
                    None => quote!(for r in 0..#n { #d += #s; }),
                    Some(g) => quote!(for r in 0..#n { #d += #g[r] * #s; }),
                }
            }
            Some(sel) if sel.len() <= 16 => {
                let stmts = sel.iter().enumerate().map(|(r, &k)| {
                    let (d, s) = (dst.at_lit(k), src.at_lit(r));
                    match scale {
                        None => quote!(#d += #s;),
                        Some(g) => {
                            let k = lit(k);
                            quote!(#d += #g[#k] * #s;)
                        }
                    }
                });
                quote!(#(#stmts)*)
            }
            Some(sel) => {
                let name = format_ident!("SEL_{}", self.pool.statics.len());
                let idx: Vec<u32> = sel.iter().map(|&k| k as u32).collect();
                self.pool.indices(&name, &idx, " Selected components.");
                let s = src.at(quote!(r));
                let db = &dst.base;
                let scaled = match scale {
                    None => quote!(#s),
                    Some(g) => quote!(::snnc_runtime::decode::at(#g, k) * #s),
                };
                quote! {
                    for (r, &k) in #name.iter().enumerate() {
                        let k = k as usize;
                        if let Some(d) = #db.get_mut(k) { *d += #scaled; }
                    }
                }
            }
        }
    }

    /// A local `[F; sel.len()]` of selected components of `src`, or `src` itself.
    pub fn selected(&self, var: &Ident, src: &Place, sel: &Option<Vec<usize>>) -> TokenStream {
        match sel {
            None => {
                let n = lit(src.len);
                let e = src.at(quote!(r));
                quote!(let #var: [F; #n] = core::array::from_fn(|r| #e);)
            }
            Some(sel) => {
                let n = lit(sel.len());
                let items = sel.iter().map(|&k| src.at_lit(k));
                quote!(let #var: [F; #n] = [#(#items),*];)
            }
        }
    }

    /// Copy rows of a sum into a connection's `weighted`, scaled by its gain parameter.
    pub fn deliver(&self, c: usize, src: &Place) -> TokenStream {
        let conn = &self.m.connections[ir::Id::new(c)];
        let w = self.p.weighted[c].clone().expect("live connection");
        let n = lit(w.len);
        let (d, s) = (w.at(quote!(r)), src.at(quote!(r)));
        match conn.gain_param {
            Some(p) => {
                let p = &self.p.params[p.index()];
                quote! {
                    let g = <F as ::snnc_runtime::Real>::from_f64(self.params.#p);
                    for r in 0..#n { #d = g * #s; }
                }
            }
            None => quote!(for r in 0..#n { #d = #s; }),
        }
    }
}
