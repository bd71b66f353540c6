//! Formatter properties on random `.snn` sources: the output means the same as the input
//! (`parse(fmt(x)) == parse(x)`, spans ignored), formatting is idempotent, every comment
//! survives in order, and each comment stays before, inside or after the same statements.
//!
//! A second property checks line widths on sources made mostly of long calls, vectors and
//! matrices: no line is longer than 100 columns unless one unbreakable token (a name,
//! string or number that long) forces it.
//!
//! The generator writes source text directly, so it also exercises odd but valid spacing:
//! missing spaces around operators, optional commas, trailing commas, comments and blank
//! lines wherever the grammar skips whitespace. Three rules keep it valid:
//! - every separator that may stand between two words starts with whitespace, so a `/`
//!   operator never runs into a following `/*` or `//`;
//! - names never spell a unit (`s`, `ms`, `us`, `Hz`, `kHz`): a number followed on the same
//!   line by such a name is read as a quantity, so `{ a = 5 s = 1 }` (no comma) or
//!   `const a = 5 s -> b` do not parse;
//! - nothing, not even a comment, goes between a number and its unit (`5 /* c */ ms` is the
//!   number 5 followed by a new statement starting with `ms`).

use proptest::prelude::*;
use snnc::fmt::format_source;
use snnc::front::syntax::ast::{Else, File, Item, ItemKind};
use snnc::front::syntax::{comments, parse};
use snnc::source::FileId;
use std::ops::RangeInclusive;

type S = BoxedStrategy<String>;

fn s(text: &'static str) -> S {
    Just(text.to_string()).boxed()
}

/// Strategies are cheap to clone but not to build, so they are built once per thread.
macro_rules! cached {
    ($name:ident, $build:expr) => {
        fn $name() -> S {
            thread_local!(static CACHE: S = $build);
            CACHE.with(S::clone)
        }
    };
}

/// `base.prop_recursive(depth, desired_size, expected_branch_size, recurse)`, but with the
/// levels built once: `prop_recursive` builds them again for every value, which made
/// building the strategies take most of the test's time. The levels are weighted as
/// `prop_recursive` weights them.
fn recursive(base: S, depth: u32, desired_size: u32, expected_branch_size: u32, recurse: impl Fn(S) -> S) -> S {
    let mut branch_probabilities = Vec::new();
    let mut k2 = u64::from(expected_branch_size) * 2;
    for _ in 0..depth {
        branch_probabilities.push(f64::from(desired_size) / k2 as f64);
        k2 = k2.saturating_mul(u64::from(expected_branch_size) * 2);
    }
    let mut strat = base;
    while let Some(p) = branch_probabilities.pop() {
        let branch = (p.min(0.9) * 1000.0).round().max(1.0) as u32;
        strat = prop_oneof![1000 - branch => strat.clone(), branch => recurse(strat)].boxed();
    }
    strat
}

// A separator where the grammar requires one (between words): whitespace, comments,
// blank lines.
cached!(ws, {
    prop_oneof![
        8 => s(" "),
        3 => s("\n"),
        1 => s(" \t "),
        1 => s("\r\n"),
        1 => s("\n\n"),
        1 => s("\n   \n\n  "),
        1 => s(" /* note # */ "),
        1 => s(" // line note #\n"),
        1 => s(" // blanks after #  \t\n"),
        1 => s(" // crlf #\r\n"),
        1 => s("\n// own line #\n"),
        1 => s("\n\n// after a blank #\n\n"),
        1 => s(" /* multi #\n   line */\n"),
    ]
    .boxed()
});

// A separator that may also be empty (next to punctuation).
cached!(ows, prop_oneof![3 => s(""), 2 => ws()].boxed());

fn pick(options: &'static [&'static str]) -> S {
    proptest::sample::select(options).prop_map(str::to_string).boxed()
}

// Names, including ones that start with a keyword.
cached!(
    ident,
    pick(&["a", "b", "x", "t", "foo", "bar_2", "_z", "u1", "inx", "iff", "formats", "model_a", "elsewhere", "e", "pi"])
);

// Long names, so that lists of them overflow a line and break.
cached!(
    long_ident,
    pick(&["fast_factor", "effort_radius", "tau_slow_integrator", "neurons_per_dimension", "contact_threshold_of"])
);

