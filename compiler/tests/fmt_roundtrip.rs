//! Formatter properties on random `.snn` sources: the output means the same as the input
//! (`parse(fmt(x)) == parse(x)`, spans ignored), formatting is idempotent, every comment
//! survives in order, and each comment stays before, inside or after the same statements.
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
use snnc::source::FileId;
use snnc::syntax::ast::{Else, File, Item, ItemKind};
use snnc::syntax::{comments, parse};

type S = BoxedStrategy<String>;

fn s(text: &'static str) -> S {
    Just(text.to_string()).boxed()
}

/// Strategies are cheap to clone but not to build, and `prop_recursive` rebuilds its
/// levels for every value, so the small ones are built once per thread.
macro_rules! cached {
    ($name:ident, $build:expr) => {
        fn $name() -> S {
            thread_local!(static CACHE: S = $build);
            CACHE.with(S::clone)
        }
    };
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
        r#""\q""#
    ])
);

/// `items` separated by `sep` (each separator is `ows , ows` or as given), possibly with
/// a trailing comma.
fn list(item: S, max: usize, trailing_comma: bool) -> S {
    (prop::collection::vec((item, ows(), ows()), 0..=max), any::<bool>())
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

fn args(expr: S) -> S {
    let arg = prop_oneof![
        2 => expr.clone(),
        1 => (ident(), ows(), ows(), expr).prop_map(|(n, a, b, e)| format!("{n}{a}={b}{e}")),
    ]
    .boxed();
    (ows(), list(arg, 3, true), ows()).prop_map(|(a, l, b)| format!("({a}{l}{b})")).boxed()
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
    leaf.prop_recursive(3, 20, 3, move |inner| {
        prop_oneof![
            6 => (inner.clone(), ows(), binop.clone(), ows(), inner.clone())
                .prop_map(|(a, s1, op, s2, b)| format!("{a}{s1}{op}{s2}{b}")),
            2 => (unop.clone(), ows(), inner.clone()).prop_map(|(op, s, e)| format!("{op}{s}{e}")),
            2 => (ident(), ows(), args(inner.clone())).prop_map(|(f, s, a)| format!("{f}{s}{a}")),
            1 => (inner.clone(), ows(), ows(), inner.clone(), ows())
                .prop_map(|(e, a, b, i, c)| format!("{e}{a}[{b}{i}{c}]")),
            1 => (inner.clone(), ows(), ows(), member()).prop_map(|(e, a, b, m)| format!("{e}{a}.{b}{m}")),
            2 => (ows(), inner.clone(), ows()).prop_map(|(a, e, b)| format!("({a}{e}{b})")),
            1 => (ows(), list(inner.clone(), 3, true), ows()).prop_map(|(a, l, b)| format!("[{a}{l}{b}]")),
            2 => (params.clone(), ows(), ows(), inner.clone()).prop_map(|(p, a, b, e)| format!("{p}{a}=>{b}{e}")),
            1 => (ws(), inner.clone(), ws(), ws(), inner.clone(), ws(), ws(), inner.clone())
                .prop_map(|(a, c, b, d, t, f, g, o)| format!("if{a}{c}{b}then{d}{t}{f}else{g}{o}")),
        ]
    })
    .boxed()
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
    let tparams = list(tparam, 3, true);
    let cond = e.clone();
    simple_item(e)
        .prop_recursive(2, 8, 3, move |inner| {
            let for_loop = (ws(), ident(), ws(), ws(), iterable.clone(), filter.clone(), ows(), block(inner.clone()))
                .prop_map(|(a, v, b, c, it, f, d, bl)| format!("for{a}{v}{b}in{c}{it}{f}{d}{bl}"));
            let branch =
                (ws(), cond.clone(), ows(), block(inner.clone())).prop_map(|(a, c, b, bl)| format!("if{a}{c}{b}{bl}"));
            let if_stmt = (
                prop::collection::vec(branch, 1..=3),
                prop_oneof![
                    s(""),
                    (ws(), ows(), block(inner.clone())).prop_map(|(a, b, bl)| format!("{a}else{b}{bl}"))
                ],
                ws(),
            )
                .prop_map(|(branches, last, sep)| branches.join(&format!("{sep}else{sep}")) + &last);
            let group = (ws(), group_name.clone(), ows(), block(inner.clone()))
                .prop_map(|(a, n, b, bl)| format!("group{a}{n}{b}{bl}"));
            let template = (ws(), ident(), ows(), ows(), tparams.clone(), ows(), block(inner))
                .prop_map(|(a, n, b, c, ps, d, bl)| format!("template{a}{n}{b}({c}{ps}){d}{bl}"));
            prop_oneof![for_loop, if_stmt, group, template]
        })
        .boxed()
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

proptest! {
    #[test]
    fn formatting_keeps_meaning_and_comments_and_is_idempotent(src in source()) {
        let before = parse(FileId(0), &src)
            .unwrap_or_else(|d| panic!("generator wrote invalid source ({}):\n{src}", d.message));
        let out = format_source(FileId(0), &src).expect("parsed above");
        let after = parse(FileId(0), &out)
            .unwrap_or_else(|d| panic!("formatted text does not parse ({}):\n{out}", d.message));
        prop_assert_eq!(&before, &after, "meaning changed; output:\n{}", out);
        prop_assert_eq!(comment_texts(&src), comment_texts(&out), "comments changed; output:\n{}", out);
        prop_assert_eq!(
            statements_before_comments(&src, &before),
            statements_before_comments(&out, &after),
            "a comment moved to another statement; output:\n{}",
            out
        );
        let again = format_source(FileId(0), &out).expect("parsed above");
        prop_assert_eq!(&again, &out, "not idempotent");
    }
}
