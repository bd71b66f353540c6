//! What the loader hands the resolver: every parsed file of a model (the root first) and
//! every table and dataset header it declares, read once each.

use super::syntax::ast;
use super::tables::TVal;
use crate::source::{FileId, Span};
use std::collections::HashMap;
use std::path::PathBuf;
use std::rc::Rc;

pub struct LoadedFile {
    pub id: FileId,
    pub path: PathBuf,
    pub ast: ast::File,
    /// Indices (into [`Program::files`]) of the files this one `use`s, in order.
    pub uses: Vec<usize>,
}

/// Everything the resolver reads: parsed files (index 0 is the root) and tables.
pub struct Program {
    pub files: Vec<LoadedFile>,
    /// Parsed tables by the span of the `table` declaration's path string (file, start).
    pub tables: HashMap<(FileId, u32), Rc<TVal>>,
    /// Each dataset's file and header, by the `dataset` path string's position.
    pub datasets: HashMap<(FileId, u32), DatasetHeader>,
}

/// A dataset as the loader found it.
#[derive(Debug, Clone)]
pub struct DatasetHeader {
    /// The file read: the declared path, or the one `--dataset NAME=PATH` put in its place.
    pub path: PathBuf,
    /// Column names of the header line, which is in the source map so columns can be
    /// pointed at.
    pub columns: Vec<(String, Span)>,
}
