//! Running a closure on a thread with a big stack: the front end recurses over
//! expressions, and a default 2 MiB test thread is too tight for it in debug builds.

/// The stack the tests give the front end (the corpus and most hostile inputs need far
/// less than the CLI's).
pub const STACK: usize = 64 << 20;

/// The stack the `snnc` binary runs the front end on.
pub const CLI_STACK: usize = 256 << 20;

/// Run `f` on a thread named `name` with `stack` bytes of stack and wait for it: its
/// result, or the message it panicked with (the panic itself is reported as usual).
pub fn on_stack<T: Send>(name: &str, stack: usize, f: impl FnOnce() -> T + Send) -> Result<T, String> {
    std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name(name.to_string())
            .stack_size(stack)
            .spawn_scoped(scope, f)
            .unwrap_or_else(|e| panic!("cannot spawn a thread with a {stack}-byte stack: {e}"));
        worker.join().map_err(|e| {
            e.downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic with a non-string payload".to_string())
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn returns_the_result_or_the_panic_message() {
        let deep = |n: u32| -> u32 {
            fn down(n: u32) -> u32 {
                let pad = std::hint::black_box([0u8; 1024]);
                if n == 0 {
                    pad[0].into()
                } else {
                    down(n - 1) + u32::from(pad[1])
                }
            }
            down(n)
        };
        // 16 000 frames of over 1 KiB: more than a default thread's 2 MiB.
        assert_eq!(on_stack("deep", STACK, || deep(16_000)), Ok(0));
        let formatted = on_stack::<()>("panics", STACK, || panic!("on purpose {}", 1));
        assert_eq!(formatted, Err("on purpose 1".to_string()));
        assert_eq!(on_stack::<()>("panics", STACK, || panic!("literal")), Err("literal".to_string()));
    }
}
