//! Fields and indices: members of tables, table rows and neuron records, indices into
//! vectors, tables and parameter families, and TOML values read as values.

use super::super::scope::{Entity, Entry};
use super::super::value::Value;
use super::super::{Resolver, R};
use crate::diag::{suggest, Diagnostic};
use crate::front::tables::{TKind, TVal};
use crate::source::Span;
use crate::units::Dim;
use std::rc::Rc;

impl<'a> Resolver<'a> {
    pub fn member(&mut self, base: Value<'a>, field: &str, fspan: Span, span: Span) -> R<Value<'a>> {
        match &base {
            Value::Toml(t) => match t.get(field) {
                Some(v) => Ok(self.toml_value(v, span)),
                None => self.missing_field(t, field, fspan, "table"),
            },
            Value::Row { .. } => {
                let row = base.row_tval().cloned().expect("row in range");
                match row.get(field) {
                    Some(v) => Ok(self.toml_value(v, span)),
                    None => self.missing_field(&row, field, fspan, "row"),
                }
            }
            Value::Record(fields) => match fields.iter().find(|(k, _)| *k == field) {
                Some((_, v)) => Ok(v.clone()),
                None => self.fail(
                    Diagnostic::error("E0212", format!("a neuron has no field `{field}`"))
                        .at(fspan, "unknown field")
                        .help("neurons in a synapse rule have `.i` (index), `.x` and `.y` (grid position)"),
                ),
            },
            other => {
                let what = other.kind_name();
                self.fail(
                    Diagnostic::error("E0403", format!("{what} has no fields"))
                        .at(fspan, format!("`.{field}` on {what}")),
                )
            }
        }
    }

    fn missing_field<T>(&mut self, t: &Rc<TVal>, field: &str, fspan: Span, what: &str) -> R<T> {
        let keys = t.keys();
        let noun = if what == "row" { "table row" } else { "table" };
        let mut d = Diagnostic::error("E0212", format!("the {noun} has no field `{field}`")).at(fspan, "read here");
        // The whole file is the root table: pointing at its first line says nothing.
        if t.span.start > 0 {
            d = d.also(t.span, format!("this {what} has no `{field}`"));
        }
        if let Some(s) = suggest(field, keys.iter().copied()) {
            d = d.help(format!("did you mean `{s}`?"));
        } else if !keys.is_empty() {
            d = d.note(format!("it has: {}", keys.join(", ")));
        }
        self.fail(d)
    }

    /// A table value read by the expression at `span`, remembering where it came from.
    fn toml_value(&mut self, v: &Rc<TVal>, span: Span) -> Value<'a> {
        if !matches!(v.kind, TKind::Table(_)) {
            self.toml_origin.insert((span.file, span.start, span.end), v.span);
        }
        self.from_toml(v)
    }

    /// TOML → value: numbers, strings, booleans directly; arrays of plain values as
    /// vectors; arrays of tables and tables stay references (rows are read lazily).
    pub fn from_toml(&self, v: &Rc<TVal>) -> Value<'a> {
        match &v.kind {
            TKind::Num(x) => Value::Num(*x, Dim::NONE),
            TKind::Str(s) => Value::Str(s.as_str().into()),
            TKind::Bool(b) => Value::Bool(*b),
            TKind::Datetime(s) => Value::Str(s.as_str().into()),
            TKind::Array(items) if items.iter().all(|i| !matches!(i.kind, TKind::Table(_))) => {
                Value::List(Rc::new(items.iter().map(|i| self.from_toml(i)).collect()))
            }
            TKind::Array(_) | TKind::Table(_) => Value::Toml(v.clone()),
        }
    }

    pub fn index(&mut self, base: Value<'a>, i: Value<'a>, ispan: Span, span: Span) -> R<Value<'a>> {
        match &base {
            Value::List(items) => {
                let n = items.len();
                let k = self.const_index(&i, n, ispan)?;
                Ok(items[k].clone())
            }
            // A 1-D value is a scalar: `x[0]` is `x`.
            Value::Num(..) | Value::Sym(..) | Value::Param(..) => {
                self.const_index(&i, 1, ispan)?;
                Ok(base.clone())
            }
            Value::Toml(t) => match &t.kind {
                TKind::Array(rows) => {
                    let k = self.const_index(&i, rows.len(), ispan)?;
                    if matches!(rows[k].kind, TKind::Table(_)) {
                        Ok(Value::Row { array: t.clone(), index: k })
                    } else {
                        Ok(self.from_toml(&rows[k]))
                    }
                }
                TKind::Table(_) => {
                    let key = self.key_of(&i, ispan)?;
                    match t.get(&key) {
                        Some(v) => Ok(self.from_toml(v)),
                        None => self.missing_field(t, &key, ispan, "table"),
                    }
                }
                _ => self.type_error("a vector or table", &base, span),
            },
            Value::ParamFamily(ns, name) => {
                let key = self.key_of(&i, ispan)?;
                let found = match &self.ns[ns.index()].entries.get(&**name).map(|e| &e.entry) {
                    Some(Entry::Family(m)) => m.get(&key).copied(),
                    _ => None,
                };
                match found {
                    Some(Entity::Param(id)) => Ok(Value::Param(id, self.model.params[id].default)),
                    _ => self.fail(
                        Diagnostic::error("E0301", format!("no parameter `{name}[{key}]`"))
                            .at(span, "not declared for this index"),
                    ),
                }
            }
            other => self.type_error("a vector or table", &other.clone(), span),
        }
    }

    pub fn const_index(&mut self, i: &Value<'a>, len: usize, span: Span) -> R<usize> {
        match i {
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 && *x >= 0.0 && (*x as usize) < len => Ok(*x as usize),
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 => self.fail(
                Diagnostic::error("E0405", format!("index {x} is out of range"))
                    .at(span, format!("valid indices are 0 to {}", len.saturating_sub(1))),
            ),
            Value::Sym(..) => self.fail(
                Diagnostic::error("E0406", "index must be known at compile time")
                    .at(span, "depends on the input or time"),
            ),
            Value::Row { index, .. } if *index < len => Ok(*index),
            other => self.type_error("a whole-number index", &other.clone(), span),
        }
    }

    /// The key a value names a family member or table field by.
    pub fn key_of(&mut self, v: &Value<'a>, span: Span) -> R<String> {
        match v {
            Value::Num(x, Dim::NONE) if x.fract() == 0.0 && x.abs() < 1e15 => Ok(format!("{}", *x as i64)),
            Value::Str(s) => Ok(s.to_string()),
            Value::Row { index, .. } => {
                let row = v.row_tval().expect("row in range");
                Ok(row.row_name().map(str::to_string).unwrap_or_else(|| index.to_string()))
            }
            other => self.type_error("a row, a string or a whole number", &other.clone(), span),
        }
    }
}
