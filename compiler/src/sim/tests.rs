//! Behaviour of the reference simulator on small networks. Agreement with Nengo itself is
//! checked by the cross-check suite (tests/nengo); these tests pin the semantics.

use super::Simulator;
use crate::ir::ObjRef;
use crate::testing::built as build;

fn probe(sim: &Simulator<'_, f64>, i: usize, size: usize) -> Vec<Vec<f64>> {
    sim.probe_data(i).chunks(size).map(<[f64]>::to_vec).collect()
}

#[test]
fn a_lif_neuron_at_j_10_fires_at_its_analytic_rate() {
    // gain 9, bias 1 at input 1 gives J = 10; rate = 1/(τref + τrc·ln(1 + 1/9)) = 243.47 Hz.
    let (m, g, b) = build("node one { function = t => 1 }\nensemble e { neurons = 1, gain = [9], bias = [1], encoders = [1] }\none -> e { synapse = none }\nprobe e.spikes");
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    for _ in 0..10_000 {
        sim.step();
    }
    let spikes = sim.probe_data(0).iter().filter(|&&s| s > 0.0).count();
    assert!((spikes as f64 - 2434.7).abs() <= 2.0, "{spikes} spikes in 10 s");
    // Spikes are 1/dt high, as in Nengo.
    assert!(sim.probe_data(0).iter().all(|&s| s == 0.0 || s == 1000.0));
}

#[test]
fn an_ensemble_decodes_a_function_of_its_input() {
    let (m, g, b) = build(
        "fn f(u) = sin(u*pi - pi/2)/2 + 1/2\nnode u { function = t => 0.5 }\nensemble a { neurons = 200 }\nensemble out { neurons = 200 }\nu -> a\na -> out : x => f(x)\nprobe y = out { synapse = 20 ms }",
    );
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    for _ in 0..500 {
        sim.step();
    }
    let y = probe(&sim, 0, 1);
    let tail: f64 = y[400..].iter().map(|v| v[0]).sum::<f64>() / 100.0;
    assert!((tail - 0.5).abs() < 0.05, "f(0.5) = 0.5, decoded {tail}");
}

