//! The driver: runs the stages in order for one model file — front end (check), build,
//! train — and hands the result to a back end (code generation here; the CLI also
//! simulates). [`Compiler`] is the whole surface a build script needs, in the manner of
//! prost-build's `Config`; `snnc build`, `simulate` and `compile` go through it too.

use crate::build::BuiltModel;
use crate::codegen::{self, network, Precision, Runtime};
use crate::diag::{self, Diagnostics};
use crate::front::{self, Checked};
use crate::ir::{Graph, Model};
use crate::source::SourceMap;
use std::path::Path;
use std::time::Instant;

/// Compile `.snn` models to Rust.
///
/// ```no_run
/// // build.rs
/// let out = std::env::var("OUT_DIR").unwrap();
/// let compiled = snnc::Compiler::new().compile("models/softgrasp.snn", &out).unwrap();
/// for file in &compiled.inputs {
///     println!("cargo:rerun-if-changed={}", file.display());
/// }
/// // lib.rs: include!(concat!(env!("OUT_DIR"), "/softgrasp.rs"));
/// ```
#[derive(Debug, Clone)]
pub struct Compiler {
    precision: Precision,
    train: bool,
    runtime: Runtime,
    datasets: Vec<(String, std::path::PathBuf)>,
    force: bool,
}

/// A model through the front end, the build and training: what the back ends read.
pub struct Loaded {
    /// Every file read (the model, its `use`s and tables, datasets): diagnostics point
    /// into them.
    pub sources: SourceMap,
    /// Warnings (there are no errors).
    pub warnings: Diagnostics,
    pub model: Model,
    pub graph: Graph,
    pub built: BuiltModel,
    /// What each training step reported, in order.
    pub training: Vec<crate::train::Report>,
    /// Milliseconds spent from reading the file to the end of training.
    pub load_ms: f64,
}

/// A run that stopped at an error: the diagnostics and the sources they point into.
/// `Display` (and `Debug`, so that `unwrap` shows them) renders them as `snnc` prints
/// them.
pub struct Failed {
    pub sources: SourceMap,
    pub diagnostics: Diagnostics,
    /// The root file could not be read (exit code 2), or an output could not be written.
    pub io_error: bool,
}

impl Failed {
    /// The exit code `snnc` gives: 2 for I/O, 1 for an invalid model.
    pub fn exit_code(&self) -> u8 {
        if self.io_error {
            2
        } else {
            1
        }
    }
}

impl std::fmt::Display for Failed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&diag::render_all(&self.diagnostics, &self.sources))
    }
}

impl std::fmt::Debug for Failed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for Failed {}

/// What a compile wrote.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub name: String,
    pub files: Vec<std::path::PathBuf>,
    /// Every file read from disk: the model, the files it `use`s, its tables and
    /// datasets (not the built-in standard templates). A build script prints
    /// `cargo:rerun-if-changed` for each.
    pub inputs: Vec<std::path::PathBuf>,
    pub report: network::Report,
    /// Warnings, rendered.
    pub warnings: String,
    pub build_ms: f64,
    pub codegen_ms: f64,
}

impl Default for Compiler {
    fn default() -> Self {
        Self::new()
    }
}

impl Compiler {
    pub fn new() -> Compiler {
        Compiler { precision: Precision::F64, train: true, runtime: Runtime::Auto, datasets: Vec::new(), force: false }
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

    /// Read the dataset `name` from `path` instead of the file the model declares (a
    /// user's own recording, without editing the model).
    pub fn dataset(mut self, name: impl Into<String>, path: impl Into<std::path::PathBuf>) -> Compiler {
        self.datasets.push((name.into(), path.into()));
        self
    }

    /// Write a crate into a directory that holds files snnc did not write (default: such
    /// a directory is refused, E0004).
    pub fn force(mut self, on: bool) -> Compiler {
        self.force = on;
        self
    }

    /// The front end alone: parse, resolve and validate.
    pub fn check(&self, file: &Path) -> Checked {
        front::check_file_with(file, &self.datasets)
    }

    /// Check, build and train a model.
    pub fn load(&self, file: &Path) -> Result<Loaded, Failed> {
        self.load_reporting(file, &mut |_, _, _| {})
    }

    /// [`Compiler::load`], reporting the progress of long training steps.
    pub fn load_reporting(&self, file: &Path, progress: crate::train::Progress) -> Result<Loaded, Failed> {
        let start = Instant::now();
        let c = self.check(file);
        let (Some(model), Some(graph)) = (c.model, c.graph) else {
            return Err(Failed { sources: c.sources, diagnostics: c.diagnostics, io_error: c.io_error });
        };
        let (mut sources, mut diagnostics) = (c.sources, c.diagnostics);
        let fail = |sources, diagnostics| Failed { sources, diagnostics, io_error: false };
        let Ok(mut built) = crate::build::build(&model, &mut diagnostics) else {
            return Err(fail(sources, diagnostics));
        };
        let mut training = Vec::new();
        if self.train {
            match crate::train::run(&model, &graph, &mut built, &mut sources, progress, &mut diagnostics) {
                Ok(r) => training = r,
                Err(_) => return Err(fail(sources, diagnostics)),
            }
        }
        Ok(Loaded { sources, warnings: diagnostics, model, graph, built, training, load_ms: ms(start) })
    }

    /// For build scripts: write `<out_dir>/<model>.rs` (one `pub mod <model>`) and its
    /// constant pool `<model>.constants.bin`. The including crate depends on
    /// `snnc-runtime` (with its `std` feature for `Network::boxed`) and `multiversion`
    /// 0.8 (run-time SIMD dispatch of `step`).
    pub fn compile(&self, file: impl AsRef<Path>, out_dir: impl AsRef<Path>) -> Result<Compiled, Failed> {
        let (file, out_dir) = (file.as_ref(), out_dir.as_ref());
        let loaded = self.load(file)?;
        let t = Instant::now();
        let written = codegen::write_module(&loaded.model, &loaded.graph, &loaded.built, self.precision, file, out_dir);
        self.compiled(loaded, written, t)
    }

    /// Write a crate for the model into `out_dir` (see docs/codegen.md).
    pub fn compile_crate(&self, file: &Path, out_dir: &Path) -> Result<Compiled, Failed> {
        let loaded = self.load(file)?;
        self.write_crate(loaded, file, out_dir)
    }

    /// Write the crate of a model already loaded from `file` into `out_dir`.
    pub fn write_crate(&self, loaded: Loaded, file: &Path, out_dir: &Path) -> Result<Compiled, Failed> {
        let t = Instant::now();
        let (m, g, b) = (&loaded.model, &loaded.graph, &loaded.built);
        let written = codegen::write_crate(m, g, b, self.precision, &self.runtime, file, out_dir, self.force);
        self.compiled(loaded, written, t)
    }

    fn compiled(&self, loaded: Loaded, written: codegen::Written, t: Instant) -> Result<Compiled, Failed> {
        match written {
            Ok((files, report)) => Ok(Compiled {
                name: network::ident_from(&loaded.model.name),
                files,
                inputs: loaded.sources.files_read(),
                report,
                warnings: diag::render_all(&loaded.warnings, &loaded.sources),
                build_ms: loaded.load_ms,
                codegen_ms: ms(t),
            }),
            Err(d) => {
                let mut diagnostics = loaded.warnings;
                diagnostics.push(d);
                Err(Failed { sources: loaded.sources, diagnostics, io_error: true })
            }
        }
    }
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}
