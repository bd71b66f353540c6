//! Training steps (`train`): PES on a recorded dataset, decoders solved over a dataset's
//! samples (`decoders`), tuning inhibitory weights to a target activity
//! (`normalise_activity`), picking the go-neuron (`select_go_neuron`) and fitting motor
//! primitives to demonstrations (`fit_primitives`), or transforms
//! between nodes fitted from a dataset (`scale`, `nmf`, `autoencoder`, `regression`).

use super::super::props::PropReader;
use super::super::scope::{Entity, ScopeRef};
use super::super::value::Value;
use super::super::{Reported, Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::Ident;
use crate::front::syntax::ast::{Expr, ExprKind, Item, ItemKind};
use crate::ir::{
    ConnectionId, FitActivities, FitLoss, FitMethod, NodeId, NodeKind, ObjRef, Port, Target, Training, TrainingKind,
};
use crate::units::Dim;

/// The training kinds, for `kind = …`.
const KINDS: [&str; 9] = [
    "pes",
    "decoders",
    "normalise_activity",
    "select_go_neuron",
    "fit_primitives",
    "scale",
    "nmf",
    "autoencoder",
    "regression",
];

/// "`pes`, `decoders`, … or `regression`".
fn kinds_list() -> String {
    let (last, rest) = KINDS.split_last().expect("kinds");
    format!("{} or `{last}`", rest.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", "))
}

/// The items of `learn = a` or `learn = [a, b]`.
fn learn_items(e: Option<&Expr>) -> Vec<&Expr> {
    match e.map(|e| &e.kind) {
        Some(ExprKind::Vector(v)) => v.iter().collect(),
        _ => e.into_iter().collect(),
    }
}

impl<'a> Resolver<'a> {
    pub(super) fn training(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Train { name, props } = &item.kind else { unreachable!() };
        let mut p = PropReader::new(self, Some(props), "training step");
        let kind_e = p.expr("kind");
        let kind = match kind_e {
            Some(e) => match self.eval(e, scope)? {
                Value::Symbol(s) if KINDS.contains(&&*s) => s,
                other => return self.type_error(&kinds_list(), &other, e.span),
            },
            None => "pes".into(),
        };
        let kind = match &*kind {
            "pes" => self.pes_training(name, p, scope)?,
            "decoders" => self.decoders_training(name, p, scope)?,
            "normalise_activity" => self.normalise_training(name, p, scope)?,
            "select_go_neuron" => self.select_go_training(name, p, scope)?,
            "fit_primitives" => self.primitives_training(name, p, scope)?,
            fit => self.fit_training(fit, name, p, scope)?,
        };
        if let Some(prev) = self.model.trainings.iter().find(|t| t.name == name.name) {
            let prev = prev.span;
            return self.fail(
                Diagnostic::error("E0302", format!("two training steps are named `{}`", name.name))
                    .at(name.span, "again")
                    .also(prev, "first"),
            );
        }
        self.model.trainings.push(Training { name: name.name.clone(), kind, span: name.span });
        Ok(())
    }

    /// `kind = pes`: PES over the dataset, in one pass or in shuffled windows.
    fn pes_training(&mut self, name: &'a Ident, mut p: PropReader<'a>, scope: &ScopeRef<'a>) -> R<TrainingKind> {
        let data_e = p.expr("data");
        let learn_e = p.expr("learn");
        let epochs = match p.expr("epochs") {
            Some(e) => self.eval_count(e, scope, "epochs", 1, 10_000)?,
            None => 1,
        };
        let window = match p.expr("window") {
            Some(e) => Some(self.eval_positive(e, scope, Dim::TIME, "window", false)?),
            None => None,
        };
        let decay = match p.expr("decay") {
            Some(e) => {
                let d = self.eval_positive(e, scope, Dim::NONE, "decay", false)?;
                if d > 1.0 {
                    return self.fail(
                        Diagnostic::error("E0404", "`decay` must be at most 1 (the rate shrinks each epoch)")
                            .at(e.span, format!("= {d}")),
                    );
                }
                d
            }
            None => 1.0,
        };
        p.finish(self, &["kind", "data", "learn", "epochs", "window", "decay"]);
        let dataset = self.training_dataset(name, data_e, scope)?;
        let learn = self.training_connections(name, learn_e, scope, true)?;
        self.check_columns(dataset)?;
        Ok(TrainingKind::Pes { dataset, learn, epochs, window, decay })
    }

