//! Pass 1: expand the program and declare its objects.

mod defs;
mod expand;
mod names;
mod objects;

use super::scope::{Scope, ScopeRef};
use super::Resolver;
use crate::front::syntax::ast::{self, Item, ItemKind};
use crate::ir::{self, SubnetId};
use crate::source::Span;

/// Work for pass 2, with the scope it was declared in.
pub enum Pending<'a> {
    Node { id: ir::NodeId, props: Option<&'a ast::Props>, scope: ScopeRef<'a> },
    Conn { item: &'a Item, scope: ScopeRef<'a> },
    Synapses { item: &'a Item, scope: ScopeRef<'a> },
    Probe { item: &'a Item, scope: ScopeRef<'a> },
    Train { item: &'a Item, scope: ScopeRef<'a> },
}

/// Where a block of items stands, which decides what it may contain.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Place {
    /// Top level of the file given to snnc.
    Root,
    /// Top level of a file named by `use`.
    Library,
    /// Inside a group, loop, `if`, or at the top of the root inside those.
    Nested { in_template: bool },
    /// Top level of a template body.
    Template,
}

impl Place {
    fn top(self) -> bool {
        matches!(self, Place::Root | Place::Library)
    }
    fn in_template(self) -> bool {
        matches!(self, Place::Template | Place::Nested { in_template: true })
    }
    fn nested(self) -> Place {
        Place::Nested { in_template: self.in_template() }
    }
}

impl<'a> Resolver<'a> {
    pub(super) fn declare_program(&mut self, root: SubnetId) {
        // File scopes: each file sees its own top-level definitions and those of the files
        // it uses directly.
        for i in 0..self.prog.files.len() {
            self.file_scopes.push(self.record_scope(Scope::root(root, i)));
        }
        for i in 0..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            let items = &self.prog.files[i].ast.items;
            self.hoist(items, &scope, if i == 0 { Place::Root } else { Place::Library });
        }
        // Each file's own definitions, before any import: `use` is not transitive.
        type Defs<'b> = Vec<(String, std::rc::Rc<super::scope::Binding<'b>>)>;
        let own: Vec<Defs<'a>> = self
            .file_scopes
            .iter()
            .map(|s| {
                let mut d: Defs<'a> = s.vars.borrow().iter().map(|(k, v)| (k.clone(), v.clone())).collect();
                d.sort_by(|a, b| a.0.cmp(&b.0));
                d
            })
            .collect();
        for i in 0..self.prog.files.len() {
            let uses = self.prog.files[i].uses.clone();
            for u in uses {
                self.import(&own[u], i, &own[i]);
            }
        }
        for i in 1..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            self.check_library(&self.prog.files[i].ast.items, &scope);
        }
        let scope = self.file_scopes[0].clone();
        self.expand(&self.prog.files[0].ast.items, &scope, root, Place::Root);
        for i in 1..self.prog.files.len() {
            let scope = self.file_scopes[i].clone();
            self.force_consts(&scope);
        }
    }
}

fn describe(item: &Item) -> &'static str {
    match item.kind {
        ItemKind::Model { .. } => "the model header",
        ItemKind::Use { .. } => "`use`",
        ItemKind::Table { .. } => "a `table` declaration",
        ItemKind::Dataset { .. } => "a `dataset` declaration",
        ItemKind::Const { .. } => "a `const`",
        ItemKind::Param { .. } => "a `param`",
        ItemKind::Fn { .. } => "a `fn`",
        ItemKind::Template { .. } => "a `template`",
        ItemKind::Group { .. } => "a `group`",
        ItemKind::Ensemble { .. } => "an ensemble",
        ItemKind::Node { .. } => "a node",
        ItemKind::Population { .. } => "a population",
        ItemKind::Synapses { .. } => "a synapse rule",
        ItemKind::Input { .. } => "an input",
        ItemKind::Output { .. } => "an output",
        ItemKind::Net { .. } => "a template instance",
        ItemKind::Probe { .. } => "a probe",
        ItemKind::Train { .. } => "a training step",
        ItemKind::Conn { .. } => "a connection",
        ItemKind::For { .. } => "a `for` loop",
        ItemKind::If { .. } => "an `if`",
    }
}

/// The first line of an item, for labels that should not cover a whole block.
fn head_span(item: &Item) -> Span {
    let s = item.span;
    Span { end: s.end.min(s.start + 40), ..s }
}
