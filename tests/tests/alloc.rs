//! Real-time properties of generated code: `step` allocates nothing (a counting global
//! allocator watches 500 steps of the softgrasp network with changing inputs). Only the
//! test's own thread is counted: the test harness allocates on its threads meanwhile.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted (a const initialiser: reading it
    /// never allocates).
    static COUNTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTED.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn step_never_allocates() {
    let mut net = softgrasp::Network::boxed();
    let mut adaptive = softgrasp_adaptive::Network::boxed();
    COUNTED.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for k in 0..500 {
        let on = if (50..250).contains(&k) { 1.0 } else { 0.0 };
        net.inputs.activate[0] = on;
        net.inputs.effort[0] = k as f64 * 0.01;
        adaptive.inputs.activate[0] = on;
        net.step();
        adaptive.step();
    }
    net.reset();
    let allocated = ALLOCATIONS.load(Ordering::SeqCst) - before;
    COUNTED.with(|c| c.set(false));
    assert_eq!(allocated, 0, "step or reset allocated");
    assert!(net.outputs.command.iter().all(|x| x.is_finite()));
}
