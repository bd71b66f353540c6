//! Emitter for connections and synapse groups: the state of each live connection
//! (weighted sums, synapse states, delay lines, merged lowpass groups) and of each
//! neuron object's fused columns, the products `weighted = W · pre` after each object
//! steps, spike delivery into synapse groups, and the synapse and delay-line updates at
//! the end of the step.

use super::emitter::{lit, Emitter};
use super::place::Place;
use crate::build::DiscreteSynapse;
use crate::codegen::expr::{self, Vars};
use crate::codegen::live;
use crate::codegen::pool::Emit;
use crate::ir::{self, ObjRef};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

impl<F: Emit> Emitter<'_, '_, F> {
    /// State fields of every live connection, in connection order (weighted sum, synapse
    /// states, delay line), then the merged lowpass groups.
    pub(super) fn connection_state(&mut self) {
        let (m, p) = (self.m, self.p);
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !p.live.connections[i] {
                continue;
            }
            let rows = p.rows(i);
            let base = p.conn_base(i);
            match self.b.connections[i].synapse {
                DiscreteSynapse::None => {
                    self.zeros(&format_ident!("{}_w", base), rows, format!("`weighted` of {}", c.path));
                }
                DiscreteSynapse::Lowpass { .. } => {}
                DiscreteSynapse::Alpha { .. } => {
                    let (u, x1, x2) =
                        (format_ident!("{}_u", base), format_ident!("{}_x1", base), format_ident!("{}_x2", base));
                    self.zeros(&u, rows, format!("`weighted` of {}", c.path));
                    self.zeros(&x1, rows, format!("alpha synapse state 1 of {}", c.path));
                    self.zeros(&x2, rows, format!("alpha synapse state 2 (output) of {}", c.path));
                }
            }
            if c.delay_steps > 0 {
                let slots = c.delay_steps + self.b.connections[i].synapse.states().min(1);
                let (s, r) = (lit(slots), lit(rows));
                self.field(
                    &format_ident!("{}_line", base),
                    quote!(::snnc_runtime::synapse::Delay<F, #s, #r>),
                    quote!(::snnc_runtime::synapse::Delay::new()),
                    slots * rows * Self::fsize() + 8,
                    format!("delay line ({} steps) of {}", c.delay_steps, c.path),
                );
            }
        }
        for (k, g) in p.lowpass.iter().enumerate() {
            let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
            self.zeros(&u, g.size, format!("inputs (`weighted`) of lowpass group {k}"));
            self.zeros(&x, g.size, format!("states (outputs) of lowpass group {k}"));
        }
    }

    /// The fused columns of each neuron object that has them, and their sums.
    pub(super) fn fused_columns(&mut self) {
        let (m, p) = (self.m, self.p);
        for f in &p.fused_columns {
            let name = p.static_name(f.obj, "COLS");
            let kind = if p.spike_height(f.obj).is_some() { "spike height folded in" } else { "dense" };
            self.pool.matrix(
                &name,
                &f.values,
                f.rows,
                &format!(" Fused outgoing columns of `{}` ({kind}).", m.obj_path(f.obj)),
            );
            let acc = p.name(f.obj, "acc");
            self.zeros(&acc, f.rows, format!("fused weighted sums of {}", m.obj_path(f.obj)));
        }
    }

    /// Delay lines are written in the update phase from their synapse's output.
    pub(super) fn delay_writes(&mut self) {
        let (m, p) = (self.m, self.p);
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !p.live.connections[i] || c.delay_steps == 0 {
                continue;
            }
            let line = format_ident!("{}_line", p.conn_base(i));
            let r = lit(p.rows(i));
            let e = p.synapse_out[i].as_ref().expect("live connection").at(quote!(r));
            self.code.update_lines.push(quote! {
                let v: [F; #r] = core::array::from_fn(|r| #e);
                self.#line.write(&v);
            });
        }
    }

