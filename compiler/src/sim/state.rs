//! The simulator's state per object kind: neurons (with Nengo's LIF step), nodes and
//! their filter chains, connections (weights, synapse filters, delay lines, PES), synapse
//! groups (arrivals per coming step) and probes.

use super::filters::FilterState;
use super::Real;
use crate::build::DiscreteSynapse;
use crate::ir::{self, NeuronType};

/// A discretised synapse in the simulator's precision.
#[derive(Debug, Clone, Copy)]
pub(super) enum Filter<F: Real> {
    None,
    /// `x ← a·x + b·u`, output x.
    Lowpass {
        a: F,
        b: F,
    },
    /// `x ← A·x + B·u`, output x₂.
    Alpha {
        a: [[F; 2]; 2],
        b: [F; 2],
    },
}

impl<F: Real> Filter<F> {
    pub(super) fn new(s: &DiscreteSynapse) -> Filter<F> {
        match *s {
            DiscreteSynapse::None => Filter::None,
            DiscreteSynapse::Lowpass { a, b } => Filter::Lowpass { a: F::from_f64(a), b: F::from_f64(b) },
            DiscreteSynapse::Alpha { a, b } => {
                Filter::Alpha { a: a.map(|row| row.map(F::from_f64)), b: b.map(F::from_f64) }
            }
        }
    }

    pub(super) fn states(&self) -> usize {
        match self {
            Filter::None => 0,
            Filter::Lowpass { .. } => 1,
            Filter::Alpha { .. } => 2,
        }
    }

    /// Advance `x` (`states × len`) with input `u`; the output is the last state row.
    pub(super) fn update(&self, x: &mut [F], u: &[F]) {
        let n = u.len();
        match *self {
            Filter::None => {}
            Filter::Lowpass { a, b } => {
                for i in 0..n {
                    x[i] = a * x[i] + b * u[i];
                }
            }
            Filter::Alpha { a, b } => {
                for i in 0..n {
                    let (x1, x2) = (x[i], x[n + i]);
                    x[i] = a[0][0] * x1 + a[0][1] * x2 + b[0] * u[i];
                    x[n + i] = a[1][0] * x1 + a[1][1] * x2 + b[1] * u[i];
                }
            }
        }
    }
}

/// State of one set of neurons (an ensemble's or a population's).
pub(super) struct Neurons<F: Real> {
    pub(super) kind: NeuronType,
    pub(super) bias: Vec<F>,
    pub(super) current: Vec<F>,
    pub(super) voltage: Vec<F>,
    pub(super) refractory: Vec<F>,
    pub(super) out: Vec<F>,
}

impl<F: Real> Neurons<F> {
    pub(super) fn new(kind: NeuronType, bias: &[f64], v0: &[f64]) -> Neurons<F> {
        let n = bias.len();
        Neurons {
            kind,
            bias: bias.iter().map(|&b| F::from_f64(b)).collect(),
            current: vec![F::ZERO; n],
            voltage: v0.iter().map(|&v| F::from_f64(v)).collect(),
            refractory: vec![F::ZERO; n],
            out: vec![F::ZERO; n],
        }
    }

    /// The first neuron whose voltage or refractory time is NaN or infinite: a LIF
    /// neuron there never fires again (its comparisons are all false).
    pub(super) fn first_non_finite(&self) -> Option<usize> {
        self.voltage.iter().zip(&self.refractory).position(|(v, r)| !(v.to_f64().is_finite() && r.to_f64().is_finite()))
    }

    /// One step of the neuron model on `current`.
    pub(super) fn step(&mut self, dt: F) {
        match self.kind {
            NeuronType::Lif { tau_rc, tau_ref, min_voltage, amplitude } => {
                let (tau_rc, tau_ref) = (F::from_f64(tau_rc), F::from_f64(tau_ref));
                let (vmin, spike) = (F::from_f64(min_voltage), F::from_f64(amplitude) / dt);
                for i in 0..self.current.len() {
                    let j = self.current[i];
                    let mut v = self.voltage[i];
                    let r = self.refractory[i] - dt;
                    let mut delta = dt - r;
                    if delta < F::ZERO {
                        delta = F::ZERO;
                    }
                    if delta > dt {
                        delta = dt;
                    }
                    v -= (j - v) * (-delta / tau_rc).expm1();
                    if v > F::ONE {
                        self.out[i] = spike;
                        let t_spike = dt + tau_rc * (-(v - F::ONE) / (j - F::ONE)).log1p();
                        self.voltage[i] = F::ZERO;
                        self.refractory[i] = tau_ref + t_spike;
                    } else {
                        self.out[i] = F::ZERO;
                        if v < vmin {
                            v = vmin;
                        }
                        self.voltage[i] = v;
                        self.refractory[i] = r;
                    }
                }
            }
            NeuronType::LifRate { tau_rc, tau_ref, amplitude } => {
                for i in 0..self.current.len() {
                    let j = self.current[i] - F::ONE;
                    self.out[i] = if j > F::ZERO {
                        F::from_f64(amplitude) / (F::from_f64(tau_ref) + F::from_f64(tau_rc) * (F::ONE / j).log1p())
                    } else {
                        F::ZERO
                    };
                }
            }
            NeuronType::Relu { amplitude } => {
                for i in 0..self.current.len() {
                    let j = self.current[i];
                    self.out[i] = if j > F::ZERO { F::from_f64(amplitude) * j } else { F::ZERO };
                }
            }
        }
    }
}