    /// `kind = decoders`: least squares over the dataset's samples.
    fn decoders_training(&mut self, name: &'a Ident, mut p: PropReader<'a>, scope: &ScopeRef<'a>) -> R<TrainingKind> {
        let data_e = p.expr("data");
        let learn_e = p.expr("learn");
        let inputs_e = p.expr("inputs");
        let targets_e = p.expr("targets");
        let activities = match p.expr("activities") {
            Some(e) => match self.eval(e, scope)? {
                Value::Symbol(s) if &*s == "rates" => FitActivities::Rates,
                Value::Symbol(s) if &*s == "filtered" => FitActivities::Filtered,
                other => return self.type_error("`rates` or `filtered`", &other, e.span),
            },
            None => FitActivities::Rates,
        };
        let reg = match p.expr("reg") {
            Some(e) => Some(self.eval_positive(e, scope, Dim::NONE, "reg", false)?),
            None => None,
        };
        let every = self.training_every(p.expr("every"), scope)?;
        p.finish(self, &["kind", "data", "learn", "inputs", "targets", "activities", "reg", "every"]);
        let dataset = self.training_dataset(name, data_e, scope)?;
        let learn = self.training_connections(name, learn_e, scope, false)?;
        let Some(targets_e) = targets_e else {
            return self.fail(
                Diagnostic::error("E0502", "a `decoders` training step needs `targets = input`")
                    .at(name.span, "which dataset columns are the targets?"),
            );
        };
        let targets = self.training_input(targets_e, scope)?;
        let inputs = self.training_inputs(inputs_e, scope, Some(targets))?;
        self.check_columns(dataset)?;
        // The targets must all be in the dataset, and fit every connection's output.
        self.check_targets(dataset, targets, targets_e)?;
        let t = &self.model.nodes[targets];
        let (tpath, tsize) = (t.path.clone(), t.size_out);
        for (&c, e) in learn.iter().zip(learn_items(learn_e)) {
            let conn = &self.model.connections[c];
            if !matches!((conn.pre.obj, conn.pre.port), (ObjRef::Ensemble(_), Port::Value)) {
                let path = conn.path.clone();
                return self.fail(
                    Diagnostic::error("E0503", format!("`{path}` is not decoded from an ensemble"))
                        .at(e.span, "no decoders to solve")
                        .help("`decoders` solves the decoders of a connection from an ensemble's value"),
                );
            }
            if conn.size_mid != tsize {
                let (path, mid) = (conn.path.clone(), conn.size_mid);
                return self.fail(
                    Diagnostic::error(
                        "E0201",
                        format!("`{path}` decodes {mid} values, the targets `{tpath}` have {tsize}"),
                    )
                    .at(e.span, format!("size {mid}"))
                    .also(targets_e.span, format!("size {tsize}")),
                );
            }
        }
        Ok(TrainingKind::Decoders { dataset, learn, inputs, targets, activities, reg, every })
    }

