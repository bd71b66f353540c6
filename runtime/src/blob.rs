//! Constant tables of a generated crate live in one little-endian binary file included
//! with `include_bytes!` (millions of float literals would take rustc minutes). This is
//! the aligned wrapper it is included into, and [`view`], the one way generated code
//! reads a table from it: a typed `&'static` view whose bounds and alignment are checked
//! when the `static` holding it is evaluated, that is, at compile time.

/// Aligned to a cache line, so every table (placed at multiples of 64) is aligned for
/// any vector width.
#[repr(C, align(64))]
pub struct Aligned<B: ?Sized>(pub B);

/// Types for which every bit pattern of their size is a valid value, so a table of them
/// can be read from raw bytes.
///
/// # Safety
/// Implement only for such types: the primitive floats and integers, and arrays of them.
pub unsafe trait Plain {}

// SAFETY: every bit pattern is a valid float or integer of these sizes.
unsafe impl Plain for f32 {}
// SAFETY: as above.
unsafe impl Plain for f64 {}
// SAFETY: as above.
unsafe impl Plain for u8 {}
// SAFETY: as above.
unsafe impl Plain for u16 {}
// SAFETY: as above.
unsafe impl Plain for u32 {}
// SAFETY: as above.
unsafe impl Plain for u64 {}
// SAFETY: an array of plain values is plain (no padding between elements).
unsafe impl<T: Plain, const N: usize> Plain for [T; N] {}

/// The `T` at byte `offset` of the constant pool `blob`.
///
/// Panics (a compile error when used to initialise a `static`, as generated code does)
/// when the table does not lie inside the pool or is not aligned for `T`.
pub const fn view<T: Plain, const N: usize>(blob: &'static Aligned<[u8; N]>, offset: usize) -> &'static T {
    let size = core::mem::size_of::<T>();
    assert!(offset <= N && size <= N - offset, "a table reaches past the end of the constant pool");
    assert!(
        offset.is_multiple_of(core::mem::align_of::<T>()) && core::mem::align_of::<T>() <= 64,
        "a table is not aligned for its type"
    );
    // SAFETY: the `size` bytes at `offset` lie inside `blob` (checked above) and are
    // aligned for `T` (the pool is 64-byte aligned, the offset a multiple of `T`'s
    // alignment); any bytes are a valid `T` (`T: Plain`); the pool is immutable and
    // lives for the whole program, so the shared `'static` borrow is sound.
    unsafe { &*(blob.0.as_ptr().add(offset) as *const T) }
}

#[cfg(test)]
mod tests {
    use super::*;

    static POOL: Aligned<[u8; 128]> = {
        let mut b = [0u8; 128];
        b[64] = 0x00;
        b[71] = 0x3f;
        b[70] = 0xf0; // 1.0f64 little-endian: 00 00 00 00 00 00 f0 3f
        Aligned(b)
    };
    static ONE: &[f64; 1] = view(&POOL, 64);
    static WORDS: &[u32; 16] = view(&POOL, 0);

    #[test]
    fn a_view_reads_the_table_at_its_offset() {
        assert_eq!(ONE[0], 1.0);
        assert!(WORDS.iter().all(|&w| w == 0));
    }

    #[test]
    #[should_panic(expected = "past the end")]
    fn a_table_past_the_end_is_refused() {
        let _: &[f64; 9] = view(&POOL, 64);
    }

    #[test]
    #[should_panic(expected = "not aligned")]
    fn a_misaligned_table_is_refused() {
        let _: &[f64; 1] = view(&POOL, 4);
    }
}
