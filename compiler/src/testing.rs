//! Helpers for the unit tests of every stage: a model from text, through the front end
//! and the build.

use crate::build::BuiltModel;
use crate::ir::{Graph, Model};

/// Check and build `src` (as a file `test.snn`); panics with the rendered errors.
pub fn built(src: &str) -> (Model, Graph, BuiltModel) {
    let c = crate::front::check_text(std::path::Path::new("test.snn"), src);
    let mut diags = c.diagnostics;
    let errors = |d: &crate::diag::Diagnostics| {
        d.list.iter().filter(|d| d.is_error()).map(|d| crate::diag::render(d, &c.sources)).collect::<String>()
    };
    let (Some(m), Some(g)) = (c.model, c.graph) else { panic!("{}", errors(&diags)) };
    let b = crate::build::build(&m, &mut diags).unwrap_or_else(|_| panic!("{}", errors(&diags)));
    (m, g, b)
}
