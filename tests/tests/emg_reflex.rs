//! Seed 000 on data: the sEMG classifier of `models/emg_reflex.snn` trained from real Myo
//! recordings (libemg 2.0.3's, fetched by `.ci/run`; skipped visibly without them, and a
//! failure under CI) through a dataset swap, scored per 250 ms window against a linear
//! discriminant; and the closed loop on seed 000's own (synthetic) protocol, where each
//! press must make the simulated SVH flex the right finger once and bring it back.
//!
//! The targets are checked on the reference simulator, which the generated crate
//! reproduces bit for bit (tests/tests/codegen.rs, the golden test below); the
//! evaluation example runs the same folds through the generated crate itself.

use emg_data::eval::{self, Fold, Probes, Scored};
use emg_data::myo::{self, Recordings};
use emg_data::score::NONE;
use emg_data::stream::Stream;
use emg_data::synth::Protocol;
use emg_data::{Segment, FINGERS};
use snnc_tests::{temp_dir, workspace};
use svh_sim::reference::SimController;
use svh_sim::{episode, Compiled, Controller, Hand};

fn model() -> std::path::PathBuf {
    workspace().join("models/emg_reflex.snn")
}

/// The libemg recordings, or a visible skip (a failure under CI).
fn recordings(test: &str) -> Option<Recordings> {
    let dir = myo::default_dir(&workspace());
    match Recordings::load(&dir) {
        Ok(r) => Some(r),
        Err(e) => {
            snnc_tests::skip(
                test,
                &format!("{e}; .ci/run fetches them (libemg 2.0.3's sdist from PyPI) into target/libemg/myo_dataset"),
            );
            None
        }
    }
}

/// The model trained on `training` in place of its dataset.
fn trained(training: &[Segment], name: &str) -> (snnc::Loaded, snnc_tests::TempDir) {
    let dir = temp_dir(name);
    let csv = dir.path().join("train.csv");
    std::fs::write(&csv, Stream::concat(training).dataset_csv()).unwrap();
    let loaded = snnc::Compiler::new().dataset("emg_recording", &csv).load(&model()).unwrap();
    (loaded, dir)
}

fn run_fold(rec: &Recordings, fold: &Fold) -> Scored {
    let training = fold.training(rec);
    let (loaded, _dir) = trained(&training, &fold.name());
    let stream = fold.stream(rec, 1);
    let csv = svh_sim::reference::replay(&loaded, &stream.input_csv(), eval::steps(&stream)).unwrap();
    let s = eval::score(&training, &stream, &Probes::parse(&csv).unwrap(), 0.5).unwrap();
    eprintln!(
        "{}: activation {:.3}, classifier {:.3}, LDA {:.3}\n{}",
        fold.name(),
        s.activation.balanced_accuracy(),
        s.classifier.balanced_accuracy(),
        s.lda.balanced_accuracy(),
        s.activation.render()
    );
    s
}

#[test]
fn the_classifier_learns_a_real_recording_and_generalises_to_a_held_out_one() {
    let Some(rec) = recordings("the_classifier_learns_a_real_recording_and_generalises_to_a_held_out_one") else {
        return;
    };
    let s = run_fold(&rec, &Fold::new("0,1", "2").unwrap());
    let (net, lda) = (s.activation.balanced_accuracy(), s.lda.balanced_accuracy());
    assert!(net >= 0.95, "balanced accuracy {net}");
    assert!(net >= lda - 0.03, "network {net} vs LDA {lda}");
    let rest = s.activation.recall()[NONE].unwrap();
    assert!(rest >= 0.9, "rest recall {rest}");
    assert!(s.spurious_per_minute() <= 1.0, "{:?} reflex onsets during rest", s.spurious);
}

#[test]
fn a_moved_armband_needs_new_data_and_a_dataset_swap_retrains_it() {
    let Some(rec) = recordings("a_moved_armband_needs_new_data_and_a_dataset_swap_retrains_it") else { return };
    // Trained before the band moved, the classifier (like the discriminant) fails on the
    // new placement; with half of the new recording added it recovers.
    let before = run_fold(&rec, &Fold::new("0,1,2", "3b").unwrap());
    assert!(before.activation.balanced_accuracy() < 0.7, "the moved band should not classify without new data");
    let after = run_fold(&rec, &Fold::new("0,1,2,3a", "3b").unwrap());
    let acc = after.activation.balanced_accuracy();
    assert!(acc >= 0.9, "retrained on the moved band: balanced accuracy {acc}");
}

/// The reflex joints of a finger: (joint, θ_min, θ_max).
fn reflex_joints() -> Vec<(String, String, f64, f64)> {
    #[derive(serde::Deserialize)]
    struct Robot {
        reflex_joints: Vec<J>,
    }
    #[derive(serde::Deserialize)]
    struct J {
        name: String,
        primitive: String,
        theta_min: f64,
        theta_max: f64,
    }
    let text = std::fs::read_to_string(workspace().join("models/tables/schunk_svh.toml")).unwrap();
    let r: Robot = toml::from_str(&text).unwrap();
    r.reflex_joints.into_iter().map(|j| (j.name, j.primitive, j.theta_min, j.theta_max)).collect()
}

/// Per step, the recording's 8 channels (each Myo sample held for 5 steps).
fn signal(stream: &Stream) -> Vec<Vec<f64>> {
    stream
        .samples
        .iter()
        .flat_map(|s| {
            std::iter::repeat_n(s.iter().map(|&v| f64::from(v)).collect::<Vec<f64>>(), eval::STEPS_PER_SAMPLE)
        })
        .collect()
}