    /// `kind = normalise_activity`: tune inhibitory weights to a target activity.
    fn normalise_training(&mut self, name: &'a Ident, mut p: PropReader<'a>, scope: &ScopeRef<'a>) -> R<TrainingKind> {
        let syn_e = self.needed(name, "normalise_activity", &mut p, "adjust")?;
        let cue_e = self.needed(name, "normalise_activity", &mut p, "cue")?;
        let target_e = self.needed(name, "normalise_activity", &mut p, "target")?;
        let window_e = self.needed(name, "normalise_activity", &mut p, "window")?;
        let step_e = self.needed(name, "normalise_activity", &mut p, "step")?;
        let iter_e = self.needed(name, "normalise_activity", &mut p, "iterations")?;
        let without_e = p.expr("without");
        let tolerance_e = p.expr("tolerance");
        let episode_e = p.expr("episode");
        let settle_e = p.expr("settle");
        p.finish(
            self,
            &[
                "kind",
                "adjust",
                "cue",
                "without",
                "target",
                "tolerance",
                "window",
                "episode",
                "step",
                "iterations",
                "settle",
            ],
        );
        let synapses = self.synapse_rule(syn_e, scope)?;
        if self.model.synapse_groups[synapses].synapses.iter().any(|s| s.weight > 0.0) {
            return self.fail(
                Diagnostic::error("E0503", "`normalise_activity` tunes inhibition: the adjusted weights must be ≤ 0")
                    .at(syn_e.span, "has excitatory weights")
                    .also(self.model.synapse_groups[synapses].span, "declared here"),
            );
        }
        let cue = self.go_cue(cue_e, scope)?;
        let grid = self.model.synapse_groups[synapses].post;
        if self.cue_population(cue) != grid || self.model.synapse_groups[synapses].pre != grid {
            return self.fail(
                Diagnostic::error("E0503", "the go-cue and the adjusted synapses must be in one population")
                    .at(cue_e.span, "cues another population")
                    .help("`adjust` is a recurrent rule of the population the go-cue drives"),
            );
        }
        let mut without = Vec::new();
        for e in learn_items(without_e) {
            let g = self.synapse_rule(e, scope)?;
            if g == synapses {
                return self
                    .fail(Diagnostic::error("E0502", "the adjusted rule cannot be switched off").at(e.span, "here"));
            }
            without.push(g);
        }
        let window = self.eval_positive(window_e, scope, Dim::TIME, "window", false)?;
        let episode = match episode_e {
            Some(e) => self.eval_positive(e, scope, Dim::TIME, "episode", false)?,
            None => 2.0,
        };
        let tolerance = match tolerance_e {
            Some(e) => self.eval_positive(e, scope, Dim::NONE, "tolerance", false)?,
            None => 0.25,
        };
        let dt = self.model.dt;
        let steps = |t: f64| (t / dt).round();
        if steps(window) < 1.0 || episode < window || steps(episode) > 1e6 {
            let at = episode_e.map_or(window_e.span, |e| e.span);
            return self.fail(
                Diagnostic::error(
                    "E0404",
                    "`window` must be at least a step, and `episode` (at most 10⁶ steps) at least a window",
                )
                .at(at, format!("window {window} s, episode {episode} s")),
            );
        }
        let iterations = self.eval_count(iter_e, scope, "iterations", 1, 1_000_000)?;
        // Every window is simulated: bound the whole training.
        if iterations as f64 * steps(window) > 2e7 {
            return self.fail(
                Diagnostic::error("E0504", "`iterations` × `window` must be at most 2·10⁷ steps")
                    .at(iter_e.span, format!("{iterations} windows of {} steps", steps(window))),
            );
        }
        Ok(TrainingKind::NormaliseActivity {
            synapses,
            cue,
            without,
            target: self.eval_positive(target_e, scope, Dim::NONE, "target", false)?,
            tolerance,
            window,
            episode,
            step: self.eval_positive(step_e, scope, Dim::NONE, "step", false)?,
            iterations,
            settle: match settle_e {
                Some(e) => self.eval_count(e, scope, "settle", 1, 1_000_000)?,
                None => 30,
            },
        })
    }

    /// `kind = select_go_neuron`: the go-neuron whose activity lasts closest to `duration`.
    fn select_go_training(&mut self, name: &'a Ident, mut p: PropReader<'a>, scope: &ScopeRef<'a>) -> R<TrainingKind> {
        let cue_e = self.needed(name, "select_go_neuron", &mut p, "cue")?;
        let duration_e = self.needed(name, "select_go_neuron", &mut p, "duration")?;
        let limit_e = p.expr("limit");
        let silence_e = p.expr("silence");
        p.finish(self, &["kind", "cue", "duration", "limit", "silence"]);
        let cue = self.go_cue(cue_e, scope)?;
        let duration = self.eval_positive(duration_e, scope, Dim::TIME, "duration", false)?;
        let limit = match limit_e {
            Some(e) => self.eval_positive(e, scope, Dim::TIME, "limit", false)?,
            None => 1.5 * duration,
        };
        let silence = match silence_e {
            Some(e) => self.eval_positive(e, scope, Dim::TIME, "silence", false)?,
            None => 0.1,
        };
        let n = self.model.neuron_count(self.cue_population(cue)) as f64;
        // Every neuron is run for up to `limit`: bound the whole scan.
        if limit < duration || n * (limit / self.model.dt) > 2e7 {
            return self.fail(
                Diagnostic::error(
                    "E0504",
                    "`limit` must be at least `duration`, and neurons × limit at most 2·10⁷ steps",
                )
                .at(limit_e.map_or(duration_e.span, |e| e.span), format!("{n} neurons × {limit} s")),
            );
        }
        Ok(TrainingKind::SelectGoNeuron { cue, duration, limit, silence })
    }

