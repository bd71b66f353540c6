//! Compiles `models/oscillator.snn` into `$OUT_DIR/oscillator.rs` with the library API,
//! as prost-build does for protobuf files, and reruns when any file the compiler read
//! changes (the model, its table, any `use`d file of its own).

fn main() {
    // The model; `SNNC_EXAMPLE_MODEL` points elsewhere (tests/tests/build_script.rs edits a
    // copy's table and checks that the crate is rebuilt).
    println!("cargo:rerun-if-env-changed=SNNC_EXAMPLE_MODEL");
    let model = std::env::var("SNNC_EXAMPLE_MODEL").unwrap_or_else(|_| "models/oscillator.snn".into());
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    match snnc::Compiler::new().compile(&model, &out) {
        Ok(compiled) => {
            for file in &compiled.inputs {
                println!("cargo:rerun-if-changed={}", file.display());
            }
        }
        Err(e) => {
            // A failed build script reruns anyway. Diagnostics as `snnc` prints them
            // (file:line:col), then fail the build.
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
