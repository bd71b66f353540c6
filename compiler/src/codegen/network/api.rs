//! The generated network's public items around its step: `F`, `DT`, the constant pool
//! and its views, `Inputs`, `Outputs`, `Params`, the `Network` state struct with `new`,
//! `boxed`, `reset`, `step` (dispatched to the best SIMD version), and its
//! `::snnc_runtime::Model` implementation for tools that drive any model.

use super::emitter::{lit, Emitter};
use super::ports::{self, Boundary, IoStruct, ParamItems, ProbeItems};
use super::Network;
use crate::codegen::pool::{float_lit, Emit};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

impl<F: Emit> Emitter<'_, '_, F> {
    /// The network's items around the step code emitted so far.
    pub(super) fn finish(mut self) -> Network {
        let m = self.m;
        self.report.constant_bytes = self.pool.bytes.len();
        let (inputs, outputs) = (ports::io_struct(m, false), ports::io_struct(m, true));
        let params = ports::params(m, &self.p.params);
        let boundary = ports::boundary(m);
        let probes = ports::probes(m);
        let constants = self.constants(&probes);
        let io = io_types(&inputs, &outputs, &params);
        let network = self.network_type(&probes);
        let step = self.step_fn();
        let model = self.model_impl(&boundary, &params);
        let items = quote!(#constants #io #network #step #model);
        Network { items, blob: self.pool.bytes, report: self.report }
    }

    /// `F`, `DT`, `NAME`, `PROBE_COLUMNS`, and the constant pool with its views.
    fn constants(&self, probes: &ProbeItems) -> TokenStream {
        let m = self.m;
        let (name, dt) = (&m.name, float_lit(m.dt, "f64"));
        let ty = format_ident!("{}", F::RUST);
        let probe_cols = &probes.columns;
        let n_probe = lit(probe_cols.len());
        let blob_len = lit(self.pool.bytes.len());
        let blob_file = &self.p.layout.blob_file;
        let statics = &self.pool.statics;
        quote! {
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

            static BLOB: ::snnc_runtime::blob::Aligned<[u8; #blob_len]> =
                ::snnc_runtime::blob::Aligned(*include_bytes!(#blob_file));

            #(#statics)*
        }
    }

    /// `Network`: the state struct, its constructors, `reset`, `step` and probe getters.
    fn network_type(&self, probes: &ProbeItems) -> TokenStream {
        let state_fields = self.fields.iter().map(|f| {
            let (n, t, d) = (&f.name, &f.ty, format!(" {} ({} bytes)", f.doc, f.bytes));
            quote!(#[doc = #d] #n: #t,)
        });
        let inits = self.fields.iter().map(|f| {
            let (n, i) = (&f.name, &f.init);
            quote!(#n: #i,)
        });
        let resets = self.fields.iter().map(|f| {
            let (n, i) = (&f.name, &f.init);
            quote!(self.#n = #i;)
        });
        let boxed_gate = if self.p.layout.std_feature { quote!(#[cfg(feature = "std")]) } else { quote!() };
        let (probe_chain, probe_getters) = (&probes.chain, &probes.getters);
        // No `Default`: it would put the whole state on the caller's stack unasked.
        let new_doc = format!(
            " A network in its initial state, returned by value: about {} KiB of state, which the \
             caller's stack must hold. For large networks use [`Network::boxed`] (on the heap), or \
             `snnc_runtime::Model::init` on memory of your own (for example a zeroed `static`).",
            self.report.state_bytes.div_ceil(1024)
        );
        quote! {
            /// The network's state. Every size is a constant and every table a `static`:
            /// `step` allocates nothing and has no panicking path.
            pub struct Network {
                pub inputs: Inputs,
                pub outputs: Outputs,
                pub params: Params,
                steps: u64,
                #(#state_fields)*
            }

            #[doc = "@ SAFETY: every field is a float, an integer, or an array or plain struct of them, so all zeros is a valid value."]
            unsafe impl ::snnc_runtime::Zeroable for Network {}

            impl Network {
                #[doc = #new_doc]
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
                    let mut n = ::snnc_runtime::zeroed::boxed_zeroed::<Network>();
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
                        *o = ::snnc_runtime::Real::to_f64(*v);
                    }
                }

                #(#probe_getters)*
            }
        }
    }

    /// The step body as a free function, one version per SIMD extension, with the LIF
    /// kernels it calls.
    fn step_fn(&self) -> TokenStream {
        let c = &self.code;
        let (pes_apply, objects, learn, update, lines, record) =
            (&c.pes_apply, &c.objects, &c.learn, &c.update, &c.update_lines, &c.record);
        let (lif_step, lif_step_encoded) = lif_kernels(self.uses_lif_step, self.uses_lif_step_encoded);
        let t = self.uses_time.then(|| quote!(let t = self.steps as f64 * DT;));
        let step_body = self_to(
            quote! {
                #lif_step
                #lif_step_encoded
                self.steps += 1;
                #t
                #(#pes_apply)*
                #(#objects)*
                #(#learn)*
                #(#update)*
                #(#lines)*
                #(#record)*
            },
            "net",
        );
        quote! {
            #[::multiversion::multiversion(targets(
                "x86_64+avx512f+avx512vl+avx512bw+avx512dq",
                "x86_64+avx2+fma",
                "aarch64+neon",
            ))]
            fn step_body(net: &mut Network) {
                #step_body
            }
        }
    }

    /// `impl ::snnc_runtime::Model for Network`.
    fn model_impl(&self, b: &Boundary, params: &ParamItems) -> TokenStream {
        let neurons = lit(self.m.total_neurons());
        let (channels, out_channels, in_ports, out_ports) = (&b.channels, &b.out_channels, &b.in_ports, &b.out_ports);
        let (set_arms, out_chain) = (&b.set_arms, &b.out_chain);
        let param_items = &params.items;
        let param_arms = &params.arms;
        let value = if param_arms.is_empty() { quote!(_value) } else { quote!(value) };
        let set_param = if param_arms.is_empty() {
            quote!(Err(::snnc_runtime::OutOfRange { index: i, len: 0 }))
        } else {
            quote! {
                let p = Self::PARAMS.get(i).ok_or(::snnc_runtime::OutOfRange { index: i, len: Self::PARAMS.len() })?;
                if let Some(v) = p.clamp(value) {
                    match i {
                        #(#param_arms)*
                        _ => {}
                    }
                }
                Ok(())
            }
        };
        let spike_lists = &self.spike_lists;
        let spike_count = lit(spike_lists.len());
        quote! {
            impl ::snnc_runtime::Model for Network {
                type Real = F;
                const NAME: &'static str = NAME;
                const DT: f64 = DT;
                const NEURONS: usize = #neurons;
                const INPUT_CHANNELS: &'static [::snnc_runtime::Channel] = &[#(#channels),*];
                const OUTPUT_CHANNELS: &'static [::snnc_runtime::Channel] = &[#(#out_channels),*];
                const INPUTS: &'static [::snnc_runtime::Port] = &[#(#in_ports),*];
                const OUTPUTS: &'static [::snnc_runtime::Port] = &[#(#out_ports),*];
                const PARAMS: &'static [::snnc_runtime::Param] = &[#(#param_items),*];
                const PROBE_COLUMNS: &'static [&'static str] = &PROBE_COLUMNS;
                fn reset(&mut self) { Network::reset(self) }
                fn init(&mut self) {
                    Network::reset(self);
                    self.params = Params::DEFAULT;
                }
                fn set_channel(&mut self, ch: usize, value: f64) -> Result<(), ::snnc_runtime::OutOfRange> {
                    let x: Option<&mut F> = match ch {
                        #(#set_arms)*
                        _ => None,
                    };
                    let x = x.ok_or(::snnc_runtime::OutOfRange { index: ch, len: Self::INPUT_CHANNELS.len() })?;
                    *x = <F as ::snnc_runtime::Real>::from_f64(value);
                    Ok(())
                }
                fn set_param(&mut self, i: usize, #value: f64) -> Result<(), ::snnc_runtime::OutOfRange> {
                    #set_param
                }
                fn advance(&mut self) { self.step(); }
                fn spikes(&self) -> usize {
                    let lists: [usize; #spike_count] = [#(self.#spike_lists.len()),*];
                    lists.into_iter().sum()
                }
                fn output_values(&self, out: &mut [f64]) {
                    for (o, v) in out.iter_mut().zip(#out_chain) {
                        *o = ::snnc_runtime::Real::to_f64(*v);
                    }
                }
                fn probe_values(&self, out: &mut [f64]) { Network::probe_values(self, out) }
            }
        }
    }
}

/// `Inputs`, `Outputs` and `Params`.
fn io_types(inputs: &IoStruct, outputs: &IoStruct, params: &ParamItems) -> TokenStream {
    let (in_fields, in_zeros, in_consts) = (&inputs.fields, &inputs.zeros, &inputs.consts);
    let (out_fields, out_zeros, out_consts) = (&outputs.fields, &outputs.zeros, &outputs.consts);
    let (param_fields, param_defaults) = (&params.fields, &params.defaults);
    quote! {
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
    }
}

/// One instance of the LIF kernel per ensemble size (and input width), compiled with the
/// features of each step version, instead of a copy per ensemble: the step of a model
/// with 1000 ensembles stays a size rustc builds quickly. They are safe functions (target
/// features on safe functions, Rust ≥ 1.86); a call needs `unsafe` only because
/// multiversion nests the body it compiles per target in a function without the features.
fn lif_kernels(step: bool, encoded: bool) -> (Option<TokenStream>, Option<TokenStream>) {
    let lif_step = step.then(|| {
        quote! {
            #[::multiversion::inherit_target]
            #[inline(never)]
            fn lif_step<C: ::snnc_runtime::lif::Count, const N: usize, const M: usize>(
                lif: &::snnc_runtime::lif::Lif<F>,
                j: &[F; N],
                v: &mut [F; N],
                r: &mut [C; N],
                p: &mut [F; N],
                out: &mut [F; M],
                spk: &mut ::snnc_runtime::Spikes<N>,
            ) {
                lif.step(j, v, r, p, out, spk)
            }
        }
    });
    let lif_step_encoded = encoded.then(|| {
        quote! {
            #[::multiversion::inherit_target]
            #[inline(never)]
            #[allow(clippy::too_many_arguments)]
            fn lif_step_encoded<
                C: ::snnc_runtime::lif::Count,
                const N: usize,
                const D: usize,
                const G: usize,
                const K: usize,
                const M: usize,
            >(
                lif: &::snnc_runtime::lif::Lif<F>,
                enc: &[[F; D]; N],
                bias: &[F; N],
                x: &[F; D],
                gain: &[F; G],
                s: &[F; K],
                v: &mut [F; N],
                r: &mut [C; N],
                p: &mut [F; N],
                out: &mut [F; M],
                spk: &mut ::snnc_runtime::Spikes<N>,
            ) {
                lif.step_encoded(enc, bias, x, gain, s, v, r, p, out, spk)
            }
        }
    });
    (lif_step, lif_step_encoded)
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