    /// `kind = fit_primitives`: rules from the cued population into two-neuron motor
    /// populations, fitted to a dataset's demonstrated trajectories.
    fn primitives_training(&mut self, name: &'a Ident, mut p: PropReader<'a>, scope: &ScopeRef<'a>) -> R<TrainingKind> {
        let cue_e = self.needed(name, "fit_primitives", &mut p, "cue")?;
        let data_e = p.expr("data");
        let learn_e = self.needed(name, "fit_primitives", &mut p, "learn")?;
        let targets_e = self.needed(name, "fit_primitives", &mut p, "targets")?;
        let step_e = self.needed(name, "fit_primitives", &mut p, "step")?;
        let reg_e = p.expr("reg");
        let calibrate_e = p.expr("calibrate");
        let limit_e = p.expr("limit");
        let silence_e = p.expr("silence");
        let disinhibit_e = p.expr("disinhibit");
        p.finish(
            self,
            &["kind", "cue", "data", "learn", "targets", "step", "reg", "calibrate", "limit", "silence", "disinhibit"],
        );
        let cue = self.go_cue(cue_e, scope)?;
        let dataset = self.training_dataset(name, data_e, scope)?;
        let grid = self.cue_population(cue);
        let mut learn = Vec::new();
        for e in learn_items(Some(learn_e)) {
            for g in self.rules_in(e, scope)? {
                let rule = &self.model.synapse_groups[g];
                let post_ok = matches!(rule.post, ObjRef::Population(q) if self.model.populations[q].size == 2
                    && self.model.populations[q].neuron.is_spiking());
                if rule.pre != grid || !post_ok {
                    let (path, span) = (rule.path.clone(), rule.span);
                    return self.fail(
                        Diagnostic::error(
                            "E0503",
                            format!("`{path}` is not a rule from the cued population into a pair of LIF motor neurons"),
                        )
                        .at(e.span, "learned here")
                        .also(span, "declared here")
                        .help("each learned rule drives one joint: neuron 0 moves it up, neuron 1 down"),
                    );
                }
                if learn.contains(&g) {
                    return self.fail(Diagnostic::error("E0502", "a synapse rule is named twice").at(e.span, "again"));
                }
                learn.push(g);
            }
        }
        let targets = self.training_input(targets_e, scope)?;
        self.check_columns(dataset)?;
        self.check_targets(dataset, targets, targets_e)?;
        let columns = self.model.nodes[targets].size_out;
        if columns != learn.len() {
            let path = self.model.nodes[targets].path.clone();
            return self.fail(
                Diagnostic::error(
                    "E0201",
                    format!("{} learned rules, but `{path}` has {columns} demonstrated trajectories", learn.len()),
                )
                .at(learn_e.span, format!("{} rules", learn.len()))
                .also(targets_e.span, format!("size {columns}"))
                .help("one target column per learned rule, in the rules' declaration order"),
            );
        }
        let step = self.eval_positive(step_e, scope, Dim::NONE, "step", false)?;
        let reg = match reg_e {
            Some(e) => self.eval_positive(e, scope, Dim::NONE, "reg", true)?,
            None => 0.01,
        };
        let calibrate = match calibrate_e {
            Some(e) => self.eval_count(e, scope, "calibrate", 0, 1000)?,
            None => 30,
        };
        let limit = match limit_e {
            Some(e) => self.eval_positive(e, scope, Dim::TIME, "limit", false)?,
            None => 30.0,
        };
        let silence = match silence_e {
            Some(e) => self.eval_positive(e, scope, Dim::TIME, "silence", false)?,
            None => 0.1,
        };
        // A reference run, three searches of up to `calibrate` runs, and a few checks,
        // each up to `limit`.
        if (3.0 * calibrate as f64 + 6.0) * (limit / self.model.dt) > 2e7 {
            return self.fail(
                Diagnostic::error("E0504", "(3 × `calibrate` + 6) × `limit` must be at most 2·10⁷ steps")
                    .at(limit_e.map_or(name.span, |e| e.span), format!("{} runs of {limit} s", 3 * calibrate + 6)),
            );
        }
        let disinhibit = match disinhibit_e {
            Some(e) => Some(self.disinhibition(e, scope, &learn)?),
            None => None,
        };
        Ok(TrainingKind::MotorPrimitives {
            cue,
            dataset,
            learn,
            targets,
            step,
            reg,
            calibrate,
            limit,
            silence,
            disinhibit,
        })
    }