cached!(member, pick(&["x", "y", "neurons", "joints", "min", "spikes", "name"]));

cached!(number, pick(&["0", "1", "2", "42", "2.5", "0.25", "1e-4", "3E2", "10_000", "6.02e+23"]));

cached!(
    string_lit,
    pick(&[
        r#""""#,
        r#""tables/svh.toml""#,
        r#""x//y""#,
        r#""/* no */""#,
        r#""q\"uote""#,
        r#""back\\slash""#,
        r#""tab\there""#,
        r#""nl\nx""#,
        "\"ü ∑\"",
        // An unknown escape (`\q`) is a syntax error (E0104), so the generator writes none.
        r#""\\q""#
    ])
);

/// `items` separated by `ows , ows`, possibly with a trailing comma.
fn list(item: S, len: RangeInclusive<usize>, trailing_comma: bool) -> S {
    (prop::collection::vec((item, ows(), ows()), len), any::<bool>())
        .prop_map(move |(items, trail)| {
            let mut out = String::new();
            let n = items.len();
            for (i, (it, s1, s2)) in items.into_iter().enumerate() {
                out.push_str(&it);
                if i + 1 < n || (trailing_comma && trail) {
                    out.push_str(&s1);
                    out.push(',');
                    out.push_str(&s2);
                }
            }
            out
        })
        .boxed()
}

// What follows an item of a long list: a comma (the last one may be left out), with
// blanks and comments around it.
cached!(
    long_sep,
    pick(&[
        ", ",
        ", ",
        ",",
        ",\n",
        " ,\n  ",
        ", /* in list # */ ",
        " /* before comma # */,",
        ", // in list #\n",
        ",\n// own line in list #\n",
    ])
);

/// A list of `len` items with one strategy per separator, which keeps long lists cheap to
/// generate; [`list`] has the full variety of separators.
fn long_list(item: S, len: RangeInclusive<usize>) -> S {
    (prop::collection::vec((item, long_sep()), len), any::<bool>())
        .prop_map(|(items, trail)| {
            let n = items.len();
            let mut out = String::new();
            for (i, (it, sep)) in items.into_iter().enumerate() {
                out.push_str(&it);
                if i + 1 < n || trail {
                    out.push_str(&sep);
                }
            }
            out
        })
        .boxed()
}

fn args(expr: S) -> S {
    let arg = prop_oneof![
        2 => expr.clone(),
        1 => (ident(), ows(), ows(), expr).prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),
    ]
    .boxed();
    (ows(), list(arg, 0..=3, true), ows()).prop_map(|(a, l, b)| format!("({a}{l}{b})")).boxed()
}

fn lambda_params() -> S {
    prop_oneof![
        2 => ident(),
        1 => prop::collection::vec(ident(), 0..=3).prop_map(|ps| format!("({})", ps.join(", "))),
    ]
    .boxed()
}

cached!(expr, expr_uncached());