    /// Compute `weighted = W · pre` for the object's outgoing connections (from its fused
    /// columns, its learned weights, or a weight table of its own) and send its spikes
    /// into its synapse groups.
    pub(super) fn emit_outgoing(&mut self, obj: ObjRef) -> TokenStream {
        let m = self.m;
        let mut out = Vec::new();
        let full = self.p.full(obj);
        if self.p.has_fused(obj) {
            let (cols, acc) = (self.p.static_name(obj, "COLS"), self.p.name(obj, "acc"));
            let fb = &full.base;
            if self.p.spike_height(obj).is_some() {
                let spk = self.p.name(obj, "spk");
                out.push(quote!(::snnc_runtime::decode::spikes(#cols, &self.#spk, &mut self.#acc);));
            } else {
                out.push(quote!(::snnc_runtime::decode::dense(#cols, &#fb, &mut self.#acc);));
            }
        }
        for &c in self.p.outgoing(obj) {
            let conn = &m.connections[ir::Id::new(c)];
            let bc = &self.b.connections[c];
            let (rows, cols) = (self.p.rows(c), bc.weights.cols);
            if let Some(f) = self.p.fused.get(&c) {
                let acc = self.p.name(obj, "acc");
                let src = Place::new(quote!(self.#acc), f.offset, f.rows);
                out.push(self.deliver(c, &src));
                continue;
            }
            let (rl, cl) = (lit(rows), lit(cols));
            let colmajor: Vec<F> = (0..cols)
                .flat_map(|j| (0..rows).map(move |r| (r, j)))
                .map(|(r, j)| F::from_f64(bc.weights.at(r, j)))
                .collect();
            let cname = format_ident!("C{}_COLS", c);
            if live::learns(m, c) {
                // Learned online: the weights are state, and a spike's height is applied
                // at run time, as the simulator does.
                let (wts, delta) = (format_ident!("c{}_wts", c), format_ident!("c{}_delta", c));
                self.pool.matrix(
                    &cname,
                    &colmajor,
                    rows,
                    &format!(" Initial weights of `{}` (by pre neuron).", conn.path),
                );
                self.field(
                    &wts,
                    quote!([[F; #rl]; #cl]),
                    quote!(*#cname),
                    rows * cols * Self::fsize(),
                    format!("learned weights of {} (by pre neuron)", conn.path),
                );
                self.field(
                    &delta,
                    quote!([[F; #rl]; #cl]),
                    quote!([[0.0; #rl]; #cl]),
                    rows * cols * Self::fsize(),
                    format!("PES update of {} for the next step", conn.path),
                );
                self.code.pes_apply.push(quote! {
                    for (w, d) in self.#wts.iter_mut().flatten().zip(self.#delta.iter().flatten()) { *w += *d; }
                });
                let src = if let Some(h) = self.p.spike_height(obj) {
                    let spk = self.p.name(obj, "spk");
                    let h = h.lit();
                    quote!(::snnc_runtime::decode::spikes_scaled(&self.#wts, &self.#spk, #h, &mut acc);)
                } else {
                    let fb = &full.base;
                    quote!(::snnc_runtime::decode::dense(&self.#wts, &#fb, &mut acc);)
                };
                let d = self.deliver(c, &Place::new(quote!(acc), 0, rows));
                out.push(quote!({ let mut acc = [0.0; #rl]; #src #d }));
                continue;
            }
            self.pool.matrix(&cname, &colmajor, rows, &format!(" Weights of `{}` (by pre column).", conn.path));
            let pre = format_ident!("pre");
            let mut stmts = Vec::new();
            if conn.function.as_ref().is_none_or(|f| f.uses_input()) {
                stmts.push(self.selected(&pre, &full, &conn.pre.select));
            }
            if let Some(f) = &conn.function {
                // A function of a node's output, computed directly (at t = 0, as the
                // simulator evaluates connection functions).
                let vars = Vars { input: quote!(xf), time: quote!(0.0), params: &self.p.params };
                let items = f.outputs.iter().map(|e| {
                    let e = expr::emit_value(e, &vars);
                    quote!(<F as ::snnc_runtime::Real>::from_f64(#e))
                });
                let nin = lit(conn.pre.size);
                if f.uses_input() {
                    stmts.push(quote!(let xf: [f64; #nin] = pre.map(::snnc_runtime::Real::to_f64);));
                }
                stmts.push(quote!(let pre: [F; #cl] = [#(#items),*];));
            }
            let d = self.deliver(c, &Place::new(quote!(acc), 0, rows));
            out.push(quote!({
                #(#stmts)*
                let mut acc = [0.0; #rl];
                ::snnc_runtime::decode::dense(#cname, &pre, &mut acc);
                #d
            }));
        }
        for &g in self.p.outgoing_groups(obj) {
            out.push(self.group_emit(g, &full));
        }
        quote!(#(#out)*)
    }

    /// The CSR synapse lists of group `g` and the delivery of spikes into its arrivals.
    fn group_emit(&mut self, g: usize, full: &Place) -> TokenStream {
        let m = self.m;
        let gr = &m.synapse_groups[ir::Id::new(g)];
        let n_pre = m.neuron_count(gr.pre);
        let rows = m.neuron_count(gr.post);
        let weights = &self.b.synapse_groups[g].weights;
        let mut lists: Vec<Vec<(u32, F, u32)>> = vec![Vec::new(); n_pre];
        let mut max_delay = 0;
        for (s, &w) in gr.synapses.iter().zip(weights) {
            lists[s.pre as usize].push((s.post, F::from_f64(w), s.delay_steps));
            max_delay = max_delay.max(s.delay_steps as usize);
        }
        let mut offsets = vec![0u32];
        let (mut post, mut wts, mut delay) = (Vec::new(), Vec::new(), Vec::new());
        for l in &lists {
            for &(p, w, d) in l {
                post.push(p);
                wts.push(w);
                delay.push(d);
            }
            offsets.push(post.len() as u32);
        }
        let base = format!("G{g}");
        let (on, pn, wn, dn) = (
            format_ident!("{}_OFFSETS", base),
            format_ident!("{}_POST", base),
            format_ident!("{}_WEIGHT", base),
            format_ident!("{}_DELAY", base),
        );
        self.pool.indices(&on, &offsets, &format!(" Synapses of `{}` by pre neuron (CSR offsets).", gr.path));
        self.pool.indices(&pn, &post, " Post neuron of each synapse.");
        self.pool.vector(&wn, &wts, " Weight of each synapse.");
        self.pool.indices(&dn, &delay, " Extra delay (steps) of each synapse.");
        let slots = max_delay + 1;
        let (rl, sl) = (lit(rows), lit(slots));
        let arr = format_ident!("g{}_arr", g);
        self.field(
            &arr,
            quote!(::snnc_runtime::synapse::Arrivals<F, #rl, #sl>),
            quote!(::snnc_runtime::synapse::Arrivals::new()),
            rows * slots * Self::fsize(),
            format!("arrivals of {} per coming step", gr.path),
        );
        let (xa, xb) = (format_ident!("g{}_x", g), format_ident!("g{}_x2", g));
        match self.b.synapse_groups[g].synapse {
            DiscreteSynapse::None => self.code.update.push(quote!(let _ = self.#arr.take(self.steps);)),
            DiscreteSynapse::Lowpass { a, b } => {
                let (a, b) = (F::from_f64(a).lit(), F::from_f64(b).lit());
                self.zeros(&xa, rows, format!("synapse state of {}", gr.path));
                self.code.update.push(quote! {
                    let w = self.#arr.take(self.steps);
                    ::snnc_runtime::synapse::lowpass(#a, #b, &mut self.#xa, &w);
                });
            }
            DiscreteSynapse::Alpha { a, b } => {
                let a = alpha_tokens::<F>(a, b);
                let x1 = format_ident!("g{}_x1", g);
                self.zeros(&x1, rows, format!("synapse state 1 of {}", gr.path));
                self.zeros(&xb, rows, format!("synapse state 2 of {}", gr.path));
                self.code.update.push(quote! {
                    let w = self.#arr.take(self.steps);
                    let (a, b) = #a;
                    ::snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#xb, &w);
                });
            }
        }
        let fb = &full.base;
        quote!(self.#arr.deliver(self.steps, &#fb, #on, #pn, #wn, #dn);)
    }

    /// Synapse updates: merged lowpass groups first, then synapse groups (pushed while
    /// their objects were emitted), then alpha synapses.
    pub(super) fn synapse_updates(&mut self) {
        for (k, g) in self.p.lowpass.iter().enumerate() {
            let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
            let (a, b) = (g.a.lit(), g.b.lit());
            self.code.update.insert(0, quote!(::snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &self.#u);));
        }
        let m = self.m;
        for i in 0..m.connections.len() {
            if !self.p.live.connections[i] {
                continue;
            }
            if let DiscreteSynapse::Alpha { a, b } = self.b.connections[i].synapse {
                let ab = alpha_tokens::<F>(a, b);
                let base = self.p.conn_base(i);
                let (u, x1, x2) =
                    (format_ident!("{}_u", base), format_ident!("{}_x1", base), format_ident!("{}_x2", base));
                self.code.update.push(quote! {
                    let (a, b) = #ab;
                    ::snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &self.#u);
                });
            }
        }
    }
}

/// The coefficients of an alpha synapse as literals: `(A, B)`.
pub(super) fn alpha_tokens<F: Emit>(a: [[f64; 2]; 2], b: [f64; 2]) -> TokenStream {
    let [[a00, a01], [a10, a11]] = a.map(|r| r.map(|x| F::from_f64(x).lit()));
    let [b0, b1] = b.map(|x| F::from_f64(x).lit());
    quote!(([[#a00, #a01], [#a10, #a11]], [#b0, #b1]))
}
