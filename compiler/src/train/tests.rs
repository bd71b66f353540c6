//! Training steps on small networks whose answer is known.

use crate::testing::built;

#[test]
fn offline_pes_training_bakes_learned_weights() {
    // Learn a channel from a recording: input u and target y = u in the dataset; the
    // error ensemble gets post − y.
    let dir = std::env::temp_dir().join(format!("snnc-train-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut csv = String::from("t,u,y\n");
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let u = (2.0 * std::f64::consts::PI * t / 0.5).sin();
        csv.push_str(&format!("{t},{u},{u}\n"));
    }
    std::fs::write(dir.join("rec.csv"), csv).unwrap();
    std::fs::write(
        dir.join("m.snn"),
        r#"
        dataset rec = "rec.csv"
        input u
        input y
        ensemble pre { neurons = 100 }
        ensemble post { neurons = 100 }
        ensemble err { neurons = 100 }
        u -> pre
        conn learned = pre -> post : x => 0 { learn = pes(rate = 1e-3, error = err) }
        post -> err
        y -> err { transform = -1 }
        train fit { data = rec, learn = [learned], epochs = 2 }
        "#,
    )
    .unwrap();
    let c = crate::front::check_file(&dir.join("m.snn"));
    let (m, g) = (c.model.expect("valid"), c.graph.expect("valid"));
    let mut sources = c.sources;
    let mut diags = crate::diag::Diagnostics::default();
    let mut b = crate::build::build(&m, &mut diags).unwrap();
    let li = m.connections.iter().position(|(_, c)| c.path == "learned").unwrap();
    let before = b.connections[li].weights.data.clone();
    assert!(before.iter().all(|w| *w == 0.0), "x => 0 starts from zero weights");
    let mut epochs = Vec::new();
    super::run(&m, &g, &mut b, &mut sources, &mut |_, done, _| epochs.push(done), &mut diags).unwrap();
    assert_eq!(epochs, [1, 2]);
    // The baked connection now decodes u from pre: check at the evaluation points.
    let e = &m.ensembles[crate::ir::Id::new(0)];
    let pts = &b.ensembles[0].eval_points;
    let acts = crate::build::activities(e, &b.ensembles[0], pts);
    let w = &b.connections[li].weights;
    let rms = ((0..pts.rows)
        .map(|p| {
            let y: f64 = (0..100).map(|i| acts.at(p, i) * w.at(0, i)).sum();
            (y - pts.at(p, 0)).powi(2)
        })
        .sum::<f64>()
        / pts.rows as f64)
        .sqrt();
    assert!(rms < 0.3, "trained channel rms error {rms}");
    // Frozen after training: no online learning in the built model.
    assert!(!m.connections[crate::ir::Id::new(li)].learning.as_ref().unwrap().online);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn activity_normalisation_tunes_inhibition() {
    let (m, g, mut b) = built(
        r#"
        node cue { function = t => if t < 10 ms then 1 else 0 }
        population grid { shape = [5, 5], bias = 0.95 }
        cue -> grid.neurons[0] { transform = 30, synapse = none }
        synapses exc: grid -> grid { where = (i, j) => abs(i.x - j.x) + abs(i.y - j.y) == 1, weight = 40, synapse = 2 ms }
        synapses inh: grid -> grid { where = (i, j) => i.i != j.i, weight = -0.5, synapse = 2 ms }
        train normalise { kind = normalise_activity, adjust = inh, cue = cue, target = 30, window = 50 ms, step = 0.2, iterations = 5 }
        "#,
    );
    let before: f64 = b.synapse_groups[1].weights.iter().sum();
    let mut sources = crate::source::SourceMap::new();
    super::run(&m, &g, &mut b, &mut sources, &mut |_, _, _| {}, &mut Default::default()).unwrap();
    let after: f64 = b.synapse_groups[1].weights.iter().sum();
    assert_ne!(before, after, "weights were adjusted");
    assert!(b.synapse_groups[1].weights.iter().all(|w| *w <= 0.0), "inhibition stays inhibitory");
}
