//! The one-shot oscillator and the hand primitive's hold (`std/oscillator.snn`,
//! `std/primitives.snn`; seed 001 Sec. II-C) on the reference simulator, over seeds and
//! periods: every start edge gives exactly one cycle, at any period from 1 s to 20 s; no
//! cycle starts without one; a start held past the top holds the grasp there until it goes
//! off, then the hand reopens. Slow oscillators used to stall short of the end of their
//! cycle (and then swallowed the next start), fast ones wandered at rest.

use snnc::sim::Simulator;
use std::sync::atomic::{AtomicUsize, Ordering};

const SEEDS: [u64; 6] = [1, 5, 7, 11, 13, 23];

/// u = (|x| - x0)/2 (eq. 3) from the oscillator state probed through 10 ms, one per step.
fn u_trace(seed: u64, period: f64, duration: f64, body: &str) -> Vec<f64> {
    // A file of its own per run: the tests run in parallel.
    static RUN: AtomicUsize = AtomicUsize::new(0);
    let run = RUN.fetch_add(1, Ordering::Relaxed);
    let file = std::env::temp_dir().join(format!("snnc-std-oscillator-{}-{run}.snn", std::process::id()));
    let model = format!("model oscillator {{ dt = 1 ms, seed = {seed} }}\nuse \"std/oscillator.snn\"\nuse \"std/primitives.snn\"\n{body}");
    std::fs::write(&file, model.replace("PERIOD", &format!("{period} s"))).unwrap();
    let loaded = snnc::Compiler::new().load(&file);
    std::fs::remove_file(&file).unwrap();
    let l = loaded.unwrap_or_else(|e| panic!("seed {seed}, T = {period} s: {e:?}"));
    let mut sim = Simulator::<f64>::new(&l.model, &l.graph, &l.built);
    let steps = (duration * 1000.0).round() as usize;
    for _ in 0..steps {
        sim.step();
    }
    let xy = sim.probe_data(0);
    xy.chunks(2).map(|x| (x[0].hypot(x[1]) - x[0]) / 2.0).collect()
}

/// Times are in steps of 1 ms.
fn window(u: &[f64], from: f64, to: f64) -> &[f64] {
    &u[(from * 1000.0) as usize..((to * 1000.0) as usize).min(u.len())]
}

fn max(u: &[f64]) -> f64 {
    u.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn min(u: &[f64]) -> f64 {
    u.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Cycles completed: rises above 0.9 (the top, u = 1 at T/2) each followed by a fall
/// below 0.15 before the next one counts.
fn cycles(u: &[f64]) -> usize {
    let mut up = false;
    let mut n = 0;
    for &v in u {
        if !up && v > 0.9 {
            n += 1;
            up = true;
        } else if up && v < 0.15 {
            up = false;
        }
    }
    n
}

/// Two start pulses of min(0.2 T, 1 s), at 2 s and at T + 4 s (the first cycle has ended
/// 2 s before): one cycle after each, rest (u < 0.15) before, between and after.
fn one_cycle_per_start(seed: u64, period: f64) -> Result<(), String> {
    let pulse = (0.2 * period).min(1.0);
    let second = period + 4.0;
    let duration = 2.0 * period + 8.0;
    let body = format!(
        "node start {{ function = t => if (t >= 2 s && t < {} s) || (t >= {second} s && t < {} s) then 1 else 0 }}\n\
         net o = oneshot_oscillator(period = PERIOD)\nstart -> o.start\nprobe xy = o.osc {{ synapse = 10 ms }}\n",
        2.0 + pulse,
        second + pulse,
    );
    let u = u_trace(seed, period, duration, &body);
    let checks = [
        ("at rest before the first start", max(window(&u, 0.0, 2.0)) < 0.15),
        ("one cycle after the first start", cycles(window(&u, 2.0, second)) == 1),
        ("back at rest before the second start", max(window(&u, second - 0.5, second)) < 0.15),
        ("one cycle after the second start", cycles(window(&u, second, duration)) == 1),
        ("at rest at the end", max(window(&u, duration - 0.5, duration)) < 0.15),
    ];
    match checks.iter().find(|c| !c.1) {
        None => Ok(()),
        Some((what, _)) => Err(format!(
            "seed {seed}, T = {period} s: not {what} (u peaks {:.2} after the first start, {:.2} after the second)",
            max(window(&u, 2.0, second)),
            max(window(&u, second, duration)),
        )),
    }
}

fn check_all(seeds: &[u64], periods: &[f64], check: fn(u64, f64) -> Result<(), String>) {
    let failures: Vec<String> = seeds
        .iter()
        .flat_map(|&s| periods.iter().map(move |&p| (s, p)))
        .filter_map(|(s, p)| check(s, p).err())
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} runs failed:\n{}",
        failures.len(),
        seeds.len() * periods.len(),
        failures.join("\n")
    );
}

#[test]
fn one_cycle_per_start_at_fast_periods() {
    check_all(&SEEDS, &[1.0, 2.0, 4.0], one_cycle_per_start);
}

#[test]
fn one_cycle_per_start_at_slow_periods() {
    check_all(&SEEDS, &[8.0, 12.0, 16.0, 20.0], one_cycle_per_start);
}

/// `start` on from 1 s for T/2 + 5 s: u stays above 0.8 from the top (1 s + T/2) until
/// `start` goes off, then the hand reopens and rests (u < 0.15) from 1 s after the
/// second half-cycle on.
fn held_until_released(seed: u64, period: f64) -> Result<(), String> {
    let on = period / 2.0 + 5.0;
    let reopened = 1.0 + on + (period / 2.0).min(4.0) + 1.0;
    let duration = reopened + 1.0;
    let body = format!(
        "node start {{ function = t => if t >= 1 s && t < {} s then 1 else 0 }}\n\
         net h = hand_primitive(period = PERIOD)\nstart -> h.start\nprobe xy = h.osc.osc {{ synapse = 10 ms }}\n",
        1.0 + on,
    );
    let u = u_trace(seed, period, duration, &body);
    let held = window(&u, 1.0 + period / 2.0, 1.0 + on);
    let after = window(&u, reopened, duration);
    if min(held) > 0.8 && max(after) < 0.15 && cycles(&u) == 1 {
        Ok(())
    } else {
        Err(format!(
            "seed {seed}, T = {period} s: u held at {:.2}..{:.2} for 5 s, {:.2} at most after the release, {} cycles",
            min(held),
            max(held),
            max(after),
            cycles(&u),
        ))
    }
}

#[test]
fn a_held_start_holds_the_grasp_until_released() {
    check_all(&[1, 7, 23], &[1.0, 2.0, 8.0, 20.0], held_until_released);
}

/// A start pulse that ends before the top gives the paper's plain cycle: no hold.
#[test]
fn a_short_start_gives_the_plain_cycle() {
    let body = "node start { function = t => if t >= 1 s && t < 1.5 s then 1 else 0 }\n\
                net h = hand_primitive(period = PERIOD)\nstart -> h.start\nprobe xy = h.osc.osc { synapse = 10 ms }\n";
    for seed in [1, 7] {
        let u = u_trace(seed, 4.0, 7.0, body);
        // The top at 1 s + T/2 = 3 s; the end of the cycle at 5 s.
        assert!(max(window(&u, 2.8, 3.2)) > 0.9, "seed {seed}: no top");
        assert!(
            max(window(&u, 5.5, 7.0)) < 0.15,
            "seed {seed}: still at u = {:.2} 0.5 s after the cycle's end",
            max(window(&u, 5.5, 7.0))
        );
    }
}