fn expr_uncached() -> S {
    let quantity = (number(), pick(&["", " ", "\t"]), pick(&["s", "ms", "us", "Hz", "kHz"]))
        .prop_map(|(n, sp, u)| format!("{n}{sp}{u}"));
    let leaf = prop_oneof![
        3 => number(),
        2 => quantity,
        4 => ident(),
        1 => string_lit(),
        1 => pick(&["true", "false"]),
    ];
    let binop = pick(&["||", "&&", "==", "!=", "<", "<=", ">", ">=", "+", "-", "*", "/", "%", "^"]);
    let unop = pick(&["-", "!"]);
    let params = lambda_params();
    let leaf = leaf.boxed();
    // Calls and vectors long enough to break, and matrices.
    let long_leaf = prop_oneof![2 => leaf.clone(), 1 => long_ident()].boxed();
    let long_vector =
        (ows(), long_list(long_leaf.clone(), 5..=12), ows()).prop_map(|(a, l, b)| format!("[{a}{l}{b}]")).boxed();
    let row = (ows(), long_list(number(), 1..=5), ows()).prop_map(|(a, l, b)| format!("[{a}{l}{b}]"));
    let matrix = (ows(), long_list(row.boxed(), 2..=6), ows()).prop_map(|(a, l, b)| format!("[{a}{l}{b}]")).boxed();
    recursive(leaf, 3, 20, 3, move |inner| {
        let long_arg = prop_oneof![
            3 => long_leaf.clone(),
            1 => inner.clone(),
            2 => (long_ident(), ows(), ows(), prop_oneof![long_leaf.clone(), inner.clone()])
                .prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),
        ];
        let long_call = (long_ident(), ows(), ows(), long_list(long_arg.boxed(), 4..=7), ows())
            .prop_map(|(f, a, b, l, c)| format!("{f}{a}({b}{l}{c})"));
        prop_oneof![
            1 => long_call,
            1 => prop_oneof![long_vector.clone(), matrix.clone()],
            6 => (inner.clone(), ows(), binop.clone(), ows(), inner.clone())
                .prop_map(|(a, s1, op, s2, b)| format!("{a}{s1}{op}{s2}{b}")),
            2 => (unop.clone(), ows(), inner.clone()).prop_map(|(op, s, e)| format!("{op}{s}{e}")),
            2 => (ident(), ows(), args(inner.clone())).prop_map(|(f, s, a)| format!("{f}{s}{a}")),
            1 => (inner.clone(), ows(), ows(), inner.clone(), ows())
                .prop_map(|(e, a, b, i, c)| format!("{e}{a}[{b}{i}{c}]")),
            1 => (inner.clone(), ows(), ows(), member()).prop_map(|(e, a, b, m)| format!("{e}{a}.{b}{m}")),
            2 => (ows(), inner.clone(), ows()).prop_map(|(a, e, b)| format!("({a}{e}{b})")),
            1 => (ows(), list(inner.clone(), 0..=3, true), ows()).prop_map(|(a, l, b)| format!("[{a}{l}{b}]")),
            2 => (params.clone(), ows(), ows(), inner.clone()).prop_map(|(p, a, b, e)| format!("{p}{a}=>{b}{e}")),
            1 => (ws(), inner.clone(), ws(), ws(), inner.clone(), ws(), ws(), inner.clone())
                .prop_map(|(a, c, b, d, t, f, g, o)| format!("if{a}{c}{b}then{d}{t}{f}else{g}{o}")),
        ]
        .boxed()
    })
}

/// `name` or `name[e, …]`.
fn name(e: &S) -> S {
    prop_oneof![
        2 => ident(),
        1 => (ident(), ows(), prop::collection::vec(e.clone(), 1..=2))
            .prop_map(|(n, s, ix)| format!("{n}{s}[{}]", ix.join(", "))),
    ]
    .boxed()
}

fn range(e: &S) -> S {
    (e.clone(), ows(), ows(), e.clone()).prop_map(|(a, s1, s2, b)| format!("{a}{s1}..{s2}{b}")).boxed()
}

fn endpoint(e: &S) -> S {
    let segment = prop_oneof![
        (ows(), prop_oneof![e.clone(), range(e)], ows()).prop_map(|(a, e, b)| format!("[{a}{e}{b}]")),
        (ows(), member()).prop_map(|(s, m)| format!("{s}.{m}")),
    ];
    (ident(), prop::collection::vec((ows(), segment), 0..=2))
        .prop_map(|(root, segs)| segs.into_iter().fold(root, |acc, (s, seg)| acc + &s + &seg))
        .boxed()
}

/// `{ key = value … }` with or without commas.
fn props(e: &S) -> S {
    let prop = (ident(), ows(), ows(), e.clone()).prop_map(|(k, a, b, v)| format!("{k}{a}={b}{v}"));
    let sep = prop_oneof![2 => ws(), 1 => (ows(), ows()).prop_map(|(a, b)| format!("{a},{b}"))];
    (ows(), prop::collection::vec((prop, sep), 0..=5), ows())
        .prop_map(|(a, ps, b)| {
            let body: String = ps.into_iter().map(|(p, s)| p + &s).collect();
            format!("{{{a}{body}{b}}}")
        })
        .boxed()
}

fn opt_props(e: &S) -> S {
    prop_oneof![1 => s(""), 2 => (ows(), props(e)).prop_map(|(s, p)| s + &p)].boxed()
}

