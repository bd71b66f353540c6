//! Resolver tests on small models written inline. Tables and libraries go in a fresh
//! temporary directory per test.

use crate::front::{check_file, Checked};
use crate::ir::{Model, NodeKind, ObjRef, Points, Port, ScalarExpr, Synapse, Target, Transform};
use std::path::PathBuf;

struct Dir(PathBuf);

impl Dir {
    fn new(tag: &str) -> Dir {
        let p = std::env::temp_dir().join(format!("snnc-resolve-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Dir(p)
    }
    fn file(&self, name: &str, text: &str) -> &Dir {
        let p = self.0.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
        self
    }
    fn check(&self, text: &str) -> Checked {
        self.file("m.snn", text);
        check_file(&self.0.join("m.snn"))
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn ok(tag: &str, text: &str) -> Model {
    let c = Dir::new(tag).check(text);
    let msgs: Vec<String> =
        c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| crate::diag::render(d, &c.sources)).collect();
    assert!(msgs.is_empty(), "unexpected errors:\n{}", msgs.join("\n"));
    c.model.expect("model")
}

/// The codes of all errors, in order.
fn errs(tag: &str, text: &str) -> Vec<&'static str> {
    let c = Dir::new(tag).check(text);
    assert!(c.model.is_none());
    c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.code).collect()
}

const SVH: &str = r#"
[[joints]]
name = "Thumb_Flexion"
primitive = "thumb"
theta_min = 0.1
theta_max = 0.9
[[joints]]
name = "Index_Distal"
primitive = "index"
theta_min = 0.1
theta_max = 1.33
[[primitives]]
name = "thumb"
[[primitives]]
name = "index"
[[affordances]]
name = "pinch"
min = { thumb = 0.0, index = 0.0 }
max = { thumb = 0.6, index = 0.9 }
"#;

#[test]
fn tables_drive_loops_names_and_folded_functions() {
    let d = Dir::new("tables");
    d.file("svh.toml", SVH);
    let c = d.check(
        r#"
        model m { seed = 3 }
        table hand = "svh.toml"
        fn f(u) = sin(u*pi - pi/2)/2 + 1/2
        input activate[hand.affordances]
        output command[hand.joints]
        for a in hand.affordances { ensemble h[a] { neurons = 50 } activate[a] -> h[a] }
        for p in hand.primitives {
            ensemble finger[p] { neurons = 60 }
            for a in hand.affordances {
                h[a] -> finger[p] : x => a.min[p] + f(x) * (a.max[p] - a.min[p])
            }
        }
        for j in hand.joints {
            finger[j.primitive] -> command[j] : x => j.theta_min + x * (j.theta_max - j.theta_min) { synapse = 10 ms }
        }
        "#,
    );
    assert!(!c.diagnostics.has_errors(), "{:?}", c.diagnostics.list.iter().map(|d| &d.message).collect::<Vec<_>>());
    let m = c.model.unwrap();
    assert_eq!(m.seed, 3);
    let paths: Vec<&str> = m.ensembles.values().map(|e| e.path.as_str()).collect();
    assert_eq!(paths, ["h[pinch]", "finger[thumb]", "finger[index]"]);
    // index primitive in pinch: 0 + f(x) * 0.9, evaluated at x = 1 gives 0.9.
    let c = m.connections.values().find(|c| c.path == "h[pinch] -> finger[index]").unwrap();
    let f = c.function.as_ref().unwrap();
    assert!((f.outputs[0].eval(0.0, &[1.0], &[]) - 0.9).abs() < 1e-12);
    assert!((f.outputs[0].eval(0.0, &[0.0], &[]) - 0.0).abs() < 1e-12);
    let out = m.outputs().next().unwrap().1;
    match &out.kind {
        NodeKind::Output { labels: Some(l), .. } => assert_eq!(l, &["Thumb_Flexion", "Index_Distal"]),
        k => panic!("{k:?}"),
    }
    // command[j] selects one channel by row.
    let to_cmd: Vec<_> = m
        .connections
        .values()
        .filter_map(|c| match &c.post {
            Target::Object(e) if matches!(e.obj, ObjRef::Node(_)) && e.select.is_some() => e.select.clone(),
            _ => None,
        })
        .collect();
    assert_eq!(to_cmd, [vec![0], vec![1]]);
    let paths: Vec<&str> = m.connections.values().map(|c| c.path.as_str()).collect();
    assert!(paths.contains(&"finger[thumb] -> command[0]"), "{paths:?}");
    assert_eq!(m.connections.values().filter(|c| c.synapse == Synapse::Lowpass { tau: 0.01 }).count(), 2);
}

#[test]
fn missing_table_field_points_at_both_files() {
    let d = Dir::new("field");
    d.file("svh.toml", SVH);
    let c = d.check("table hand = \"svh.toml\"\nfor j in hand.joints { ensemble e[j] { neurons = j.theta_maxx } }\n");
    let diag = &c.diagnostics.list[0];
    assert_eq!(diag.code, "E0212");
    assert_eq!(diag.help.as_deref(), Some("did you mean `theta_max`?"));
    let toml_label = &diag.secondary[0];
    assert!(c.sources.get(toml_label.span.file).path.ends_with("svh.toml"));
}

#[test]
fn units_are_checked() {
    assert_eq!(errs("u1", "ensemble a { neurons = 10 }\na -> a { synapse = 5 }"), ["E0401"]);
    assert_eq!(errs("u2", "ensemble a { neurons = 10, max_rates = uniform(200, 400) }"), ["E0401"]);
    assert_eq!(errs("u3", "const x = sin(2 s)"), ["E0401"]);
    assert_eq!(errs("u4", "const x = 1 s + 1 Hz\nensemble a { neurons = x }"), ["E0401"]);
    let m = ok("u5", "const T = 2 s\nnode n { function = t => sin(2*pi*t/T) }\nconst r = 1 / (4 ms)\nensemble a { neurons = 10, max_rates = uniform(r, 2*r) }");
    match &m.ensembles.values().next().unwrap().max_rates {
        crate::ir::Dist::Uniform { low, high } => assert_eq!((*low, *high), (250.0, 500.0)),
        d => panic!("{d:?}"),
    };
}

#[test]
fn sizes_are_checked() {
    assert_eq!(errs("s1", "ensemble a { neurons = 10, dims = 2 }\nensemble b { neurons = 10 }\na -> b"), ["E0402"]);
    assert_eq!(errs("s2", "ensemble a { neurons = 10 }\nensemble b { neurons = 10 }\na -> b : x => [x, x]"), ["E0402"]);
    assert_eq!(errs("s3", "ensemble a { neurons = 10^12 }"), ["E0404"]);
    assert_eq!(errs("s4", "for i in 0..10^9 { ensemble e[i] { neurons = 1 } }"), ["E0404"]);
    assert_eq!(errs("s5", "ensemble a { neurons = 10, dims = 2 }\nensemble b { neurons = 10 }\na[2] -> b"), ["E0405"]);
    let m = ok("s6", "ensemble a { neurons = 10, dims = 3 }\nensemble b { neurons = 10, dims = 2 }\na -> b { transform = [[1, 0, 0], [0, 1, 0]] }\na[0..2] -> b");
    assert!(matches!(m.connections.values().next().unwrap().transform, Transform::Dense { rows: 2, cols: 3, .. }));
    assert_eq!(m.connections.values().nth(1).unwrap().pre.select, Some(vec![0, 1]));
}

#[test]
fn inhibition_broadcasts_a_scalar_to_every_neuron() {
    let m = ok("inh", "ensemble c { neurons = 20 }\nensemble f { neurons = 50 }\nc -> f.neurons { transform = -3 }");
    let c = m.connections.values().next().unwrap();
    match (&c.transform, &c.post) {
        (Transform::Dense { rows: 50, cols: 1, values }, Target::Object(e)) => {
            assert!(values.iter().all(|v| *v == -3.0));
            assert_eq!(e.port, Port::Neurons);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn templates_are_hygienic_and_ports_connect() {
    let d = Dir::new("tmpl");
    d.file(
        "lib/osc.snn",
        "template osc(period, neurons = 100) {\n input start\n output u\n ensemble e { neurons = neurons, dims = 2 }\n start -> e[0]\n e -> u : x => x[0] / period * 1 s\n}\n",
    );
    let m = ok_in(&d, "use \"lib/osc.snn\"\ninput go\nnet o = osc(period = 2 s)\ngo -> o.start\n".to_string());
    assert_eq!(m.subnets.values().nth(1).unwrap().path, "o");
    assert_eq!(m.ensembles.values().next().unwrap().path, "o.e");
    // A template body cannot see objects outside it.
    d.file("lib/bad.snn", "template bad() {\n ensemble x { neurons = 1 }\n outside -> x\n}\n");
    assert_eq!(errs_in(&d, "use \"lib/bad.snn\"\nensemble outside { neurons = 1 }\nnet b = bad()\n"), ["E0301"]);
    let codes = errs_in(&d, "use \"lib/osc.snn\"\nnet o = osc()\n");
    assert_eq!(codes, ["E0408"]);
    let codes = errs_in(&d, "use \"lib/osc.snn\"\nnet o = osc(periodd = 1 s)\n");
    assert_eq!(codes, ["E0407"]);
}

fn ok_in(d: &Dir, text: String) -> Model {
    let c = d.check(&text);
    let msgs: Vec<String> =
        c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| crate::diag::render(d, &c.sources)).collect();
    assert!(msgs.is_empty(), "{}", msgs.join("\n"));
    c.model.unwrap()
}

fn errs_in(d: &Dir, text: &str) -> Vec<&'static str> {
    let c = d.check(text);
    c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.code).collect()
}

#[test]
fn recursion_and_cycles_are_errors_not_hangs() {
    assert_eq!(errs("rec", "fn f(x) = f(x) + 1\nconst y = f(1)"), ["E0306"]);
    assert_eq!(errs("cyc", "const a = b\nconst b = a + 1\nensemble e { neurons = a }"), ["E0305"]);
    let d = Dir::new("usecycle");
    d.file("a.snn", "use \"b.snn\"\n").file("b.snn", "use \"a.snn\"\n");
    assert_eq!(errs_in(&d, "use \"a.snn\"\n"), ["E0201"]);
    let d = Dir::new("tmplrec");
    d.file("r.snn", "template r() { net again = r() }\n");
    assert_eq!(errs_in(&d, "use \"r.snn\"\nnet top = r()\n"), ["E0306"]);
}

#[test]
fn several_errors_in_one_run() {
    let codes = errs("many", "ensemble a { neurons = 10, nerons = 3 }\nensemble b { neurons = 0 }\na -> c\n");
    assert_eq!(codes, ["E0501", "E0404", "E0301"]);
}

#[test]
fn pes_creates_an_error_connection_and_train_freezes_it() {
    let d = Dir::new("pes");
    d.file("data.csv", "t,u[0]\n0,0\n");
    let m = ok_in(
        &d,
        r#"
        dataset rec = "data.csv"
        input u
        ensemble pre { neurons = 50 }
        ensemble post { neurons = 50 }
        ensemble err { neurons = 50 }
        param kappa = 1e-4
        u -> pre
        conn learned = pre -> post : x => 0 { learn = pes(rate = kappa, error = err) }
        train fit { data = rec, learn = [learned], epochs = 2 }
        "#
        .to_string(),
    );
    let learned = m.connections.values().find(|c| c.path == "learned").unwrap();
    let pes = learned.learning.as_ref().unwrap();
    assert!(!pes.online);
    assert_eq!(pes.rate, 1e-4);
    assert!(pes.rate_param.is_some());
    assert!(m.connections.values().any(|c| matches!(c.post, Target::Learning { .. })));
    assert_eq!(m.trainings.len(), 1);
}

#[test]
fn synapse_rules_generate_grid_connectivity() {
    let m = ok(
        "grid",
        r#"
        population grid { shape = [4, 5] }
        synapses near: grid -> grid { where = (i, j) => abs(i.x - j.x) + abs(i.y - j.y) == 1, weight = (i, j) => 0.1 * (j.x + 1) }
        population inh { size = 3 }
        synapses rnd: grid -> inh { rule = fixed_fanout(2), weight = -1 }
        "#,
    );
    let near = &m.synapse_groups.values().next().unwrap().synapses;
    // Von Neumann neighbours in a 4×5 grid: 2·(4·4 + 3·5) = 62 directed pairs.
    assert_eq!(near.len(), 62);
    assert!(near.iter().all(|s| s.weight > 0.0));
    let rnd = &m.synapse_groups.values().nth(1).unwrap().synapses;
    assert_eq!(rnd.len(), 40);
    // Deterministic: the same model gives the same random synapses.
    let again = ok("grid2", "population grid { shape = [4, 5] }\npopulation inh { size = 3 }\nsynapses rnd: grid -> inh { rule = fixed_fanout(2), weight = -1 }");
    assert_eq!(&again.synapse_groups.values().next().unwrap().synapses, rnd);
}

#[test]
fn node_functions_lower_to_scalar_trees() {
    let m = ok("node", "node cue { function = t => if t >= 100 ms && t < 110 ms then 1 else 0 }\nnode p { size_in = 2, function = (t, x) => [x[0] * x[1], max(x)] }");
    let cue = m.nodes.values().find(|n| n.path == "cue").unwrap();
    let NodeKind::Function { function } = &cue.kind else { panic!() };
    assert_eq!(function.outputs[0].eval(0.105, &[], &[]), 1.0);
    assert_eq!(function.outputs[0].eval(0.2, &[], &[]), 0.0);
    let p = m.nodes.values().find(|n| n.path == "p").unwrap();
    let NodeKind::Function { function } = &p.kind else { panic!() };
    assert_eq!(p.size_out, 2);
    assert_eq!(function.outputs[1].eval(0.0, &[2.0, 3.0], &[]), 3.0);
    assert!(matches!(function.outputs[0], ScalarExpr::Binary { .. }));
}

#[test]
fn zero_delay_node_loops_are_rejected() {
    let codes = errs(
        "loop",
        "node a { size_in = 1 }\nnode b { size_in = 1 }\na -> b { synapse = none }\nb -> a { synapse = none }",
    );
    assert_eq!(codes, ["E0701"]);
    ok("loop_ok", "node a { size_in = 1 }\nnode b { size_in = 1 }\na -> b { synapse = none }\nb -> a");
}

#[test]
fn groups_nest_and_see_outer_objects() {
    let m = ok("group", "ensemble top { neurons = 5 }\ngroup g { ensemble inner { neurons = 5 }\n top -> inner }\ngroup h { g.inner -> top }");
    assert_eq!(m.ensembles.values().nth(1).unwrap().path, "g.inner");
    assert_eq!(m.connections.len(), 2);
}

#[test]
fn standard_templates_come_with_the_compiler() {
    // No file on disk but the model: `std/…` is built in, and a standard template's own
    // relative `use` (primitives.snn uses oscillator.snn) stays inside the set.
    let d = Dir::new("stdlib");
    let c = d.check(
        "use \"std/primitives.snn\"\nuse \"std/integrator.snn\"\ninput go\nnet h = hand_primitive(period = 2 s)\n\
         go -> h.start\nnet i = integrator()\ngo -> i.u\n",
    );
    assert!(c.model.is_some(), "{:?}", c.diagnostics.list.iter().map(|d| &d.message).collect::<Vec<_>>());
    // Only the model is a file read from disk; the templates are shown as `std/…`.
    assert_eq!(c.sources.files_read(), [d.0.join("m.snn")]);
    let c = d.check("use \"std/oscilator.snn\"\n");
    let e = &c.diagnostics.list[0];
    assert_eq!(e.code, "E0001");
    assert!(crate::diag::render(e, &c.sources).contains("`std/oscillator.snn`"));
    // A folder of the user's own called `std` is reached with `./`.
    d.file("std/mine.snn", "const k = 2\n");
    assert!(d.check("use \"./std/mine.snn\"\nensemble e { neurons = k }\n").model.is_some());
}

/// The rendered errors of a check.
fn errors(c: &Checked) -> Vec<String> {
    c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| crate::diag::render(d, &c.sources)).collect()
}