    /// `disinhibit = input`: an input whose connections into the learned motor neurons
    /// each carry one channel (the inhibition) into all of a pair.
    fn disinhibition(&mut self, e: &'a Expr, scope: &ScopeRef<'a>, learn: &[crate::ir::SynapseGroupId]) -> R<NodeId> {
        let input = self.training_input(e, scope)?;
        let posts: Vec<ObjRef> = learn.iter().map(|&g| self.model.synapse_groups[g].post).collect();
        let bad = self.model.connections.iter().map(|(_, c)| c).find(|c| {
            let Target::Object(p) = &c.post else { return false };
            c.pre.obj == ObjRef::Node(input)
                && posts.contains(&p.obj)
                && (c.size_mid != 1 || p.select.is_some() || p.port != Port::Neurons)
        });
        if let Some(c) = bad {
            let (path, span) = (c.path.clone(), c.span);
            return self.fail(
                Diagnostic::error("E0503", format!("`{path}` is not one inhibition channel into a pair's `.neurons`"))
                    .at(e.span, "disinhibited here")
                    .also(span, "declared here")
                    .help("`target -> motor.neurons : x => 1 - need(x)`: 1 inhibits fully, 0 not at all"),
            );
        }
        Ok(input)
    }

    /// A synapse rule, or every rule declared inside a group (in declaration order).
    fn rules_in(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<Vec<crate::ir::SynapseGroupId>> {
        let r = self.resolve_expr_object(e, scope)?;
        match r.ent {
            Entity::Synapses(g) => Ok(vec![g]),
            Entity::Subnet(s) => {
                let inside = |mut at: Option<crate::ir::SubnetId>| {
                    while let Some(x) = at {
                        if x == s {
                            return true;
                        }
                        at = self.model.subnets[x].parent;
                    }
                    false
                };
                let rules: Vec<_> = self
                    .model
                    .synapse_groups
                    .iter()
                    .filter(|(_, g)| inside(Some(g.subnet)))
                    .map(|(id, _)| id)
                    .collect();
                if rules.is_empty() {
                    return self.fail(
                        Diagnostic::error("E0503", "no synapse rules in this group").at(e.span, "nothing to learn"),
                    );
                }
                Ok(rules)
            }
            other => {
                self.type_error("a synapse rule or a group of them", &Value::Symbol(other.kind_name().into()), e.span)
            }
        }
    }

    /// A required property of a training step.
    fn needed(&mut self, name: &'a Ident, kind: &str, p: &mut PropReader<'a>, k: &str) -> R<&'a Expr> {
        match p.expr(k) {
            Some(e) => Ok(e),
            None => self.fail(
                Diagnostic::error("E0502", format!("`{kind}` needs `{k}`")).at(name.span, format!("`{k}` missing")),
            ),
        }
    }