fn simple_item(e: &S) -> S {
    let kw_name_props = (pick(&["ensemble", "node", "population"]), ws(), name(e), opt_props(e))
        .prop_map(|(k, s, n, p)| format!("{k}{s}{n}{p}"));
    let io = (
        pick(&["input", "output"]),
        ws(),
        ident(),
        prop_oneof![s(""), e.clone().prop_map(|e| format!("[{e}]"))],
        opt_props(e),
    )
        .prop_map(|(k, s, n, size, p)| format!("{k}{s}{n}{size}{p}"));
    let conn = (
        prop_oneof![s(""), (ws(), name(e), ows(), ows()).prop_map(|(a, n, b, c)| format!("conn{a}{n}{b}={c}"))],
        endpoint(e),
        ows(),
        ows(),
        endpoint(e),
        prop_oneof![s(""), (ows(), ows(), e.clone()).prop_map(|(a, b, e)| format!("{a}:{b}{e}"))],
        opt_props(e),
    )
        .prop_map(|(n, pre, a, b, post, f, p)| format!("{n}{pre}{a}->{b}{post}{f}{p}"));
    prop_oneof![
        1 => (ws(), ident(), opt_props(e)).prop_map(|(s, n, p)| format!("model{s}{n}{p}")),
        1 => (ws(), string_lit()).prop_map(|(s, p)| format!("use{s}{p}")),
        1 => (ws(), ident(), ows(), ows(), string_lit()).prop_map(|(s, n, a, b, p)| format!("table{s}{n}{a}={b}{p}")),
        1 => (ws(), ident(), ows(), ows(), string_lit(), opt_props(e))
            .prop_map(|(s, n, a, b, p, pr)| format!("dataset{s}{n}{a}={b}{p}{pr}")),
        1 => (ws(), ident(), ows(), ows(), e.clone()).prop_map(|(s, n, a, b, e)| format!("const{s}{n}{a}={b}{e}")),
        1 => (ws(), name(e), ows(), ows(), e.clone(), opt_props(e))
            .prop_map(|(s, n, a, b, e, p)| format!("param{s}{n}{a}={b}{e}{p}")),
        1 => (ws(), ident(), ows(), prop::collection::vec(ident(), 0..=3), ows(), e.clone())
            .prop_map(|(s, n, a, ps, b, e)| format!("fn{s}{n}{a}({}){b}={e}", ps.join(","))),
        3 => kw_name_props,
        1 => (ws(), name(e), ows(), ows(), endpoint(e), ows(), endpoint(e), opt_props(e))
            .prop_map(|(s, n, a, b, pre, c, post, p)| format!("synapses{s}{n}{a}:{b}{pre}{c}->{post}{p}")),
        1 => io,
        1 => (ws(), name(e), ows(), ows(), ident(), ows(), args(e.clone()))
            .prop_map(|(s, n, a, b, t, c, ar)| format!("net{s}{n}{a}={b}{t}{c}{ar}")),
        1 => (ws(), prop_oneof![s(""), (name(e), ows(), ows()).prop_map(|(n, a, b)| format!("{n}{a}={b}"))], endpoint(e), opt_props(e))
            .prop_map(|(s, n, ep, p)| format!("probe{s}{n}{ep}{p}")),
        1 => (ws(), ident(), ows(), props(e)).prop_map(|(s, n, a, p)| format!("train{s}{n}{a}{p}")),
        4 => conn,
    ]
    .boxed()
}

fn block(item: S) -> S {
    (ows(), prop::collection::vec((item, ws()), 0..=3))
        .prop_map(|(a, items)| {
            let body: String = items.into_iter().map(|(i, s)| i + &s).collect();
            format!("{{{a}{body}}}")
        })
        .boxed()
}

