//! The model's boundary as token lists for the public items: the fields of `Inputs` and
//! `Outputs` (with table-row constants), the `Params` fields, the channel and port tables
//! of `::snnc_runtime::Model`, and the probe columns and getters.

use super::emitter::lit;
use super::ident_from;
use super::plan::io_field;
use crate::codegen::pool::float_lit;
use crate::ir::{self, Model, NodeKind};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

/// Fields, zero values and row constants of `Inputs` or `Outputs`.
pub(super) struct IoStruct {
    pub fields: Vec<TokenStream>,
    pub zeros: Vec<TokenStream>,
    pub consts: Vec<TokenStream>,
}

/// The inputs (`outputs = false`) or outputs of the model as struct fields.
pub(super) fn io_struct(m: &Model, outputs: bool) -> IoStruct {
    let mut s = IoStruct { fields: Vec::new(), zeros: Vec::new(), consts: Vec::new() };
    for (id, n) in m.nodes.iter() {
        let (labels, meta) = match (&n.kind, outputs) {
            (NodeKind::Input { labels, meta }, false) | (NodeKind::Output { labels, meta }, true) => (labels, meta),
            _ => continue,
        };
        let f = format_ident!("{}", io_field(m, id));
        let l = lit(n.size_out);
        let mut doc = format!(" `{}` ({} channel{})", n.path, n.size_out, if n.size_out == 1 { "" } else { "s" });
        if !meta.is_empty() {
            let kv: Vec<String> = meta.iter().map(|(k, v)| format!("{k} = {v:?}")).collect();
            doc.push_str(&format!("; {}", kv.join(", ")));
        }
        s.fields.push(quote!(#[doc = #doc] pub #f: [F; #l],));
        s.zeros.push(quote!(#f: [0.0; #l],));
        if let Some(labels) = labels {
            let c = format_ident!("{}_ROWS", io_field(m, id).to_uppercase());
            let doc = format!(" Table rows of `{}`, in channel order.", n.path);
            s.consts.push(quote!(#[doc = #doc] pub const #c: [&'static str; #l] = [#(#labels),*];));
            for (k, lab) in labels.iter().enumerate() {
                let c = format_ident!("{}_{}", io_field(m, id).to_uppercase(), ident_from(lab).to_uppercase());
                let k = lit(k);
                s.consts.push(quote!(pub const #c: usize = #k;));
            }
        }
    }
    s
}

/// `Params` fields and defaults, `Model::PARAMS` entries and the `set_param` arms.
pub(super) struct ParamItems {
    pub fields: Vec<TokenStream>,
    pub defaults: Vec<TokenStream>,
    pub items: Vec<TokenStream>,
    pub arms: Vec<TokenStream>,
}

pub(super) fn params(m: &Model, ids: &[Ident]) -> ParamItems {
    let fields = m
        .params
        .values()
        .zip(ids)
        .map(|(p, id)| {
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
        })
        .collect();
    let defaults = m
        .params
        .values()
        .zip(ids)
        .map(|(p, id)| {
            let v = float_lit(p.default, "f64");
            quote!(#id: #v,)
        })
        .collect();
    let items = m
        .params
        .values()
        .map(|p| {
            let bound = |b: Option<f64>, inf: TokenStream| match b {
                Some(x) => float_lit(x, "f64"),
                None => inf,
            };
            let (path, default) = (p.path.as_str(), float_lit(p.default, "f64"));
            let min = bound(p.min, quote!(f64::NEG_INFINITY));
            let max = bound(p.max, quote!(f64::INFINITY));
            quote!(::snnc_runtime::Param { path: #path, default: #default, min: #min, max: #max })
        })
        .collect();
    let arms = ids
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let i = lit(i);
            quote!(#i => self.params.#id = v,)
        })
        .collect();
    ParamItems { fields, defaults, items, arms }
}

/// Channels and ports of inputs and outputs (`::snnc_runtime::Channel`, `Port`), for tools
/// that drive any model by name: replay, the closed loop, ROS; and the `set_channel`
/// arms and the chain of output values.
pub(super) struct Boundary {
    pub in_ports: Vec<TokenStream>,
    pub out_ports: Vec<TokenStream>,
    pub channels: Vec<TokenStream>,
    pub set_arms: Vec<TokenStream>,
    pub out_channels: Vec<TokenStream>,
    pub out_chain: TokenStream,
}

pub(super) fn boundary(m: &Model) -> Boundary {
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
                quote!(::snnc_runtime::Channel { input: #name, size: #size, index: #index, label: #label })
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
        quote!(::snnc_runtime::Port { name: #name, size: #size, labels: &[#(#labels),*], meta: &[#(#meta),*] })
    };
    let in_ports = m.inputs().map(|(_, n)| port_item(n)).collect();
    let out_ports = m.outputs().map(|(_, n)| port_item(n)).collect();
    let mut channels = Vec::new();
    let mut set_arms = Vec::new();
    let mut start = 0usize;
    for (id, n) in m.inputs() {
        channels.extend(channel_items(n));
        let f = format_ident!("{}", io_field(m, id));
        let (s, e) = (lit(start), lit(start + n.size_out));
        set_arms.push(quote!(c if c < #e => self.inputs.#f.get_mut(c - #s),));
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
    Boundary { in_ports, out_ports, channels, set_arms, out_channels, out_chain }
}

/// Probe CSV columns after `t`, the chain of probe values in their order, and one getter
/// per probe name.
pub(super) struct ProbeItems {
    pub columns: Vec<String>,
    pub chain: TokenStream,
    pub getters: Vec<TokenStream>,
}

pub(super) fn probes(m: &Model) -> ProbeItems {
    let columns: Vec<String> = crate::io::probe_columns(m).into_iter().skip(1).collect();
    let values: Vec<TokenStream> = m
        .probes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let v = format_ident!("probe{}_{}", i, ident_from(&p.name));
            quote!(self.#v.iter())
        })
        .collect();
    let chain = values.iter().fold(quote!(core::iter::empty::<&F>()), |acc, p| quote!(#acc.chain(#p)));
    // One getter per probe name (two probes whose names map to one identifier: the first).
    let mut getter_names = std::collections::HashSet::new();
    let getters = m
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
    ProbeItems { columns, chain, getters }
}