    fn synapse_rule(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<crate::ir::SynapseGroupId> {
        let r = self.resolve_expr_object(e, scope)?;
        match r.ent {
            Entity::Synapses(g) => Ok(g),
            other => self.type_error("a synapse rule", &Value::Symbol(other.kind_name().into()), e.span),
        }
    }

    /// The go-cue: a connection from a one-channel node into all of a population's
    /// `.neurons` (`conn go = cue -> grid.neurons { transform = zeros(400, 1) }`), whose
    /// transform column the training points at one neuron.
    fn go_cue(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<ConnectionId> {
        let r = self.resolve_expr_object(e, scope)?;
        let Entity::Conn(id) = r.ent else {
            return self.fail(
                Diagnostic::error("E0303", format!("expected the go-cue connection, found {}", r.ent.kind_name()))
                    .at(e.span, "not a connection")
                    .help("name it: `conn go = go_cue -> grid.neurons { transform = zeros(400, 1), synapse = none }`"),
            );
        };
        let c = &self.model.connections[id];
        let from_node =
            matches!(c.pre.obj, ObjRef::Node(n) if self.model.nodes[n].size_out == 1) && c.pre.select.is_none();
        let into_all = matches!(&c.post, Target::Object(p) if matches!(p.obj, ObjRef::Population(_)) && p.port == Port::Neurons && p.select.is_none());
        if !from_node || !into_all || c.function.is_some() {
            let span = c.span;
            return self.fail(
                Diagnostic::error("E0503", "a go-cue connects a one-channel node to all of a population's `.neurons`")
                    .at(e.span, "not such a connection")
                    .also(span, "declared here")
                    .help("`conn go = go_cue -> grid.neurons { transform = zeros(400, 1), synapse = none }`"),
            );
        }
        Ok(id)
    }

    fn cue_population(&self, cue: ConnectionId) -> ObjRef {
        match &self.model.connections[cue].post {
            Target::Object(p) => p.obj,
            Target::Learning { .. } => unreachable!("checked by go_cue"),
        }
    }

    /// `every = T`: a whole number of steps.
    fn training_every(&mut self, e: Option<&'a Expr>, scope: &ScopeRef<'a>) -> R<usize> {
        let Some(e) = e else { return Ok(1) };
        let t = self.eval_positive(e, scope, Dim::TIME, "every", false)?;
        let k = (t / self.model.dt).round();
        if !(1.0..=1e6).contains(&k) || ((k * self.model.dt - t).abs() > 1e-9 * t.max(self.model.dt)) {
            return self.fail(
                Diagnostic::error("E0404", "`every` must be a whole number of steps (at most 10⁶)")
                    .at(e.span, format!("= {t} s with dt = {} s", self.model.dt)),
            );
        }
        Ok(k as usize)
    }

    /// `inputs = [a, b]`: the model inputs a dataset drives (none of them the targets).
    fn training_inputs(
        &mut self,
        e: Option<&'a Expr>,
        scope: &ScopeRef<'a>,
        targets: Option<NodeId>,
    ) -> R<Vec<NodeId>> {
        let Some(e) = e else { return Ok(Vec::new()) };
        let items: Vec<&'a Expr> = match &e.kind {
            ExprKind::Vector(v) => v.iter().collect(),
            _ => vec![e],
        };
        let mut ids = Vec::new();
        for e in items {
            let id = self.training_input(e, scope)?;
            if Some(id) == targets {
                return self.fail(
                    Diagnostic::error("E0503", "the targets cannot also be an input").at(e.span, "also `targets`"),
                );
            }
            ids.push(id);
        }
        Ok(ids)
    }

    /// Every channel of the input `targets` must have a column in the dataset.
    fn check_targets(&mut self, dataset: usize, targets: NodeId, targets_e: &'a Expr) -> R<()> {
        let t = &self.model.nodes[targets];
        let (tpath, tsize) = (t.path.clone(), t.size_out);
        let ds = &self.model.datasets[dataset];
        let names = self.input_channels();
        let have = |k: usize| {
            ds.columns.iter().any(|(c, _)| names.iter().any(|(n, id, i)| n == c && *id == targets && *i == k))
        };
        if let Some(k) = (0..tsize).find(|&k| !have(k)) {
            let ds_span = ds.span;
            return self.fail(
                Diagnostic::error("E0214", format!("dataset `{}` has no column for `{tpath}[{k}]`", ds.name))
                    .at(targets_e.span, "the targets")
                    .also(ds_span, "the dataset"),
            );
        }
        Ok(())
    }

    /// `kind = scale | nmf | autoencoder | regression`: transforms between nodes fitted
    /// from samples of a dataset replay.
    fn fit_training(
        &mut self,
        kind: &str,
        name: &'a Ident,
        mut p: PropReader<'a>,
        scope: &ScopeRef<'a>,
    ) -> R<TrainingKind> {
        let data_e = p.expr("data");
        let learn_e = p.expr("learn");
        let inputs_e = p.expr("inputs");
        let every = self.training_every(p.expr("every"), scope)?;
        let count = |r: &mut Self, p: &mut PropReader<'a>, key: &str, default: usize, max: usize| -> R<usize> {
            match p.expr(key) {
                Some(e) => r.eval_count(e, scope, key, 1, max),
                None => Ok(default),
            }
        };
        let mut allowed = vec!["kind", "data", "learn", "inputs", "every"];
        let (method, targets_e) = match kind {
            "scale" => (FitMethod::Scale, None),
            "nmf" => {
                let iterations = count(self, &mut p, "iterations", 1000, 1_000_000)?;
                let tol = match p.expr("tol") {
                    Some(e) => self.eval_positive(e, scope, Dim::NONE, "tol", true)?,
                    None => 1e-4,
                };
                allowed.extend(["iterations", "tol"]);
                (FitMethod::Nmf { iterations, tol }, None)
            }
            "autoencoder" => {
                let iterations = count(self, &mut p, "iterations", 200, 100_000)?;
                let restarts = count(self, &mut p, "restarts", 10, 1000)?;
                allowed.extend(["iterations", "restarts"]);
                (FitMethod::Autoencoder { iterations, restarts }, None)
            }
            _ => {
                let iterations = count(self, &mut p, "iterations", 200, 100_000)?;
                let loss = match p.expr("loss") {
                    None => FitLoss::Mse,
                    Some(e) => match self.eval(e, scope)? {
                        Value::Symbol(s) if &*s == "mse" => FitLoss::Mse,
                        Value::Ctor(c) if c.name == "soft_dtw" => {
                            let a = self.ctor_args(&c, &["gamma"])?;
                            let gamma = match a[0] {
                                Some(g) => self.eval_positive(g, &c.scope, Dim::NONE, "gamma", false)?,
                                None => 0.1,
                            };
                            FitLoss::SoftDtw { gamma }
                        }
                        other => return self.type_error("`mse` or `soft_dtw(gamma = …)`", &other, e.span),
                    },
                };
                let warm_start = match p.expr("warm_start") {
                    Some(e) => match self.eval(e, scope)? {
                        Value::Bool(b) => b,
                        other => return self.type_error("`true` or `false`", &other, e.span),
                    },
                    None => true,
                };
                let Some(output_e) = p.expr("predict") else {
                    return self.fail(
                        Diagnostic::error("E0502", "a `regression` training step needs `predict = node`")
                            .at(name.span, "which node follows the targets?"),
                    );
                };
                let Some(targets_e) = p.expr("targets") else {
                    return self.fail(
                        Diagnostic::error("E0502", "a `regression` training step needs `targets = input`")
                            .at(name.span, "which dataset columns are the targets?"),
                    );
                };
                let out = self.resolve_expr_object(output_e, scope)?;
                let Entity::Node(output) = out.ent else {
                    return self.type_error("a node", &Value::Symbol(out.ent.kind_name().into()), output_e.span);
                };
                let targets = self.training_input(targets_e, scope)?;
                let (osize, tsize) = (self.model.nodes[output].size_out, self.model.nodes[targets].size_out);
                if osize != tsize {
                    return self.fail(
                        Diagnostic::error("E0201", format!("the output has {osize} values, the targets {tsize}"))
                            .at(output_e.span, format!("size {osize}"))
                            .also(targets_e.span, format!("size {tsize}")),
                    );
                }
                let reg = match p.expr("reg") {
                    Some(e) => self.eval_positive(e, scope, Dim::NONE, "reg", true)?,
                    None => 0.0,
                };
                allowed.extend(["iterations", "loss", "warm_start", "predict", "targets", "reg"]);
                (FitMethod::Regression { targets, output, loss, iterations, warm_start, reg }, Some(targets_e))
            }
        };
        p.finish(self, &allowed);
        let dataset = self.training_dataset(name, data_e, scope)?;
        let learn = self.training_connections(name, learn_e, scope, false)?;
        let targets = match &method {
            FitMethod::Regression { targets, .. } => Some(*targets),
            _ => None,
        };
        let inputs = self.training_inputs(inputs_e, scope, targets)?;
        self.check_columns(dataset)?;
        if let (Some(t), Some(e)) = (targets, targets_e) {
            self.check_targets(dataset, t, e)?;
        }
        // Every learned connection runs between the values of two nodes.
        let mut posts = Vec::new();
        for (&c, e) in learn.iter().zip(learn_items(learn_e)) {
            let conn = &self.model.connections[c];
            let post = match &conn.post {
                Target::Object(ep) if ep.port == Port::Value => match ep.obj {
                    ObjRef::Node(n) => Some(n),
                    _ => None,
                },
                _ => None,
            };
            let from_node = matches!((conn.pre.obj, conn.pre.port), (ObjRef::Node(_), Port::Value));
            let (Some(post), true) = (post, from_node) else {
                let path = conn.path.clone();
                return self.fail(
                    Diagnostic::error("E0503", format!("`{path}` does not run between two nodes"))
                        .at(e.span, "not from a node to a node")
                        .help(format!("`{kind}` fits the transforms of connections from a node's value to a node")),
                );
            };
            if kind == "scale" && conn.size_mid != conn.post_size() {
                let (path, a, b) = (conn.path.clone(), conn.size_mid, conn.post_size());
                return self.fail(
                    Diagnostic::error("E0201", format!("`{path}` maps {a} channels onto {b}"))
                        .at(e.span, "`scale` scales each channel")
                        .help("give the post as many channels as the pre"),
                );
            }
            posts.push((post, e.span));
        }
        match kind {
            "nmf" if learn.len() != 1 => {
                return self.fail(
                    Diagnostic::error("E0502", "`nmf` fits one connection (the data to the drives)")
                        .at(name.span, format!("{} given", learn.len())),
                )
            }
            "autoencoder" => {
                if let Some((_, span)) = posts.iter().find(|(p, _)| *p != posts[0].0) {
                    return self.fail(
                        Diagnostic::error("E0503", "an autoencoder's learned connections all feed its code layer")
                            .at(*span, "into another node")
                            .also(posts[0].1, "the code layer is this connection's post"),
                    );
                }
            }
            _ => {}
        }
        Ok(TrainingKind::Fit { dataset, learn, inputs, every, method })
    }

