//! Formatter tests on whole files: statements, blocks, blank lines, comments and line
//! breaking; each output is checked to be a fixed point with the same tree and comments.

use super::*;
use crate::front::syntax::parse_expr;

fn fmt(src: &str) -> String {
    format_source(FileId(0), src).unwrap_or_else(|d| panic!("{}", d.message))
}

/// Formats `src`, checks the output is a fixed point with the same meaning, returns it.
fn check(src: &str) -> String {
    let out = fmt(src);
    assert_eq!(fmt(&out), out, "not idempotent; first output:\n{out}");
    let before = parse(FileId(0), src).unwrap();
    let after = parse(FileId(0), &out).unwrap_or_else(|d| panic!("{}\n{out}", d.message));
    assert_eq!(before, after, "meaning changed:\n{out}");
    let texts = |s: &str| comments::collect(FileId(0), s).into_iter().map(|c| c.text).collect::<Vec<_>>();
    assert_eq!(texts(src), texts(&out), "comments changed:\n{out}");
    out
}

#[test]
fn statements_and_layout() {
    let src = r#"
model   m { dt = 1ms, seed = 7 }
use "lib/osc.snn"
table robot="tables/svh.toml"
const T=2 s
fn f(u)=sin(u*pi-pi/2)/2+1/2
input  position[robot.joints]
output command[robot.joints] { ros_topic = "/right_hand/joint_trajectory", ros_field = "positions" }
ensemble finger[p] { neurons = 200 dims = 1 radius = 1 seed = 3 }
node product { size_in = 2, function = (t, x) => x[0] * x[1] }
ensemble e {}
synapses grid_exc:grid->grid{delay=1ms}
conn adapt[j] = err[j] -> ctrl[j] : x => 0 { learn = pes(rate = 1e-4, error = e[j]) }
contact[f]->finger[f].neurons{transform=-3}
emg[0..4] -> d
probe spikes = grid.spikes
train t { data = emg }
net osc[a] = oneshot(period = 2 s, 400)
"#;
    let want = r#"model m { dt = 1 ms, seed = 7 }
use "lib/osc.snn"
table robot = "tables/svh.toml"
const T = 2 s
fn f(u) = sin(u * pi - pi / 2) / 2 + 1 / 2
input position[robot.joints]
output command[robot.joints] { ros_topic = "/right_hand/joint_trajectory", ros_field = "positions" }
ensemble finger[p] {
    neurons = 200
    dims = 1
    radius = 1
    seed = 3
}
node product { size_in = 2, function = (t, x) => x[0] * x[1] }
ensemble e {}
synapses grid_exc: grid -> grid { delay = 1 ms }
conn adapt[j] = err[j] -> ctrl[j] : x => 0 { learn = pes(rate = 1e-4, error = e[j]) }
contact[f] -> finger[f].neurons { transform = -3 }
emg[0..4] -> d
probe spikes = grid.spikes
train t { data = emg }
net osc[a] = oneshot(period = 2 s, 400)
"#;
    assert_eq!(check(src), want);
}

#[test]
fn blocks_nest_and_empty_ones_stay_closed() {
    let src =
        "for j in robot.joints if j.primitive != \"none\" { position[j] -> a : x => x * 2 { synapse = 10 ms } }\n\
                   for i in 0..5 { group g[i] { ensemble s[i] { neurons = 100 } } }\n\
                   if a { } else if b { probe x } else { }\n\
                   template osc(period, neurons = 400,) { input start output u }\n\
                   group empty {}";
    let want = r#"for j in robot.joints if j.primitive != "none" {
    position[j] -> a : x => x * 2 { synapse = 10 ms }
}
for i in 0..5 {
    group g[i] {
        ensemble s[i] { neurons = 100 }
    }
}
if a {} else if b {
    probe x
} else {}
template osc(period, neurons = 400) {
    input start
    output u
}
group empty {}
"#;
    assert_eq!(check(src), want);
}

#[test]
fn blank_lines_are_kept_but_collapsed() {
    let src =
        "\n\nmodel m\n\n\n\nconst a = 1\nconst b = 2\n   \n  \nfor i in 0..2 {\n\n  probe a\n\n\n  probe b\n\n}\n\n";
    assert_eq!(check(src), "model m\n\nconst a = 1\nconst b = 2\n\nfor i in 0..2 {\n    probe a\n\n    probe b\n}\n");
}