#[test]
fn a_library_constant_is_computed_with_its_own_uses() {
    // `y` reads `x` from the file its library uses; the model does not use that file.
    let d = Dir::new("libuse");
    d.file("lib/d.snn", "const x = 4\n").file("lib/b.snn", "use \"d.snn\"\nconst y = x * 2\n");
    let c = d.check("use \"lib/b.snn\"\nensemble e { neurons = 10 * y }\n");
    assert!(errors(&c).is_empty(), "{:?}", errors(&c));
    assert_eq!(c.model.unwrap().ensembles.values().next().unwrap().n_neurons, 80);
    // `use` is not transitive: the model itself cannot read `x`.
    let c = d.check("use \"lib/b.snn\"\nensemble e { neurons = x }\n");
    assert!(errors(&c).iter().any(|e| e.contains("unknown name `x`")), "{:?}", errors(&c));
}

#[test]
fn a_diamond_of_uses_is_one_definition_and_a_clash_names_both() {
    let d = Dir::new("diamond");
    d.file("d.snn", "const x = 4\n")
        .file("b.snn", "use \"d.snn\"\nconst y = x\n")
        .file("c.snn", "use \"d.snn\"\nconst z = x\n");
    let c = d.check("use \"b.snn\"\nuse \"c.snn\"\nuse \"d.snn\"\nensemble e { neurons = x * y * z }\n");
    assert!(errors(&c).is_empty(), "{:?}", errors(&c));
    // Two used files that define one name differently: an error at both, not "first wins".
    d.file("c.snn", "const y = 3\n");
    let c = d.check("use \"b.snn\"\nuse \"c.snn\"\nensemble e { neurons = 10 * y }\n");
    let e = errors(&c);
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].contains("`y` is defined by two of the files this one uses"), "{e:?}");
    assert!(e[0].contains("b.snn:2:7") || e[0].contains("c.snn:1:7"), "{e:?}");
    assert!(e[0].contains("b.snn") && e[0].contains("c.snn"), "names both files: {e:?}");
    // The model's own definition shadows an imported one.
    let c = d.check("use \"c.snn\"\nconst y = 5\nensemble e { neurons = 10 * y }\n");
    assert!(errors(&c).is_empty(), "{:?}", errors(&c));
}

