//! The shipped models: they check cleanly, their sizes are the papers', they are laid out
//! as `snnc fmt` lays them out, and they build.

use snnc_tests::{rendered, workspace};
use std::path::PathBuf;

fn models() -> PathBuf {
    workspace().join("models")
}

fn report(name: &str) -> snnc::inspect::Report {
    let c = snnc::front::check_file(&models().join(name));
    assert!(c.diagnostics.list.is_empty(), "{name}:\n{}", rendered(&c));
    snnc::inspect::report(c.model.as_ref().unwrap())
}

fn group<'r>(r: &'r snnc::inspect::Report, path: &str) -> &'r snnc::inspect::Counts {
    &r.subnets.iter().find(|s| s.path == path).unwrap_or_else(|| panic!("no sub-network `{path}`")).counts
}

#[test]
fn softgrasp_has_the_papers_sizes() {
    // Seed 001, Sec. III-D: primitives 22 ensembles / 4 400 neurons; reflexes with the
    // classical PI controller 36 / 20 700. Here 41 ensembles: each of the five contact
    // detectors has a 100-neuron joint-speed ensemble taken from its motion ensemble
    // (std/contact.snn), so the neuron total stays the paper's. Primitives 22 / 5 600:
    // each of the four hand primitives has a 600-neuron oscillator (with 200, slow
    // cycles stalled) that the fingers decode from directly, and a 100-neuron ensemble
    // that holds the grasp until it is released, instead of a 200-neuron [u, active]
    // ensemble (std/oscillator.snn, std/primitives.snn).
    let r = report("softgrasp.snn");
    let p = group(&r, "primitives");
    assert_eq!((p.ensembles, p.neurons), (22, 5600));
    let x = group(&r, "reflexes");
    assert_eq!((x.ensembles, x.neurons), (41, 20700));
    assert_eq!(r.outputs[0].labels.as_ref().unwrap().len(), 9, "the SVH's nine joints");
}

#[test]
fn adaptive_softgrasp_has_the_papers_sizes() {
    // Adaptive controller variant: 21 ensembles / 7 350 neurons, PES online (here 26:
    // the five joint-speed ensembles, as above).
    let r = report("softgrasp_adaptive.snn");
    let x = group(&r, "reflexes");
    assert_eq!((x.ensembles, x.neurons), (26, 7350));
    assert!(x.learning_connections > 0);
    assert_eq!(group(&r, "primitives").neurons, 5600);
}

#[test]
fn pointing_has_450_neurons_and_about_20000_synapses() {
    let r = report("pointing.snn");
    assert_eq!(r.totals.population_neurons, 450);
    assert!((18_000..=22_000).contains(&r.totals.synapses), "{} synapses", r.totals.synapses);
    assert_eq!(r.trainings.len(), 3, "activity normalisation, the go-neuron (Sec. 2.1), the primitives (Sec. 2.2)");
}

#[test]
fn emg_reflex_has_the_classification_chain() {
    let r = report("emg_reflex.snn");
    let sizes: Vec<usize> =
        r.ensembles.iter().filter(|e| e.path.starts_with("classification.")).map(|e| e.neurons).collect();
    assert_eq!(sizes, [800, 500, 500, 500]);
    assert_eq!(r.trainings.len(), 1, "offline PES on the recording");
}

#[test]
fn semg_regression_checks() {
    let r = report("semg_regression.snn");
    assert_eq!(r.outputs.iter().map(|o| o.size).sum::<usize>(), 15, "the UB Hand's 15 joints");
}

#[test]
fn shipped_models_are_formatted() {
    let mut unformatted = Vec::new();
    let std_templates = workspace().join("compiler/std");
    for entry in std::fs::read_dir(models()).unwrap().chain(std::fs::read_dir(std_templates).unwrap()) {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "snn") {
            let text = std::fs::read_to_string(&p).unwrap();
            let formatted = snnc::fmt::format_source(snnc::source::FileId(0), &text).unwrap();
            if formatted != text {
                unformatted.push(p.display().to_string());
            }
        }
    }
    assert!(unformatted.is_empty(), "run `snnc fmt` on: {unformatted:?}");
}
