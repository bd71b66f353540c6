//! Probes: what is recorded (values, activities, spikes, voltages), from which object,
//! and through which synapse.

use super::super::props::PropReader;
use super::super::scope::ScopeRef;
use super::super::{Resolver, R};
use super::endpoints::Role;
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{Item, ItemKind};
use crate::ir::{ObjRef, Probe, ProbeWhat, Synapse};

impl<'a> Resolver<'a> {
    pub(super) fn probe(&mut self, item: &'a Item, scope: &ScopeRef<'a>) -> R<()> {
        let ItemKind::Probe { name, target, props } = &item.kind else { unreachable!() };
        let r = self.resolve_endpoint(target, scope)?;
        let (ep, what) = self.ir_endpoint(&r, Role::Probe)?;
        let prefix = self.ns[scope.ns.index()].prefix.clone();
        let probe_name = match name {
            Some(n) => self.decl_name(n, scope, scope.ns)?.2,
            None => format!("{prefix}{}", self.text(target.span)),
        };
        if let Some(prev) = self.model.probes.iter().find(|p| p.name == probe_name) {
            let prev = prev.span;
            return self.fail(
                Diagnostic::error("E0302", format!("two probes are named `{probe_name}`"))
                    .at(item.span, "again here")
                    .also(prev, "first here"),
            );
        }
        let mut p = PropReader::new(self, props.as_ref(), "probe");
        let synapse = match p.expr("synapse") {
            Some(e) => self.synapse(e, scope)?,
            None => Synapse::None,
        };
        p.finish(self, &["synapse"]);
        if what == ProbeWhat::Spikes || what == ProbeWhat::Voltage {
            let spiking = match ep.obj {
                ObjRef::Ensemble(id) => self.model.ensembles[id].neuron.is_spiking(),
                ObjRef::Population(id) => self.model.populations[id].neuron.is_spiking(),
                ObjRef::Node(_) => false,
            };
            if !spiking {
                return self.fail(
                    Diagnostic::error("E0503", "only spiking (lif) neurons have spikes and voltages")
                        .at(r.span, "rate neurons"),
                );
            }
        }
        self.model.probes.push(Probe {
            name: probe_name,
            obj: ep.obj,
            what,
            select: ep.select,
            size: ep.size,
            synapse,
            span: item.span,
        });
        Ok(())
    }
}
