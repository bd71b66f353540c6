//! Loading: read the root file and, depth first, every file it `use`s, every table and
//! dataset header it declares, and parse them into a [`Program`]. Files are read once
//! each (by canonical path) and a `use` cycle is an error.

use super::program::{DatasetHeader, LoadedFile, Program};
use super::stdlib;
use super::syntax::ast::{self, ItemKind};
use super::tables::{self, TVal};
use crate::diag::{Diagnostic, Diagnostics};
use crate::source::{FileId, SourceMap, Span};
use snnc_runtime::files::{self, ReadError};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// Source files larger than this are refused before parsing.
pub const MAX_FILE_BYTES: usize = 64 << 20;

/// Read a file as UTF-8 text into the source map. `from` is the span that named it (a
/// `use` or `table` path), for the error.
pub fn read_source(sources: &mut SourceMap, path: &Path, from: Option<Span>) -> Result<FileId, Diagnostic> {
    let located = |d: Diagnostic| match from {
        Some(s) => d.at(s, "named here"),
        None => d,
    };
    let bytes = files::read_bounded(path, MAX_FILE_BYTES as u64).map_err(|e| located(read_error(path, &e)))?;
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            // Shown with the file's text (invalid bytes as U+FFFD, which leaves the valid
            // prefix and so the position unchanged), so the error has its file:line:col.
            let bad = e.utf8_error().valid_up_to();
            let byte = e.as_bytes()[bad];
            let lossy = String::from_utf8_lossy(e.as_bytes()).into_owned();
            let id = sources.add(path, lossy);
            let data = path.extension().is_some_and(|x| x.eq_ignore_ascii_case("csv"));
            let help = if data {
                "data files must be saved as UTF-8; e.g. `iconv -f latin1 -t utf-8 old.csv > new.csv` converts one"
            } else {
                "models and tables must be saved as UTF-8"
            };
            let mut d = Diagnostic::error("E0002", format!("`{}` is not UTF-8 text", path.display()))
                .at(Span::new(id, bad, bad + '\u{fffd}'.len_utf8()), format!("invalid byte 0x{byte:02x}"))
                .help(help);
            if let Some(s) = from {
                d = d.also(s, "named here");
            }
            return Err(d);
        }
    };
    if let Some(nul) = text.find('\0') {
        let id = sources.add(path, text);
        return Err(Diagnostic::error("E0003", "file contains a NUL byte; it does not look like text")
            .at(Span::new(id, nul, nul + 1), "NUL byte"));
    }
    Ok(sources.add(path, text))
}

/// The header line of a CSV file, registered in the source map, split into columns.
fn read_header(sources: &mut SourceMap, path: &Path, from: Span) -> Result<Vec<(String, Span)>, Diagnostic> {
    use std::io::BufRead;
    let mut file = files::open_bounded(path, MAX_FILE_BYTES as u64).map_err(|e| {
        Diagnostic::error("E0213", format!("cannot read dataset `{}`: {e}", path.display())).at(from, "named here")
    })?;
    // Only the header line is read here (the rows are read by training, through read_source).
    file.set_limit(1 << 20);
    let mut line = String::new();
    std::io::BufReader::new(file).read_line(&mut line).map_err(|e| {
        Diagnostic::error("E0213", format!("cannot read the header of `{}`: {e}", path.display()))
            .at(from, "named here")
    })?;
    let header = line.trim_end_matches(['\n', '\r']).to_string();
    if header.trim().is_empty() {
        return Err(Diagnostic::error("E0213", format!("dataset `{}` has no header line", path.display()))
            .at(from, "named here")
            .help("the first line names the columns, e.g. `t,emg[0],emg[1]`"));
    }
    let id = sources.add(path, header.clone());
    let mut cols = Vec::new();
    let mut start = 0;
    for part in header.split(',') {
        let lead = part.len() - part.trim_start().len();
        let name = part.trim();
        cols.push((name.to_string(), Span::new(id, start + lead, start + lead + name.len().max(1))));
        start += part.len() + 1;
    }
    Ok(cols)
}

/// The diagnostic for a file that could not be read (E0003 for one over the limit).
pub fn read_error(path: &Path, e: &ReadError) -> Diagnostic {
    match e {
        ReadError::TooLarge { .. } => Diagnostic::error(
            "E0003",
            format!(
                "`{}` is larger than {} MiB, the limit for source and data files",
                path.display(),
                MAX_FILE_BYTES >> 20
            ),
        ),
        // `ReadError` says why in the user's words ("no such file", "it is a FIFO…").
        ReadError::Io(_) | ReadError::NotRegular(_) => {
            Diagnostic::error("E0001", format!("cannot read `{}`: {e}", path.display()))
        }
    }
}

/// Parse the root and, depth first, every used file; load every declared table.
/// `datasets` replaces the files of datasets by name (`--dataset NAME=PATH`); a name the
/// model does not declare is an error.
pub fn load_program(
    sources: &mut SourceMap,
    root: FileId,
    datasets: &[(String, PathBuf)],
    diags: &mut Diagnostics,
) -> Option<Program> {
    let mut loader = Loader {
        files: Vec::new(),
        by_path: HashMap::new(),
        tables: HashMap::new(),
        table_cache: HashMap::new(),
        datasets: HashMap::new(),
        replace: datasets,
        declared: Vec::new(),
    };
    let root_path = canonical(&sources.get(root).path);
    loader.parse_file(sources, root, root_path, &mut Vec::new(), diags)?;
    for (name, path) in datasets {
        if !loader.declared.contains(name) {
            let known = if loader.declared.is_empty() { "none".to_string() } else { loader.declared.join(", ") };
            diags.push(
                Diagnostic::error(
                    "E0216",
                    format!("`--dataset {name}={}`: the model has no dataset `{name}`", path.display()),
                )
                .note(format!("the model's datasets: {known}")),
            );
        }
    }
    Some(Program { files: loader.files, tables: loader.tables, datasets: loader.datasets })
}

