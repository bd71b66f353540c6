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

use super::expr::{self, Vars};
use super::live::{self, Live};
use super::pool::{usize_lit, Emit, Pool};
use crate::build::filters::Design;
use crate::build::{BuiltModel, DiscreteSynapse};
use crate::ir::{self, Graph, Model, NeuronType, NodeKind, ObjRef, Port, ProbeWhat, Target};
use proc_macro2::{Ident, Literal, TokenStream};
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

/// An `len`-vector at `base[off..]`, or (`broadcast`) one value at `base[off]` read as
/// `len` equal elements.
#[derive(Clone)]
struct Place {
    base: TokenStream,
    off: usize,
    len: usize,
    broadcast: bool,
}

impl Place {
    fn new(base: TokenStream, off: usize, len: usize) -> Place {
        Place { base, off, len, broadcast: false }
    }
    fn field(name: &Ident, len: usize) -> Place {
        Place::new(quote!(self.#name), 0, len)
    }
    /// The same storage read as `len` copies of its first element.
    fn broadcast(self, len: usize) -> Place {
        Place { len, broadcast: true, ..self }
    }
    /// Element `r` (an expression).
    fn at(&self, r: TokenStream) -> TokenStream {
        let b = &self.base;
        if self.broadcast {
            return self.at_lit(0);
        }
        if self.off == 0 {
            quote!(#b[#r])
        } else {
            let o = usize_lit(self.off);
            quote!(#b[#o + #r])
        }
    }
    fn at_lit(&self, r: usize) -> TokenStream {
        let b = &self.base;
        let i = usize_lit(self.off + if self.broadcast { 0 } else { r });
        quote!(#b[#i])
    }
}

struct Field {
    name: Ident,
    ty: TokenStream,
    init: TokenStream,
    bytes: usize,
    doc: String,
}

/// A consumer of a neuron object's fused columns.
struct Fused {
    offset: usize,
    rows: usize,
}

struct Gen<'a, F: Emit> {
    m: &'a Model,
    graph: &'a Graph,
    b: &'a BuiltModel,
    live: Live,
    layout: &'a Layout,
    pool: Pool,
    fields: Vec<Field>,
    params: Vec<Ident>,
    dt: F,
    /// Per connection: where `weighted` is written, and what its post reads.
    weighted: Vec<Option<Place>>,
    reads: Vec<Option<Place>>,
    /// Per connection: whether it carries one row read by every post neuron.
    broadcast: Vec<bool>,
    /// LIF ensembles whose input currents are their encoded input plus broadcast inputs
    /// into their neurons (the one value each, in the order the reference adds them):
    /// the kernel computes them in place (no `j` array).
    encoded_inline: HashMap<ObjRef, Vec<TokenStream>>,
    /// Whether the step calls the shared LIF kernels `lif_step`, `lif_step_encoded`.
    uses_lif_step: bool,
    uses_lif_step_encoded: bool,
    /// The spike lists of the LIF objects, for `Model::spikes`.
    spike_lists: Vec<Ident>,
    /// Per connection taken from its pre's fused columns: offset and rows.
    fused: HashMap<usize, Fused>,
    /// Decoded probes taken from fused columns.
    fused_probes: HashMap<usize, Fused>,
    /// Merged lowpass groups: (a, b) → (state name, input name, size).
    lowpass: Vec<(F, F, usize)>,
    obj_names: HashMap<ObjRef, String>,
    incoming: HashMap<ObjRef, Vec<usize>>,
    outgoing: HashMap<ObjRef, Vec<usize>>,
    incoming_groups: HashMap<ObjRef, Vec<usize>>,
    outgoing_groups: HashMap<ObjRef, Vec<usize>>,
    errors: Vec<Vec<usize>>,
    report: Report,
    pes_apply: Vec<TokenStream>,
    objects: Vec<TokenStream>,
    learn: Vec<TokenStream>,
    update: Vec<TokenStream>,
    update_lines: Vec<TokenStream>,
    record: Vec<TokenStream>,
}

/// A Rust identifier from a model path: `hand.thumb[2]` → `hand_thumb_2`.
pub fn ident_from(path: &str) -> String {
    let mut s: String =
        path.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    let s = s.trim_matches('_').to_string();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        format!("x_{s}")
    } else if syn::parse_str::<Ident>(&s).is_err() {
        format!("{s}_")
    } else {
        s
    }
}

fn lit(n: usize) -> Literal {
    usize_lit(n)
}

pub fn generate<F: Emit>(m: &Model, graph: &Graph, b: &BuiltModel, layout: &Layout) -> Network {
    let live = live::analyse(m);
    let mut g = Gen::<F> {
        m,
        graph,
        b,
        live,
        layout,
        pool: Pool::default(),
        fields: Vec::new(),
        params: unique_idents(m.params.values().map(|p| p.path.as_str())),
        dt: F::from_f64(m.dt),
        weighted: vec![None; m.connections.len()],
        reads: vec![None; m.connections.len()],
        broadcast: vec![false; m.connections.len()],
        encoded_inline: Default::default(),
        uses_lif_step: false,
        uses_lif_step_encoded: false,
        spike_lists: Vec::new(),
        fused: HashMap::new(),
        fused_probes: HashMap::new(),
        lowpass: Vec::new(),
        obj_names: HashMap::new(),
        incoming: HashMap::new(),
        outgoing: HashMap::new(),
        incoming_groups: HashMap::new(),
        outgoing_groups: HashMap::new(),
        errors: vec![Vec::new(); m.connections.len()],
        report: Report { neurons: m.total_neurons(), ..Report::default() },
        pes_apply: Vec::new(),
        objects: Vec::new(),
        learn: Vec::new(),
        update: Vec::new(),
        update_lines: Vec::new(),
        record: Vec::new(),
    };
    g.index();
    g.plan_broadcast();
    g.plan_connections();
    g.plan_fused();
    for &obj in &graph.order {
        if g.live.objects.contains(&obj) {
            g.object(obj);
        } else if !matches!(obj, ObjRef::Node(id) if matches!(m.nodes[id].kind, NodeKind::Input { .. })) {
            g.report.dropped_objects.push(m.obj_path(obj).to_string());
            g.report.dropped_neurons += m.neuron_count(obj);
        }
    }
    g.learning();
    g.updates();
    g.probes();
    g.finish()
}

fn unique_idents<'p>(paths: impl Iterator<Item = &'p str>) -> Vec<Ident> {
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

impl<'a, F: Emit> Gen<'a, F> {
    fn index(&mut self) {
        let m = self.m;
        for (id, e) in m.ensembles.iter() {
            self.obj_names.insert(ObjRef::Ensemble(id), format!("e{}_{}", id.index(), ident_from(&e.path)));
        }
        for (id, p) in m.populations.iter() {
            self.obj_names.insert(ObjRef::Population(id), format!("p{}_{}", id.index(), ident_from(&p.path)));
        }
        for (id, n) in m.nodes.iter() {
            self.obj_names.insert(ObjRef::Node(id), format!("n{}_{}", id.index(), ident_from(&n.path)));
        }
        let graph = self.graph;
        let live = |ids: &[ir::ConnectionId]| -> Vec<usize> {
            ids.iter().map(|c| c.index()).filter(|&c| self.live.connections[c]).collect()
        };
        let live_groups = |ids: &[ir::SynapseGroupId]| -> Vec<usize> {
            ids.iter().map(|g| g.index()).filter(|&g| self.live.groups[g]).collect()
        };
        let mut maps = (HashMap::new(), HashMap::new(), HashMap::new(), HashMap::new());
        for slot in 0..graph.objects() {
            let obj = graph.object(slot);
            for (map, list) in [(&mut maps.0, live(graph.outgoing(obj))), (&mut maps.1, live(graph.incoming(obj)))] {
                if !list.is_empty() {
                    map.insert(obj, list);
                }
            }
            for (map, list) in [
                (&mut maps.2, live_groups(graph.outgoing_groups(obj))),
                (&mut maps.3, live_groups(graph.incoming_groups(obj))),
            ] {
                if !list.is_empty() {
                    map.insert(obj, list);
                }
            }
        }
        let errors = m.connections.iter().map(|(id, _)| live(graph.errors(id))).collect();
        (self.outgoing, self.incoming, self.outgoing_groups, self.incoming_groups) = maps;
        self.errors = errors;
    }

    fn name(&self, obj: ObjRef, suffix: &str) -> Ident {
        format_ident!("{}_{}", self.obj_names[&obj], suffix)
    }

    fn static_name(&self, obj: ObjRef, suffix: &str) -> Ident {
        format_ident!("{}_{}", self.obj_names[&obj].to_uppercase(), suffix)
    }

    fn field(&mut self, name: &Ident, ty: TokenStream, init: TokenStream, bytes: usize, doc: String) {
        self.report.state_bytes += bytes;
        self.fields.push(Field { name: name.clone(), ty, init, bytes, doc });
    }

    /// A `[F; n]` state field starting at zero.
    fn zeros(&mut self, name: &Ident, n: usize, doc: String) {
        let l = lit(n);
        self.field(name, quote!([F; #l]), quote!([0.0; #l]), n * size_of::<F>(), doc);
    }

    fn fsize() -> usize {
        size_of::<F>()
    }

    /// The full output of an object as a place.
    fn full(&self, obj: ObjRef) -> Place {
        let m = self.m;
        match obj {
            ObjRef::Ensemble(_) | ObjRef::Population(_) => Place::field(&self.name(obj, "out"), m.neuron_count(obj)),
            ObjRef::Node(id) => {
                let n = &m.nodes[id];
                match &n.kind {
                    NodeKind::Input { .. } => {
                        let f = format_ident!("{}", io_field(m, id));
                        Place::new(quote!(self.inputs.#f), 0, n.size_out)
                    }
                    NodeKind::Output { .. } => {
                        let f = format_ident!("{}", io_field(m, id));
                        Place::new(quote!(self.outputs.#f), 0, n.size_out)
                    }
                    _ => Place::field(&self.name(obj, "out"), n.size_out),
                }
            }
        }
    }

    fn plan_connections(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !self.live.connections[i] {
                continue;
            }
            let rows = self.rows(i);
            let r = lit(rows);
            let base = format!("c{}_{}", i, ident_from(&c.path));
            let line = format_ident!("{}_line", base);
            let (weighted, out) = match self.b.connections[i].synapse {
                DiscreteSynapse::None => {
                    let w = format_ident!("{}_w", base);
                    self.zeros(&w, rows, format!("`weighted` of {}", c.path));
                    (Place::field(&w, rows), Place::field(&w, rows))
                }
                DiscreteSynapse::Lowpass { a, b } => {
                    let (a, b) = (F::from_f64(a), F::from_f64(b));
                    let k = match self
                        .lowpass
                        .iter()
                        .position(|(x, y, _)| x.to_f64() == a.to_f64() && y.to_f64() == b.to_f64())
                    {
                        Some(k) => k,
                        None => {
                            self.lowpass.push((a, b, 0));
                            self.lowpass.len() - 1
                        }
                    };
                    let off = self.lowpass[k].2;
                    self.lowpass[k].2 += rows;
                    self.report.lowpass_filters += 1;
                    let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
                    (Place::new(quote!(self.#u), off, rows), Place::new(quote!(self.#x), off, rows))
                }
                DiscreteSynapse::Alpha { .. } => {
                    let (u, x1, x2) =
                        (format_ident!("{}_u", base), format_ident!("{}_x1", base), format_ident!("{}_x2", base));
                    self.zeros(&u, rows, format!("`weighted` of {}", c.path));
                    self.zeros(&x1, rows, format!("alpha synapse state 1 of {}", c.path));
                    self.zeros(&x2, rows, format!("alpha synapse state 2 (output) of {}", c.path));
                    (Place::field(&u, rows), Place::field(&x2, rows))
                }
            };
            let reads = if c.delay_steps == 0 {
                out
            } else {
                let slots = c.delay_steps + self.b.connections[i].synapse.states().min(1);
                let s = lit(slots);
                self.field(
                    &line,
                    quote!(snnc_runtime::synapse::Delay<F, #s, #r>),
                    quote!(snnc_runtime::synapse::Delay::new()),
                    slots * rows * Self::fsize() + 8,
                    format!("delay line ({} steps) of {}", c.delay_steps, c.path),
                );
                // Written in the update phase from the synapse output.
                let e = out.at(quote!(r));
                let write = quote! {
                    let v: [F; #r] = core::array::from_fn(|r| #e);
                    self.#line.write(&v);
                };
                self.update_lines.push(write);
                Place::new(quote!(self.#line.read()), 0, rows)
            };
            let logical = self.b.connections[i].weights.rows;
            self.weighted[i] = Some(weighted);
            self.reads[i] = Some(if self.broadcast[i] { reads.broadcast(logical) } else { reads });
        }
        for (k, (_, _, size)) in self.lowpass.clone().iter().enumerate() {
            let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
            self.zeros(&u, *size, format!("inputs (`weighted`) of lowpass group {k}"));
            self.zeros(&x, *size, format!("states (outputs) of lowpass group {k}"));
        }
        self.report.lowpass_groups = self.lowpass.len();
    }

    /// Connections into neurons (no selection, not learned) whose weight rows are all
    /// bit-identical carry one row.
    fn plan_broadcast(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            let w = &self.b.connections[i].weights;
            let into_neurons = match &c.post {
                Target::Object(e) => {
                    e.select.is_none()
                        && match e.obj {
                            ObjRef::Ensemble(_) => e.port == Port::Neurons,
                            ObjRef::Population(_) => true,
                            ObjRef::Node(_) => false,
                        }
                }
                Target::Learning { .. } => false,
            };
            if self.live.connections[i] && into_neurons && w.rows > 1 && !live::learns(m, i) && identical_rows(w) {
                self.broadcast[i] = true;
                self.report.broadcast_connections += 1;
                self.report.broadcast_rows_saved += w.rows - 1;
            }
        }
    }

    /// Whether anything reads the output array of neuron object `obj`: a connection not
    /// taken from its fused columns (neuron selections, functions of neurons, learned
    /// connections and their PES rule), a synapse group, or a probe other than a fused
    /// decoded value or the voltage.
    fn reads_outputs(&self, obj: ObjRef) -> bool {
        let m = self.m;
        let conns = self.outgoing.get(&obj).is_some_and(|cs| cs.iter().any(|c| !self.fused.contains_key(c)));
        let groups = self.outgoing_groups.get(&obj).is_some_and(|g| !g.is_empty());
        let probes = m
            .probes
            .iter()
            .enumerate()
            .any(|(i, p)| p.obj == obj && p.what != ProbeWhat::Voltage && !self.fused_probes.contains_key(&i));
        conns || groups || probes
    }

    /// Rows connection `c` carries: one if it is broadcast.
    fn rows(&self, c: usize) -> usize {
        if self.broadcast[c] {
            1
        } else {
            self.b.connections[c].weights.rows
        }
    }

    /// Whether connection `c` reads its pre's outputs as they are (so it can be fused).
    fn fusable(&self, c: usize) -> bool {
        let conn = &self.m.connections[ir::Id::new(c)];
        let decoded = matches!(conn.pre.obj, ObjRef::Ensemble(_)) && conn.pre.port == Port::Value;
        let neurons = matches!(conn.pre.obj, ObjRef::Ensemble(_) | ObjRef::Population(_))
            && conn.pre.port == Port::Neurons
            && conn.pre.select.is_none()
            && conn.function.is_none();
        (decoded || neurons) && !live::learns(self.m, c)
    }

    fn neuron_type(&self, obj: ObjRef) -> NeuronType {
        match obj {
            ObjRef::Ensemble(id) => self.m.ensembles[id].neuron,
            ObjRef::Population(id) => self.m.populations[id].neuron,
            ObjRef::Node(_) => unreachable!("nodes have no neurons"),
        }
    }

    /// The spike height of a spiking object, computed as the simulator does.
    fn spike_height(&self, obj: ObjRef) -> Option<F> {
        match self.neuron_type(obj) {
            NeuronType::Lif { amplitude, .. } => Some(F::from_f64(amplitude) / self.dt),
            _ => None,
        }
    }

    fn plan_fused(&mut self) {
        let m = self.m;
        let objs: Vec<ObjRef> = m
            .ensembles
            .iter()
            .map(|(id, _)| ObjRef::Ensemble(id))
            .chain(m.populations.iter().map(|(id, _)| ObjRef::Population(id)))
            .filter(|o| self.live.objects.contains(o))
            .collect();
        for obj in objs {
            let n = m.neuron_count(obj);
            let height = self.spike_height(obj);
            let mut columns: Vec<Vec<F>> = vec![Vec::new(); n];
            let mut rows_total = 0;
            let push = |w: &crate::build::Matrix, cols: &mut Vec<Vec<F>>| {
                for (j, col) in cols.iter_mut().enumerate() {
                    for r in 0..w.rows {
                        let x = F::from_f64(w.at(r, j));
                        col.push(match height {
                            Some(h) => x * h,
                            None => x,
                        });
                    }
                }
            };
            for &c in self.outgoing.get(&obj).cloned().unwrap_or_default().iter() {
                if self.fusable(c) {
                    let w = &self.b.connections[c].weights;
                    let first;
                    let w = if self.broadcast[c] {
                        first = crate::build::Matrix { rows: 1, cols: w.cols, data: w.row(0).to_vec() };
                        &first
                    } else {
                        w
                    };
                    self.fused.insert(c, Fused { offset: rows_total, rows: w.rows });
                    push(w, &mut columns);
                    rows_total += w.rows;
                }
            }
            for (i, p) in m.probes.iter().enumerate() {
                if p.obj == obj && p.what == ProbeWhat::Value {
                    if let Some(d) = &self.b.probes[i].decoders {
                        self.fused_probes.insert(i, Fused { offset: rows_total, rows: d.rows });
                        push(d, &mut columns);
                        rows_total += d.rows;
                    }
                }
            }
            if rows_total > 0 {
                let flat: Vec<F> = columns.into_iter().flatten().collect();
                let name = self.static_name(obj, "COLS");
                let kind = if height.is_some() { "spike height folded in" } else { "dense" };
                self.pool.matrix(
                    &name,
                    &flat,
                    rows_total,
                    &format!(" Fused outgoing columns of `{}` ({kind}).", m.obj_path(obj)),
                );
                let acc = self.name(obj, "acc");
                self.zeros(&acc, rows_total, format!("fused weighted sums of {}", m.obj_path(obj)));
                self.report.fused_columns += rows_total;
            }
        }
    }

    /// `dst[sel[r]] += scale[sel[r]] · src[r]` (or without selection / scale).
    fn add_into(&mut self, dst: &Place, src: &Place, sel: Option<&[usize]>, scale: Option<&Ident>) -> TokenStream {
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
                    Some(g) => quote!(snnc_runtime::decode::at(#g, k) * #s),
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
    fn selected(&mut self, var: &Ident, src: &Place, sel: &Option<Vec<usize>>) -> TokenStream {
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
        let code = [self.gather(obj), self.compute(obj), self.emit(obj)];
        let doc = format!("@ {label}");
        self.objects.push(quote! {
            #[doc = #doc]
            { #(#code)* }
        });
    }

    fn conn_post(&self, c: usize) -> Option<&'a ir::Endpoint> {
        match &self.m.connections[ir::Id::new(c)].post {
            Target::Object(e) => Some(e),
            Target::Learning { .. } => None,
        }
    }

    fn group_read(&self, g: usize) -> Place {
        let m = self.m;
        let gr = &m.synapse_groups[ir::Id::new(g)];
        let rows = m.neuron_count(gr.post);
        match self.b.synapse_groups[g].synapse {
            DiscreteSynapse::None => {
                let a = format_ident!("g{}_arr", g);
                Place::new(quote!(self.#a.now(self.steps)), 0, rows)
            }
            DiscreteSynapse::Lowpass { .. } => Place::field(&format_ident!("g{}_x", g), rows),
            DiscreteSynapse::Alpha { .. } => Place::field(&format_ident!("g{}_x2", g), rows),
        }
    }

    fn gather(&mut self, obj: ObjRef) -> TokenStream {
        let m = self.m;
        let conns = self.incoming.get(&obj).cloned().unwrap_or_default();
        let groups = self.incoming_groups.get(&obj).cloned().unwrap_or_default();
        let mut out = Vec::new();
        match obj {
            ObjRef::Ensemble(id) => {
                let e = &m.ensembles[id];
                let (n, d) = (e.n_neurons, e.dims);
                let input = self.name(obj, "in");
                self.zeros(&input, d, format!("decoded input of {}", e.path));
                let dl = lit(d);
                out.push(quote!(self.#input = [0.0; #dl];));
                for &c in &conns {
                    let Some(post) = self.conn_post(c) else { continue };
                    if post.port == Port::Value {
                        let src = self.reads[c].clone().expect("live connection");
                        out.push(self.add_into(&Place::field(&input, d), &src, post.select.as_deref(), None));
                    }
                }
                let (enc, bias, j) = (self.static_name(obj, "ENC"), self.static_name(obj, "BIAS"), self.name(obj, "j"));
                let be = &self.b.ensembles[id.index()];
                let encs: Vec<F> = be.scaled_encoders.data.iter().map(|&x| F::from_f64(x)).collect();
                self.pool.matrix(&enc, &encs, d, &format!(" Scaled encoders (gain / radius) of `{}`.", e.path));
                let biases: Vec<F> = be.bias.iter().map(|&x| F::from_f64(x)).collect();
                self.pool.vector(&bias, &biases, &format!(" Bias currents of `{}`.", e.path));
                let neuron_conns: Vec<usize> = conns
                    .iter()
                    .copied()
                    .filter(|&c| self.conn_post(c).is_some_and(|p| p.port == Port::Neurons))
                    .collect();
                let gain = self.static_name(obj, "GAIN");
                if !neuron_conns.is_empty() {
                    let gains: Vec<F> = be.gain.iter().map(|&x| F::from_f64(x)).collect();
                    self.pool.vector(
                        &gain,
                        &gains,
                        &format!(" Gains of `{}` (scale inputs into its neurons).", e.path),
                    );
                }
                // One value per neuron input, if every one is broadcast to all neurons.
                let shared: Option<Vec<TokenStream>> = neuron_conns
                    .iter()
                    .map(|&c| {
                        let src = self.reads[c].as_ref().expect("live connection");
                        let whole = self.conn_post(c).is_some_and(|p| p.select.is_none());
                        (whole && src.broadcast).then(|| src.at_lit(0))
                    })
                    .collect();
                if let (true, Some(shared), NeuronType::Lif { .. }) = (groups.is_empty(), shared, e.neuron) {
                    self.encoded_inline.insert(obj, shared);
                    return quote!(#(#out)*);
                }
                self.zeros(&j, n, format!("input currents of {}", e.path));
                out.push(quote!(snnc_runtime::decode::encode(#enc, #bias, &self.#input, &mut self.#j);));
                for &g in &groups {
                    let src = self.group_read(g);
                    out.push(self.add_into(&Place::field(&j, n), &src, None, None));
                }
                for c in neuron_conns {
                    let post = self.conn_post(c).expect("object target");
                    let src = self.reads[c].clone().expect("live connection");
                    out.push(self.add_into(&Place::field(&j, n), &src, post.select.as_deref(), Some(&gain)));
                }
            }
            ObjRef::Population(id) => {
                let p = &m.populations[id];
                let (bias, j) = (self.static_name(obj, "BIAS"), self.name(obj, "j"));
                let biases: Vec<F> = p.bias.iter().map(|&x| F::from_f64(x)).collect();
                self.pool.vector(&bias, &biases, &format!(" Bias currents of `{}`.", p.path));
                self.zeros(&j, p.size, format!("input currents of {}", p.path));
                out.push(quote!(self.#j = *#bias;));
                for &c in &conns {
                    let Some(post) = self.conn_post(c) else { continue };
                    let src = self.reads[c].clone().expect("live connection");
                    out.push(self.add_into(&Place::field(&j, p.size), &src, post.select.as_deref(), None));
                }
                for &g in &groups {
                    let src = self.group_read(g);
                    out.push(self.add_into(&Place::field(&j, p.size), &src, None, None));
                }
            }
            ObjRef::Node(id) => {
                let node = &m.nodes[id];
                if matches!(node.kind, NodeKind::Input { .. }) {
                    return quote!();
                }
                let input = self.name(obj, "in");
                self.zeros(&input, node.size_in, format!("input of {}", node.path));
                let l = lit(node.size_in);
                out.push(quote!(self.#input = [0.0; #l];));
                for &c in &conns {
                    let Some(post) = self.conn_post(c) else { continue };
                    let src = self.reads[c].clone().expect("live connection");
                    out.push(self.add_into(&Place::field(&input, node.size_in), &src, post.select.as_deref(), None));
                }
            }
        }
        quote!(#(#out)*)
    }

    fn neurons_step(&mut self, obj: ObjRef, v0: &[f64]) -> TokenStream {
        let m = self.m;
        let n = m.neuron_count(obj);
        let path = m.obj_path(obj).to_string();
        let (j, out) = (self.name(obj, "j"), self.name(obj, "out"));
        let has_out = self.spike_height(obj).is_none() || self.reads_outputs(obj);
        if has_out {
            self.zeros(&out, n, format!("neuron outputs of {path}"));
        }
        // Nothing reads a spiking object's output array: the kernel gets an empty one.
        let out_arg = if has_out { quote!(&mut self.#out) } else { quote!(&mut []) };
        match self.neuron_type(obj) {
            NeuronType::Lif { tau_rc, tau_ref, min_voltage, amplitude } => {
                let p = snnc_runtime::lif::Lif::<F>::new(
                    self.dt,
                    F::from_f64(tau_rc),
                    F::from_f64(tau_ref),
                    F::from_f64(min_voltage),
                    F::from_f64(amplitude),
                );
                let (dt, trc, tref, vmin, spike, decay) =
                    (p.dt.lit(), p.tau_rc.lit(), p.tau_ref.lit(), p.min_voltage.lit(), p.spike.lit(), p.decay.lit());
                let countdown = Literal::u32_unsuffixed(p.countdown);
                let (quiet_x, quiet_s) = self.quiet_inputs(obj);
                let (quiet_x, quiet_s) = (quiet_x.lit(), quiet_s.lit());
                let v0s: Vec<F> = v0.iter().map(|&x| F::from_f64(x)).collect();
                let rest = match self.rest(obj, p.min_voltage, &v0s) {
                    Some(snnc_runtime::lif::Rest { rho, level, slack }) => {
                        let (rho, level, slack) = (rho.lit(), level.lit(), slack.lit());
                        quote!(Some(snnc_runtime::lif::Rest { rho: #rho, level: #level, slack: #slack }))
                    }
                    None => quote!(None),
                };
                let lif = self.static_name(obj, "LIF");
                let (v, r, pf, spk, v0n) = (
                    self.name(obj, "v"),
                    self.name(obj, "r"),
                    self.name(obj, "p"),
                    self.name(obj, "spk"),
                    self.static_name(obj, "V0"),
                );
                self.pool.vector(&v0n, &v0s, &format!(" Initial voltages of `{path}`."));
                self.pool.statics.push(quote! {
                    const #lif: snnc_runtime::lif::Lif<F> = snnc_runtime::lif::Lif {
                        dt: #dt, tau_rc: #trc, tau_ref: #tref, min_voltage: #vmin, spike: #spike, decay: #decay,
                        countdown: #countdown, quiet_x: #quiet_x, quiet_s: #quiet_s, rest: #rest,
                    };
                });
                let nl = lit(n);
                self.field(&v, quote!([F; #nl]), quote!(*#v0n), n * Self::fsize(), format!("voltages of {path}"));
                // The smallest count that holds the refractory period's steps.
                let (count, count_bytes) = match p.countdown {
                    0..=0xff => (quote!(u8), 1),
                    0x100..=0xffff => (quote!(u16), 2),
                    _ => (quote!(u32), 4),
                };
                self.field(
                    &r,
                    quote!([#count; #nl]),
                    quote!([0; #nl]),
                    n * count_bytes,
                    format!("steps left of the refractory periods of {path}"),
                );
                self.zeros(&pf, n, format!("factors of the steps that end the refractory periods of {path}"));
                self.field(
                    &spk,
                    quote!(snnc_runtime::Spikes<#nl>),
                    quote!(snnc_runtime::Spikes::new()),
                    (n * 4 + 9).div_ceil(8) * 8, // indices, length, rest flag
                    format!("neurons of {path} that spiked this step"),
                );
                self.report.event_driven_objects += 1;
                self.spike_lists.push(spk.clone());
                if let Some(shared) = self.encoded_inline.get(&obj) {
                    let (enc, bias, input) =
                        (self.static_name(obj, "ENC"), self.static_name(obj, "BIAS"), self.name(obj, "in"));
                    let gain = if shared.is_empty() {
                        quote!(&[])
                    } else {
                        let g = self.static_name(obj, "GAIN");
                        quote!(#g)
                    };
                    self.uses_lif_step_encoded = true;
                    // SAFETY: the kernel has the target features of the step version
                    // that calls it (`inherit_target`), which dispatch chose for this CPU.
                    return quote! {
                        unsafe {
                            lif_step_encoded(
                                &#lif, #enc, #bias, &self.#input, #gain, &[#(#shared),*],
                                &mut self.#v, &mut self.#r, &mut self.#pf, #out_arg, &mut self.#spk,
                            );
                        }
                    };
                }
                self.uses_lif_step = true;
                // SAFETY: as above.
                quote! {
                    unsafe { lif_step(&#lif, &self.#j, &mut self.#v, &mut self.#r, &mut self.#pf, #out_arg, &mut self.#spk); }
                }
            }
            NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
                self.report.dense_objects += 1;
                let (a, tr, tc) = (F::from_f64(amplitude).lit(), F::from_f64(tau_ref).lit(), F::from_f64(tau_rc).lit());
                quote! {
                    for (o, j) in self.#out.iter_mut().zip(&self.#j) {
                        let x = *j - 1.0;
                        *o = if x > 0.0 { #a / (#tr + #tc * snnc_runtime::Real::log1p(1.0 / x)) } else { 0.0 };
                    }
                }
            }
            NeuronType::Relu { amplitude } => {
                self.report.dense_objects += 1;
                let a = F::from_f64(amplitude).lit();
                quote! {
                    for (o, j) in self.#out.iter_mut().zip(&self.#j) {
                        *o = if *j > 0.0 { #a * *j } else { 0.0 };
                    }
                }
            }
        }
    }

    /// Thresholds below which the inputs of an ensemble whose kernel computes its currents
    /// (`Lif::quiet_x`, `quiet_s`) cannot change them: each of |enc·x| and Σ|gain·s| below
    /// 2⁻⁶² (f64; 2⁻³⁴ for f32) of the smallest |bias|, far below half an ulp of any bias.
    /// Zero (never quiet) for other objects and when a bias is below 2⁻⁶⁰, so that the
    /// rounding of subnormal products stays negligible too.
    fn quiet_inputs(&self, obj: ObjRef) -> (F, F) {
        let (ObjRef::Ensemble(id), Some(shared)) = (obj, self.encoded_inline.get(&obj)) else {
            return (F::ZERO, F::ZERO);
        };
        let be = &self.b.ensembles[id.index()];
        let f = |x: f64| F::from_f64(x).to_f64().abs();
        let min_bias = be.bias.iter().map(|&b| f(b)).fold(f64::INFINITY, f64::min);
        if !(min_bias >= 2f64.powi(-60) && min_bias.is_finite()) {
            return (F::ZERO, F::ZERO);
        }
        let margin = min_bias * if F::RUST == "f32" { 2f64.powi(-34) } else { 2f64.powi(-62) };
        let d = be.scaled_encoders.cols;
        let enc = be.scaled_encoders.data.chunks(d.max(1)).map(|row| row.iter().map(|&e| f(e)).sum::<f64>());
        let enc = enc.fold(0.0, f64::max);
        let gain = be.gain.iter().map(|&g| f(g)).fold(0.0, f64::max) * shared.len() as f64;
        let t = |scale: f64| if scale > 0.0 { F::from_f64(margin / scale) } else { F::from_f64(margin) };
        (t(enc), t(gain))
    }

    /// The test by which a resting ensemble whose kernel computes its currents skips the
    /// steps that cannot wake it (`Lif::rest`), from the constants as the kernel has them.
    fn rest(&self, obj: ObjRef, min_voltage: F, v0: &[F]) -> Option<snnc_runtime::lif::Rest<F>> {
        let (ObjRef::Ensemble(id), Some(shared)) = (obj, self.encoded_inline.get(&obj)) else {
            return None;
        };
        let be = &self.b.ensembles[id.index()];
        let f = |x: &[f64]| x.iter().map(|&x| F::from_f64(x)).collect::<Vec<F>>();
        let (enc, bias, gain) = (f(&be.scaled_encoders.data), f(&be.bias), f(&be.gain));
        let d = be.scaled_encoders.cols;
        snnc_runtime::lif::Rest::new(&enc, d, &bias, &gain, shared.len(), min_voltage, v0)
    }

    fn compute(&mut self, obj: ObjRef) -> TokenStream {
        let m = self.m;
        match obj {
            ObjRef::Ensemble(id) => {
                let v0 = self.b.ensembles[id.index()].initial_voltage.clone();
                self.neurons_step(obj, &v0)
            }
            ObjRef::Population(id) => {
                let v0 = self.b.populations[id.index()].initial_voltage.clone();
                self.neurons_step(obj, &v0)
            }
            ObjRef::Node(id) => {
                let node = &m.nodes[id];
                let input = self.name(obj, "in");
                match &node.kind {
                    NodeKind::Input { .. } => quote!(),
                    NodeKind::Output { .. } => {
                        let f = format_ident!("{}", io_field(m, id));
                        quote!(self.outputs.#f = self.#input;)
                    }
                    NodeKind::Passthrough => {
                        let out = self.name(obj, "out");
                        self.zeros(&out, node.size_out, format!("output of {}", node.path));
                        quote!(self.#out = self.#input;)
                    }
                    NodeKind::Function { function } => {
                        let out = self.name(obj, "out");
                        self.zeros(&out, node.size_out, format!("output of {}", node.path));
                        let vars = Vars { input: quote!(x), time: quote!(t), params: &self.params };
                        let stmts = function.outputs.iter().enumerate().map(|(k, e)| {
                            let k = lit(k);
                            let e = expr::emit(e, &vars);
                            quote!(self.#out[#k] = <F as snnc_runtime::Real>::from_f64(#e);)
                        });
                        let n = lit(node.size_in);
                        quote! {
                            let x: [f64; #n] = core::array::from_fn(|i| snnc_runtime::Real::to_f64(self.#input[i]));
                            #(#stmts)*
                        }
                    }
                    NodeKind::Filters { .. } => self.filter_node(obj),
                }
            }
        }
    }

    fn filter_node(&mut self, obj: ObjRef) -> TokenStream {
        let m = self.m;
        let ObjRef::Node(id) = obj else { unreachable!() };
        let node = &m.nodes[id];
        let ch = node.size_in;
        let chl = lit(ch);
        let (input, out) = (self.name(obj, "in"), self.name(obj, "out"));
        self.zeros(&out, node.size_out, format!("output of {}", node.path));
        // Per filter: its state field (and coefficients), and its step on channel `c`.
        let mut body = Vec::new();
        for (k, d) in self.b.nodes[id.index()].filters.iter().enumerate() {
            match d {
                Design::Sections { sections: s } => {
                    let name = self.static_name(obj, &format!("BQ{k}"));
                    let z = self.name(obj, &format!("z{k}"));
                    let secs = s.iter().map(|q| {
                        let b = q.b.map(|x| F::from_f64(x).lit());
                        let a = q.a.map(|x| F::from_f64(x).lit());
                        let [b0, b1, b2] = b;
                        let [a0, a1] = a;
                        quote!(snnc_runtime::filters::Biquad { b: [#b0, #b1, #b2], a: [#a0, #a1] })
                    });
                    let ns = lit(s.len());
                    self.pool.statics.push(quote! {
                        const #name: [snnc_runtime::filters::Biquad<F>; #ns] = [#(#secs),*];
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
                    let w = self.name(obj, &format!("w{k}"));
                    let l = lit(len);
                    self.field(
                        &w,
                        quote!([snnc_runtime::filters::Window<F, #l>; #chl]),
                        quote!([snnc_runtime::filters::Window::new(); #chl]),
                        ch * (len * Self::fsize() + 8),
                        format!("window of {} (filter {k})", node.path),
                    );
                    body.push(quote! {
                        if let Some(w) = self.#w.get_mut(c) { v = w.step(v, #rms); }
                    });
                }
                Design::Integrate => {
                    let a = self.name(obj, &format!("acc{k}"));
                    self.zeros(&a, ch, format!("integrator of {} (filter {k})", node.path));
                    let dt = self.dt.lit();
                    body.push(quote! {
                        if let Some(a) = self.#a.get_mut(c) { v = snnc_runtime::filters::integrate(a, #dt, v); }
                    });
                }
            }
        }
        quote! {
            for c in 0..#chl {
                let mut v = self.#input[c];
                #(#body)*
                self.#out[c] = v;
            }
        }
    }

    /// Copy rows of a sum into a connection's `weighted`, scaled by its gain parameter.
    fn deliver(&self, c: usize, src: &Place) -> TokenStream {
        let conn = &self.m.connections[ir::Id::new(c)];
        let w = self.weighted[c].clone().expect("live connection");
        let n = lit(w.len);
        let (d, s) = (w.at(quote!(r)), src.at(quote!(r)));
        match conn.gain_param {
            Some(p) => {
                let p = &self.params[p.index()];
                quote! {
                    let g = <F as snnc_runtime::Real>::from_f64(self.params.#p);
                    for r in 0..#n { #d = g * #s; }
                }
            }
            None => quote!(for r in 0..#n { #d = #s; }),
        }
    }

    fn emit(&mut self, obj: ObjRef) -> TokenStream {
        let m = self.m;
        let mut out = Vec::new();
        let full = self.full(obj);
        let is_neurons = !matches!(obj, ObjRef::Node(_));
        if is_neurons && self.fused.keys().any(|c| m.connections[ir::Id::new(*c)].pre.obj == obj)
            || self.fused_probes.keys().any(|p| m.probes[*p].obj == obj)
        {
            let (cols, acc) = (self.static_name(obj, "COLS"), self.name(obj, "acc"));
            let fb = &full.base;
            if self.spike_height(obj).is_some() {
                let spk = self.name(obj, "spk");
                out.push(quote!(snnc_runtime::decode::spikes(#cols, &self.#spk, &mut self.#acc);));
            } else {
                out.push(quote!(snnc_runtime::decode::dense(#cols, &#fb, &mut self.#acc);));
            }
        }
        for c in self.outgoing.get(&obj).cloned().unwrap_or_default() {
            let conn = &m.connections[ir::Id::new(c)];
            let bc = &self.b.connections[c];
            let (rows, cols) = (self.rows(c), bc.weights.cols);
            if let Some(f) = self.fused.get(&c) {
                let acc = self.name(obj, "acc");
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
                self.pes_apply.push(quote! {
                    for (w, d) in self.#wts.iter_mut().flatten().zip(self.#delta.iter().flatten()) { *w += *d; }
                });
                let src = if let Some(h) = self.spike_height(obj) {
                    let spk = self.name(obj, "spk");
                    let h = h.lit();
                    quote!(snnc_runtime::decode::spikes_scaled(&self.#wts, &self.#spk, #h, &mut acc);)
                } else {
                    let fb = &full.base;
                    quote!(snnc_runtime::decode::dense(&self.#wts, &#fb, &mut acc);)
                };
                let d = self.deliver(c, &Place::new(quote!(acc), 0, rows));
                out.push(quote!({ let mut acc = [0.0; #rl]; #src #d }));
                continue;
            }
            self.pool.matrix(&cname, &colmajor, rows, &format!(" Weights of `{}` (by pre column).", conn.path));
            let pre = format_ident!("pre");
            let mut stmts = vec![self.selected(&pre, &full, &conn.pre.select)];
            if let Some(f) = &conn.function {
                // A function of a node's output, computed directly (at t = 0, as the
                // simulator evaluates connection functions).
                let vars = Vars { input: quote!(xf), time: quote!(0.0), params: &self.params };
                let items = f.outputs.iter().map(|e| {
                    let e = expr::emit(e, &vars);
                    quote!(<F as snnc_runtime::Real>::from_f64(#e))
                });
                let nin = lit(conn.pre.size);
                stmts.push(quote! {
                    let xf: [f64; #nin] = pre.map(snnc_runtime::Real::to_f64);
                    let pre: [F; #cl] = [#(#items),*];
                });
            }
            let d = self.deliver(c, &Place::new(quote!(acc), 0, rows));
            out.push(quote!({
                #(#stmts)*
                let mut acc = [0.0; #rl];
                snnc_runtime::decode::dense(#cname, &pre, &mut acc);
                #d
            }));
        }
        for g in self.outgoing_groups.get(&obj).cloned().unwrap_or_default() {
            out.push(self.group_emit(g, &full));
        }
        quote!(#(#out)*)
    }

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
            quote!(snnc_runtime::synapse::Arrivals<F, #rl, #sl>),
            quote!(snnc_runtime::synapse::Arrivals::new()),
            rows * slots * Self::fsize(),
            format!("arrivals of {} per coming step", gr.path),
        );
        let (xa, xb) = (format_ident!("g{}_x", g), format_ident!("g{}_x2", g));
        match self.b.synapse_groups[g].synapse {
            DiscreteSynapse::None => self.update.push(quote!(let _ = self.#arr.take(self.steps);)),
            DiscreteSynapse::Lowpass { a, b } => {
                let (a, b) = (F::from_f64(a).lit(), F::from_f64(b).lit());
                self.zeros(&xa, rows, format!("synapse state of {}", gr.path));
                self.update.push(quote! {
                    let w = self.#arr.take(self.steps);
                    snnc_runtime::synapse::lowpass(#a, #b, &mut self.#xa, &w);
                });
            }
            DiscreteSynapse::Alpha { a, b } => {
                let a = alpha_tokens::<F>(a, b);
                let x1 = format_ident!("g{}_x1", g);
                self.zeros(&x1, rows, format!("synapse state 1 of {}", gr.path));
                self.zeros(&xb, rows, format!("synapse state 2 of {}", gr.path));
                self.update.push(quote! {
                    let w = self.#arr.take(self.steps);
                    let (a, b) = #a;
                    snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#xb, &w);
                });
            }
        }
        let fb = &full.base;
        quote!(self.#arr.deliver(self.steps, &#fb, #on, #pn, #wn, #dn);)
    }

    fn learning(&mut self) {
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !self.live.connections[i] || !live::learns(m, i) {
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
            for e in self.errors[i].clone() {
                let src = self.reads[e].clone().expect("live error connection");
                code.push(self.add_into(&Place::field(&err, rows), &src, None, None));
            }
            let out = self.name(pre, "out");
            let acts = match self.b.connections[i].pes_synapse.expect("a learned connection's PES filter") {
                DiscreteSynapse::None => quote!(self.#out),
                DiscreteSynapse::Lowpass { a, b } => {
                    let (a, b) = (F::from_f64(a).lit(), F::from_f64(b).lit());
                    let x = format_ident!("c{}_acts", i);
                    self.zeros(&x, n, format!("filtered pre activities of {} (PES)", c.path));
                    code.push(quote!(snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &self.#out);));
                    quote!(self.#x)
                }
                DiscreteSynapse::Alpha { a, b } => {
                    let ab = alpha_tokens::<F>(a, b);
                    let (x1, x2) = (format_ident!("c{}_acts1", i), format_ident!("c{}_acts", i));
                    self.zeros(&x1, n, format!("PES pre filter state 1 of {}", c.path));
                    self.zeros(&x2, n, format!("filtered pre activities of {} (PES)", c.path));
                    code.push(quote! {
                        let (a, b) = #ab;
                        snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &self.#out);
                    });
                    quote!(self.#x2)
                }
            };
            let rate = match l.rate_param {
                Some(p) => {
                    let p = &self.params[p.index()];
                    quote!(self.params.#p)
                }
                None => super::pool::float_lit(l.rate, "f64"),
            };
            let (dt, nf) = (super::pool::float_lit(m.dt, "f64"), super::pool::float_lit(n as f64, "f64"));
            code.push(quote! {
                let alpha = <F as snnc_runtime::Real>::from_f64(-#rate * #dt / #nf);
                for (col, a) in self.#delta.iter_mut().zip(&#acts) {
                    for (d, e) in col.iter_mut().zip(&self.#err) { *d = alpha * *e * *a; }
                }
            });
            let doc = format!("@ PES of {}", c.path);
            self.learn.push(quote!(#[doc = #doc] { #(#code)* }));
        }
    }

    fn updates(&mut self) {
        for (k, (a, b, _)) in self.lowpass.clone().into_iter().enumerate() {
            let (u, x) = (format_ident!("lp{}_u", k), format_ident!("lp{}_x", k));
            let (a, b) = (a.lit(), b.lit());
            self.update.insert(0, quote!(snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &self.#u);));
        }
        let m = self.m;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if !self.live.connections[i] {
                continue;
            }
            if let DiscreteSynapse::Alpha { a, b } = self.b.connections[i].synapse {
                let ab = alpha_tokens::<F>(a, b);
                let base = format!("c{}_{}", i, ident_from(&c.path));
                let (u, x1, x2) =
                    (format_ident!("{}_u", base), format_ident!("{}_x1", base), format_ident!("{}_x2", base));
                self.update.push(quote! {
                    let (a, b) = #ab;
                    snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &self.#u);
                });
            }
        }
    }

    fn probes(&mut self) {
        let m = self.m;
        for (i, p) in m.probes.iter().enumerate() {
            let val = format_ident!("probe{}_{}", i, ident_from(&p.name));
            self.zeros(&val, p.size, format!("value of probe `{}` this step", p.name));
            let raw = format_ident!("raw");
            let mut code = Vec::new();
            if let Some(f) = self.fused_probes.get(&i) {
                let acc = self.name(p.obj, "acc");
                let src = Place::new(quote!(self.#acc), f.offset, f.rows);
                code.push(self.selected(&raw, &src, &None));
            } else {
                let src = match (p.obj, p.what) {
                    (ObjRef::Node(_), _) => self.full(p.obj),
                    (obj, ProbeWhat::Voltage) if self.spike_height(obj).is_some() => {
                        Place::field(&self.name(obj, "v"), m.neuron_count(obj))
                    }
                    (obj, _) => self.full(obj),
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
                        snnc_runtime::synapse::lowpass(#a, #b, &mut self.#x, &raw);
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
                        snnc_runtime::synapse::alpha(a, b, &mut self.#x1, &mut self.#x2, &raw);
                    });
                }
            }
            let doc = format!("@ probe `{}`", p.name);
            self.record.push(quote!(#[doc = #doc] { #(#code)* }));
        }
    }

    fn finish(mut self) -> Network {
        let m = self.m;
        // Inputs, outputs, parameters.
        let io = |kind: &str| -> (Vec<TokenStream>, Vec<TokenStream>, Vec<TokenStream>) {
            let (mut fields, mut zeros, mut consts) = (Vec::new(), Vec::new(), Vec::new());
            for (id, n) in m.nodes.iter() {
                let (labels, meta) = match (&n.kind, kind) {
                    (NodeKind::Input { labels, meta }, "in") | (NodeKind::Output { labels, meta }, "out") => {
                        (labels, meta)
                    }
                    _ => continue,
                };
                let f = format_ident!("{}", io_field(m, id));
                let l = lit(n.size_out);
                let mut doc =
                    format!(" `{}` ({} channel{})", n.path, n.size_out, if n.size_out == 1 { "" } else { "s" });
                if !meta.is_empty() {
                    let kv: Vec<String> = meta.iter().map(|(k, v)| format!("{k} = {v:?}")).collect();
                    doc.push_str(&format!("; {}", kv.join(", ")));
                }
                fields.push(quote!(#[doc = #doc] pub #f: [F; #l],));
                zeros.push(quote!(#f: [0.0; #l],));
                if let Some(labels) = labels {
                    let c = format_ident!("{}_ROWS", io_field(m, id).to_uppercase());
                    let doc = format!(" Table rows of `{}`, in channel order.", n.path);
                    consts.push(quote!(#[doc = #doc] pub const #c: [&'static str; #l] = [#(#labels),*];));
                    for (k, lab) in labels.iter().enumerate() {
                        let c = format_ident!("{}_{}", io_field(m, id).to_uppercase(), ident_from(lab).to_uppercase());
                        let k = lit(k);
                        consts.push(quote!(pub const #c: usize = #k;));
                    }
                }
            }
            (fields, zeros, consts)
        };
        let (in_fields, in_zeros, in_consts) = io("in");
        let (out_fields, out_zeros, out_consts) = io("out");
        let param_fields = m.params.values().zip(&self.params).map(|(p, id)| {
            let unit = match p.unit {
                1 => " (seconds)",
                -1 => " (hertz)",
                _ => "",
            };
            let range = match (p.min, p.max) {
                (Some(a), Some(b)) => format!(", range {a}..{b}"),
                (Some(a), None) => format!(", at least {a}"),
                (None, Some(b)) => format!(", at most {b}"),
                _ => String::new(),
            };
            let doc = format!(" `{}`{unit}: default {}{range}", p.path, p.default);
            quote!(#[doc = #doc] pub #id: f64,)
        });
        let param_defaults = m.params.values().zip(&self.params).map(|(p, id)| {
            let v = super::pool::float_lit(p.default, "f64");
            quote!(#id: #v,)
        });
        // Channels of inputs and outputs (`snnc_runtime::Channel`), for tools that drive
        // any model by name: replay, the closed loop, ROS.
        let channel_items = |n: &ir::Node| -> Vec<TokenStream> {
            let labels = match &n.kind {
                NodeKind::Input { labels, .. } | NodeKind::Output { labels, .. } => labels.as_ref(),
                _ => None,
            };
            (0..n.size_out)
                .map(|k| {
                    let (name, size, index) = (&n.path, lit(n.size_out), lit(k));
                    let label = match labels.and_then(|l| l.get(k)) {
                        Some(l) => quote!(Some(#l)),
                        None => quote!(None),
                    };
                    quote!(snnc_runtime::Channel { input: #name, size: #size, index: #index, label: #label })
                })
                .collect()
        };
        let port_item = |n: &ir::Node| -> TokenStream {
            let (labels, meta) = match &n.kind {
                NodeKind::Input { labels, meta } | NodeKind::Output { labels, meta } => {
                    (labels.as_deref().unwrap_or(&[]), &meta[..])
                }
                _ => (&[][..], &[][..]),
            };
            let (name, size) = (&n.path, lit(n.size_out));
            let meta = meta.iter().map(|(k, v)| quote!((#k, #v)));
            quote!(snnc_runtime::Port { name: #name, size: #size, labels: &[#(#labels),*], meta: &[#(#meta),*] })
        };
        let in_ports: Vec<TokenStream> = m.inputs().map(|(_, n)| port_item(n)).collect();
        let out_ports: Vec<TokenStream> = m.outputs().map(|(_, n)| port_item(n)).collect();
        let mut channels = Vec::new();
        let mut set_arms = Vec::new();
        let mut start = 0usize;
        for (id, n) in m.inputs() {
            channels.extend(channel_items(n));
            let f = format_ident!("{}", io_field(m, id));
            let (s, e) = (lit(start), lit(start + n.size_out));
            set_arms.push(quote! {
                c if c < #e => if let Some(x) = self.inputs.#f.get_mut(c - #s) {
                    *x = <F as snnc_runtime::Real>::from_f64(value);
                },
            });
            start += n.size_out;
        }
        let mut out_channels = Vec::new();
        let mut out_values = Vec::new();
        for (id, n) in m.outputs() {
            out_channels.extend(channel_items(n));
            let f = format_ident!("{}", io_field(m, id));
            out_values.push(quote!(self.outputs.#f.iter()));
        }
        let out_chain = out_values.iter().fold(quote!(core::iter::empty::<&F>()), |acc, p| quote!(#acc.chain(#p)));
        let param_items = m.params.values().map(|p| {
            let bound = |b: Option<f64>, inf: TokenStream| match b {
                Some(x) => super::pool::float_lit(x, "f64"),
                None => inf,
            };
            let (path, default) = (p.path.as_str(), super::pool::float_lit(p.default, "f64"));
            let min = bound(p.min, quote!(f64::NEG_INFINITY));
            let max = bound(p.max, quote!(f64::INFINITY));
            quote!(snnc_runtime::Param { path: #path, default: #default, min: #min, max: #max })
        });
        let param_arms = self.params.iter().enumerate().map(|(i, id)| {
            let i = lit(i);
            quote!(#i => self.params.#id = v,)
        });
        let probe_cols: Vec<String> = crate::io::probe_columns(m).into_iter().skip(1).collect();
        let probe_vals: Vec<TokenStream> = m
            .probes
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let v = format_ident!("probe{}_{}", i, ident_from(&p.name));
                quote!(self.#v.iter())
            })
            .collect();
        let probe_chain = probe_vals.iter().fold(quote!(core::iter::empty::<&F>()), |acc, p| quote!(#acc.chain(#p)));
        let spike_lists = &self.spike_lists;
        let spike_count = lit(spike_lists.len());
        // One getter per probe name (two probes whose names map to one identifier: the first).
        let mut getter_names = std::collections::HashSet::new();
        let probe_getters: Vec<TokenStream> = m
            .probes
            .iter()
            .enumerate()
            .filter(|(_, p)| getter_names.insert(ident_from(&p.name)))
            .map(|(i, p)| {
                let v = format_ident!("probe{}_{}", i, ident_from(&p.name));
                let getter = format_ident!("probe_{}", ident_from(&p.name));
                let l = lit(p.size);
                let doc = format!(" Probe `{}` ({:?} of `{}`) this step.", p.name, p.what, m.obj_path(p.obj));
                quote!(#[doc = #doc] pub fn #getter(&self) -> &[F; #l] { &self.#v })
            })
            .collect();
        self.report.constant_bytes = self.pool.bytes.len();
        let state_fields = self.fields.iter().map(|f| {
            let (n, t, d) = (&f.name, &f.ty, format!(" {} ({} bytes)", f.doc, f.bytes));
            quote!(#[doc = #d] #n: #t,)
        });
        let inits: Vec<TokenStream> = self
            .fields
            .iter()
            .map(|f| {
                let (n, i) = (&f.name, &f.init);
                quote!(#n: #i,)
            })
            .collect();
        let resets = self.fields.iter().map(|f| {
            let (n, i) = (&f.name, &f.init);
            quote!(self.#n = #i;)
        });
        let blob_len = lit(self.pool.bytes.len());
        let statics = &self.pool.statics;
        let (name, dt) = (&m.name, super::pool::float_lit(m.dt, "f64"));
        let ty = format_ident!("{}", F::RUST);
        let (pes_apply, objects, learn, update, lines, record) =
            (&self.pes_apply, &self.objects, &self.learn, &self.update, &self.update_lines, &self.record);
        let n_probe = lit(probe_cols.len());
        let blob_file = &self.layout.blob_file;
        let boxed_gate = if self.layout.std_feature { quote!(#[cfg(feature = "std")]) } else { quote!() };
        // One instance of the LIF kernel per ensemble size (and input width), compiled
        // with the features of each step version, instead of a copy per ensemble: the
        // step of a model with 1000 ensembles stays a size rustc builds quickly.
        let lif_step = self.uses_lif_step.then(|| {
            quote! {
                #[multiversion::inherit_target]
                #[inline(never)]
                unsafe fn lif_step<C: snnc_runtime::lif::Count, const N: usize, const M: usize>(
                    lif: &snnc_runtime::lif::Lif<F>,
                    j: &[F; N],
                    v: &mut [F; N],
                    r: &mut [C; N],
                    p: &mut [F; N],
                    out: &mut [F; M],
                    spk: &mut snnc_runtime::Spikes<N>,
                ) {
                    lif.step(j, v, r, p, out, spk)
                }
            }
        });
        let lif_step_encoded = self.uses_lif_step_encoded.then(|| {
            quote! {
                #[multiversion::inherit_target]
                #[inline(never)]
                #[allow(clippy::too_many_arguments)]
                unsafe fn lif_step_encoded<
                    C: snnc_runtime::lif::Count,
                    const N: usize,
                    const D: usize,
                    const G: usize,
                    const K: usize,
                    const M: usize,
                >(
                    lif: &snnc_runtime::lif::Lif<F>,
                    enc: &[[F; D]; N],
                    bias: &[F; N],
                    x: &[F; D],
                    gain: &[F; G],
                    s: &[F; K],
                    v: &mut [F; N],
                    r: &mut [C; N],
                    p: &mut [F; N],
                    out: &mut [F; M],
                    spk: &mut snnc_runtime::Spikes<N>,
                ) {
                    lif.step_encoded(enc, bias, x, gain, s, v, r, p, out, spk)
                }
            }
        });
        let step_body = self_to(
            quote! {
                #lif_step
                #lif_step_encoded
                self.steps += 1;
                let t = self.steps as f64 * DT;
                #(#pes_apply)*
                #(#objects)*
                #(#learn)*
                #(#update)*
                #(#lines)*
                #(#record)*
            },
            "net",
        );
        let neurons = lit(m.total_neurons());
        let items = quote! {
            /// The precision this network was compiled for.
            pub type F = #ty;
            /// Step in seconds.
            pub const DT: f64 = #dt;
            /// The model's name.
            pub const NAME: &str = #name;
            /// Probe CSV columns after `t`, in the order of [`Network::probe_values`].
            pub const PROBE_COLUMNS: [&str; #n_probe] = [#(#probe_cols),*];

            #[cfg(target_endian = "big")]
            compile_error!("the constant pool is little-endian");

            static BLOB: snnc_runtime::blob::Aligned<[u8; #blob_len]> =
                snnc_runtime::blob::Aligned(*include_bytes!(#blob_file));

            #(#statics)*

            /// The model's inputs: set them, then call [`Network::step`]; they hold until changed.
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct Inputs { #(#in_fields)* }
            impl Inputs {
                pub const ZERO: Inputs = Inputs { #(#in_zeros)* };
                #(#in_consts)*
            }
            impl Default for Inputs { fn default() -> Self { Self::ZERO } }

            /// The model's outputs after the last step.
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct Outputs { #(#out_fields)* }
            impl Outputs {
                pub const ZERO: Outputs = Outputs { #(#out_zeros)* };
                #(#out_consts)*
            }
            impl Default for Outputs { fn default() -> Self { Self::ZERO } }

            /// Run-time parameters (`param` in the model): change them between steps
            /// without recompiling.
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct Params { #(#param_fields)* }
            impl Params {
                pub const DEFAULT: Params = Params { #(#param_defaults)* };
            }
            impl Default for Params { fn default() -> Self { Self::DEFAULT } }

            /// The network's state. Every size is a constant and every table a `static`:
            /// `step` allocates nothing and has no panicking path.
            pub struct Network {
                pub inputs: Inputs,
                pub outputs: Outputs,
                pub params: Params,
                steps: u64,
                #(#state_fields)*
            }

            // SAFETY: every field is a float, an integer, or an array or plain struct of them.
            unsafe impl snnc_runtime::Zeroable for Network {}

            impl Default for Network { fn default() -> Self { Self::new() } }

            impl Network {
                /// A network in its initial state. It is large for big models: see [`Network::boxed`].
                pub fn new() -> Network {
                    Network {
                        inputs: Inputs::ZERO,
                        outputs: Outputs::ZERO,
                        params: Params::DEFAULT,
                        steps: 0,
                        #(#inits)*
                    }
                }

                /// A network in its initial state, built on the heap.
                #boxed_gate
                pub fn boxed() -> std::boxed::Box<Network> {
                    let mut n = snnc_runtime::zeroed::boxed_zeroed::<Network>();
                    n.reset();
                    n.params = Params::DEFAULT;
                    n
                }

                /// Back to the initial state; inputs and outputs are zeroed, parameters kept.
                pub fn reset(&mut self) {
                    self.inputs = Inputs::ZERO;
                    self.outputs = Outputs::ZERO;
                    self.steps = 0;
                    #(#resets)*
                }

                /// Steps taken since the start.
                pub fn steps(&self) -> u64 { self.steps }

                /// Simulated time in seconds.
                pub fn time(&self) -> f64 { self.steps as f64 * DT }

                /// Advance one step of `DT`. With the `std` feature the body runs in the
                /// version compiled for the best SIMD extension this CPU has (AVX-512,
                /// AVX2, NEON), chosen once at run time; every version computes the
                /// same bits (no FMA contraction, no reassociation).
                // Not inlined: one call per step costs nothing, and the function stays
                // a symbol (profiles, and the no-panic check of the optimised code).
                #[inline(never)]
                pub fn step(&mut self) -> &Outputs {
                    step_body(self);
                    &self.outputs
                }

                /// This step's probe values as f64, in [`PROBE_COLUMNS`] order.
                pub fn probe_values(&self, out: &mut [f64]) {
                    for (o, v) in out.iter_mut().zip(#probe_chain) {
                        *o = snnc_runtime::Real::to_f64(*v);
                    }
                }

                #(#probe_getters)*
            }

            #[multiversion::multiversion(targets(
                "x86_64+avx512f+avx512vl+avx512bw+avx512dq",
                "x86_64+avx2+fma",
                "aarch64+neon",
            ))]
            fn step_body(net: &mut Network) {
                #step_body
            }

            impl snnc_runtime::Model for Network {
                const NAME: &'static str = NAME;
                const DT: f64 = DT;
                const NEURONS: usize = #neurons;
                const INPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[#(#channels),*];
                const OUTPUT_CHANNELS: &'static [snnc_runtime::Channel] = &[#(#out_channels),*];
                const INPUTS: &'static [snnc_runtime::Port] = &[#(#in_ports),*];
                const OUTPUTS: &'static [snnc_runtime::Port] = &[#(#out_ports),*];
                const PARAMS: &'static [snnc_runtime::Param] = &[#(#param_items),*];
                const PROBE_COLUMNS: &'static [&'static str] = &PROBE_COLUMNS;
                fn reset(&mut self) { Network::reset(self) }
                fn init(&mut self) {
                    Network::reset(self);
                    self.params = Params::DEFAULT;
                }
                fn set_channel(&mut self, ch: usize, value: f64) {
                    match ch {
                        #(#set_arms)*
                        _ => {}
                    }
                }
                fn set_param(&mut self, i: usize, value: f64) {
                    let Some(v) = Self::PARAMS.get(i).and_then(|p| p.clamp(value)) else { return };
                    match i {
                        #(#param_arms)*
                        _ => {}
                    }
                }
                fn advance(&mut self) { self.step(); }
                fn spikes(&self) -> usize {
                    let lists: [usize; #spike_count] = [#(self.#spike_lists.len()),*];
                    lists.into_iter().sum()
                }
                fn output_values(&self, out: &mut [f64]) {
                    for (o, v) in out.iter_mut().zip(#out_chain) {
                        *o = snnc_runtime::Real::to_f64(*v);
                    }
                }
                fn probe_values(&self, out: &mut [f64]) { Network::probe_values(self, out) }
            }
        };
        Network { items, blob: self.pool.bytes, report: self.report }
    }
}

/// Whether every row of `w` is bit-identical to the first.
fn identical_rows(w: &crate::build::Matrix) -> bool {
    (1..w.rows).all(|r| (0..w.cols).all(|j| w.at(r, j).to_bits() == w.at(0, j).to_bits()))
}

/// `tokens` with every `self` renamed (the step body becomes a free function, which
/// multiversion needs).
fn self_to(tokens: TokenStream, name: &str) -> TokenStream {
    use proc_macro2::{Group, TokenTree};
    tokens
        .into_iter()
        .map(|t| match t {
            TokenTree::Ident(i) if i == "self" => TokenTree::Ident(Ident::new(name, i.span())),
            TokenTree::Group(g) => {
                let mut n = Group::new(g.delimiter(), self_to(g.stream(), name));
                n.set_span(g.span());
                TokenTree::Group(n)
            }
            other => other,
        })
        .collect()
}

fn alpha_tokens<F: Emit>(a: [[f64; 2]; 2], b: [f64; 2]) -> TokenStream {
    let [[a00, a01], [a10, a11]] = a.map(|r| r.map(|x| F::from_f64(x).lit()));
    let [b0, b1] = b.map(|x| F::from_f64(x).lit());
    quote!(([[#a00, #a01], [#a10, #a11]], [#b0, #b1]))
}

/// The field name of an input or output in `Inputs` / `Outputs`.
fn io_field(m: &Model, id: ir::NodeId) -> String {
    ident_from(&m.nodes[id].path)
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
