//! The IR: one flat, validated network. Templates, loops and groups are expanded, names
//! resolved, table expressions folded and every size is known. Objects live in arenas and
//! refer to each other by typed ids; each keeps its source span and its path (the dotted
//! name a user sees, e.g. `reflexes.contact[thumb].inter`).
//!
//! The NEF build, training, the reference simulator and the code generator read only
//! this and its [`Graph`] (from [`validate`]).

pub mod dual;
pub mod expr;
pub mod graph;
pub mod names;
mod validate;
pub use graph::Graph;
pub use validate::validate;

pub use expr::{Builtin, Function, ScalarExpr};

use crate::source::Span;
use serde::Serialize;
use std::marker::PhantomData;

/// A typed index into an [`Arena`].
#[derive(Serialize)]
#[serde(transparent)]
pub struct Id<T> {
    index: u32,
    #[serde(skip)]
    _kind: PhantomData<fn() -> T>,
}

impl<T> Id<T> {
    pub fn new(index: usize) -> Id<T> {
        Id { index: index as u32, _kind: PhantomData }
    }
    pub fn index(self) -> usize {
        self.index as usize
    }
}
impl<T> Clone for Id<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Id<T> {}
impl<T> PartialEq for Id<T> {
    fn eq(&self, o: &Self) -> bool {
        self.index == o.index
    }
}
impl<T> Eq for Id<T> {}
impl<T> std::hash::Hash for Id<T> {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.index.hash(h)
    }
}
impl<T> PartialOrd for Id<T> {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl<T> Ord for Id<T> {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.index.cmp(&o.index)
    }
}
impl<T> std::fmt::Debug for Id<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "#{}", self.index)
    }
}

#[derive(Debug, Clone, Serialize)]
#[serde(transparent)]
pub struct Arena<T> {
    items: Vec<T>,
}

impl<T> Default for Arena<T> {
    fn default() -> Self {
        Arena { items: Vec::new() }
    }
}

impl<T> Arena<T> {
    pub fn push(&mut self, item: T) -> Id<T> {
        self.items.push(item);
        Id::new(self.items.len() - 1)
    }
    pub fn len(&self) -> usize {
        self.items.len()
    }
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
    pub fn iter(&self) -> impl Iterator<Item = (Id<T>, &T)> {
        self.items.iter().enumerate().map(|(i, t)| (Id::new(i), t))
    }
    pub fn values(&self) -> impl Iterator<Item = &T> {
        self.items.iter()
    }
}

impl<T> std::ops::Index<Id<T>> for Arena<T> {
    type Output = T;
    fn index(&self, id: Id<T>) -> &T {
        &self.items[id.index()]
    }
}
impl<T> std::ops::IndexMut<Id<T>> for Arena<T> {
    fn index_mut(&mut self, id: Id<T>) -> &mut T {
        &mut self.items[id.index()]
    }
}

pub type EnsembleId = Id<Ensemble>;
pub type NodeId = Id<Node>;
pub type PopulationId = Id<Population>;
pub type ConnectionId = Id<Connection>;
pub type SynapseGroupId = Id<SynapseGroup>;
pub type ParamId = Id<Param>;
pub type SubnetId = Id<Subnet>;

/// The whole network.
#[derive(Debug, Clone, Serialize)]
pub struct Model {
    pub name: String,
    /// Step in seconds.
    pub dt: f64,
    pub seed: u64,
    pub subnets: Arena<Subnet>,
    pub ensembles: Arena<Ensemble>,
    pub populations: Arena<Population>,
    pub nodes: Arena<Node>,
    pub connections: Arena<Connection>,
    pub synapse_groups: Arena<SynapseGroup>,
    pub params: Arena<Param>,
    pub probes: Vec<Probe>,
    pub datasets: Vec<Dataset>,
    pub trainings: Vec<Training>,
}

/// A namespace: the model root, a `group`, or one `net` instance of a template. Used for
/// per-sub-network reports and for object paths.
#[derive(Debug, Clone, Serialize)]
pub struct Subnet {
    pub path: String,
    pub parent: Option<SubnetId>,
    /// The template a `net` instantiates; `None` for groups and the root.
    pub template: Option<String>,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NeuronType {
    Lif { tau_rc: f64, tau_ref: f64, min_voltage: f64, amplitude: f64 },
    LifRate { tau_rc: f64, tau_ref: f64, amplitude: f64 },
    Relu { amplitude: f64 },
}

impl NeuronType {
    pub const NENGO_LIF: NeuronType =
        NeuronType::Lif { tau_rc: 0.02, tau_ref: 0.002, min_voltage: 0.0, amplitude: 1.0 };