#[test]
fn synapses_delay_by_one_step_and_delays_add_whole_steps() {
    // Node → node: a step input seen through a lowpass (one step late) and a delay.
    let (m, g, b) = build(
        "node u { function = t => if t > 1.5 ms then 1 else 0 }\nnode direct { size_in = 1 }\nnode filt { size_in = 1 }\nnode late { size_in = 1 }\nu -> direct { synapse = none }\nu -> filt { synapse = 1 ms }\nu -> late { synapse = none, delay = 3 ms }\nprobe direct\nprobe filt\nprobe late",
    );
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    for _ in 0..8 {
        sim.step();
    }
    let d: Vec<f64> = sim.probe_data(0).to_vec();
    let f: Vec<f64> = sim.probe_data(1).to_vec();
    let l: Vec<f64> = sim.probe_data(2).to_vec();
    // Steps are t = 1, 2, 3, … ms; u switches on at t = 2 ms.
    assert_eq!(d, [0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
    assert_eq!(f[1], 0.0, "a synapse's output is read one step later");
    assert!((f[2] - (1.0 - (-1.0f64).exp())).abs() < 1e-15, "{f:?}");
    assert_eq!(l, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]);
}

#[test]
fn f32_tracks_f64() {
    let src = "node u { function = t => sin(2*pi*t / 1 s) }\nensemble a { neurons = 100 }\nu -> a\nprobe a { synapse = 10 ms }";
    let (m, g, b) = build(src);
    let mut s64 = Simulator::<f64>::new(&m, &g, &b);
    let mut s32 = Simulator::<f32>::new(&m, &g, &b);
    for _ in 0..300 {
        s64.step();
        s32.step();
    }
    let err = s64.probe_data(0).iter().zip(s32.probe_data(0)).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(err < 0.05, "{err}");
}

#[test]
fn inhibiting_neurons_silences_an_ensemble() {
    let (m, g, b) = build(
        "node on { function = t => 1 }\nensemble a { neurons = 50 }\nensemble c { neurons = 20, intercepts = uniform(0.1, 0.5) }\non -> c\nc -> a.neurons { transform = -5 }\nprobe a.spikes",
    );
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    for _ in 0..200 {
        sim.step();
    }
    let late: f64 = sim.probe_data(0)[100 * 50..].iter().sum();
    assert_eq!(late, 0.0, "inhibited ensemble still fires");
    assert!(sim.spikes(ObjRef::Ensemble(crate::ir::Id::new(1))).iter().any(|&s| s > 0.0), "the inhibitor is silent");
}

#[test]
fn pes_learns_a_channel() {
    let (m, g, b) = build(
        r#"
        node u { function = t => sin(2*pi*t / 1 s) }
        ensemble pre { neurons = 100 }
        ensemble post { neurons = 100 }
        ensemble err { neurons = 100 }
        u -> pre
        conn l = pre -> post : x => 0 { learn = pes(rate = 1e-3, error = err) }
        post -> err
        u -> err { transform = -1 }
        probe e = err { synapse = 10 ms }
        "#,
    );
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    for _ in 0..4000 {
        sim.step();
    }
    let e = sim.probe_data(0);
    let rms = |a: &[f64]| (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
    let early = rms(&e[100..600]);
    let late = rms(&e[3000..4000]);
    assert!(late < 0.5 * early && late < 0.15, "error rms {early} → {late}");
}

#[test]
fn builds_are_deterministic_and_objects_keep_their_samples_when_others_change() {
    let base = "model m { seed = 4 }\nensemble a { neurons = 30, dims = 2 }\nensemble b { neurons = 20 }\na -> b : x => x[0] * x[1]";
    let (m1, _, b1) = build(base);
    let (_, _, b2) = build(base);
    assert_eq!(serde_json::to_string(&b1).unwrap(), serde_json::to_string(&b2).unwrap());
    // Add an ensemble and a connection before the others: `a` and `b` draw the same samples.
    let edited = format!("ensemble extra {{ neurons = 10 }}\nextra -> extra\n{base}");
    let (m3, _, b3) = build(&edited);
    let idx = |m: &crate::ir::Model, p: &str| m.ensembles.iter().position(|(_, e)| e.path == p).unwrap();
    for p in ["a", "b"] {
        let (x, y) = (&b1.ensembles[idx(&m1, p)], &b3.ensembles[idx(&m3, p)]);
        assert_eq!(x.encoders, y.encoders);
        assert_eq!(x.gain, y.gain);
        assert_eq!(x.initial_voltage, y.initial_voltage);
    }
    // A different model seed changes them.
    let (m4, _, b4) = build(&base.replace("seed = 4", "seed = 5"));
    assert_ne!(b1.ensembles[idx(&m1, "a")].gain, b4.ensembles[idx(&m4, "a")].gain);
}

#[test]
fn connection_eval_points_live_in_the_pre_space_even_with_a_selection() {
    let (m, g, b) = build(
        "ensemble a { neurons = 50, dims = 2 }\nensemble b { neurons = 50 }\na[1] -> b { eval_points = [[0, -0.9], [0, -0.5], [0, 0], [0, 0.5], [0, 0.9], [0.3, 0.2]] }",
    );
    let mut sim = Simulator::<f64>::new(&m, &g, &b);
    sim.step();
    assert_eq!(b.connections[0].weights.rows, 1);
}

#[test]
fn synapse_rules_deliver_after_their_delay_whatever_the_declaration_order() {
    // A spike of `a` reaches `b` exactly `delay` steps later, with or without `b` first.
    for order in [["a", "b"], ["b", "a"]] {
        let decl = |n: &str| {
            if n == "a" {
                "population a { size = 1, bias = 30 }\n".to_string()
            } else {
                "population b { size = 1, neuron = relu() }\n".to_string()
            }
        };
        let src = format!(
            "{}{}synapses s: a -> b {{ rule = one_to_one, weight = 1, delay = 2 ms, synapse = none }}\nprobe sa = a.spikes\nprobe rb = b.neurons",
            decl(order[0]),
            decl(order[1])
        );
        let (m, g, b) = build(&src);
        let mut sim = Simulator::<f64>::new(&m, &g, &b);
        for _ in 0..40 {
            sim.step();
        }
        let first_spike = sim.probe_data(0).iter().position(|&s| s > 0.0).expect("a fires");
        let first_rate = sim.probe_data(1).iter().position(|&r| r > 0.0).expect("b responds");
        assert_eq!(first_rate, first_spike + 2, "order {order:?}");
    }
}

#[test]
fn synapse_rules_into_ensemble_neurons_reach_them() {
    let src = |w: f64| {
        format!(
            "population p {{ size = 5, bias = 30 }}\nensemble e {{ neurons = 5 }}\nsynapses s: p -> e.neurons {{ rule = one_to_one, weight = {w}, synapse = 5 ms }}\nprobe sp = e.spikes"
        )
    };
    let run = |w: f64| {
        let (m, g, b) = build(&src(w));
        let mut sim = Simulator::<f64>::new(&m, &g, &b);
        for _ in 0..100 {
            sim.step();
        }
        sim.probe_data(0).iter().filter(|&&s| s > 0.0).count()
    };
    assert!(run(-1.0) < run(0.0), "inhibitory synapses reduce spiking");
}

#[test]
fn instant_loops_through_ensembles_are_rejected() {
    let c = crate::front::check_text(
        std::path::Path::new("t.snn"),
        "ensemble a { neurons = 10 }\nensemble b { neurons = 10 }\na -> b { synapse = none }\nb -> a { synapse = none }",
    );
    assert_eq!(c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.code).collect::<Vec<_>>(), ["E0701"]);
    let c = crate::front::check_text(
        std::path::Path::new("t.snn"),
        "ensemble a { neurons = 10 }\na -> a { synapse = none }",
    );
    assert!(c.model.is_none(), "a self-loop without synapse has no order either");
}

#[test]
fn activity_normalisation_only_tunes_inhibition() {
    let c = crate::front::check_text(
        std::path::Path::new("t.snn"),
        "node cue { function = t => 1 }\npopulation g { size = 4 }\nconn go = cue -> g.neurons { transform = zeros(4, 1), synapse = none }\nsynapses e: g -> g { rule = all_to_all, weight = 0.5 }\ntrain n { kind = normalise_activity, adjust = e, cue = go, target = 10, window = 50 ms, step = 0.1, iterations = 2 }",
    );
    assert_eq!(c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.code).collect::<Vec<_>>(), ["E0503"]);
    // The go-cue is a connection into all of the population's neurons, not a node.
    for (cue, code) in [("cue", "E0303"), ("one", "E0503")] {
        let c = crate::front::check_text(
            std::path::Path::new("t.snn"),
            &format!("node cue {{ function = t => 1 }}\npopulation g {{ size = 4 }}\nconn one = cue -> g.neurons[0] {{ synapse = none }}\nsynapses i: g -> g {{ rule = all_to_all, weight = -0.5 }}\ntrain n {{ kind = normalise_activity, adjust = i, cue = {cue}, target = 10, window = 50 ms, step = 0.1, iterations = 2 }}"),
        );
        assert_eq!(
            c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.code).collect::<Vec<_>>(),
            [code],
            "{cue}"
        );
    }
}
