//! The reference simulator as a grasp controller of the simulated SVH hand: closed-loop
//! runs of a model built at run time, and a check of the generated crate step for step.

use crate::Controller;
use snnc::ir::{Model, NodeKind};
use snnc::sim::Simulator;
use snnc::Loaded;

pub struct SimController<'m> {
    model: &'m Model,
    sim: Simulator<'m, f64>,
    /// Per model input: its node and the offset of its rows in `values`.
    inputs: Vec<(snnc::ir::NodeId, usize)>,
    /// Every input channel's current value, inputs in model order.
    values: Vec<f64>,
    command_probe: usize,
    columns: Vec<String>,
}

impl<'m> SimController<'m> {
    /// `model` must probe its `command` output raw (the soft-grasping models' `commands`).
    pub fn new(loaded: &'m Loaded) -> Result<SimController<'m>, String> {
        let model = &loaded.model;
        let mut inputs = Vec::new();
        let mut width = 0;
        for (id, n) in model.inputs() {
            inputs.push((id, width));
            width += n.size_out;
        }
        let command = model.outputs().find(|(_, n)| n.path == "command").ok_or("the model has no output `command`")?;
        let command_probe = model
            .probes
            .iter()
            .position(|p| p.obj == snnc::ir::ObjRef::Node(command.0) && p.synapse == snnc::ir::Synapse::None)
            .ok_or("the model does not probe `command` unfiltered")?;
        let columns = snnc::io::probe_columns(model).into_iter().skip(1).collect();
        Ok(SimController {
            model,
            sim: Simulator::new(model, &loaded.graph, &loaded.built),
            inputs,
            values: vec![0.0; width],
            command_probe,
            columns,
        })
    }
}

impl Controller for SimController<'_> {
    fn dt(&self) -> f64 {
        self.model.dt
    }

    fn rows(&self, port: &str) -> Vec<String> {
        let node = self.model.inputs().chain(self.model.outputs()).find(|(_, n)| n.path == port);
        match node.map(|(_, n)| &n.kind) {
            Some(NodeKind::Input { labels: Some(l), .. } | NodeKind::Output { labels: Some(l), .. }) => l.clone(),
            Some(_) => (0..node.map_or(0, |(_, n)| n.size_out)).map(|i| i.to_string()).collect(),
            None => vec![],
        }
    }

    fn input(&self, port: &str, row: usize) -> Option<usize> {
        let &(id, offset) = self.inputs.iter().find(|(id, _)| self.model.nodes[*id].path == port)?;
        (row < self.model.nodes[id].size_out).then_some(offset + row)
    }

    fn set_input(&mut self, channel: usize, value: f64) {
        if let Some(x) = self.values.get_mut(channel) {
            *x = value;
        }
    }

    fn set_param(&mut self, path: &str, value: f64) -> bool {
        match self.model.params.iter().find(|(_, p)| p.path == path) {
            Some((id, _)) => {
                self.sim.set_param(id, value);
                true
            }
            None => false,
        }
    }

    fn step(&mut self, command: &mut [f64]) {
        for &(id, offset) in &self.inputs {
            self.sim.set_input(id, &self.values[offset..offset + self.model.nodes[id].size_out]);
        }
        self.sim.step();
        let size = self.model.probes[self.command_probe].size;
        let data = self.sim.probe_data(self.command_probe);
        command.copy_from_slice(&data[data.len() - size..]);
    }

    fn probe_columns(&self) -> Vec<String> {
        self.columns.clone()
    }

    fn probe_values(&self, out: &mut [f64]) {
        let mut c = 0;
        for (i, p) in self.model.probes.iter().enumerate() {
            let data = self.sim.probe_data(i);
            for v in &data[data.len() - p.size..] {
                out[c] = *v;
                c += 1;
            }
        }
    }
}

/// Copy the directory tree `from` to `to` (a model with its `lib/` and `tables/`), so an
/// experiment or a test can edit a table and rebuild the model without touching the
/// shipped files.
pub fn copy_tree(from: &std::path::Path, to: &std::path::Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let dest = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_tree(&e.path(), &dest)?;
        } else {
            std::fs::copy(e.path(), dest)?;
        }
    }
    Ok(())
}

/// The probe CSV the reference simulator writes for an input CSV given as text (what
/// `snnc simulate --input` and a generated crate's replay write), over `steps` steps.
pub fn replay(loaded: &Loaded, input_csv: &str, steps: u64) -> Result<String, String> {
    let mut sources = snnc::source::SourceMap::new();
    let id = sources.add(std::path::Path::new("input.csv"), input_csv.to_string());
    let table = snnc::io::parse_inputs(&loaded.model, id, input_csv).map_err(|d| snnc::diag::render(&d, &sources))?;
    let mut sim = Simulator::<f64>::new(&loaded.model, &loaded.graph, &loaded.built);
    for k in 1..=steps {
        sim.feed(&table, k);
        sim.step();
    }
    let data = sim.take_probe_data();
    let refs: Vec<&[f64]> = data.iter().map(Vec::as_slice).collect();
    let mut out = Vec::new();
    snnc::io::write_probes(&loaded.model, &refs, steps as usize, &mut out).map_err(|e| e.to_string())?;
    String::from_utf8(out).map_err(|e| e.to_string())
}

/// The probe CSV the generated crate's replay binary writes for `input_csv` over `steps`
/// steps: compile `model` into `scratch/<crate>` (with `compiler`'s dataset overrides
/// and the workspace's runtime), build its `<crate>-replay` binary in release mode under
/// `target` (cached between runs) and run it.
pub fn replay_crate(
    compiler: &snnc::Compiler,
    workspace: &std::path::Path,
    model: &std::path::Path,
    scratch: &std::path::Path,
    target: &std::path::Path,
    input_csv: &str,
    steps: u64,
) -> Result<String, String> {
    let compiler = compiler.clone().runtime(snnc::codegen::Runtime::Path(workspace.join("runtime")));
    let stem = model.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let dir = scratch.join(&stem);
    compiler.compile_crate(model, &dir).map_err(|f| f.to_string())?;
    let bin = format!("{}-replay", stem.replace('_', "-"));
    let status = std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args(["build", "--release", "--quiet", "--bin", &bin, "--manifest-path"])
        .arg(dir.join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", target)
        .status()
        .map_err(|e| format!("cargo: {e}"))?;
    if !status.success() {
        return Err("the generated crate did not build".into());
    }
    let input = scratch.join("replay-input.csv");
    std::fs::write(&input, input_csv).map_err(|e| format!("{}: {e}", input.display()))?;
    let out = std::process::Command::new(target.join("release").join(&bin))
        .arg("--input")
        .arg(&input)
        .args(["--steps", &steps.to_string()])
        .output()
        .map_err(|e| format!("replay: {e}"))?;
    if !out.status.success() {
        return Err(format!("replay failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    String::from_utf8(out.stdout).map_err(|e| e.to_string())
}
