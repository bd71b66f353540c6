//! Code generation: a checked, built (and trained) model becomes Rust — a crate with a
//! `replay` binary (`snnc compile`), or one module for a build script
//! ([`Compiler::compile`], in the manner of prost-build).
//!
//! The generated `step` reproduces `sim::Simulator::step` bit for bit at the same
//! precision; see [`network`] for what is specialised and how.

pub mod expr;
pub mod live;
pub mod network;
pub mod pool;

use crate::diag::render;
use crate::ir::Model;
use crate::nef::BuiltModel;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use std::path::{Path, PathBuf};
use std::time::Instant;

pub use network::Report;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
pub enum Precision {
    F32,
    #[default]
    F64,
}

/// How a generated crate depends on the runtime.
#[derive(Debug, Clone)]
pub enum Runtime {
    /// Next to this workspace's `runtime/` when the output is inside the workspace, else by
    /// version from crates.io.
    Auto,
    Path(PathBuf),
    Version(String),
}

/// A failed compile: rendered diagnostics and the exit code `snnc` would give.
#[derive(Debug)]
pub struct CompileError {
    pub message: String,
    pub exit_code: u8,
}

impl std::fmt::Display for CompileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CompileError {}

/// What a compile produced.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub name: String,
    pub files: Vec<PathBuf>,
    pub report: Report,
    /// Warnings, rendered.
    pub warnings: String,
    pub build_ms: f64,
    pub codegen_ms: f64,
}

/// Compile `.snn` models to Rust.
///
/// ```no_run
/// // build.rs
/// let out = std::env::var("OUT_DIR").unwrap();
/// snnc::Compiler::new().compile("models/softgrasp.snn", &out).unwrap();
/// // lib.rs: include!(concat!(env!("OUT_DIR"), "/softgrasp.rs"));
/// ```
#[derive(Debug, Clone)]
pub struct Compiler {
    precision: Precision,
    train: bool,
    runtime: Runtime,
}

impl Default for Compiler {
    fn default() -> Self {
        Self::new()
    }
}

impl Compiler {
    pub fn new() -> Compiler {
        Compiler { precision: Precision::F64, train: true, runtime: Runtime::Auto }
    }

    pub fn precision(mut self, p: Precision) -> Compiler {
        self.precision = p;
        self
    }

    /// Run the model's offline training steps before emitting (default: yes).
    pub fn train(mut self, on: bool) -> Compiler {
        self.train = on;
        self
    }

    pub fn runtime(mut self, r: Runtime) -> Compiler {
        self.runtime = r;
        self
    }

    /// Check, build and train a model.
    pub fn load(&self, file: &Path) -> Result<(Model, BuiltModel, String), CompileError> {
        let mut c = crate::load::check_file(file);
        let mut text = String::new();
        for d in &c.diagnostics.list {
            text.push_str(&render(d, &c.sources));
        }
        let Some(model) = c.model.clone() else {
            return Err(CompileError { message: text, exit_code: c.exit_code() });
        };
        let mut built = crate::nef::build(&model)
            .map_err(|ds| CompileError { message: ds.iter().map(|d| render(d, &c.sources)).collect(), exit_code: 1 })?;
        if self.train {
            crate::sim::train::run(&model, &mut built, &mut c.sources, &mut |_, _, _| {})
                .map_err(|d| CompileError { message: render(&d, &c.sources), exit_code: 1 })?;
        }
        Ok((model, built, text))
    }

    /// Generate the network's Rust items and constant pool.
    pub fn generate(&self, model: &Model, built: &BuiltModel, layout: &network::Layout) -> network::Network {
        match self.precision {
            Precision::F64 => network::generate::<f64>(model, built, layout),
            Precision::F32 => network::generate::<f32>(model, built, layout),
        }
    }

    /// Load and generate, timing both: (model, network, warnings, build ms, codegen start).
    fn emit(
        &self,
        file: &Path,
        layout: impl Fn(&str) -> network::Layout,
    ) -> Result<(Model, network::Network, String, f64, Instant), CompileError> {
        let start = Instant::now();
        let (model, built, warnings) = self.load(file)?;
        let build_ms = ms(start);
        let t = Instant::now();
        let net = self.generate(&model, &built, &layout(&network::ident_from(&model.name)));
        Ok((model, net, warnings, build_ms, t))
    }