fn item(e: &S) -> S {
    // Everything that does not depend on `inner` is built once, outside the closure.
    let iterable = prop_oneof![range(e), e.clone()].boxed();
    let filter = prop_oneof![s(""), (ws(), ws(), e.clone()).prop_map(|(a, b, e)| format!("{a}if{b}{e}"))].boxed();
    let group_name = name(e);
    let tparam =
        prop_oneof![ident(), (ident(), ows(), ows(), e.clone()).prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),]
            .boxed();
    let tparams = list(tparam, 0..=3, true);
    let cond = e.clone();
    recursive(simple_item(e), 2, 8, 3, move |inner| {
        let for_loop = (ws(), ident(), ws(), ws(), iterable.clone(), filter.clone(), ows(), block(inner.clone()))
            .prop_map(|(a, v, b, c, it, f, d, bl)| format!("for{a}{v}{b}in{c}{it}{f}{d}{bl}"));
        let branch =
            (ws(), cond.clone(), ows(), block(inner.clone())).prop_map(|(a, c, b, bl)| format!("if{a}{c}{b}{bl}"));
        let if_stmt = (
            prop::collection::vec(branch, 1..=3),
            prop_oneof![s(""), (ws(), ows(), block(inner.clone())).prop_map(|(a, b, bl)| format!("{a}else{b}{bl}"))],
            ws(),
        )
            .prop_map(|(branches, last, sep)| branches.join(&format!("{sep}else{sep}")) + &last);
        let group = (ws(), group_name.clone(), ows(), block(inner.clone()))
            .prop_map(|(a, n, b, bl)| format!("group{a}{n}{b}{bl}"));
        let template = (ws(), ident(), ows(), ows(), tparams.clone(), ows(), block(inner))
            .prop_map(|(a, n, b, c, ps, d, bl)| format!("template{a}{n}{b}({c}{ps}){d}{bl}"));
        prop_oneof![for_loop, if_stmt, group, template].boxed()
    })
}

fn source() -> S {
    (ows(), prop::collection::vec((item(&expr()), ws()), 0..=4))
        .prop_map(|(lead, items)| {
            let src = lead + &items.into_iter().map(|(i, s)| i + &s).collect::<String>();
            // Number the comments so that a comment moved past another one is noticed.
            let mut n = 0;
            src.chars()
                .map(|c| match c {
                    '#' => {
                        n += 1;
                        n.to_string()
                    }
                    c => c.to_string(),
                })
                .collect()
        })
        .boxed()
}

fn comment_texts(src: &str) -> Vec<String> {
    comments::collect(FileId(0), src).into_iter().map(|c| c.text).collect()
}

/// For each comment, how many statements (at any depth) end before it. The formatter keeps
/// statements in order and a comment stays before, inside or after the same statement, so
/// this must not change; it catches a comment attached to the wrong statement.
fn statements_before_comments(src: &str, tree: &File) -> Vec<usize> {
    let comments = comments::collect(FileId(0), src);
    let mut ends = Vec::new();
    collect_ends(src, &comments, &tree.items, &mut ends);
    comments.iter().map(|c| ends.iter().filter(|&&e| e <= c.span.start as usize).count()).collect()
}

fn collect_ends(src: &str, comments: &[comments::Comment], items: &[Item], ends: &mut Vec<usize>) {
    for item in items {
        // Item spans run on over the whitespace and comments after the statement; trim them
        // (a line comment's span includes the blanks after its text).
        let start = item.span.start as usize;
        let mut end = item.span.end as usize;
        loop {
            end = start + src[start..end].trim_end().len();
            let inside =
                |c: &&comments::Comment| (start..end).contains(&(c.span.start as usize)) && c.span.end as usize >= end;
            match comments.iter().rfind(inside) {
                Some(c) => end = c.span.start as usize,
                None => break,
            }
        }
        ends.push(end);
        match &item.kind {
            ItemKind::Template { body, .. } | ItemKind::Group { body, .. } | ItemKind::For { body, .. } => {
                collect_ends(src, comments, &body.items, ends)
            }
            ItemKind::If { then, otherwise, .. } => {
                collect_ends(src, comments, &then.items, ends);
                match otherwise {
                    Some(Else::Block(b)) => collect_ends(src, comments, &b.items, ends),
                    Some(Else::If(next)) => collect_ends(src, comments, std::slice::from_ref(&**next), ends),
                    None => {}
                }
            }
            _ => {}
        }
    }
}

