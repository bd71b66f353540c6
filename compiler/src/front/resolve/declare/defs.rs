//! Definitions (`const`, `fn`, `template`, `table`): registered before the block that
//! holds them runs, shared between files, and the only statements a library file may hold.

use super::super::scope::{Binding, ConstState, ScopeRef};
use super::super::value::{FnVal, Value};
use super::super::Resolver;
use super::{describe, head_span, Place};
use crate::diag::Diagnostic;
use crate::front::syntax::ast::{self, Item, ItemKind};
use crate::source::Span;
use std::cell::RefCell;
use std::rc::Rc;

/// Where a binding is defined.
pub(super) fn span_of(b: &Binding) -> Span {
    match b {
        Binding::Const { span, .. } | Binding::Value(_, span) => *span,
    }
}

impl<'a> Resolver<'a> {
    /// Evaluate the constants of a scope nobody has used yet, so that their errors are
    /// reported too (constants are otherwise computed on first use).
    pub(super) fn force_consts(&mut self, scope: &ScopeRef<'a>) {
        let pending: Vec<(String, Span)> = scope
            .vars
            .borrow()
            .iter()
            .filter(|(_, b)| matches!(&***b, Binding::Const { state, .. } if matches!(*state.borrow(), ConstState::Pending)))
            .map(|(k, b)| (k.clone(), span_of(b)))
            .collect();
        let mut pending = pending;
        pending.sort_by_key(|(_, s)| s.start);
        for (name, span) in pending {
            let _ = self.lookup_value(&name, span, scope);
        }
    }

    /// Make the definitions of file `from` (`defined`: its own, not what it imports in
    /// turn) visible in file `into`. A file's own definition shadows an imported one; the
    /// same definition reached twice (two used files that both use a third) is one; two
    /// different definitions of one name from two used files are an error naming both.
    pub(super) fn import(
        &mut self,
        defined: &[(String, Rc<Binding<'a>>)],
        into: usize,
        own: &[(String, Rc<Binding<'a>>)],
    ) {
        let dst = self.file_scopes[into].clone();
        let mut clashes = Vec::new();
        {
            let mut vars = dst.vars.borrow_mut();
            for (k, b) in defined {
                match vars.get(k) {
                    None => {
                        vars.insert(k.clone(), b.clone());
                    }
                    Some(have) if Rc::ptr_eq(have, b) => {}
                    Some(have) if own.iter().any(|(_, o)| Rc::ptr_eq(o, have)) => {}
                    Some(have) => clashes.push((k.clone(), span_of(have), span_of(b))),
                }
            }
        }
        clashes.sort_by_key(|c| (c.1.file, c.1.start));
        for (name, first, second) in clashes {
            self.diags.push(
                Diagnostic::error("E0302", format!("`{name}` is defined by two of the files this one uses"))
                    .at(second, "defined here")
                    .also(first, "and here")
                    .help("rename one, or define it in one file that both use"),
            );
        }
    }

    /// Only definitions may stand in a library file.
    pub(super) fn check_library(&mut self, items: &'a [Item], _scope: &ScopeRef<'a>) {
        for item in items {
            let ok = matches!(
                item.kind,
                ItemKind::Use { .. }
                    | ItemKind::Table { .. }
                    | ItemKind::Const { .. }
                    | ItemKind::Fn { .. }
                    | ItemKind::Template { .. }
            );
            if !ok {
                self.diags.push(
                    Diagnostic::error("E0602", format!("{} in a library file", describe(item)))
                        .at(head_span(item), "not allowed in a file named by `use`")
                        .help("a used file may only define `template`s, `fn`s, `const`s and `table`s"),
                );
            }
        }
    }

    /// Register the definitions of a block (constants, functions, templates, tables) before
    /// anything in it runs, so they may be used before the line that defines them.
    pub(super) fn hoist(&mut self, items: &'a [Item], scope: &ScopeRef<'a>, place: Place) {
        for item in items {
            let (name, binding): (&ast::Ident, Binding<'a>) = match &item.kind {
                ItemKind::Const { name, value } => {
                    let state = RefCell::new(ConstState::Pending);
                    (name, Binding::Const { expr: value, state, span: name.span, scope: scope.clone() })
                }
                ItemKind::Fn { name, params, body } => {
                    let f = FnVal::User { params, body, scope: scope.clone(), name: &name.name };
                    (name, Binding::Value(Value::Fn(f), name.span))
                }
                ItemKind::Template { name, .. } if place.top() => {
                    (name, Binding::Value(Value::Template(item, scope.clone()), name.span))
                }
                ItemKind::Table { name, path } if place.top() => {
                    let Some(t) = self.prog.tables.get(&(path.span.file, path.span.start)) else { continue };
                    (name, Binding::Value(Value::Toml(t.clone()), name.span))
                }
                _ => continue,
            };
            if let Some(prev) = scope.span_of(&name.name) {
                self.diags.push(
                    Diagnostic::error("E0302", format!("`{}` is defined twice", name.name))
                        .at(name.span, "defined again here")
                        .also(prev, "first defined here"),
                );
                continue;
            }
            if matches!(name.name.as_str(), "pi" | "e") {
                self.diags.push(
                    Diagnostic::error("E0302", format!("`{}` is a built-in name", name.name))
                        .at(name.span, "cannot be redefined")
                        .help("choose another name"),
                );
                continue;
            }
            scope.vars.borrow_mut().insert(name.name.clone(), Rc::new(binding));
        }
    }
}
