//! The front end: `.snn` text and TOML tables → a validated [`ir::Model`] and its
//! [`ir::Graph`].
//!
//! [`load`] reads the root file and everything it names into a [`Program`] (parsed by
//! [`syntax`], tables by [`tables`]); [`resolve`] expands and names it into the IR;
//! [`ir::validate`] checks the whole model and computes its graph. Each of these imports
//! only the ones before it. I/O problems on the root file are usage errors (exit code 2);
//! everything else is a diagnostic about the model (exit code 1).

pub mod load;
pub mod program;
pub mod resolve;
pub mod stdlib;
pub mod syntax;
pub mod tables;

pub use load::{read_source, MAX_FILE_BYTES};
pub use program::Program;

use crate::diag::Diagnostics;
use crate::ir;
use crate::source::{FileId, SourceMap};
use std::path::{Path, PathBuf};

/// The front end's result: the model and its graph when there were no errors.
pub struct Checked {
    pub sources: SourceMap,
    /// Errors and warnings, in the order found.
    pub diagnostics: Diagnostics,
    /// `Some` exactly when there are no errors; so is `graph`.
    pub model: Option<ir::Model>,
    pub graph: Option<ir::Graph>,
    /// The root file could not be read at all (exit code 2).
    pub io_error: bool,
}

impl Checked {
    pub fn exit_code(&self) -> u8 {
        if self.io_error {
            2
        } else if self.diagnostics.has_errors() {
            1
        } else {
            0
        }
    }
}

/// Parse, resolve and validate one model file.
pub fn check_file(path: &Path) -> Checked {
    check_file_with(path, &[])
}

/// [`check_file`] with dataset files replaced by name (`--dataset NAME=PATH`).
pub fn check_file_with(path: &Path, datasets: &[(String, PathBuf)]) -> Checked {
    let mut sources = SourceMap::new();
    let mut diags = Diagnostics::default();
    let root = match read_source(&mut sources, path, None) {
        Ok(id) => id,
        Err(d) => {
            // Unreadable is an I/O error (exit 2); readable but not text is a bad model (1).
            let io_error = d.code == "E0001";
            diags.push(d);
            return Checked { sources, diagnostics: diags, model: None, graph: None, io_error };
        }
    };
    check_source(sources, root, datasets, diags)
}

/// Like [`check_file`], for text that is already in memory (tests, fuzzing, editors).
/// `use` and `table` paths are relative to `path`'s directory.
pub fn check_text(path: &Path, text: &str) -> Checked {
    let mut sources = SourceMap::new();
    let root = sources.add(path, text.to_string());
    check_source(sources, root, &[], Diagnostics::default())
}

fn check_source(
    mut sources: SourceMap,
    root: FileId,
    datasets: &[(String, PathBuf)],
    mut diags: Diagnostics,
) -> Checked {
    let program = load::load_program(&mut sources, root, datasets, &mut diags);
    // Resolving after a file failed to load would only report its consequences, and
    // validating after a failed resolve the same.
    let model = match program {
        Some(p) if !diags.has_errors() => resolve::resolve(&p, &sources, &mut diags),
        _ => None,
    };
    let graph = model.as_ref().filter(|_| !diags.has_errors()).map(|m| ir::validate(m, &mut diags));
    let (model, graph) = if diags.has_errors() { (None, None) } else { (model, graph) };
    Checked { sources, diagnostics: diags, model, graph, io_error: false }
}
