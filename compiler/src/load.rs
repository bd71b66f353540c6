//! The front end: read files, parse, resolve.
use crate::diag::Diagnostics;
use crate::source::SourceMap;
pub struct Checked { pub sources: SourceMap, pub diagnostics: Diagnostics }
pub fn check_file(_p: &std::path::Path) -> Checked { todo!() }