#[test]
fn each_press_of_the_protocol_flexes_the_right_finger_once_on_the_svh() {
    // Seed 000's protocol (synthetic): train on one 60 s recording, then press through
    // two cycles of another in closed loop with the simulated hand.
    let (loaded, _dir) = trained(&Protocol::default().record(1), "protocol");
    let test = Stream::concat(&Protocol { cycles: 2, ..Protocol::default() }.record(2));
    let steps = eval::steps(&test) + 2600;
    let mut ctl = SimController::new(&loaded).unwrap();
    let mut hand = Hand::svh(None, 1).unwrap();
    let run = episode::drive(&mut ctl, &mut hand, "emg", &signal(&test), steps).unwrap();
    let joints = reflex_joints();
    let presses: Vec<(usize, usize)> =
        test.spans.iter().filter_map(|&(a, _, f)| f.map(|f| (a * eval::STEPS_PER_SAMPLE, f))).collect();
    for (f, finger) in FINGERS.iter().enumerate() {
        for (joint, _, lo, hi) in joints.iter().filter(|j| j.1 == *finger) {
            let k = run.joint(joint).unwrap();
            let q: Vec<f64> = run.samples.iter().map(|s| s.position[k]).collect();
            // Flexes: the joint rises past half its range, then back below a quarter.
            let (mid, low) = (lo + 0.5 * (hi - lo), lo + 0.25 * (hi - lo));
            let mut flexes = Vec::new();
            let mut up = false;
            for (t, &x) in q.iter().enumerate() {
                if !up && x > mid {
                    up = true;
                    flexes.push(t);
                } else if up && x < low {
                    up = false;
                }
            }
            let mine: Vec<usize> = presses.iter().filter(|p| p.1 == f).map(|p| p.0).collect();
            assert_eq!(flexes.len(), mine.len(), "{joint}: flexes at steps {flexes:?} for presses at {mine:?}");
            for (&press, &flex) in mine.iter().zip(&flexes) {
                assert!(flex > press && flex < press + 1000, "{joint}: flex at {flex} for the press at {press}");
                // The flex reaches 90 % of the range and is back within 2.6 s of the press
                // (a reflex lasts 2 s).
                let peak = q[press..press + 2600].iter().copied().fold(f64::MIN, f64::max);
                let cmd = run.samples[press..press + 2600].iter().map(|s| s.command[k]).fold(f64::MIN, f64::max);
                eprintln!("{joint}: press at step {press}, flex at {flex}, peak {peak:.3} (command {cmd:.3}) of {hi}, 2.6 s later {:.3}", q[press + 2600]);
                assert!(peak >= lo + 0.9 * (hi - lo), "{joint}: peak {peak} of [{lo}, {hi}]");
                let back = q[press + 2600];
                assert!(back < lo + 0.15 * (hi - lo), "{joint}: at {back} 2.6 s after the press");
            }
        }
    }
}

#[test]
fn golden_trace_of_the_shipped_model() {
    // The shipped model (trained on its real default recording) on a fixed stretch of
    // that recording replayed with the hand: the generated crate and the reference
    // simulator must reproduce the stored trace (every 10th step, every value) bit for
    // bit. Re-bless after an intended change of model, tables or training data:
    //     SNNC_BLESS=1 cargo test -p snnc-tests --test emg_reflex golden
    let text = std::fs::read_to_string(workspace().join("models/data/myo_train.csv")).unwrap();
    // 3 s of repetition 1: the second half of its index class (libemg class 1), then
    // the first half of its rest (rows 3900..4500 of the 200 Hz samples).
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1 + 3900)
        .take(600)
        .map(|l| l.split(',').skip(1).take(8).map(|v| v.parse().unwrap()).collect())
        .collect();
    let signal: Vec<Vec<f64>> = rows.iter().flat_map(|r| std::iter::repeat_n(r.clone(), 5)).collect();
    let trace = |ctl: &mut dyn Controller| {
        let mut hand = Hand::svh(None, 1).unwrap();
        let run = episode::drive(ctl, &mut hand, "emg", &signal, signal.len() as u64).unwrap();
        let csv = run.to_csv();
        let mut lines = csv.lines();
        let mut out = format!("{}\n", lines.next().unwrap());
        lines.skip(9).step_by(10).for_each(|l| {
            out.push_str(l);
            out.push('\n');
        });
        out
    };
    let path = workspace().join("tests/golden/emg_reflex_myo_rep1.csv");
    let generated = trace(&mut Compiled::<emg_reflex::Network>::new());
    if std::env::var_os("SNNC_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let want =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e} (bless with SNNC_BLESS=1)", path.display()));
    let loaded = snnc::Compiler::new().load(&model()).unwrap();
    let simulated = trace(&mut SimController::new(&loaded).unwrap());
    for (who, got) in [("generated", &generated), ("simulator", &simulated)] {
        if let Some((i, (w, g))) = want.lines().zip(got.lines()).enumerate().find(|(_, (w, g))| w != g) {
            panic!("emg_reflex ({who}) differs from {} at line {}:\n  want {w}\n  got  {g}", path.display(), i + 1);
        }
        assert_eq!(want.lines().count(), got.lines().count(), "{who}: trace length");
    }
}
