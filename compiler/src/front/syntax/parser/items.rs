//! Statements: each declaration's pairs into an [`Item`], with its names, endpoints,
//! property lists and blocks.

use super::super::ast::*;
use super::{is_keyword, Builder, Rule, MAX_NESTING};
use crate::diag::Diagnostic;
use pest::iterators::Pair;

impl Builder<'_> {
    fn name(&self, p: Pair<Rule>) -> Name {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let ident = self.ident(it.next().unwrap());
        Name { ident, index: it.map(|e| self.expr(e)).collect(), span }
    }

    fn props(&self, p: Pair<Rule>) -> Props {
        let span = self.span(&p);
        let props = p
            .into_inner()
            .map(|prop| {
                let span = self.span(&prop);
                let mut it = prop.into_inner();
                let key = self.ident(it.next().unwrap());
                let value = self.expr(it.next().unwrap());
                Prop { key, value, span }
            })
            .collect();
        Props { props, span }
    }

    fn block(&self, p: Pair<Rule>) -> Block {
        let span = self.span(&p);
        Block { items: p.into_inner().map(|i| self.item(i)).collect(), span }
    }

    fn endpoint(&self, p: Pair<Rule>) -> Endpoint {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let root = self.ident(it.next().unwrap());
        let segments = it
            .map(|s| match s.as_rule() {
                Rule::ep_member => Segment::Member(self.ident(s.into_inner().next().unwrap())),
                Rule::ep_index => {
                    let inner = s.into_inner().next().unwrap();
                    match inner.as_rule() {
                        Rule::range => {
                            let mut r = inner.into_inner();
                            Segment::Range(self.expr(r.next().unwrap()), self.expr(r.next().unwrap()))
                        }
                        _ => Segment::Index(self.expr(inner)),
                    }
                }
                r => unreachable!("endpoint segment {r:?}"),
            })
            .collect();
        Endpoint { root, segments, span }
    }

    pub(super) fn item(&self, p: Pair<Rule>) -> Item {
        let span = self.span(&p);
        let rule = p.as_rule();
        // Keyword pairs carry no information; drop them.
        let mut it = p.into_inner().filter(|c| !is_keyword(c.as_rule())).collect::<Vec<_>>().into_iter();
        let mut next = || it.next();
        let kind = match rule {
            Rule::model_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Model { name, props: next().map(|p| self.props(p)) }
            }
            Rule::use_decl => ItemKind::Use { path: self.string(next().unwrap()) },
            Rule::table_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Table { name, path: self.string(next().unwrap()) }
            }
            Rule::dataset_decl => {
                let name = self.ident(next().unwrap());
                let path = self.string(next().unwrap());
                ItemKind::Dataset { name, path, props: next().map(|p| self.props(p)) }
            }
            Rule::const_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Const { name, value: self.expr(next().unwrap()) }
            }
            Rule::param_decl => {
                let name = self.name(next().unwrap());
                let value = self.expr(next().unwrap());
                ItemKind::Param { name, value, props: next().map(|p| self.props(p)) }
            }
            Rule::fn_decl => {
                let name = self.ident(next().unwrap());
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.expr(rest.pop().unwrap());
                let params = rest
                    .into_iter()
                    .map(|tp| {
                        let mut t = tp.into_inner();
                        let param = self.ident(t.next().unwrap());
                        if let Some(default) = t.next() {
                            let d = Diagnostic::error("E0101", "function parameters take no default value")
                                .at(self.span(&default), "a default")
                                .help("pass every argument; templates take defaults (`template t(n = 100)`)");
                            self.error.borrow_mut().get_or_insert(d);
                        }
                        param
                    })
                    .collect();
                ItemKind::Fn { name, params, body }
            }
            Rule::template_decl => {
                let name = self.ident(next().unwrap());
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.block(rest.pop().unwrap());
                let params = rest
                    .into_iter()
                    .map(|tp| {
                        let mut t = tp.into_inner();
                        let name = self.ident(t.next().unwrap());
                        TemplateParam { name, default: t.next().map(|e| self.expr(e)) }
                    })
                    .collect();
                ItemKind::Template { name, params, body }
            }
            Rule::group_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Group { name, body: self.block(next().unwrap()) }
            }
            Rule::ensemble_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Ensemble { name, props: next().map(|p| self.props(p)) }
            }
            Rule::node_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Node { name, props: next().map(|p| self.props(p)) }
            }
            Rule::population_decl => {
                let name = self.name(next().unwrap());
                ItemKind::Population { name, props: next().map(|p| self.props(p)) }
            }
            Rule::synapses_decl => {
                let name = self.name(next().unwrap());
                let pre = self.endpoint(next().unwrap());
                let post = self.endpoint(next().unwrap());
                ItemKind::Synapses { name, pre, post, props: next().map(|p| self.props(p)) }
            }
            Rule::input_decl | Rule::output_decl => {
                let name = self.ident(next().unwrap());
                let mut size = None;
                let mut props = None;
                for p in std::iter::from_fn(&mut next) {
                    match p.as_rule() {
                        Rule::size => size = Some(self.expr(p.into_inner().next().unwrap())),
                        _ => props = Some(self.props(p)),
                    }
                }
                if rule == Rule::input_decl {
                    ItemKind::Input { name, size, props }
                } else {
                    ItemKind::Output { name, size, props }
                }
            }
            Rule::net_decl => {
                let name = self.name(next().unwrap());
                let template = self.ident(next().unwrap());
                ItemKind::Net { name, template, args: self.call_args(next().unwrap()) }
            }
            Rule::probe_decl => {
                let first = next().unwrap();
                let (name, target) = if first.as_rule() == Rule::name {
                    (Some(self.name(first)), self.endpoint(next().unwrap()))
                } else {
                    (None, self.endpoint(first))
                };
                ItemKind::Probe { name, target, props: next().map(|p| self.props(p)) }
            }
            Rule::train_decl => {
                let name = self.ident(next().unwrap());
                ItemKind::Train { name, props: self.props(next().unwrap()) }
            }
            Rule::conn_decl => {
                let first = next().unwrap();
                let (name, pre) = if first.as_rule() == Rule::name {
                    (Some(self.name(first)), self.endpoint(next().unwrap()))
                } else {
                    (None, self.endpoint(first))
                };
                let post = self.endpoint(next().unwrap());
                let mut function = None;
                let mut props = None;
                for p in std::iter::from_fn(&mut next) {
                    match p.as_rule() {
                        Rule::expr => function = Some(self.expr(p)),
                        _ => props = Some(self.props(p)),
                    }
                }
                ItemKind::Conn { name, pre, post, function, props }
            }
            Rule::for_stmt => {
                let var = self.ident(next().unwrap());
                let iter_pair = next().unwrap().into_inner().next().unwrap();
                let iter = match iter_pair.as_rule() {
                    Rule::range => {
                        let mut r = iter_pair.into_inner();
                        Iterable::Range(self.expr(r.next().unwrap()), self.expr(r.next().unwrap()))
                    }
                    _ => Iterable::Expr(self.expr(iter_pair)),
                };
                let mut rest: Vec<Pair<Rule>> = std::iter::from_fn(&mut next).collect();
                let body = self.block(rest.pop().unwrap());
                let filter = rest.pop().map(|e| self.expr(e));
                ItemKind::For { var, iter, filter, body }
            }
            Rule::if_stmt => {
                let cond = self.expr(next().unwrap());
                let then = self.block(next().unwrap());
                let otherwise = next().map(|e| match e.as_rule() {
                    Rule::if_stmt if self.depth.get() >= MAX_NESTING => {
                        self.too_deep(self.span(&e));
                        Else::Block(Block { items: Vec::new(), span })
                    }
                    Rule::if_stmt => {
                        self.depth.set(self.depth.get() + 1);
                        let item = self.item(e);
                        self.depth.set(self.depth.get() - 1);
                        Else::If(Box::new(item))
                    }
                    _ => Else::Block(self.block(e)),
                });
                ItemKind::If { cond, then, otherwise }
            }
            r => unreachable!("item rule {r:?}"),
        };
        Item { kind, span }
    }
}
