//! Compiles `models/oscillator.snn` into `$OUT_DIR/oscillator.rs` with the library API,
//! as prost-build does for protobuf files.

fn main() {
    let model = "models/oscillator.snn";
    println!("cargo:rerun-if-changed={model}");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    if let Err(e) = snnc::Compiler::new().compile(model, &out) {
        // Diagnostics as `snnc` prints them (file:line:col), then fail the build.
        eprintln!("{e}");
        std::process::exit(1);
    }
}