pub(super) struct NodeState<F: Real> {
    pub(super) input: Vec<F>,
    pub(super) output: Vec<F>,
    /// One filter chain per channel (filter nodes).
    pub(super) chains: Vec<Vec<FilterState<F>>>,
}

/// A delay line of `slots` vectors: reading gives what was written `slots` writes ago.
pub(super) struct DelayLine<F: Real> {
    pub(super) data: Vec<F>,
    pub(super) len: usize,
    pub(super) head: usize,
    pub(super) slots: usize,
}

impl<F: Real> DelayLine<F> {
    pub(super) fn new(slots: usize, len: usize) -> DelayLine<F> {
        DelayLine { data: vec![F::ZERO; slots * len], len, head: 0, slots }
    }
    pub(super) fn read(&self) -> &[F] {
        &self.data[self.head * self.len..(self.head + 1) * self.len]
    }
    pub(super) fn write(&mut self, v: &[F]) {
        self.data[self.head * self.len..(self.head + 1) * self.len].copy_from_slice(v);
        self.head = (self.head + 1) % self.slots;
    }
}

pub(super) struct Pes<F: Real> {
    pub(super) rate: f64,
    pub(super) rate_param: Option<ir::ParamId>,
    pub(super) enabled: bool,
    pub(super) delta: Vec<F>,
    /// Pre activities filtered by the pre synapse (state of `filter`).
    pub(super) acts: Vec<F>,
    pub(super) filter: Filter<F>,
    pub(super) error: Vec<F>,
}

pub(super) struct ConnState<F: Real> {
    pub(super) weights: Vec<F>,
    pub(super) rows: usize,
    pub(super) cols: usize,
    pub(super) weighted: Vec<F>,
    pub(super) filter: Filter<F>,
    pub(super) state: Vec<F>,
    /// `None` without delay and synapse: post reads `weighted` in the same step.
    pub(super) line: Option<DelayLine<F>>,
    pub(super) pes: Option<Pes<F>>,
    /// Scratch for the pre quantity when it is not an ensemble's spikes as they are.
    pub(super) pre: Vec<F>,
}

impl<F: Real> ConnState<F> {
    /// What the connection delivers to its post object this step.
    pub(super) fn output(&self) -> &[F] {
        match &self.line {
            None => &self.weighted,
            Some(l) => l.read(),
        }
    }
}

impl<F: Real> GroupState<F> {
    /// The arrivals row of step `steps` (spikes sent `delay` steps before).
    pub(super) fn arrivals_now(&self, steps: u64) -> &[F] {
        let now = steps as usize % (self.arrivals.len() / self.rows);
        &self.arrivals[now * self.rows..(now + 1) * self.rows]
    }

    /// What the group delivers this step: without a synapse, what arrives now; with one,
    /// the filter's previous output.
    pub(super) fn output(&self, steps: u64) -> &[F] {
        match &self.line {
            None => self.arrivals_now(steps),
            Some(l) => l.read(),
        }
    }
}

pub(super) struct GroupState<F: Real> {
    /// Outgoing synapses of each pre neuron: (post, weight, delay).
    pub(super) fanout: Vec<Vec<(u32, F, u32)>>,
    /// Arrivals per future step (`max delay + 1` rows of post size).
    pub(super) arrivals: Vec<F>,
    pub(super) rows: usize,
    pub(super) weighted: Vec<F>,
    pub(super) filter: Filter<F>,
    pub(super) state: Vec<F>,
    pub(super) line: Option<DelayLine<F>>,
}

pub(super) struct ProbeState<F: Real> {
    pub(super) decoders: Option<Vec<F>>,
    pub(super) filter: Filter<F>,
    pub(super) state: Vec<F>,
    pub(super) value: Vec<F>,
    pub(super) data: Vec<f64>,
}