#[test]
fn carriage_returns_alone_end_lines() {
    // Old Mac line ends: the comment ends at its line, and errors name line 3.
    let c = Dir::new("cr").check("// a comment\rensemble e { neurons = 10 }\re -> g\r");
    let e = errors(&c);
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].contains("m.snn:3:6: error[E0301]: unknown object `g`"), "{e:?}");
}

#[test]
fn shell_eval_points_for_ensembles_and_connections() {
    let m = ok(
        "sh1",
        "ensemble a { neurons = 10, dims = 2, eval_points = shell(0.5, 1) }\nensemble b { neurons = 10, dims = 2 }\na -> b : x => x { eval_points = shell(0.8, 0.95, share = 0.6) }",
    );
    assert_eq!(m.ensembles.values().next().unwrap().eval_points, Points::Shell { inner: 0.5, outer: 1.0, share: 1.0 });
    assert_eq!(
        m.connections.values().next().unwrap().eval_points,
        Some(Points::Shell { inner: 0.8, outer: 0.95, share: 0.6 })
    );
    assert_eq!(errs("sh2", "ensemble a { neurons = 10, eval_points = shell(0.9, 0.5) }"), ["E0404"]);
    assert_eq!(errs("sh3", "ensemble a { neurons = 10, eval_points = shell(0.5, 1.5) }"), ["E0404"]);
    assert_eq!(errs("sh5", "ensemble a { neurons = 10, eval_points = shell(0.5, 1, share = 0) }"), ["E0404"]);
    // Encoders lie on the sphere: a shell is not one of their distributions.
    assert_eq!(errs("sh4", "ensemble a { neurons = 10, encoders = shell(0.5, 1) }"), ["E0503"]);
}