    /// `data = dataset`.
    fn training_dataset(&mut self, name: &'a Ident, e: Option<&'a Expr>, scope: &ScopeRef<'a>) -> R<usize> {
        let Some(e) = e else {
            return self
                .fail(Diagnostic::error("E0502", "a training step needs `data`").at(name.span, "which recording?"));
        };
        match self.eval(e, scope)? {
            Value::Dataset(i) => Ok(i),
            other => self.type_error("a dataset", &other, e.span),
        }
    }

    /// `learn = [connections]`; a PES step freezes their learning rule (`pes`: they must
    /// have one).
    fn training_connections(
        &mut self,
        name: &'a Ident,
        e: Option<&'a Expr>,
        scope: &ScopeRef<'a>,
        pes: bool,
    ) -> R<Vec<ConnectionId>> {
        let Some(learn_e) = e else {
            return self.fail(
                Diagnostic::error("E0502", "a training step needs `learn = [connections]`")
                    .at(name.span, "what to train?"),
            );
        };
        let mut learn = Vec::new();
        for e in learn_items(Some(learn_e)) {
            let r = self.resolve_expr_object(e, scope)?;
            let Entity::Conn(id) = r.ent else {
                let kind = r.ent.kind_name();
                return self.fail(
                    Diagnostic::error("E0303", format!("expected a connection, found {kind}"))
                        .at(e.span, "not a connection")
                        .help("name the connection: `conn cls = a -> b : … { learn = pes(…) }`"),
                );
            };
            if pes {
                let conn = &mut self.model.connections[id];
                match &mut conn.learning {
                    Some(rule) => rule.online = false,
                    None => {
                        let path = conn.path.clone();
                        return self.fail(
                            Diagnostic::error("E0503", format!("connection `{path}` has no learning rule to train"))
                                .at(e.span, "not learned")
                                .help("give it `learn = pes(rate = …, error = …)`"),
                        );
                    }
                }
            }
            if learn.contains(&id) {
                return self.fail(Diagnostic::error("E0502", "a connection is named twice").at(e.span, "again"));
            }
            learn.push(id);
        }
        Ok(learn)
    }