struct Loader<'r> {
    files: Vec<LoadedFile>,
    by_path: HashMap<PathBuf, usize>,
    tables: HashMap<(FileId, u32), Rc<TVal>>,
    table_cache: HashMap<PathBuf, Option<Rc<TVal>>>,
    datasets: HashMap<(FileId, u32), DatasetHeader>,
    /// Dataset files replaced by name.
    replace: &'r [(String, PathBuf)],
    /// Names of the datasets declared so far.
    declared: Vec<String>,
}

/// The loader's key for the standard templates (never a real path: `<` cannot start
/// a canonical path).
const STD_KEY: &str = "<std>";

/// The standard template a `use` names: `std/x.snn` anywhere, or a relative `x.snn`
/// inside a standard template (which `use` each other by file name).
fn std_name(path: &str, from_std: bool) -> Option<&str> {
    match path.strip_prefix(stdlib::PREFIX) {
        Some(name) => Some(name),
        None if from_std => Some(path),
        None => None,
    }
}

/// Register a standard template in the source map, shown as `std/<name>`.
fn std_source(sources: &mut SourceMap, name: &str, from: Span) -> Result<FileId, Diagnostic> {
    match stdlib::get(name) {
        Some(text) => Ok(sources.add_embedded(Path::new(stdlib::PREFIX).join(name), text.to_string())),
        None => Err(Diagnostic::error("E0001", format!("there is no standard template `{}{name}`", stdlib::PREFIX))
            .at(from, "named here")
            .help(format!("the standard templates are {}", stdlib::names()))),
    }
}

fn canonical(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
}

impl Loader<'_> {
    /// Returns the index of the parsed file, or `None` if it does not parse.
    fn parse_file(
        &mut self,
        sources: &mut SourceMap,
        id: FileId,
        path: PathBuf,
        stack: &mut Vec<(PathBuf, Span)>,
        diags: &mut Diagnostics,
    ) -> Option<usize> {
        let ast = match super::syntax::parse(id, &sources.get(id).text) {
            Ok(ast) => ast,
            Err(d) => {
                diags.push(d);
                return None;
            }
        };
        let index = self.files.len();
        self.by_path.insert(path.clone(), index);
        self.files.push(LoadedFile { id, path: path.clone(), ast: ast::File { items: Vec::new() }, uses: Vec::new() });
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let shown_dir = sources.get(id).path.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut uses = Vec::new();
        for item in &ast.items {
            match &item.kind {
                ItemKind::Use { path: lit } => {
                    let from_std = path.starts_with(STD_KEY);
                    let std_name = std_name(&lit.value, from_std);
                    let target = match std_name {
                        Some(name) => Path::new(STD_KEY).join(name),
                        None => canonical(&dir.join(&lit.value)),
                    };
                    if let Some(pos) =
                        stack.iter().position(|(p, _)| *p == target).or((target == path).then_some(usize::MAX))
                    {
                        let mut d = Diagnostic::error(
                            "E0201",
                            format!(
                                "`use` cycle: `{}` is already being loaded by a file that uses this one",
                                lit.value
                            ),
                        )
                        .at(lit.span, "closes the cycle");
                        if pos != usize::MAX {
                            d = d.also(stack[pos].1, "the cycle starts here");
                        }
                        diags.push(d.help("move the shared definitions into a library file that both use"));
                        continue;
                    }
                    if let Some(&done) = self.by_path.get(&target) {
                        uses.push(done);
                        continue;
                    }
                    let read = match std_name {
                        Some(name) => std_source(sources, name, lit.span),
                        None => read_source(sources, &shown_dir.join(&lit.value), Some(lit.span)),
                    };
                    let fid = match read {
                        Ok(f) => f,
                        Err(d) => {
                            diags.push(d);
                            continue;
                        }
                    };
                    stack.push((path.clone(), lit.span));
                    if let Some(i) = self.parse_file(sources, fid, target, stack, diags) {
                        uses.push(i);
                    }
                    stack.pop();
                }
                ItemKind::Dataset { name, path: lit, .. } => {
                    self.declared.push(name.name.clone());
                    let path = match self.replace.iter().find(|(n, _)| *n == name.name) {
                        Some((_, p)) => p.clone(),
                        None => shown_dir.join(&lit.value),
                    };
                    match read_header(sources, &path, lit.span) {
                        Ok(columns) => {
                            self.datasets.insert((lit.span.file, lit.span.start), DatasetHeader { path, columns });
                        }
                        Err(d) => diags.push(d),
                    }
                }
                ItemKind::Table { path: lit, .. } => {
                    let target = canonical(&dir.join(&lit.value));
                    let cached = match self.table_cache.get(&target) {
                        Some(t) => t.clone(),
                        None => {
                            let shown = shown_dir.join(&lit.value);
                            let t = read_source(sources, &shown, Some(lit.span)).and_then(|fid| {
                                tables::parse_table(fid, &sources.get(fid).text)
                                    .map_err(|d| d.also(lit.span, "the table is declared here"))
                            });
                            let t = t.map_err(|d| diags.push(d)).ok();
                            self.table_cache.insert(target, t.clone());
                            t
                        }
                    };
                    if let Some(t) = cached {
                        self.tables.insert((lit.span.file, lit.span.start), t);
                    }
                }
                _ => {}
            }
        }
        self.files[index].ast = ast;
        self.files[index].uses = uses;
        Some(index)
    }
}
