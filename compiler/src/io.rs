//! CSV in and out of simulations and generated networks: input tables (and datasets)
//! mapped onto model inputs, and the probe CSV whose column names the generated crates
//! share.
//!
//! **Input**: a header naming model input channels — `name` (a size-1 input), `name[i]`,
//! or `name[row]` for inputs sized by a table — then one row of numbers per step. If the
//! first column is `t`, each row instead holds from its time until the next row's time
//! (zero-order hold), so a recording at any rate drives a model at its own step. Channels
//! the file does not name are 0. **Probes**: `t`, then one column per probe component
//! (`name` for size 1, else `name[i]`), one row per step, numbers in the shortest form
//! that reads back to the same `f64`.

use crate::diag::Diagnostic;
use crate::ir::{Model, NodeId, NodeKind};
use crate::source::{FileId, SourceMap, Span};
use std::io::Write;
use std::path::Path;

/// A parsed input file.
pub struct InputTable {
    /// For each column: the input node and channel it drives.
    pub columns: Vec<(NodeId, usize)>,
    pub times: Option<Vec<f64>>,
    /// Row-major values, `rows × columns.len()`.
    pub values: Vec<f64>,
    pub rows: usize,
}

/// Map a column name to an input channel.
pub fn channel(model: &Model, name: &str) -> Option<(NodeId, usize)> {
    let (base, index) = match name.split_once('[') {
        Some((b, rest)) => (b, Some(rest.strip_suffix(']')?)),
        None => (name, None),
    };
    let (id, node) = model.inputs().find(|(_, n)| n.path == base)?;
    match index {
        None if node.size_out == 1 => Some((id, 0)),
        None => None,
        Some(i) => {
            if let Ok(k) = i.parse::<usize>() {
                return (k < node.size_out).then_some((id, k));
            }
            match &node.kind {
                NodeKind::Input { labels: Some(l), .. } => l.iter().position(|x| x == i).map(|k| (id, k)),
                _ => None,
            }
        }
    }
}

/// Read an input CSV. Errors point into the file (registered in `sources`).
pub fn read_inputs(model: &Model, path: &Path, sources: &mut SourceMap) -> Result<InputTable, Diagnostic> {
    let id = crate::front::read_source(sources, path, None)?;
    parse_inputs(model, id, &sources.get(id).text.clone())
}

fn at(file: FileId, text: &str, line: usize, col: usize) -> Span {
    // Byte offset of 1-based line and column (columns counted in fields here).
    let start: usize = text.split_inclusive('\n').take(line - 1).map(str::len).sum();
    let line_text = text[start..].lines().next().unwrap_or("");
    let mut offset = 0;
    for (i, field) in line_text.split(',').enumerate() {
        if i + 1 == col {
            return Span::new(file, start + offset, start + offset + field.len().max(1));
        }
        offset += field.len() + 1;
    }
    Span::new(file, start, start + line_text.len().max(1))
}

pub fn parse_inputs(model: &Model, file: FileId, text: &str) -> Result<InputTable, Diagnostic> {
    // Flexible: a row of the wrong length is reported once, by the check below.
    let mut reader =
        csv::ReaderBuilder::new().has_headers(true).flexible(true).trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| {
            Diagnostic::error("E0901", format!("cannot read the CSV header: {e}")).at(at(file, text, 1, 1), "here")
        })?
        .clone();
    let timed = headers.get(0) == Some("t");
    let mut columns = Vec::new();
    for (i, h) in headers.iter().enumerate().skip(usize::from(timed)) {
        match channel(model, h) {
            Some(c) if columns.contains(&c) => {
                return Err(Diagnostic::error("E0902", format!("column `{h}` drives a channel another column drives"))
                    .at(at(file, text, 1, i + 1), "duplicate channel"));
            }
            Some(c) => columns.push(c),
            None => {
                let names: Vec<String> = model
                    .inputs()
                    .map(
                        |(_, n)| {
                            if n.size_out == 1 {
                                n.path.clone()
                            } else {
                                format!("{}[0..{}]", n.path, n.size_out)
                            }
                        },
                    )
                    .collect();
                return Err(Diagnostic::error("E0902", snnc_runtime::files::unknown_column(h, i))
                    .at(at(file, text, 1, i + 1), "unknown column")
                    .note(format!("inputs: {}", if names.is_empty() { "none".into() } else { names.join(", ") })));
            }
        }
    }
    let mut values = Vec::new();
    let mut times = Vec::new();
    let mut rows = 0;
    for (r, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(r + 2, |p| p.line() as usize);
            Diagnostic::error("E0901", format!("malformed CSV row: {e}")).at(at(file, text, line, 1), "here")
        })?;
        // The reader skips blank lines; its own line count is the one to report.
        let line = rec.position().map_or(r + 2, |p| p.line() as usize);
        if rec.len() != headers.len() {
            return Err(Diagnostic::error(
                "E0901",
                format!("row has {} fields, the header has {}", rec.len(), headers.len()),
            )
            .at(at(file, text, line, 1), "this row"));
        }
        for (c, field) in rec.iter().enumerate() {
            let v: f64 = field.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                Diagnostic::error("E0903", snnc_runtime::files::not_a_number(field))
                    .at(at(file, text, line, c + 1), "here")
            })?;
            if timed && c == 0 {
                if times.last().is_some_and(|&p| v < p) {
                    return Err(Diagnostic::error("E0903", "times must not decrease")
                        .at(at(file, text, line, 1), "earlier than the row above"));
                }
                times.push(v);
            } else {
                values.push(v);
            }
        }
        rows += 1;
    }
    Ok(InputTable { columns, times: timed.then_some(times), values, rows })
}