    pub fn is_spiking(&self) -> bool {
        matches!(self, NeuronType::Lif { .. })
    }
}

/// A distribution over scalars (max rates, intercepts), or given values.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Dist {
    Uniform {
        low: f64,
        high: f64,
    },
    Gaussian {
        mean: f64,
        std: f64,
    },
    Choice {
        options: Vec<f64>,
    },
    Constant {
        value: f64,
    },
    /// One value per neuron, in order.
    Values {
        values: Vec<f64>,
    },
}

/// How to choose points in `dims` dimensions (encoders, eval points).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Points {
    /// Evenly spread on the unit sphere's surface (Nengo's ScatteredHypersphere, surface).
    Sphere,
    /// Evenly spread in the unit ball.
    Ball,
    /// A share of the points evenly spread in the shell `inner ≤ |x| ≤ outer` of the unit
    /// ball, the rest in the whole ball: evaluation points dense where a function matters
    /// most (an oscillator's limit cycle) without leaving the rest of the space empty.
    Shell { inner: f64, outer: f64, share: f64 },
    /// Each component from a distribution.
    Each { dist: Dist },
    /// Given points, row-major `rows × dims`.
    Given { rows: usize, values: Vec<f64> },
}

#[derive(Debug, Clone, Serialize)]
pub struct Ensemble {
    pub path: String,
    pub subnet: SubnetId,
    pub n_neurons: usize,
    pub dims: usize,
    pub radius: f64,
    pub neuron: NeuronType,
    pub max_rates: Dist,
    pub intercepts: Dist,
    /// Gain and bias given directly, overriding `max_rates` and `intercepts`.
    pub gain_bias: Option<(Vec<f64>, Vec<f64>)>,
    pub encoders: Points,
    pub normalize_encoders: bool,
    pub eval_points: Points,
    /// `None`: Nengo's rule, max(clip(500·d, 750, 2500), 2n).
    pub eval_count: Option<usize>,
    pub seed: Option<u64>,
    #[serde(skip)]
    pub span: Span,
}

/// Neurons without decoders: explicit spiking networks wired by [`SynapseGroup`]s.
#[derive(Debug, Clone, Serialize)]
pub struct Population {
    pub path: String,
    pub subnet: SubnetId,
    pub size: usize,
    /// Grid shape (row-major); `[size]` for a plain list.
    pub shape: Vec<usize>,
    pub neuron: NeuronType,
    /// Constant input current per neuron.
    pub bias: Vec<f64>,
    pub seed: Option<u64>,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Filter {
    Notch { freq: f64, q: f64 },
    Highpass { cutoff: f64, order: usize },
    Lowpass { cutoff: f64, order: usize },
    Rms { window: f64 },
    MovingAverage { window: f64 },
    Integrate,
}

#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NodeKind {
    /// A model input, set by the caller each step. `labels` names the channels when the
    /// size came from a table (row names).
    Input { labels: Option<Vec<String>>, meta: Vec<(String, String)> },
    /// A model output: the sum of what is connected into it.
    Output { labels: Option<Vec<String>>, meta: Vec<(String, String)> },
    /// A template port: passes its input through unchanged.
    Passthrough,
    /// Computes `function(t, x)`.
    Function { function: Function },
    /// Runs the filters in order on each channel, one sample every `stride` steps (the
    /// node's `rate`); the output is held between samples.
    Filters { chain: Vec<Filter>, stride: usize },
}

#[derive(Debug, Clone, Serialize)]
pub struct Node {
    pub path: String,
    pub subnet: SubnetId,
    pub size_in: usize,
    pub size_out: usize,
    pub kind: NodeKind,
    #[serde(skip)]
    pub span: Span,
}

/// A reference to an object that can send or receive values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(tag = "kind", content = "id", rename_all = "snake_case")]
pub enum ObjRef {
    Ensemble(EnsembleId),
    Node(NodeId),
    Population(PopulationId),
}