/// The properties every formatted source must have; `Err` describes the first one broken.
fn check_formatting(src: &str) -> Result<String, TestCaseError> {
    let before =
        parse(FileId(0), src).unwrap_or_else(|d| panic!("generator wrote invalid source ({}):\n{src}", d.message));
    let out = format_source(FileId(0), src).expect("parsed above");
    let after =
        parse(FileId(0), &out).unwrap_or_else(|d| panic!("formatted text does not parse ({}):\n{out}", d.message));
    prop_assert_eq!(&before, &after, "meaning changed; output:\n{}", out);
    prop_assert_eq!(comment_texts(src), comment_texts(&out), "comments changed; output:\n{}", out);
    prop_assert_eq!(
        statements_before_comments(src, &before),
        statements_before_comments(&out, &after),
        "a comment moved to another statement; output:\n{}",
        out
    );
    let again = format_source(FileId(0), &out).expect("parsed above");
    prop_assert_eq!(&again, &out, "not idempotent");
    Ok(out)
}

// ---- sources for the width property ----------------------------------------------
//
// Calls, vectors and matrices of names, numbers, strings and member accesses, with names
// short enough that every line fits once its lists are broken, except for the tokens in
// `TOO_LONG`, which do not fit on any line. No comments (a trailing one may make a line
// long) and no brackets other than those of the lists (indices, parentheses), so that the
// check can tell a list that stayed on one line by its brackets.

/// Tokens longer than a line.
const TOO_LONG: [&str; 3] = [
    "a_name_that_goes_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on_and_on",
    "\"a string that goes on and on and on and on and on and on and on and on and on and on and on and on\"",
    "1000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000",
];

// Names of up to 30 characters; `w_short` ones of up to 12 for operands.
cached!(w_short, pick(&["kp", "ki", "x", "gain", "tau_fast", "n_error", "y_radius"]));
cached!(
    w_name,
    prop_oneof![
        2 => w_short(),
        1 => pick(&["fast_factor", "effort_radius", "neurons_per_dimension", "contact_threshold_of_the_thumb"]),
    ]
    .boxed()
);

// Blanks where the grammar allows them, without comments.
cached!(w_ws, pick(&[" ", " ", "\n", "\t", "\n\n    "]));
cached!(w_ows, prop_oneof![2 => s(""), 1 => w_ws()].boxed());

/// `items` separated by commas, possibly with a trailing one.
fn w_list(item: S, len: RangeInclusive<usize>) -> S {
    (prop::collection::vec((item, w_ows()), len), any::<bool>(), w_ows())
        .prop_map(|(items, trail, end)| {
            let n = items.len();
            let mut out: String = items
                .into_iter()
                .enumerate()
                .map(|(i, (it, sp))| it + if i + 1 < n { "," } else { "" } + &sp)
                .collect();
            if trail && n > 0 {
                out.push(',');
            }
            out + &end
        })
        .boxed()
}

cached!(w_expr, {
    let leaf = prop_oneof![
        40 => w_name(),
        30 => number(),
        10 => (number(), pick(&[" ms", " s", "Hz"])).prop_map(|(n, u)| n + &u),
        10 => (w_short(), w_name()).prop_map(|(a, b)| format!("{a}.{b}")),
        10 => pick(&[r#""tables/svh.toml""#, r#""a, b""#, r#""""#]),
        10 => (w_short(), pick(&["+", "*", "-", "/", "=="]), w_short()).prop_map(|(a, op, b)| format!("{a} {op} {b}")),
        // Rare, so that most sources have none.
        1 => pick(&TOO_LONG),
    ]
    .boxed();
    let row = (w_ows(), w_list(number(), 1..=5)).prop_map(|(a, l)| format!("[{a}{l}]"));
    let matrix = (w_ows(), w_list(row.boxed(), 2..=15)).prop_map(|(a, l)| format!("[{a}{l}]")).boxed();
    recursive(leaf, 3, 16, 4, move |inner| {
        let arg = prop_oneof![
            2 => inner.clone(),
            1 => (w_name(), w_ows(), w_ows(), inner.clone()).prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),
        ];
        prop_oneof![
            4 => (w_name(), w_ows(), w_list(arg.boxed(), 0..=8)).prop_map(|(f, a, l)| format!("{f}{a}({l})")),
            2 => (w_ows(), w_list(inner.clone(), 0..=12)).prop_map(|(a, l)| format!("[{a}{l}]")),
            1 => matrix.clone(),
            1 => inner.prop_map(|e| format!("x => {e}")),
        ]
        .boxed()
    })
});

fn w_props() -> S {
    let prop = (pick(&["function", "transform", "synapse"]), w_expr()).prop_map(|(k, v)| format!("{k} = {v}"));
    (w_ows(), w_list(prop.boxed(), 0..=3)).prop_map(|(a, l)| format!("{{{a}{l}}}")).boxed()
}

fn w_item() -> S {
    let tparam = prop_oneof![
        w_name(),
        (w_name(), w_ows(), w_ows(), w_expr()).prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),
    ];
    let simple = prop_oneof![
        (w_name(), w_ws(), w_expr()).prop_map(|(n, s, e)| format!("const {n} ={s}{e}")),
        (w_name(), w_name(), w_ws(), w_list(w_expr(), 0..=9)).prop_map(|(n, t, s, l)| format!("net {n} ={s}{t}({l})")),
        (w_name(), w_expr(), w_props()).prop_map(|(n, e, p)| format!("param {n} = {e} {p}")),
        (w_name(), w_props()).prop_map(|(n, p)| format!("node {n} {p}")),
        (w_short(), w_short(), w_props()).prop_map(|(a, b, p)| format!("{a} -> {b} {p}")),
        (w_short(), w_short(), w_expr(), w_props()).prop_map(|(a, b, f, p)| format!("{a} -> {b} : {f} {p}")),
    ]
    .boxed();
    let body = |items: S| prop::collection::vec(items, 0..=2).prop_map(|items| items.join("\n"));
    recursive(simple, 2, 6, 3, move |inner| {
        prop_oneof![
            (w_name(), w_list(tparam.clone().boxed(), 0..=9), body(inner.clone()))
                .prop_map(|(n, ps, b)| format!("template {n}({ps}) {{\n{b}\n}}")),
            body(inner.clone()).prop_map(|b| format!("group g {{\n{b}\n}}")),
            body(inner).prop_map(|b| format!("for i in 0..3 {{\n{b}\n}}")),
        ]
        .boxed()
    })
}

