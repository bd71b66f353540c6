//! Lexical scopes (values: constants, functions, templates, loop variables, template
//! arguments) and namespaces (objects: ensembles, nodes, sub-networks, …).
//!
//! The two are separate on purpose: a template body sees the constants and functions of
//! the file that defines it, but only its own objects (instances are hygienic), while a
//! `group` sees the objects around it.

use super::value::Value;
use crate::front::syntax::ast;
use crate::ir::{ConnectionId, EnsembleId, NodeId, ParamId, PopulationId, SubnetId, SynapseGroupId};
use crate::source::Span;
use indexmap::IndexMap;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

pub type ScopeRef<'a> = Rc<Scope<'a>>;

pub enum Binding<'a> {
    Value(Value<'a>, Span),
    /// Evaluated on first use, in the scope that declares it.
    Const {
        expr: &'a ast::Expr,
        state: RefCell<ConstState<'a>>,
        span: Span,
        /// Where it is defined: its value is computed there (with that file's `use`s),
        /// wherever it is read from.
        scope: ScopeRef<'a>,
    },
}

pub enum ConstState<'a> {
    Pending,
    Evaluating,
    Done(Value<'a>),
    Failed,
}

pub struct Scope<'a> {
    pub parent: Option<ScopeRef<'a>>,
    /// Namespace whose objects and parameters names in this scope refer to.
    pub ns: SubnetId,
    /// Index of the file the scope belongs to.
    pub file: usize,
    pub vars: RefCell<HashMap<String, Rc<Binding<'a>>>>,
}

impl<'a> Scope<'a> {
    pub fn root(ns: SubnetId, file: usize) -> ScopeRef<'a> {
        Rc::new(Scope { parent: None, ns, file, vars: RefCell::default() })
    }

    pub fn child(parent: &ScopeRef<'a>, ns: SubnetId) -> ScopeRef<'a> {
        Rc::new(Scope { parent: Some(parent.clone()), ns, file: parent.file, vars: RefCell::default() })
    }

    /// Find a binding and the scope that holds it.
    pub fn lookup(self: &ScopeRef<'a>, name: &str) -> Option<(Rc<Binding<'a>>, ScopeRef<'a>)> {
        let mut s = self.clone();
        loop {
            if let Some(b) = s.vars.borrow().get(name) {
                return Some((b.clone(), s.clone()));
            }
            let next = s.parent.clone()?;
            s = next;
        }
    }

    /// Every visible name, for suggestions.
    pub fn names(&self) -> Vec<String> {
        let mut out: Vec<String> = self.vars.borrow().keys().cloned().collect();
        if let Some(p) = &self.parent {
            out.extend(p.names());
        }
        out
    }

    pub fn span_of(&self, name: &str) -> Option<Span> {
        self.vars.borrow().get(name).map(|b| match &**b {
            Binding::Value(_, s) | Binding::Const { span: s, .. } => *s,
        })
    }
}

/// An object a namespace name can stand for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Entity {
    Ensemble(EnsembleId),
    Node(NodeId),
    Population(PopulationId),
    Subnet(SubnetId),
    Conn(ConnectionId),
    Synapses(SynapseGroupId),
    Param(ParamId),
}

impl Entity {
    pub fn kind_name(self) -> &'static str {
        match self {
            Entity::Ensemble(_) => "an ensemble",
            Entity::Node(_) => "a node",
            Entity::Population(_) => "a population",
            Entity::Subnet(_) => "a sub-network",
            Entity::Conn(_) => "a connection",
            Entity::Synapses(_) => "a synapse group",
            Entity::Param(_) => "a parameter",
        }
    }
}

pub enum Entry {
    Single(Entity),
    /// `hand[a]` members by key (row name, number or string), in declaration order.
    Family(IndexMap<String, Entity>),
}

pub struct NsEntry {
    pub entry: Entry,
    pub span: Span,
}

pub struct Namespace {
    /// Prefix of member paths: "" for the root, "reflexes." for a group, "osc[pinch]." …
    pub prefix: String,
    /// Where names not found here are looked up; `None` for template instances.
    pub lexical_parent: Option<SubnetId>,
    pub entries: IndexMap<String, NsEntry>,
}