#[test]
fn comments_keep_their_place() {
    let src = r#"// header

model m // trailing
/* before a */ const a = 1 /* after a */ /* again */
const b = 1 + // inside b
    2
ensemble finger[p] {
    neurons = 200   // count

    // about rates
    max_rates = uniform(200 Hz, 400 Hz)
    // end of props
}
for i in 0..2 { // opening
    probe a
    // closing
} // after for
if c {
    probe a
} // between
else {
}
node n { /* lone */ }
// last
"#;
    let want = r#"// header

model m // trailing
/* before a */
const a = 1 /* after a */ /* again */
// inside b
const b = 1 + 2
ensemble finger[p] {
    neurons = 200 // count

    // about rates
    max_rates = uniform(200 Hz, 400 Hz)
    // end of props
}
for i in 0..2 {
    // opening
    probe a
    // closing
} // after for
if c {
    probe a
    // between
} else {}
node n {
    /* lone */
}
// last
"#;
    assert_eq!(check(src), want);
}

#[test]
fn odd_comment_spots_are_stable() {
    for src in [
        "if a {} /* x */ else if /* y */ b { probe p } /* z */ else /* w */ {}",
        "ensemble /* n */ a[/* i */ i] { neurons = /* v */ 1 }",
        "/* multi\n   line */ const a = [1, /* in vec */ 2] /* trailing\n multi */\nconst b = 2",
        "template t(a = 1 /* d */) { /* only */ }",
        "group g { probe a } // c\n// d\n\n\n// e\n",
        "// only a comment",
        "const a = 1 // blanks after   \nconst b = 2 // crlf\r\nconst c = 3",
        "const s = \"//not a comment\" // but this is",
    ] {
        check(src);
    }
    assert_eq!(
        fmt("const a = 1 // blanks after   \nconst b = 2 // crlf\r\nconst c = 3"),
        "const a = 1 // blanks after\nconst b = 2 // crlf\nconst c = 3\n"
    );
    assert_eq!(fmt(""), "");
    assert_eq!(fmt("// c"), "// c\n");
}

#[test]
fn long_or_many_properties_go_one_per_line() {
    let long = format!("node n {{ function = t => {} }}", "t + ".repeat(30) + "t");
    assert!(check(&long).starts_with("node n {\n    function = t => t + t"));
    // Indentation counts towards the width.
    let body = format!("ensemble eee {{ neurons = {} }}", "1 + ".repeat(18) + "1");
    assert_eq!(body.len(), 100);
    assert_eq!(check(&body).lines().count(), 1);
    assert_eq!(check(&format!("group g {{ {body} }}")).lines().count(), 5);
}

#[test]
fn calls_that_do_not_fit_take_one_argument_per_line() {
    let src = "group reflexes {\n    for c in gains.joints {\n        net control[c] = pi_controller(kp = c.p, \
                   ki = c.i, fast_factor = c.fast_factor, fast_offset = c.fast_offset, effort_radius = \
                   j.effort_limit, tau_fast = gains.tau_fast * 1 s, tau_slow = gains.tau_slow * 1 s, \
                   y_radius = gains.y_radius)\n    }\n}\n";
    let want = r#"group reflexes {
    for c in gains.joints {
        net control[c] = pi_controller(
            kp = c.p,
            ki = c.i,
            fast_factor = c.fast_factor,
            fast_offset = c.fast_offset,
            effort_radius = j.effort_limit,
            tau_fast = gains.tau_fast * 1 s,
            tau_slow = gains.tau_slow * 1 s,
            y_radius = gains.y_radius,
        )
    }
}
"#;
    assert_eq!(check(src), want);
    // Up to 100 columns stay on one line, one more breaks.
    let fits = format!("const aaaaaa = f({})", ["argument_0"; 7].join(", "));
    assert_eq!(fits.len(), 100);
    assert_eq!(check(&fits), fits.clone() + "\n");
    let over = fits.replace("f(", "ff(");
    assert_eq!(check(&over), format!("const aaaaaa = ff(\n{}\n)\n", ["    argument_0,"; 7].join("\n")));
    // Template parameters break the same way.
    let src = format!("template t({}) {{}}", ["parameter = 100 ms"; 6].join(", "));
    assert_eq!(check(&src), format!("template t(\n{}\n) {{}}\n", ["    parameter = 100 ms,"; 6].join("\n")));
}

#[test]
fn vectors_that_do_not_fit_take_one_element_per_line_and_matrices_one_row() {
    let rows = [
        "[1, 0, 0]",
        "[0, 1, 0]",
        "[0, 0, 1]",
        "[1, 1, 0]",
        "[0, 1, 1]",
        "[1, 0, 1]",
        "[1, 1, 1]",
        "[0, 0, 0]",
        "[2, 0, 0]",
        "[0, 2, 0]",
        "[0, 0, 2]",
        "[2, 2, 0]",
        "[0, 2, 2]",
        "[2, 0, 2]",
        "[2, 2, 2]",
    ];
    let src = format!("a -> b {{ transform = [{}] }}", rows.join(", "));
    let want = r#"a -> b {
    transform = [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 1, 0],
        [0, 1, 1],
        [1, 0, 1],
        [1, 1, 1],
        [0, 0, 0],
        [2, 0, 0],
        [0, 2, 0],
        [0, 0, 2],
        [2, 2, 0],
        [0, 2, 2],
        [2, 0, 2],
        [2, 2, 2],
    ]
}
"#;
    assert_eq!(check(&src), want);
    // A small matrix stays as it is.
    let small = "a -> b { transform = [[1, 0, 0], [0, 1, 0]], synapse = 5 ms }\n";
    assert_eq!(check(small), small);
    // A row that does not fit breaks too.
    let long_row = ["0.125"; 17].join(", ");
    let want = format!("const w = [\n    [\n{}\n    ],\n    [2],\n]\n", ["        0.125,"; 17].join("\n"));
    assert_eq!(check(&format!("const w = [[{long_row}], [2]]")), want);
}

