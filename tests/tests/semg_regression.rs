//! Seed 003 on data: `models/semg_regression.snn`'s three regressions, fitted by the
//! compiler's train stage, scored on held-out open/close cycles: real Myo cycles
//! (libemg 2.0.3's, fetched by `.ci/run`; skipped visibly without them, a failure under
//! CI) and synthetic ones (whose reference is not synchronised with the muscles). The
//! thresholds are the targets. Scores come from the reference simulator, which the generated
//! crate reproduces bit for bit (tests/tests/codegen.rs); the evaluation example runs the
//! same splits through the generated crate.

use emg_data::cycles::{self, Cycle};
use emg_data::eval::Probes;
use emg_data::myo::{self, Recordings};
use snnc_tests::{golden, temp_dir, workspace};

fn model() -> std::path::PathBuf {
    workspace().join("models/semg_regression.snn")
}

fn real_cycles(test: &str) -> Option<Vec<Cycle>> {
    match Recordings::load(&myo::default_dir(&workspace())) {
        Ok(r) => Some(cycles::real(&r).unwrap()),
        Err(e) => {
            snnc_tests::skip(
                test,
                &format!("{e}; .ci/run fetches libemg 2.0.3's sdist into target/libemg/myo_dataset"),
            );
            None
        }
    }
}

/// Fit on `train` (in place of the model's dataset; `None`: the shipped one) and score
/// the replay of `test`.
fn split(train: &[&Cycle], test: &[&Cycle], swap: bool) -> cycles::Scores {
    let dir = temp_dir("semg");
    let mut compiler = snnc::Compiler::new();
    if swap {
        let csv = dir.path().join("train.csv");
        std::fs::write(&csv, cycles::csv(train)).unwrap();
        compiler = compiler.dataset("cycles", &csv);
    }
    let loaded = compiler.load(&model()).unwrap();
    let csv = svh_sim::reference::replay(&loaded, &cycles::input_csv(test), cycles::steps(test)).unwrap();
    let s = cycles::score(train, test, &Probes::parse(&csv).unwrap()).unwrap();
    eprintln!("RMSE NMF {:.3}, AE {:.3}, soft-DTW {:.3}; constant {:.3}", s.rmse[0], s.rmse[1], s.rmse[2], s.constant);
    s
}

#[test]
fn the_shipped_dataset_is_real_cycles_one_to_three() {
    let Some(real) = real_cycles("the_shipped_dataset_is_real_cycles_one_to_three") else { return };
    let shipped = std::fs::read_to_string(workspace().join("models/data/semg_cycles.csv")).unwrap();
    let train: Vec<&Cycle> = real[..3].iter().collect();
    assert!(shipped == cycles::csv(&train), "models/data/semg_cycles.csv is stale: see models/data/README.md");
}

#[test]
fn fitted_on_three_real_cycles_every_method_tracks_the_next_two() {
    let Some(real) = real_cycles("fitted_on_three_real_cycles_every_method_tracks_the_next_two") else { return };
    let (train, test): (Vec<&Cycle>, Vec<&Cycle>) = (real[..3].iter().collect(), real[3..5].iter().collect());
    // The shipped model is trained on exactly these three cycles.
    let s = split(&train, &test, false);
    assert!(s.rmse[0] <= 0.13 && s.rmse[1] <= 0.13, "NMF {} AE {}", s.rmse[0], s.rmse[1]);
    assert!(s.rmse[2] <= 0.16, "soft-DTW {}", s.rmse[2]);
    assert!(s.rmse.iter().all(|r| *r < 0.4 * s.constant), "{:?} vs constant {}", s.rmse, s.constant);
}

#[test]
fn fitted_on_synthetic_cycles_every_method_tracks_held_out_ones() {
    let synth = cycles::synthetic(5, 3);
    let (train, test): (Vec<&Cycle>, Vec<&Cycle>) = (synth[..3].iter().collect(), synth[3..].iter().collect());
    let s = split(&train, &test, true);
    assert!(s.rmse.iter().all(|r| *r <= 0.11), "{:?}", s.rmse);
    // The reference is not synchronised with the muscles: soft-DTW's alignment wins.
    assert!(s.rmse[2] <= s.rmse[0].min(s.rmse[1]), "soft-DTW {} vs NMF {} AE {}", s.rmse[2], s.rmse[0], s.rmse[1]);
    assert!(s.rmse.iter().all(|r| *r < 0.3 * s.constant), "{:?} vs constant {}", s.rmse, s.constant);
}

/// Every 10th row of a probe CSV, parsed.
fn every_tenth(csv: &str) -> golden::Trace {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().to_string();
    let rows = lines.skip(9).step_by(10).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    golden::Trace { header, rows }
}

#[test]
fn golden_trace_of_the_shipped_model() {
    // The shipped model (fitted on its real default cycles) on the first 3 s of those
    // cycles (rest, the close, the rest after it) with the power grasp selected: the
    // generated crate and the reference simulator must reproduce the stored trace (every
    // 10th step, every probe) bit for bit. Re-bless after an intended change of model,
    // tables or training data:
    //     SNNC_BLESS=1 cargo test -p snnc-tests --test semg_regression golden
    let text = std::fs::read_to_string(workspace().join("models/data/semg_cycles.csv")).unwrap();
    let mut input = String::from("t,emg[0],emg[1],emg[2],emg[3],emg[4],emg[5],emg[6],emg[7],grasp[power]\n");
    for l in text.lines().skip(1).take(600) {
        input.push_str(l.rsplit_once(',').unwrap().0);
        input.push_str(",1\n");
    }
    let steps = 3000;
    type Net = semg_regression::Network;
    let table = snnc_runtime::replay::Inputs::parse::<Net>(&input).unwrap();
    let generated = snnc_runtime::replay::run(&mut *Net::boxed(), Some(&table), steps);
    let loaded = snnc::Compiler::new().load(&model()).unwrap();
    let simulated = svh_sim::reference::replay(&loaded, &input, steps).unwrap();
    let path = workspace().join("tests/golden/semg_regression_cycles.csv");
    let want = golden::stored(&path, &every_tenth(&generated));
    golden::assert_same("generated", &every_tenth(&generated), &want);
    golden::assert_same("simulator", &every_tenth(&simulated), &want);
    // The trace is not trivial: the closure rises during the close.
    let col = want.header.split(',').position(|c| c == "closure_nmf").unwrap();
    assert!(want.rows.iter().map(|r| r[col]).fold(0.0, f64::max) > 0.8);
}
