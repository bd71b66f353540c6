//! Golden closed-loop traces of the soft-grasping models (seed 001): a sphere grasp of the
//! balloon on the simulated SVH hand, held (the activation stays on), 4.5 s (closing,
//! contact, effort control, the top of the cycle where the hold takes over). Both the generated crate and the reference simulator drive the hand
//! and must reproduce the stored trace (every 10th step, every value) bit for bit.
//!
//! Re-bless after an intended change of model, tables or hand:
//!     SNNC_BLESS=1 cargo test -p snnc-tests --test softgrasp_golden

use svh_sim::episode::Timing;
use svh_sim::reference::SimController;
use svh_sim::{episode, Compiled, Controller, Hand, Scenario};

const OBJECT: &str = "balloon";
const GRASP: &str = "sphere";
const SECONDS: f64 = 4.5;
const SEED: u64 = 1;
const EVERY: usize = 10;

use snnc_tests::workspace;

fn trace(ctl: &mut dyn Controller) -> String {
    let mut hand = Hand::svh(Some(OBJECT), SEED).unwrap();
    let period = svh_sim::table::affordance_period(&svh_sim::table::tables_dir(), GRASP).unwrap();
    let mut scenario = Scenario::held(GRASP, Timing { period, hold: 5.0 });
    scenario.duration = SECONDS;
    let run = episode::run(ctl, &mut hand, &scenario).unwrap();
    let csv = run.to_csv();
    let mut lines = csv.lines();
    let mut out = String::from(lines.next().unwrap());
    out.push('\n');
    for l in lines.skip(EVERY - 1).step_by(EVERY) {
        out += l;
        out.push('\n');
    }
    out
}

/// The first differing line, for a readable failure.
fn check(model: &str, who: &str, got: &str) {
    let path = workspace().join(format!("tests/golden/{model}_{GRASP}_{OBJECT}.csv"));
    if std::env::var_os("SNNC_BLESS").is_some() && who == "generated" {
        std::fs::write(&path, got).unwrap();
        return;
    }
    let want =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e} (bless with SNNC_BLESS=1)", path.display()));
    if let Some((i, (w, g))) = want.lines().zip(got.lines()).enumerate().find(|(_, (w, g))| w != g) {
        panic!("{model} ({who}) differs from {} at line {}:\n  want {w}\n  got  {g}", path.display(), i + 1);
    }
    assert_eq!(want.lines().count(), got.lines().count(), "{model} ({who}): trace length");
}

fn golden<M: snnc_runtime::Model>(model: &str) {
    let generated = trace(&mut Compiled::<M>::new());
    check(model, "generated", &generated);
    let path = workspace().join(format!("models/{model}.snn"));
    let loaded = snnc::Compiler::new().load(&path).unwrap();
    let simulated = trace(&mut SimController::new(&loaded).unwrap());
    check(model, "simulator", &simulated);
}

#[test]
fn softgrasp_pi() {
    golden::<softgrasp::Network>("softgrasp");
}

#[test]
fn softgrasp_adaptive() {
    golden::<softgrasp_adaptive::Network>("softgrasp_adaptive");
}