impl InputTable {
    /// The row in force during step `k` (1-based), by the rule the generated `replay`
    /// binary shares ([`snnc_runtime::model::row_at`]).
    pub fn row_at(&self, k: u64, dt: f64) -> Option<&[f64]> {
        let r = snnc_runtime::model::row_at(self.times.as_deref(), self.rows, k, dt)?;
        let w = self.columns.len();
        Some(&self.values[r * w..(r + 1) * w])
    }
}

impl InputTable {
    /// Steps needed to play the table: one per row, or up to the step that starts at the
    /// last row's time.
    pub fn steps(&self, dt: f64) -> usize {
        match &self.times {
            Some(ts) => ts.last().map_or(0, |&t| (t / dt).round() as usize + 1),
            None => self.rows,
        }
    }
}

/// Header names of the probe CSV.
pub fn probe_columns(model: &Model) -> Vec<String> {
    let mut out = vec!["t".to_string()];
    for p in &model.probes {
        if p.size == 1 {
            out.push(p.name.clone());
        } else {
            out.extend((0..p.size).map(|i| format!("{}[{i}]", p.name)));
        }
    }
    out
}

/// W0004 at the first input value that is finite in f64 but beyond f32's range: an
/// `f32` run reads it as an infinity.
pub fn f32_overflow(model: &Model, table: &InputTable) -> Option<Diagnostic> {
    let w = table.columns.len().max(1);
    let i = table.values.iter().position(|v| v.abs() > f64::from(f32::MAX))?;
    let (node, ch) = table.columns[i % w];
    let n = &model.nodes[node];
    let name = if n.size_out == 1 { n.path.clone() } else { format!("{}[{ch}]", n.path) };
    Some(Diagnostic::warning(
        "W0004",
        format!(
            "input `{name}` is {:?} in data row {}: beyond f32's range, so the f32 run reads it as infinite",
            table.values[i],
            i / w + 1
        ),
    ))
}

/// W0003 at the first probe value that is NaN or infinite in a chunk of probe data
/// (`data[p]` is `steps × size` of probe p, the chunk starting after step `before`): an
/// input far out of range drove the network there, and the probe CSV holds a value an
/// input reader refuses.
pub fn non_finite(model: &Model, data: &[Vec<f64>], before: u64) -> Option<Diagnostic> {
    let (step, name, v) = model
        .probes
        .iter()
        .zip(data)
        .filter_map(|(p, d)| d.iter().position(|v| !v.is_finite()).map(|i| (i / p.size.max(1), &p.name, d[i])))
        .min_by_key(|f| f.0)?;
    let k = before + step as u64 + 1;
    Some(Diagnostic::warning(
        "W0003",
        format!(
            "probe `{name}` is {v} at step {k} (t = {} s): an input far out of range drove the network there; the probe CSV holds it as `{v}`",
            k as f64 * model.dt
        ),
    ))
}

/// W0003 at a neuron whose state became NaN or infinite in step `step`
/// ([`crate::sim::Simulator::non_finite_neuron`]): it is silent from then on, whether or
/// not a probe shows it.
pub fn non_finite_neuron(model: &Model, object: &str, neuron: usize, step: u64) -> Diagnostic {
    Diagnostic::warning(
        "W0003",
        format!(
            "neuron {neuron} of `{object}` is NaN or infinite after step {step} (t = {} s): an input far out of range drove it there, and it will not fire again",
            step as f64 * model.dt
        ),
    )
}

/// Write probe data (`data[p]` is `steps × size` of probe p) as CSV.
pub fn write_probes(model: &Model, data: &[&[f64]], steps: usize, out: &mut impl Write) -> std::io::Result<()> {
    let mut rows = ProbeRows::new(model);
    out.write_all(rows.header().as_bytes())?;
    out.write_all(rows.rows(data, steps).as_bytes())
}

/// The probe CSV in pieces, for a run that streams its rows (`snnc simulate`): the
/// header once, then each chunk of steps as whole rows; the same bytes as
/// [`write_probes`] for the same data.
pub struct ProbeRows<'m> {
    model: &'m Model,
    /// Steps written so far (the next row's time is `(written + 1) · dt`).
    written: usize,
}

impl<'m> ProbeRows<'m> {
    pub fn new(model: &'m Model) -> ProbeRows<'m> {
        ProbeRows { model, written: 0 }
    }

    pub fn header(&self) -> String {
        let cols: Vec<String> =
            probe_columns(self.model).iter().map(|c| snnc_runtime::files::csv_field(c).into_owned()).collect();
        format!("{}\n", cols.join(","))
    }

    /// The rows of the next `steps` steps; `data[i]` holds probe `i`'s values for them.
    pub fn rows(&mut self, data: &[&[f64]], steps: usize) -> String {
        let mut out = String::new();
        for k in 0..steps {
            out.push_str(&format!("{}", (self.written + k + 1) as f64 * self.model.dt));
            for (p, d) in self.model.probes.iter().zip(data) {
                for v in &d[k * p.size..(k + 1) * p.size] {
                    out.push(',');
                    out.push_str(&format!("{v:?}"));
                }
            }
            out.push('\n');
        }
        self.written += steps;
        out
    }
}