#[test]
fn lists_inside_broken_lists_break_only_if_they_do_not_fit_either() {
    let src = "const q = outer(alpha, inner(first_argument_number_one, second_argument_number_two, \
                   third_argument_three), [first_element_of_the_vector, second_element_of_the_vector, \
                   third_element_of_it, and_one_more_element])";
    let want = r#"const q = outer(
    alpha,
    inner(first_argument_number_one, second_argument_number_two, third_argument_three),
    [
        first_element_of_the_vector,
        second_element_of_the_vector,
        third_element_of_it,
        and_one_more_element,
    ],
)
"#;
    assert_eq!(check(src), want);
}

#[test]
fn only_the_list_that_ends_an_expression_breaks() {
    // A lambda body: the vector breaks, the lambda stays on the opening line.
    let src = "node n { function = x => [strongest(x, 0), strongest(x, 1), strongest(x, 2), \
                   strongest(x, 3), strongest(x, 4)] }";
    let want = r#"node n {
    function = x => [
        strongest(x, 0),
        strongest(x, 1),
        strongest(x, 2),
        strongest(x, 3),
        strongest(x, 4),
    ]
}
"#;
    assert_eq!(check(src), want);
    let src = "const s = f(first_argument_number_one, second_argument_number_two) + g(third_argument, fourth, fifth)";
    let want = r#"const s = f(first_argument_number_one, second_argument_number_two) + g(
    third_argument,
    fourth,
    fifth,
)
"#;
    assert_eq!(check(src), want);
    // Lists followed by more of their expression, operators and `if … then … else`
    // stay on one line; so does a list that would open past the limit.
    for src in [
        "const m = lookup(first_argument_number_one, second_argument_number_two, third_argument_three).y",
        "const m = lookup(first_argument_number_one, second_argument_number_two, third_argument_three) * 2",
        "fn osc_rate(x, hold, rest, stop) = if osc_stopping(x) then -stop else if osc_idle(x) then -rest \
             else hold * (1 - osc_r2(x))",
        "const a = b + ccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc + f(x, y)",
        "param gain[f(first_argument_number_one, second_argument_number_two, third_argument_number_three)] = 1",
    ] {
        assert_eq!(check(src), format!("{src}\n"));
    }
    assert_eq!(
        format_expr(&parse_expr(FileId(0), &format!("f({})", ["a"; 60].join(", "))).unwrap()).lines().count(),
        1
    );
}

#[test]
fn comments_in_lists_stay_with_their_items() {
    let src = r#"template pi_controller(
    kp,                     // P part
    ki, fast_factor,
    // Neurons:
    n_error = 500, n_fast = 1000 /* thousand */
) // after the list
{
}
net n = tmpl(a, // first
  b)
const c = f(a + /* in a */ b, g(x, // in g
  y))
"#;
    let want = r#"template pi_controller(
    kp, // P part
    ki,
    fast_factor,
    // Neurons:
    n_error = 500,
    n_fast = 1000, /* thousand */
    // after the list
) {}
net n = tmpl(
    a, // first
    b,
)
const c = f(
    /* in a */
    a + b,
    g(
        x, // in g
        y,
    ),
)
"#;
    assert_eq!(check(src), want);
    // After an item's own list: on its line while that holds, then on lines of their own.
    let src = "const c = f(a, (e(x, y // inner\n) // after e\n// own line\n) /* after ) */, b)";
    let want = r#"const c = f(
    a,
    (e(
        x,
        y, // inner
    )), // after e
    // own line
    /* after ) */
    b,
)
"#;
    assert_eq!(check(src), want);
    // Comments where the header cannot break still go above the statement.
    assert_eq!(check("const c = f(x) + /* c */ g(y)"), "/* c */\nconst c = f(x) + g(y)\n");
}

#[test]
fn syntax_errors_are_reported() {
    let d = format_source(FileId(0), "ensemble a { neurons = }").unwrap_err();
    assert_eq!(d.code, "E0101");
}

#[test]
fn format_file_prints_trees_without_source() {
    let tree = parse(FileId(0), "model m\n\n// gone\nconst a = (1 + 2) * 3").unwrap();
    assert_eq!(format_file(&tree), "model m\nconst a = (1 + 2) * 3\n");
}
