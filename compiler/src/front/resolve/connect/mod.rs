//! Pass 2: node functions, connections, synapse rules, probes and training steps.
//!
//! Endpoints ([`endpoints`]) are resolved the same way for every kind of statement that
//! names objects; each kind has a file of its own.

mod connections;
mod endpoints;
mod nodes;
mod probes;
mod synapses;
mod training;

use super::declare::Pending;
use super::Resolver;

impl<'a> Resolver<'a> {
    pub(super) fn connect_all(&mut self) {
        let pending = std::mem::take(&mut self.pending);
        // Node functions first: connections need the nodes' sizes.
        for p in &pending {
            if let Pending::Node { id, props, scope } = p {
                if self.node(*id, *props, scope).is_err() {
                    self.poisoned.insert(*id);
                }
            }
        }
        for p in &pending {
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                return;
            }
            let _ = match p {
                Pending::Conn { item, scope } => self.connection(item, scope),
                Pending::Synapses { item, scope } => self.synapses(item, scope),
                Pending::Probe { item, scope } => self.probe(item, scope),
                _ => Ok(()),
            };
        }
        for p in &pending {
            if let Pending::Train { item, scope } = p {
                let _ = self.training(item, scope);
            }
        }
    }
}
