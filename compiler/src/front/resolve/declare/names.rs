//! Declared names: their paths, their entries in a namespace (one object or a family),
//! and the limits on how many objects and neurons a model may declare.

use super::super::scope::{Entity, Entry, NsEntry, ScopeRef};
use super::super::{member_path, Resolver, R};
use crate::diag::Diagnostic;
use crate::front::syntax::ast;
use crate::ir::SubnetId;
use crate::source::Span;

impl<'a> Resolver<'a> {
    /// Evaluate a declared name: its base, its index keys, and its full path.
    pub(in crate::front::resolve) fn decl_name(
        &mut self,
        name: &'a ast::Name,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<(String, Vec<String>, String)> {
        let mut keys = Vec::with_capacity(name.index.len());
        for e in &name.index {
            let v = self.eval(e, scope)?;
            keys.push(self.key_of(&v, e.span)?);
        }
        let path = member_path(&self.ns[ns.index()].prefix, &name.ident.name, &keys);
        Ok((name.ident.name.clone(), keys, path))
    }

    pub(in crate::front::resolve) fn register(
        &mut self,
        ns: SubnetId,
        base: &str,
        keys: Vec<String>,
        ent: Entity,
        span: Span,
    ) -> R<()> {
        if is_reserved(base) {
            return self.fail(
                Diagnostic::error("E0302", format!("`{base}` is a built-in name")).at(span, "choose another name"),
            );
        }
        let entries = &mut self.ns[ns.index()].entries;
        match (entries.get_mut(base), keys.is_empty()) {
            (None, true) => {
                entries.insert(base.to_string(), NsEntry { entry: Entry::Single(ent), span });
                Ok(())
            }
            (None, false) => {
                let mut m = indexmap::IndexMap::new();
                m.insert(keys.join(","), ent);
                entries.insert(base.to_string(), NsEntry { entry: Entry::Family(m), span });
                Ok(())
            }
            (Some(NsEntry { entry: Entry::Family(m), span: first }), false) => {
                let key = keys.join(",");
                if m.contains_key(&key) {
                    let first = *first;
                    return self.fail(
                        Diagnostic::error("E0302", format!("`{base}[{key}]` is declared twice"))
                            .at(span, "declared again here")
                            .also(first, "first declared here"),
                    );
                }
                m.insert(key, ent);
                Ok(())
            }
            (Some(e), _) => {
                let first = e.span;
                let mut d = Diagnostic::error("E0302", format!("`{base}` is declared twice"))
                    .at(span, "declared again here")
                    .also(first, "first declared here");
                if keys.is_empty() {
                    d = d.help(format!("if this is inside a loop, index the name with the loop variable: `{base}[…]`"));
                }
                self.fail(d)
            }
        }
    }
}

/// Object names that would clash with endpoint members.
pub fn is_reserved(name: &str) -> bool {
    matches!(name, "neurons" | "spikes" | "voltage")
}