/// Which quantity of an object a connection reads or writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Port {
    /// The decoded (ensemble) or output (node) vector; on the post side, the input vector.
    Value,
    /// Neuron activities (pre) or input currents (post).
    Neurons,
}

#[derive(Debug, Clone, Serialize)]
pub struct Endpoint {
    pub obj: ObjRef,
    pub port: Port,
    /// Selected components, in order; `None` is all of them.
    pub select: Option<Vec<usize>>,
    /// Size after selection.
    pub size: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Synapse {
    None,
    Lowpass { tau: f64 },
    Alpha { tau: f64 },
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Transform {
    Scalar {
        value: f64,
    },
    /// Elementwise gains; `rows = cols = len`.
    Diagonal {
        values: Vec<f64>,
    },
    /// Row-major `rows × cols`.
    Dense {
        rows: usize,
        cols: usize,
        values: Vec<f64>,
    },
}

impl Transform {
    /// Output size given the input size.
    pub fn rows(&self, cols: usize) -> usize {
        match self {
            Transform::Scalar { .. } => cols,
            Transform::Diagonal { values } => values.len(),
            Transform::Dense { rows, .. } => *rows,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Solver {
    LstsqL2 { reg: f64 },
}

#[derive(Debug, Clone, Serialize)]
pub struct Pes {
    pub rate: f64,
    /// A `param` that overrides `rate` at run time.
    pub rate_param: Option<ParamId>,
    pub pre_synapse: Synapse,
    /// True while no `train` step freezes it: learning continues in the generated code.
    pub online: bool,
}

/// Where a connection delivers its value.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Target {
    Object(Endpoint),
    /// The error signal of a PES connection.
    Learning {
        connection: ConnectionId,
        size: usize,
    },
}

#[derive(Debug, Clone, Serialize)]
pub struct Connection {
    pub path: String,
    pub subnet: SubnetId,
    pub pre: Endpoint,
    pub post: Target,
    /// Decoded function; `None` is the identity. Only meaningful from an ensemble's value
    /// or a node's output.
    pub function: Option<Function>,
    /// Size of the function's output (= `pre.size` without a function).
    pub size_mid: usize,
    pub transform: Transform,
    /// A `param` scaling the transform at run time.
    pub gain_param: Option<ParamId>,
    pub synapse: Synapse,
    /// Extra delay in whole steps.
    pub delay_steps: usize,
    pub solver: Solver,
    pub eval_points: Option<Points>,
    pub learning: Option<Pes>,
    #[serde(skip)]
    pub span: Span,
}

impl Connection {
    pub fn post_size(&self) -> usize {
        match &self.post {
            Target::Object(e) => e.size,
            Target::Learning { size, .. } => *size,
        }
    }
}

/// One explicit synapse: pre neuron, post neuron, weight, extra delay in steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Synapse1 {
    pub pre: u32,
    pub post: u32,
    pub weight: f64,
    pub delay_steps: u32,
}

/// Neuron-to-neuron synapses generated by a rule.
#[derive(Debug, Clone, Serialize)]
pub struct SynapseGroup {
    pub path: String,
    pub subnet: SubnetId,
    pub pre: ObjRef,
    pub post: ObjRef,
    pub synapse: Synapse,
    pub synapses: Vec<Synapse1>,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, Serialize)]
pub struct Param {
    pub path: String,
    /// In SI units.
    pub default: f64,
    /// Power of seconds of the value's unit (0 plain, 1 time, −1 frequency).
    pub unit: i8,
    pub min: Option<f64>,
    pub max: Option<f64>,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ProbeWhat {
    Value,
    Spikes,
    Voltage,
    Activities,
}

#[derive(Debug, Clone, Serialize)]
pub struct Probe {
    pub name: String,
    pub obj: ObjRef,
    pub what: ProbeWhat,
    pub select: Option<Vec<usize>>,
    pub size: usize,
    pub synapse: Synapse,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, Serialize)]
pub struct Dataset {
    pub name: String,
    /// Resolved path of the CSV file.
    pub path: std::path::PathBuf,
    /// Sampling rate in Hz, when the file has no time column.
    pub rate: Option<f64>,
    /// Header columns and where they stand (in the source map).
    #[serde(skip)]
    pub columns: Vec<(String, Span)>,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TrainingKind {
    /// Replay a dataset into the model's inputs (columns matched by name) with PES on,
    /// then keep the learned decoders of `learn`.
    Pes {
        dataset: usize,
        learn: Vec<ConnectionId>,
        epochs: usize,
        /// Replay the dataset cut into windows of this length (seconds), in a new random
        /// order every epoch, instead of in one pass from start to end.
        window: Option<f64>,
        /// The learning rate of epoch `e` (from 0) is the rule's rate × `decay`^e.
        decay: f64,
    },
    /// Solve the decoders of `learn` by regularised least squares over the dataset's
    /// samples: the pre ensemble's activities while the dataset drives `inputs`, against
    /// the dataset's columns of the input `targets` (Nengo's
    /// `Connection(eval_points=X, function=Y)`).
    Decoders {
        dataset: usize,
        learn: Vec<ConnectionId>,
        /// The model inputs the dataset drives; the other inputs stay 0.
        inputs: Vec<NodeId>,
        /// The input whose dataset columns are the targets.
        targets: NodeId,
        activities: FitActivities,
        /// Regularisation (Nengo's LstsqL2 `reg`); `None`: each connection's solver's.
        reg: Option<f64>,
        /// Take a sample every this many steps.
        every: usize,
    },
    /// Fit the transforms of `learn` (connections between nodes) from samples of the
    /// model's nodes while the dataset drives `inputs` (seed 003's training kinds).
    Fit {
        dataset: usize,
        learn: Vec<ConnectionId>,
        /// The model inputs the dataset drives; the other inputs stay 0.
        inputs: Vec<NodeId>,
        /// Take a sample every this many steps.
        every: usize,
        method: FitMethod,
    },
    /// Seed 002 Sec. 2.1: go-cues through `cue` into random neurons of the post
    /// population, the activity run on in windows, and after each window the weights of
    /// `synapses` out of the neurons active in it moved by `step` towards `target` spikes
    /// per window, with the groups `without` switched off.
    NormaliseActivity {
        synapses: SynapseGroupId,
        /// The go-cue: a connection from a node into a population's `.neurons`, whose
        /// transform column is set to one neuron per go-cue.
        cue: ConnectionId,
        without: Vec<SynapseGroupId>,
        target: f64,
        /// Stop once `settle` windows in a row are within `target · (1 ± tolerance)`.
        tolerance: f64,
        /// Window length and the longest run of one go-cue (s).
        window: f64,
        episode: f64,
        step: f64,
        /// Windows at most.
        iterations: usize,
        settle: usize,
    },
    /// Seed 002 Sec. 2.1: a go-cue through `cue` into every neuron of its population in
    /// turn, the time until the activity ends (no spike for `silence`) or `limit`
    /// measured, and the neuron whose time is closest to `duration` made the go-neuron.
    SelectGoNeuron { cue: ConnectionId, duration: f64, limit: f64, silence: f64 },
    /// Seed 002 Sec. 2.2: the weights of `learn` (from the cue's population into
    /// two-neuron populations, neuron 0 moving its joint by +`step` per spike and neuron
    /// 1 by −`step`) fitted so that, after the go-cue, each rule's post reproduces its
    /// column of `targets` in the dataset (a demonstrated trajectory, time-scaled to the
    /// activity): a ridge regression of the currents the target rates need on the
    /// filtered activity, then each neuron's spike count calibrated in `calibrate` runs.
    MotorPrimitives {
        cue: ConnectionId,
        dataset: usize,
        learn: Vec<SynapseGroupId>,
        targets: NodeId,
        step: f64,
        reg: f64,
        calibrate: usize,
        /// The activity ends after `silence` without a spike, at most `limit` after the cue.
        limit: f64,
        silence: f64,
        /// The input whose connections into the motor neurons inhibit them (their output
        /// 1 for full inhibition, 0 for none): their transforms are set so that partial
        /// inhibition scales a neuron's rate in proportion.
        disinhibit: Option<NodeId>,
    },
}

/// What a [`TrainingKind::Fit`] fits.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum FitMethod {
    /// Each connection's transform becomes diag(1 / the largest value of each pre
    /// channel over the samples): normalisation by the maximum voluntary contraction.
    Scale,
    /// One connection `E → U`: NMF of its pre's samples, E ≈ S_M U with as many synergies
    /// as the post has channels; the transform becomes the pseudo-inverse of S_M.
    Nmf { iterations: usize, tol: f64 },
    /// The connections into one node (the code layer), fitted together with a linear
    /// decoder of the step's own to reconstruct the first connection's pre; the best of
    /// `restarts` random starts is kept.
    Autoencoder { iterations: usize, restarts: usize },
    /// The network of nodes from the learned connections to `output`, fitted so that
    /// `output` follows the dataset's columns of the input `targets`; `reg` is the weight
    /// decay (`reg · Σ w²` added to the loss).
    Regression { targets: NodeId, output: NodeId, loss: FitLoss, iterations: usize, warm_start: bool, reg: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "loss", rename_all = "snake_case")]
pub enum FitLoss {
    /// Mean squared error, sample by sample.
    Mse,
    /// The soft-DTW divergence between the output and target sequences (seed 003,
    /// eq. 7): no instant-by-instant alignment.
    SoftDtw { gamma: f64 },
}

/// Which activities of the pre ensemble a dataset fit solves over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FitActivities {
    /// The rate (LIF tuning-curve) activities at the value the ensemble is driven with at
    /// each sample: the dataset's points become evaluation points.
    Rates,
    /// The spikes filtered by the connection's synapse, as the post object receives them.
    Filtered,
}

#[derive(Debug, Clone, Serialize)]
pub struct Training {
    pub name: String,
    pub kind: TrainingKind,
    #[serde(skip)]
    pub span: Span,
}

impl Model {
    pub fn obj_path(&self, r: ObjRef) -> &str {
        match r {
            ObjRef::Ensemble(id) => &self.ensembles[id].path,
            ObjRef::Node(id) => &self.nodes[id].path,
            ObjRef::Population(id) => &self.populations[id].path,
        }
    }