fn wide_source() -> S {
    prop::collection::vec(w_item(), 1..=3).prop_map(|items| items.join("\n")).boxed()
}

/// Why the formatted `line` is too long, if it is: longer than 100 columns without a
/// token from `TOO_LONG` on it, or with a list on one line that could have been broken
/// (one that opens within the limit: only a list opening past it is kept on one line).
fn width_problem(line: &str) -> Option<String> {
    let width = line.chars().count();
    if width <= 100 {
        return None;
    }
    if !TOO_LONG.iter().any(|t| line.contains(t)) {
        return Some(format!("{width} columns, but no token is that long"));
    }
    let mut open = Vec::new();
    let mut in_string = false;
    let mut escaped = false;
    for (col, c) in line.chars().enumerate() {
        match c {
            _ if escaped => escaped = false,
            '\\' if in_string => escaped = true,
            '"' => in_string = !in_string,
            _ if in_string => {}
            '(' | '[' => open.push(col),
            ')' | ']' => {
                if let Some(at) = open.pop().filter(|&at| at + 1 < col && at < 100) {
                    return Some(format!("{width} columns, and the list opened in column {} was not broken", at + 1));
                }
            }
            _ => {}
        }
    }
    None
}

proptest! {
    #[test]
    fn formatting_keeps_meaning_and_comments_and_is_idempotent(src in source()) {
        check_formatting(&src)?;
    }
}

proptest! {
    // Its sources are larger; fewer of them keep the two tests at a few seconds each.
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn lines_fit_unless_a_token_is_too_long(src in wide_source()) {
        let out = check_formatting(&src)?;
        for line in out.lines() {
            if let Some(problem) = width_problem(line) {
                prop_assert!(false, "{}:\n{}\n\noutput:\n{}", problem, line, out);
            }
        }
    }
}

#[test]
fn the_width_check_finds_lines_that_are_too_long() {
    let long_name = TOO_LONG[0];
    assert_eq!(width_problem(&"x".repeat(100)), None);
    assert!(width_problem(&format!("const a = f({})", ["argument"; 10].join(", "))).is_some());
    // A long token excuses the line, but not a list on it that could have been broken.
    assert_eq!(width_problem(&format!("    {long_name},")), None);
    assert_eq!(width_problem(&format!("    {long_name} = f(a, b)")), None);
    assert!(width_problem(&format!("    f(a, {long_name})")).is_some());
    assert_eq!(width_problem(&format!("    f(\"(\", {long_name}")), None);
}
