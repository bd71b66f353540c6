//! Emitter for neuron objects (ensembles and populations): gathering their input
//! currents (encoders, biases, synapse groups, inputs into neurons scaled by gain) and
//! stepping them — LIF through the runtime's kernels (`Lif::step`, or
//! `Lif::step_encoded` when the kernel computes the currents itself), rate neurons in
//! place.

use super::emitter::{lit, Emitter};
use super::place::Place;
use crate::codegen::pool::Emit;
use crate::ir::{NeuronType, ObjRef, Port};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// Why a kernel call is sound, written above each one in the generated code.
const SAFETY_KERNEL: &str = "@ SAFETY: the kernel has the target features of this step version (`inherit_target`), which run-time detection chose for this CPU (no features in the default version, where the call is safe).";

impl<F: Emit> Emitter<'_, '_, F> {
    /// Sum what an ensemble's incoming connections and synapse groups deliver into its
    /// decoded input and its currents, in the order the reference adds them.
    pub(super) fn gather_ensemble(&mut self, obj: ObjRef) -> TokenStream {
        let ObjRef::Ensemble(id) = obj else { unreachable!("an ensemble") };
        let (m, p) = (self.m, self.p);
        let conns = p.incoming(obj);
        let groups = p.incoming_groups(obj);
        let mut out = Vec::new();
        let e = &m.ensembles[id];
        let (n, d) = (e.n_neurons, e.dims);
        let input = p.name(obj, "in");
        self.zeros(&input, d, format!("decoded input of {}", e.path));
        let dl = lit(d);
        out.push(quote!(self.#input = [0.0; #dl];));
        for &c in conns {
            let Some(post) = p.conn_post(c) else { continue };
            if post.port == Port::Value {
                let src = p.reads[c].clone().expect("live connection");
                out.push(self.add_into(&Place::field(&input, d), &src, post.select.as_deref(), None));
            }
        }
        let (enc, bias, j) = (p.static_name(obj, "ENC"), p.static_name(obj, "BIAS"), p.name(obj, "j"));
        let be = &self.b.ensembles[id.index()];
        let encs: Vec<F> = be.scaled_encoders.data.iter().map(|&x| F::from_f64(x)).collect();
        self.pool.matrix(&enc, &encs, d, &format!(" Scaled encoders (gain / radius) of `{}`.", e.path));
        let biases: Vec<F> = be.bias.iter().map(|&x| F::from_f64(x)).collect();
        self.pool.vector(&bias, &biases, &format!(" Bias currents of `{}`.", e.path));
        let neuron_conns = p.neuron_inputs(obj);
        let gain = p.static_name(obj, "GAIN");
        if !neuron_conns.is_empty() {
            let gains: Vec<F> = be.gain.iter().map(|&x| F::from_f64(x)).collect();
            self.pool.vector(&gain, &gains, &format!(" Gains of `{}` (scale inputs into its neurons).", e.path));
        }
        if p.encoded_inline.contains_key(&obj) {
            return quote!(#(#out)*);
        }
        self.zeros(&j, n, format!("input currents of {}", e.path));
        out.push(quote!(::snnc_runtime::decode::encode(#enc, #bias, &self.#input, &mut self.#j);));
        for &g in groups {
            let src = p.group_read(g);
            out.push(self.add_into(&Place::field(&j, n), &src, None, None));
        }
        for c in neuron_conns {
            let post = p.conn_post(c).expect("object target");
            let src = p.reads[c].clone().expect("live connection");
            out.push(self.add_into(&Place::field(&j, n), &src, post.select.as_deref(), Some(&gain)));
        }
        quote!(#(#out)*)
    }

    /// A population's currents: its biases plus what its connections and synapse groups
    /// deliver.
    pub(super) fn gather_population(&mut self, obj: ObjRef) -> TokenStream {
        let ObjRef::Population(id) = obj else { unreachable!("a population") };
        let (m, p) = (self.m, self.p);
        let mut out = Vec::new();
        let pop = &m.populations[id];
        let (bias, j) = (p.static_name(obj, "BIAS"), p.name(obj, "j"));
        let biases: Vec<F> = pop.bias.iter().map(|&x| F::from_f64(x)).collect();
        self.pool.vector(&bias, &biases, &format!(" Bias currents of `{}`.", pop.path));
        self.zeros(&j, pop.size, format!("input currents of {}", pop.path));
        out.push(quote!(self.#j = *#bias;));
        for &c in p.incoming(obj) {
            let Some(post) = p.conn_post(c) else { continue };
            let src = p.reads[c].clone().expect("live connection");
            out.push(self.add_into(&Place::field(&j, pop.size), &src, post.select.as_deref(), None));
        }
        for &g in p.incoming_groups(obj) {
            let src = p.group_read(g);
            out.push(self.add_into(&Place::field(&j, pop.size), &src, None, None));
        }
        quote!(#(#out)*)
    }

    /// One step of a neuron object's neurons.
    pub(super) fn neurons_step(&mut self, obj: ObjRef) -> TokenStream {
        let (m, p) = (self.m, self.p);
        let v0: &[f64] = match obj {
            ObjRef::Ensemble(id) => &self.b.ensembles[id.index()].initial_voltage,
            ObjRef::Population(id) => &self.b.populations[id.index()].initial_voltage,
            ObjRef::Node(_) => unreachable!("nodes have no neurons"),
        };
        let n = m.neuron_count(obj);
        let path = m.obj_path(obj).to_string();
        let (j, out) = (p.name(obj, "j"), p.name(obj, "out"));
        let has_out = p.spike_height(obj).is_none() || p.reads_outputs(obj);
        if has_out {
            self.zeros(&out, n, format!("neuron outputs of {path}"));
        }
        // Nothing reads a spiking object's output array: the kernel gets an empty one.
        let out_arg = if has_out { quote!(&mut self.#out) } else { quote!(&mut []) };
        match p.neuron_type(obj) {
            NeuronType::Lif { tau_rc, tau_ref, min_voltage, amplitude } => {
                let l = ::snnc_runtime::lif::Lif::<F>::new(
                    p.dt,
                    F::from_f64(tau_rc),
                    F::from_f64(tau_ref),
                    F::from_f64(min_voltage),
                    F::from_f64(amplitude),
                );
                let (dt, trc, tref, vmin, spike, decay) =
                    (l.dt.lit(), l.tau_rc.lit(), l.tau_ref.lit(), l.min_voltage.lit(), l.spike.lit(), l.decay.lit());
                let countdown = Literal::u32_unsuffixed(l.countdown);
                let (quiet_x, quiet_s) = self.quiet_inputs(obj);
                let (quiet_x, quiet_s) = (quiet_x.lit(), quiet_s.lit());
                let v0s: Vec<F> = v0.iter().map(|&x| F::from_f64(x)).collect();
                let rest = match self.rest(obj, l.min_voltage, &v0s) {
                    Some(::snnc_runtime::lif::Rest { rho, level, slack }) => {
                        let (rho, level, slack) = (rho.lit(), level.lit(), slack.lit());
                        quote!(Some(::snnc_runtime::lif::Rest { rho: #rho, level: #level, slack: #slack }))
                    }
                    None => quote!(None),
                };
                let lif = p.static_name(obj, "LIF");
                let (v, r, pf, spk, v0n) = (
                    p.name(obj, "v"),
                    p.name(obj, "r"),
                    p.name(obj, "p"),
                    p.name(obj, "spk"),
                    p.static_name(obj, "V0"),
                );
                self.pool.vector(&v0n, &v0s, &format!(" Initial voltages of `{path}`."));
                self.pool.statics.push(quote! {
                    const #lif: ::snnc_runtime::lif::Lif<F> = ::snnc_runtime::lif::Lif {
                        dt: #dt, tau_rc: #trc, tau_ref: #tref, min_voltage: #vmin, spike: #spike, decay: #decay,
                        countdown: #countdown, quiet_x: #quiet_x, quiet_s: #quiet_s, rest: #rest,
                    };
                });
                let nl = lit(n);
                self.field(&v, quote!([F; #nl]), quote!(*#v0n), n * Self::fsize(), format!("voltages of {path}"));
                // The smallest count that holds the refractory period's steps.
                let (count, count_bytes) = match l.countdown {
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
                    quote!(::snnc_runtime::Spikes<#nl>),
                    quote!(::snnc_runtime::Spikes::new()),
                    (n * 4 + 9).div_ceil(8) * 8, // indices, length, rest flag
                    format!("neurons of {path} that spiked this step"),
                );
                self.report.event_driven_objects += 1;
                self.spike_lists.push(spk.clone());
                if let Some(shared) = p.encoded_inline.get(&obj) {
                    let (enc, bias, input) = (p.static_name(obj, "ENC"), p.static_name(obj, "BIAS"), p.name(obj, "in"));
                    let gain = if shared.is_empty() {
                        quote!(&[])
                    } else {
                        let g = p.static_name(obj, "GAIN");
                        quote!(#g)
                    };
                    self.uses_lif_step_encoded = true;
                    return quote! {
                        #[doc = #SAFETY_KERNEL]
                        #[allow(unused_unsafe)]
                        unsafe {
                            lif_step_encoded(
                                &#lif, #enc, #bias, &self.#input, #gain, &[#(#shared),*],
                                &mut self.#v, &mut self.#r, &mut self.#pf, #out_arg, &mut self.#spk,
                            );
                        }
                    };
                }
                self.uses_lif_step = true;
                quote! {
                    #[doc = #SAFETY_KERNEL]
                    #[allow(unused_unsafe)]
                    unsafe { lif_step(&#lif, &self.#j, &mut self.#v, &mut self.#r, &mut self.#pf, #out_arg, &mut self.#spk); }
                }
            }
            NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
                self.report.dense_objects += 1;
                let (a, tr, tc) = (F::from_f64(amplitude).lit(), F::from_f64(tau_ref).lit(), F::from_f64(tau_rc).lit());
                quote! {
                    for (o, j) in self.#out.iter_mut().zip(&self.#j) {
                        let x = *j - 1.0;
                        *o = if x > 0.0 { #a / (#tr + #tc * ::snnc_runtime::Real::log1p(1.0 / x)) } else { 0.0 };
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
        let (ObjRef::Ensemble(id), Some(shared)) = (obj, self.p.encoded_inline.get(&obj)) else {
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
    fn rest(&self, obj: ObjRef, min_voltage: F, v0: &[F]) -> Option<::snnc_runtime::lif::Rest<F>> {
        let (ObjRef::Ensemble(id), Some(shared)) = (obj, self.p.encoded_inline.get(&obj)) else {
            return None;
        };
        let be = &self.b.ensembles[id.index()];
        let f = |x: &[f64]| x.iter().map(|&x| F::from_f64(x)).collect::<Vec<F>>();
        let (enc, bias, gain) = (f(&be.scaled_encoders.data), f(&be.bias), f(&be.gain));
        let d = be.scaled_encoders.cols;
        ::snnc_runtime::lif::Rest::new(&enc, d, &bias, &gain, shared.len(), min_voltage, v0)
    }
}
