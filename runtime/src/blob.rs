//! Constant tables of a generated crate live in one little-endian binary file included
//! with `include_bytes!` (millions of float literals would take rustc minutes). This is
//! the aligned wrapper it is included into; the generated code takes typed `static`
//! views into it, which rustc checks for alignment and bounds at compile time.

/// Aligned to a cache line, so every table (placed at multiples of 64) is aligned for
/// any vector width.
#[repr(C, align(64))]
pub struct Aligned<B: ?Sized>(pub B);
