//! Training steps (`train`): PES on a recorded dataset, or tuning inhibitory weights to a
//! target activity (`normalise_activity`).

use super::super::props::PropReader;
use super::super::scope::{Entity, ScopeRef};
use super::super::value::Value;
use super::super::{Reported, Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{Expr, ExprKind, Item, ItemKind};
use crate::ir::{NodeKind, Training, TrainingKind};
use crate::units::Dim;

impl<'a> Resolver<'a> {
    pub(super) fn training(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Train { name, props } = &item.kind else { unreachable!() };
        let mut p = PropReader::new(self, Some(props), "training step");
        let kind_e = p.expr("kind");
        let kind = match kind_e {
            Some(e) => match self.eval(e, scope)? {
                Value::Symbol(s) if &*s == "pes" || &*s == "normalise_activity" => s,
                other => return self.type_error("`pes` or `normalise_activity`", &other, e.span),
            },
            None => "pes".into(),
        };
        let kind = if &*kind == "pes" {
            let data_e = p.expr("data");
            let learn_e = p.expr("learn");
            let epochs = match p.expr("epochs") {
                Some(e) => self.eval_count(e, scope, "epochs", 1, 10_000)?,
                None => 1,
            };
            p.finish(self, &["kind", "data", "learn", "epochs"]);
            let Some(data_e) = data_e else {
                return self.fail(
                    Diagnostic::error("E0502", "a PES training step needs `data`").at(name.span, "which recording?"),
                );
            };
            let dataset = match self.eval(data_e, scope)? {
                Value::Dataset(i) => i,
                other => return self.type_error("a dataset", &other, data_e.span),
            };
            let Some(learn_e) = learn_e else {
                return self.fail(
                    Diagnostic::error("E0502", "a PES training step needs `learn = [connections]`")
                        .at(name.span, "what to train?"),
                );
            };
            let items: Vec<&'a Expr> = match &learn_e.kind {
                ExprKind::Vector(v) => v.iter().collect(),
                _ => vec![learn_e],
            };
            let mut learn = Vec::new();
            for e in items {
                let r = self.resolve_expr_object(e, scope)?;
                let Entity::Conn(id) = r.ent else {
                    let kind = r.ent.kind_name();
                    return self.fail(
                        Diagnostic::error("E0303", format!("expected a connection, found {kind}"))
                            .at(e.span, "not a connection")
                            .help("name the connection: `conn cls = a -> b : … { learn = pes(…) }`"),
                    );
                };
                let conn = &mut self.model.connections[id];
                match &mut conn.learning {
                    Some(pes) => pes.online = false,
                    None => {
                        let path = conn.path.clone();
                        return self.fail(
                            Diagnostic::error("E0503", format!("connection `{path}` has no learning rule to train"))
                                .at(e.span, "not learned")
                                .help("give it `learn = pes(rate = …, error = …)`"),
                        );
                    }
                }
                learn.push(id);
            }
            self.check_columns(dataset)?;
            TrainingKind::Pes { dataset, learn, epochs }
        } else {
            let mut need = |r: &mut Self, k: &str| -> R<&'a Expr> {
                match p.expr(k) {
                    Some(e) => Ok(e),
                    None => r.fail(
                        Diagnostic::error("E0502", format!("`normalise_activity` needs `{k}`"))
                            .at(name.span, format!("`{k}` missing")),
                    ),
                }
            };
            let syn_e = need(self, "adjust")?;
            let cue_e = need(self, "cue")?;
            let target_e = need(self, "target")?;
            let window_e = need(self, "window")?;
            let step_e = need(self, "step")?;
            let iter_e = need(self, "iterations")?;
            p.finish(self, &["kind", "adjust", "cue", "target", "window", "step", "iterations"]);
            let syn = self.resolve_expr_object(syn_e, scope)?;
            let Entity::Synapses(synapses) = syn.ent else {
                return self.type_error("a synapse rule", &Value::Symbol(syn.ent.kind_name().into()), syn_e.span);
            };
            if self.model.synapse_groups[synapses].synapses.iter().any(|s| s.weight > 0.0) {
                return self.fail(
                    Diagnostic::error(
                        "E0503",
                        "`normalise_activity` tunes inhibition: the adjusted weights must be ≤ 0",
                    )
                    .at(syn_e.span, "has excitatory weights")
                    .also(self.model.synapse_groups[synapses].span, "declared here"),
                );
            }
            let cue = self.resolve_expr_object(cue_e, scope)?;
            let Entity::Node(cue) = cue.ent else {
                return self.type_error("a node (the go-cue)", &Value::Symbol(cue.ent.kind_name().into()), cue_e.span);
            };
            TrainingKind::NormaliseActivity {
                synapses,
                cue,
                target: self.eval_positive(target_e, scope, Dim::NONE, "target", false)?,
                window: self.eval_positive(window_e, scope, Dim::TIME, "window", false)?,
                step: self.eval_positive(step_e, scope, Dim::NONE, "step", false)?,
                iterations: self.eval_count(iter_e, scope, "iterations", 1, 1_000_000)?,
            }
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

    /// Every dataset column must be `t` or a model input channel: `name` (size 1),
    /// `name[i]`, or `name[row]` for inputs sized by a table.
    fn check_columns(&mut self, dataset: usize) -> R<()> {
        let mut channels: Vec<String> = vec!["t".to_string()];
        for (_, n) in self.model.inputs() {
            let labels = match &n.kind {
                NodeKind::Input { labels, .. } => labels.clone(),
                _ => None,
            };
            if n.size_out == 1 {
                channels.push(n.path.clone());
            }
            for i in 0..n.size_out {
                channels.push(format!("{}[{i}]", n.path));
                if let Some(l) = &labels {
                    channels.push(format!("{}[{}]", n.path, l[i]));
                }
            }
        }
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