    pub fn obj_subnet(&self, r: ObjRef) -> SubnetId {
        match r {
            ObjRef::Ensemble(id) => self.ensembles[id].subnet,
            ObjRef::Node(id) => self.nodes[id].subnet,
            ObjRef::Population(id) => self.populations[id].subnet,
        }
    }

    /// Number of neurons of an ensemble or population (0 for nodes).
    pub fn neuron_count(&self, r: ObjRef) -> usize {
        match r {
            ObjRef::Ensemble(id) => self.ensembles[id].n_neurons,
            ObjRef::Population(id) => self.populations[id].size,
            ObjRef::Node(_) => 0,
        }
    }

    /// Size of an object's value port: ensemble dims, node output size; populations have
    /// no value.
    pub fn value_size(&self, r: ObjRef) -> usize {
        match r {
            ObjRef::Ensemble(id) => self.ensembles[id].dims,
            ObjRef::Node(id) => self.nodes[id].size_out,
            ObjRef::Population(_) => 0,
        }
    }

    /// Size of an object's input port.
    pub fn input_size(&self, r: ObjRef) -> usize {
        match r {
            ObjRef::Ensemble(id) => self.ensembles[id].dims,
            ObjRef::Node(id) => self.nodes[id].size_in,
            ObjRef::Population(_) => 0,
        }
    }

    pub fn total_neurons(&self) -> usize {
        self.ensembles.values().map(|e| e.n_neurons).sum::<usize>()
            + self.populations.values().map(|p| p.size).sum::<usize>()
    }

    pub fn inputs(&self) -> impl Iterator<Item = (NodeId, &Node)> {
        self.nodes.iter().filter(|(_, n)| matches!(n.kind, NodeKind::Input { .. }))
    }

    pub fn outputs(&self) -> impl Iterator<Item = (NodeId, &Node)> {
        self.nodes.iter().filter(|(_, n)| matches!(n.kind, NodeKind::Output { .. }))
    }

    /// Is `sub` equal to `ancestor` or nested inside it?
    pub fn subnet_within(&self, mut sub: SubnetId, ancestor: SubnetId) -> bool {
        loop {
            if sub == ancestor {
                return true;
            }
            match self.subnets[sub].parent {
                Some(p) => sub = p,
                None => return false,
            }
        }
    }
}
