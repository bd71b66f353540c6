//! Expanding a block: each statement declared, or queued for pass 2; `group`, `if`, `for`
//! and template instances (`net`) expand their bodies in scopes of their own.

use super::super::scope::{Binding, Entity, ScopeRef};
use super::super::value::Value;
use super::super::{member_path, Resolver, R};
use super::super::{MAX_ITERATIONS, MAX_TEMPLATE_DEPTH};
use super::{describe, head_span, Pending, Place};
use crate::diag::{suggest, Diagnostic};
use crate::front::syntax::ast::{self, Item, ItemKind};
use crate::front::tables::TKind;
use crate::ir::{Node, NodeKind, SubnetId};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    /// Expand a block into objects in namespace `ns`.
    pub(super) fn expand(&mut self, items: &'a [Item], scope: &ScopeRef<'a>, ns: SubnetId, place: Place) {
        if !place.top() {
            self.hoist(items, scope, place);
        }
        for item in items {
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                return;
            }
            if self.expand_item(item, scope, ns, place).is_err() {
                // Its error is reported; uses of the name stay quiet instead of adding
                // "unknown object" or "has no member" after it.
                if let Some(name) = declared_name(item) {
                    self.failed_decls.insert((ns, name.to_string()));
                }
            }
        }
        self.force_consts(scope);
    }

    fn misplaced<T>(&mut self, item: &'a Item, why: &str) -> R<T> {
        self.fail(
            Diagnostic::error("E0602", format!("{} {why}", describe(item))).at(head_span(item), "not allowed here"),
        )
    }

    fn expand_item(&mut self, item: &'a Item, scope: &ScopeRef<'a>, ns: SubnetId, place: Place) -> R<()> {
        match &item.kind {
            ItemKind::Model { props, .. } => {
                if place != Place::Root {
                    return self.misplaced(item, "can only stand at the top of the model file");
                }
                self.model_header(item, props.as_ref(), scope)
            }
            ItemKind::Use { .. } | ItemKind::Table { .. } | ItemKind::Template { .. } if !place.top() => {
                self.misplaced(item, "must stand at the top level of a file")
            }
            ItemKind::Use { .. }
            | ItemKind::Table { .. }
            | ItemKind::Template { .. }
            | ItemKind::Const { .. }
            | ItemKind::Fn { .. } => Ok(()),
            ItemKind::Dataset { name, path, props } => {
                if place != Place::Root {
                    return self.misplaced(item, "must stand at the top level of the model file");
                }
                self.dataset(name, path, props.as_ref(), scope)
            }
            ItemKind::Param { name, value, props } => self.param(name, value, props.as_ref(), scope, ns),
            ItemKind::Group { name, body } => {
                let (base, keys, _) = self.decl_name(name, scope, ns)?;
                self.count_object(name.span)?;
                let local = member_path("", &base, &keys);
                let sub = self.new_subnet(ns, &local, None, true, name.span);
                self.register(ns, &base, keys, Entity::Subnet(sub), name.span)?;
                let inner = self.child_scope(scope, sub);
                self.expand(&body.items, &inner, sub, place.nested());
                Ok(())
            }
            ItemKind::Ensemble { name, props } => self.ensemble(name, props.as_ref(), scope, ns),
            ItemKind::Population { name, props } => self.population(name, props.as_ref(), scope, ns),
            ItemKind::Node { name, props } => {
                let (base, keys, path) = self.decl_name(name, scope, ns)?;
                self.count_object(name.span)?;
                let id = self.model.nodes.push(Node {
                    path,
                    subnet: ns,
                    size_in: 0,
                    size_out: 0,
                    kind: NodeKind::Passthrough,
                    span: name.span,
                });
                self.register(ns, &base, keys, Entity::Node(id), name.span)?;
                self.pending.push(Pending::Node { id, props: props.as_ref(), scope: scope.clone() });
                Ok(())
            }
            ItemKind::Input { name, size, props } | ItemKind::Output { name, size, props } => {
                let is_input = matches!(item.kind, ItemKind::Input { .. });
                self.port(is_input, name, size.as_ref(), props.as_ref(), scope, ns, place)
            }
            ItemKind::Net { name, template, args } => self.instantiate(name, template, args, scope, ns),
            ItemKind::Synapses { .. } => {
                self.pending.push(Pending::Synapses { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Conn { .. } => {
                self.pending.push(Pending::Conn { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Probe { .. } => {
                self.pending.push(Pending::Probe { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::Train { .. } => {
                if place != Place::Root {
                    return self.misplaced(item, "must stand at the top level of the model file");
                }
                self.pending.push(Pending::Train { item, scope: scope.clone() });
                Ok(())
            }
            ItemKind::For { var, iter, filter, body } => {
                self.for_loop(var, iter, filter.as_ref(), body, scope, ns, place)
            }
            ItemKind::If { cond, then, otherwise } => {
                let mut c = self.eval_bool(cond, scope)?;
                let mut then = then;
                let mut otherwise = otherwise;
                loop {
                    if c {
                        self.expand(&then.items, &self.child_scope(scope, ns), ns, place.nested());
                        return Ok(());
                    }
                    match otherwise {
                        None => return Ok(()),
                        Some(ast::Else::Block(b)) => {
                            self.expand(&b.items, &self.child_scope(scope, ns), ns, place.nested());
                            return Ok(());
                        }
                        Some(ast::Else::If(next)) => {
                            let ItemKind::If { cond, then: t, otherwise: o } = &next.kind else {
                                unreachable!("else-if holds an if")
                            };
                            c = self.eval_bool(cond, scope)?;
                            then = t;
                            otherwise = o;
                        }
                    }
                }
            }
        }
    }

    fn instantiate(
        &mut self,
        name: &'a ast::Name,
        template: &'a ast::Ident,
        args: &'a [ast::Arg],
        scope: &ScopeRef<'a>,
        ns: SubnetId,
    ) -> R<()> {
        let (item, home) = match scope.lookup(&template.name).map(|(b, _)| b) {
            Some(b) => match &*b {
                Binding::Value(Value::Template(item, home), _) => (*item, home.clone()),
                _ => {
                    return self.fail(
                        Diagnostic::error("E0303", format!("`{}` is not a template", template.name))
                            .at(template.span, "not a template"),
                    )
                }
            },
            None => {
                let names: Vec<String> = scope
                    .names()
                    .into_iter()
                    .filter(|n| matches!(scope.lookup(n).map(|(b, _)| b), Some(b) if matches!(&*b, Binding::Value(Value::Template(..), _))))
                    .collect();
                let mut d = Diagnostic::error("E0301", format!("unknown template `{}`", template.name))
                    .at(template.span, "not defined");
                if let Some(s) = suggest(&template.name, names.iter().map(String::as_str)) {
                    d = d.help(format!("did you mean `{s}`?"));
                } else {
                    d = d.help("templates come from `use \"std/….snn\"` (the standard templates), a library file of your own, or a `template` in this file");
                }
                return self.fail(d);
            }
        };
        let ItemKind::Template { params, body, .. } = &item.kind else {
            unreachable!("template binding holds a template")
        };
        if self.template_depth >= MAX_TEMPLATE_DEPTH {
            return self.fail(
                Diagnostic::error("E0306", format!("templates nest more than {MAX_TEMPLATE_DEPTH} deep"))
                    .at(template.span, "instantiated here")
                    .help("a template that instantiates itself never ends"),
            );
        }
        let (base, keys, _) = self.decl_name(name, scope, ns)?;
        // An instance counts as an object even when empty: a template tree doubles per level.
        self.count_object(name.span)?;
        let local = member_path("", &base, &keys);
        let sub = self.new_subnet(ns, &local, Some(template.name.clone()), false, name.span);
        self.register(ns, &base, keys, Entity::Subnet(sub), name.span)?;
        // Arguments are evaluated where the instance is written; defaults inside the template.
        let inner = self.child_scope(&home, sub);
        let mut given: Vec<Option<(Value<'a>, Span)>> = vec![None; params.len()];
        let mut positional = 0;
        for a in args {
            let slot = match &a.name {
                Some(n) => match params.iter().position(|p| p.name.name == n.name) {
                    Some(i) => i,
                    None => {
                        let names: Vec<&str> = params.iter().map(|p| p.name.name.as_str()).collect();
                        let mut d = Diagnostic::error(
                            "E0407",
                            format!("template `{}` has no parameter `{}`", template.name, n.name),
                        )
                        .at(n.span, "unknown parameter");
                        d = match suggest(&n.name, names.iter().copied()) {
                            Some(s) => d.help(format!("did you mean `{s}`?")),
                            None => d.note(format!("parameters: {}", names.join(", "))),
                        };
                        return self.fail(d);
                    }
                },
                None => {
                    positional += 1;
                    if positional > params.len() {
                        return self.fail(
                            Diagnostic::error(
                                "E0408",
                                format!("template `{}` takes {} parameter(s)", template.name, params.len()),
                            )
                            .at(a.value.span, "extra argument"),
                        );
                    }
                    positional - 1
                }
            };
            if given[slot].is_some() {
                let pname = &params[slot].name.name;
                let at = a.name.as_ref().map_or(a.value.span, |n| n.span);
                return self.fail(
                    Diagnostic::error("E0407", format!("template parameter `{pname}` is given twice"))
                        .at(at, "given again here"),
                );
            }
            given[slot] = Some((self.eval(&a.value, scope)?, a.value.span));
        }
        for (p, g) in params.iter().zip(given) {
            let (v, s) = match (g, &p.default) {
                (Some(g), _) => g,
                (None, Some(d)) => (self.eval(d, &inner)?, d.span),
                (None, None) => {
                    return self.fail(
                        Diagnostic::error(
                            "E0408",
                            format!("template `{}` needs parameter `{}`", template.name, p.name.name),
                        )
                        .at(name.span, "missing argument")
                        .also(p.name.span, "declared here without a default"),
                    )
                }
            };
            inner.vars.borrow_mut().insert(p.name.name.clone(), Rc::new(Binding::Value(v, s)));
        }
        self.template_depth += 1;
        self.expand(&body.items, &inner, sub, Place::Template);
        self.template_depth -= 1;
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn for_loop(
        &mut self,
        var: &'a ast::Ident,
        iter: &'a ast::Iterable,
        filter: Option<&'a ast::Expr>,
        body: &'a ast::Block,
        scope: &ScopeRef<'a>,
        ns: SubnetId,
        place: Place,
    ) -> R<()> {
        let values: Vec<Value<'a>> = match iter {
            ast::Iterable::Range(a, b) => {
                let lo = self.eval(a, scope)?;
                let hi = self.eval(b, scope)?;
                let lo = self.as_count(&lo, "range start", 0, i32::MAX as usize, a.span)?;
                let hi = self.as_count(&hi, "range end", 0, i32::MAX as usize, b.span)?;
                if hi.saturating_sub(lo) > MAX_ITERATIONS {
                    return self.fail(
                        Diagnostic::error(
                            "E0404",
                            format!("the range has {} steps; at most {MAX_ITERATIONS} are allowed", hi - lo),
                        )
                        .at(b.span, "too many"),
                    );
                }
                (lo..hi).map(|i| Value::Num(i as f64, Dim::NONE)).collect()
            }
            ast::Iterable::Expr(e) => match self.eval(e, scope)? {
                Value::List(items) => items.iter().cloned().collect(),
                Value::Toml(t) => match &t.kind {
                    TKind::Array(rows) => (0..rows.len())
                        .map(|i| {
                            if matches!(rows[i].kind, TKind::Table(_)) {
                                Value::Row { array: t.clone(), index: i }
                            } else {
                                self.from_toml(&rows[i])
                            }
                        })
                        .collect(),
                    TKind::Table(_) => {
                        return self.fail(
                            Diagnostic::error("E0403", "cannot loop over a TOML table")
                                .at(e.span, "a table, not an array")
                                .help("loop over an array of tables (`[[rows]]` in the TOML file), or over a range"),
                        )
                    }
                    _ => return self.type_error("a table array, a vector or a range", &Value::Toml(t.clone()), e.span),
                },
                other => return self.type_error("a table array, a vector or a range", &other, e.span),
            },
        };
        for v in values {
            self.count_iteration(var.span)?;
            let inner = self.child_scope(scope, ns);
            inner.vars.borrow_mut().insert(var.name.clone(), Rc::new(Binding::Value(v, var.span)));
            if let Some(f) = filter {
                if !self.eval_bool(f, &inner)? {
                    continue;
                }
            }
            self.expand(&body.items, &inner, ns, place.nested());
            if self.diags.error_count() >= crate::diag::MAX_ERRORS {
                break;
            }
        }
        Ok(())
    }
}

/// The name an item declares in its namespace, if it declares one.
fn declared_name(item: &Item) -> Option<&str> {
    match &item.kind {
        ItemKind::Param { name, .. }
        | ItemKind::Group { name, .. }
        | ItemKind::Ensemble { name, .. }
        | ItemKind::Node { name, .. }
        | ItemKind::Population { name, .. }
        | ItemKind::Net { name, .. } => Some(&name.ident.name),
        ItemKind::Input { name, .. } | ItemKind::Output { name, .. } => Some(&name.name),
        _ => None,
    }
}