    /// For build scripts: write `<out_dir>/<model>.rs` (one `pub mod <model>`) and its
    /// constant pool `<model>.constants.bin`. The including crate depends on
    /// `snnc-runtime` (with its `std` feature for `Network::boxed`) and `multiversion`
    /// 0.8 (run-time SIMD dispatch of `step`).
    pub fn compile(&self, file: impl AsRef<Path>, out_dir: impl AsRef<Path>) -> Result<Compiled, CompileError> {
        let (file, out_dir) = (file.as_ref(), out_dir.as_ref());
        let (model, net, warnings, build_ms, t) =
            self.emit(file, |name| network::Layout { blob_file: format!("{name}.constants.bin"), std_feature: false })?;
        let name = network::ident_from(&model.name);
        let blob_name = format!("{name}.constants.bin");
        let items = net.items;
        let m = format_ident!("{}", name);
        let doc = format!(" Generated by snnc from `{}`. Do not edit.", file.display());
        let module = quote! {
            #[doc = #doc]
            #[allow(clippy::all, unused_parens, unused_imports, unused_variables, dead_code)]
            pub mod #m {
                use snnc_runtime::libm;
                #items
            }
        };
        let code = format_code(module, &[])?;
        let files = vec![out_dir.join(format!("{name}.rs")), out_dir.join(&blob_name)];
        write_if_changed(&files[0], code.as_bytes())?;
        write_if_changed(&files[1], &net.blob)?;
        Ok(Compiled { name, files, report: net.report, warnings, build_ms, codegen_ms: ms(t) })
    }

    /// Write a crate for the model into `out_dir` (see docs/codegen.md).
    pub fn compile_crate(&self, file: &Path, out_dir: &Path) -> Result<Compiled, CompileError> {
        let (model, net, warnings, build_ms, t) =
            self.emit(file, |_| network::Layout { blob_file: "constants.bin".into(), std_feature: true })?;
        let name = network::ident_from(&model.name);
        let src = file.display().to_string();
        let r = &net.report;
        let header = [
            format!("//! `{}`: generated by snnc {} from `{src}`. Do not edit:", model.name, env!("CARGO_PKG_VERSION")),
            format!("//! regenerate with `snnc compile {src}`."),
            "//!".into(),
            format!(
                "//! {} neurons; precision {}; state {} bytes; constants {} bytes; {} objects dropped \
                 (reach no output or probe).",
                r.neurons,
                match self.precision {
                    Precision::F32 => "f32",
                    Precision::F64 => "f64",
                },
                r.state_bytes,
                r.constant_bytes,
                r.dropped_objects.len()
            ),
            "//!".into(),
            "//! Set `Network::inputs`, call `Network::step()` once per `DT`, read `Network::outputs`.".into(),
            "#![no_std]".into(),
            "// Generated code is laid out for the optimiser; the generator itself is linted.".into(),
            "#![allow(clippy::all, unused_parens, unused_imports, unused_variables, dead_code)]".into(),
            "#[cfg(feature = \"std\")]".into(),
            "extern crate std;".into(),
            "use snnc_runtime::libm;".into(),
            String::new(),
            "// The network, formatted by prettyplease (outside rustfmt's reach, so the bytes".into(),
            "// stay what the compiler wrote).".into(),
            "include!(\"network.rs\");".into(),
        ];
        let mut lib = header.join("\n");
        lib.push('\n');
        let body = format_code(net.items, &[])?;
        std::fs::create_dir_all(out_dir.join("src/bin")).map_err(io_err(out_dir))?;
        let runtime = self.runtime_dependency(out_dir, "");
        let ros2 = self.runtime_dependency(out_dir, "/ros2");
        let cargo = format!(
            "# Generated by snnc from `{src}`. Do not edit: regenerate with `snnc compile {src}`.\n\
             [package]\nname = \"{crate_name}\"\nversion = \"0.1.0\"\nedition = \"2021\"\npublish = false\n\
             description = \"The `{model}` network, compiled by snnc\"\n\n\
             [features]\ndefault = [\"replay\"]\n# Heap allocation (`Network::boxed`).\nstd = [\"snnc-runtime/std\", \"multiversion/std\"]\n\
             # The `{crate_name}-replay` binary: input CSV in, probe CSV out, as `snnc simulate`.\n\
             replay = [\"std\", \"snnc-runtime/replay\"]\n\
             # The `{name}_node` binary: a ROS 2 node (DDS, no ROS install), see docs/ros2.md.\n\
             ros2 = [\"std\", \"dep:snnc-ros2\"]\n\n\
             [dependencies]\nsnnc-runtime = {{ {runtime}, default-features = false }}\n\
             # Run-time SIMD dispatch of `step` (its macro needs a direct dependency).\n\
             multiversion = {{ version = \"0.8\", default-features = false }}\n\
             snnc-ros2 = {{ {ros2}, optional = true }}\n\n\
             [[bin]]\nname = \"{crate_name}-replay\"\npath = \"src/bin/replay.rs\"\nrequired-features = [\"replay\"]\n\n\
             [[bin]]\nname = \"{name}_node\"\npath = \"src/bin/node.rs\"\nrequired-features = [\"ros2\"]\n",
            crate_name = name.replace('_', "-"),
            model = model.name,
        );
        let replay = format!(
            "//! Generated by snnc: run the network on an input CSV and write the probe CSV,\n\
             //! exactly as `snnc simulate` does (see docs/simulate.md).\n\n\
             fn main() -> std::process::ExitCode {{\n    snnc_runtime::replay::main::<{name}::Network>()\n}}\n"
        );
        let node = format!(
            "//! Generated by snnc: the network as a ROS 2 node (`--features ros2`); bindings from\n\
             //! the model's `ros_*` attributes and a TOML configuration (see docs/ros2.md).\n\n\
             fn main() -> std::process::ExitCode {{\n    snnc_ros2::main::<{name}::Network>()\n}}\n"
        );
        let files = vec![
            out_dir.join("Cargo.toml"),
            out_dir.join("src/lib.rs"),
            out_dir.join("src/network.rs"),
            out_dir.join("src/constants.bin"),
            out_dir.join("src/bin/replay.rs"),
            out_dir.join("src/bin/node.rs"),
        ];
        write_if_changed(&files[0], cargo.as_bytes())?;
        write_if_changed(&files[1], lib.as_bytes())?;
        write_if_changed(&files[2], body.as_bytes())?;
        write_if_changed(&files[3], &net.blob)?;
        write_if_changed(&files[4], replay.as_bytes())?;
        write_if_changed(&files[5], node.as_bytes())?;
        Ok(Compiled { name, files, report: net.report, warnings, build_ms, codegen_ms: ms(t) })
    }

    /// The dependency on the runtime crate, or on a crate in its folder `sub` (`/ros2`).
    fn runtime_dependency(&self, out_dir: &Path, sub: &str) -> String {
        let version = || format!("version = \"{}\"", env!("CARGO_PKG_VERSION"));
        match &self.runtime {
            Runtime::Path(p) => format!("path = {:?}", format!("{}{sub}", p.display())),
            Runtime::Version(v) => format!("version = {v:?}"),
            Runtime::Auto => {
                let Ok(out) = out_dir.canonicalize() else { return version() };
                for dir in out.ancestors().skip(1) {
                    let manifest = dir.join("runtime/Cargo.toml");
                    if std::fs::read_to_string(&manifest).is_ok_and(|t| t.contains("name = \"snnc-runtime\"")) {
                        let depth = out.strip_prefix(dir).map(|r| r.components().count()).unwrap_or(0);
                        return format!("path = \"{}runtime{sub}\"", "../".repeat(depth));
                    }
                }
                version()
            }
        }
    }
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

