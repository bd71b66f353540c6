//! Diagnostics rendered as the compiler prints them, for assertion messages and
//! snapshots.

use snnc::front::Checked;

/// Every diagnostic of `c` rendered, in order (rendering must not panic either).
pub fn rendered(c: &Checked) -> String {
    snnc::diag::render_all(&c.diagnostics, &c.sources)
}
