//! Allocating a network on the heap without building it on the stack first (a network
//! of a million neurons is tens of megabytes).

/// # Safety
/// Implement only for types whose all-zero bit pattern is a valid value: structs and
/// arrays of floats and integers (what generated networks are made of).
pub unsafe trait Zeroable: Sized {}

/// A zeroed `T` on the heap.
#[cfg(feature = "std")]
pub fn boxed_zeroed<T: Zeroable>() -> std::boxed::Box<T> {
    // SAFETY: `T: Zeroable` promises that zero bytes are a valid `T`.
    unsafe { std::boxed::Box::<T>::new_zeroed().assume_init() }
}