    /// A model input named in a training step.
    fn training_input(&mut self, e: &'a Expr, scope: &ScopeRef<'a>) -> R<NodeId> {
        let r = self.resolve_expr_object(e, scope)?;
        match r.ent {
            Entity::Node(id) if matches!(self.model.nodes[id].kind, NodeKind::Input { .. }) => Ok(id),
            other => {
                let kind = other.kind_name();
                self.fail(
                    Diagnostic::error("E0303", format!("expected a model input, found {kind}"))
                        .at(e.span, "not an `input`")
                        .help("datasets drive the model's `input`s; name one"),
                )
            }
        }
    }

    /// Every name a dataset column may give a model input channel, with the channel:
    /// `name` (size 1), `name[i]`, or `name[row]` for inputs sized by a table.
    fn input_channels(&self) -> Vec<(String, NodeId, usize)> {
        let mut out = Vec::new();
        for (id, n) in self.model.inputs() {
            let labels = match &n.kind {
                NodeKind::Input { labels, .. } => labels.clone(),
                _ => None,
            };
            if n.size_out == 1 {
                out.push((n.path.clone(), id, 0));
            }
            for i in 0..n.size_out {
                out.push((format!("{}[{i}]", n.path), id, i));
                if let Some(l) = &labels {
                    out.push((format!("{}[{}]", n.path, l[i]), id, i));
                }
            }
        }
        out
    }

    /// Every dataset column must be `t` or a model input channel: `name` (size 1),
    /// `name[i]`, or `name[row]` for inputs sized by a table.
    fn check_columns(&mut self, dataset: usize) -> R<()> {
        let mut channels: Vec<String> = vec!["t".to_string()];
        channels.extend(self.input_channels().into_iter().map(|(name, _, _)| name));
        let columns = self.model.datasets[dataset].columns.clone();
        let mut bad = false;
        for (name, span) in &columns {
            if !channels.iter().any(|c| c == name) {
                let mut d = Diagnostic::error("E0214", format!("dataset column `{name}` is not a model input"))
                    .at(*span, "no input with this name");
                if let Some(s) = suggest(name, channels.iter().map(String::as_str)) {
                    d = d.help(format!("did you mean `{s}`?"));
                }
                self.diags.push(d);
                bad = true;
            }
        }
        if bad {
            Err(Reported)
        } else {
            Ok(())
        }
    }
}
