//! `snnc fmt`: canonical layout of a `.snn` file. (Being written.)
use crate::diag::Diagnostic;
use crate::source::FileId;
pub fn format_source(_file: FileId, text: &str) -> Result<String, Diagnostic> {
    Ok(text.to_string())
}