/// Format with prettyplease, after `header` lines (comments and inner attributes).
fn format_code(items: TokenStream, header: &[String]) -> Result<String, CompileError> {
    let file: syn::File = syn::parse2(items).map_err(|e| CompileError {
        message: format!("internal error: the generated code does not parse: {e}"),
        exit_code: 2,
    })?;
    let mut out = header.join("\n");
    if !out.is_empty() {
        out.push('\n');
    }
    // Block labels travel as `#[doc = "@ …"]` (tokens cannot carry comments); they
    // become plain comments here.
    for line in prettyplease::unparse(&file).lines() {
        match line.trim_start().strip_prefix("///@ ") {
            Some(text) => {
                let indent = &line[..line.len() - line.trim_start().len()];
                out.push_str(&format!("{indent}// {text}\n"));
            }
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    Ok(out)
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> CompileError + '_ {
    move |e| CompileError { message: format!("error[E0001]: cannot write `{}`: {e}\n", path.display()), exit_code: 2 }
}

/// Write only when the bytes differ (so cargo does not rebuild an unchanged crate), via
/// a temporary file and a rename.
fn write_if_changed(path: &Path, bytes: &[u8]) -> Result<(), CompileError> {
    if std::fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(());
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    }
    let tmp = path.with_extension("snnc-tmp");
    std::fs::write(&tmp, bytes).map_err(io_err(path))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io_err(path)(e)
    })
}
