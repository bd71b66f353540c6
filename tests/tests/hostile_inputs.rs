//! Hostile inputs, generated at run time: each must give a clean diagnostic (or succeed,
//! for the valid ones) without panicking, hanging or overflowing the stack.
//!
//! Every case runs in a child process (this test binary re-run with `--exact CASE` and
//! `SNNC_HOSTILE_CASE=CASE`), on a thread with a 64 MiB stack. A stack overflow aborts the
//! process it happens in; isolating each case turns it into an ordinary test failure
//! instead of taking down the whole suite. There are no timing assertions; the big inputs
//! are sized to finish in seconds in a debug build.
//!
//! Every case runs in a child process, so a stack overflow fails its test instead of
//! aborting the suite.

use snnc::front::{check_file, check_text, Checked};
use snnc_tests::{on_stack, rendered, workspace, CLI_STACK, STACK};
use std::path::{Path, PathBuf};
use std::process::Command;

const CHILD_ENV: &str = "SNNC_HOSTILE_CASE";

/// Run `case` isolated in a child process (see the module docs). `name` must be the name
/// of the calling `#[test]` function.
fn isolated(name: &str, case: fn()) {
    isolated_with_stack(name, STACK, case)
}

fn isolated_with_stack(name: &str, stack: usize, case: fn()) {
    if std::env::var(CHILD_ENV).as_deref() == Ok(name) {
        if on_stack(name, stack, case).is_err() {
            panic!("{name} failed (see the panic above)");
        }
        return;
    }
    let exe = std::env::current_exe().expect("path of the test binary");
    let out = Command::new(exe)
        .args([name, "--exact", "--nocapture", "--test-threads=1", "--include-ignored"])
        .env(CHILD_ENV, name)
        .output()
        .expect("run the test binary");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let tail = |s: &str| s.lines().rev().take(40).collect::<Vec<_>>().into_iter().rev().collect::<Vec<_>>().join("\n");
    if !out.status.success() {
        let how = describe_exit(&out.status);
        panic!("{name}: the check {how}\n--- stdout ---\n{}\n--- stderr ---\n{}", tail(&stdout), tail(&stderr));
    }
    assert!(stdout.contains("1 passed"), "{name}: the child ran no test:\n{stdout}");
}

#[cfg(unix)]
fn describe_exit(status: &std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match status.signal() {
        Some(6) => "aborted (SIGABRT: most likely a stack overflow)".to_string(),
        Some(11) => "crashed (SIGSEGV)".to_string(),
        Some(s) => format!("was killed by signal {s}"),
        None => format!("failed with {status}"),
    }
}

#[cfg(not(unix))]
fn describe_exit(status: &std::process::ExitStatus) -> String {
    format!("failed with {status}")
}

/// A scratch file under cargo's per-test temporary directory.
fn scratch(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("hostile_inputs");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn expect_valid(what: &str, c: &Checked) {
    let text = rendered(c);
    assert_eq!(c.exit_code(), 0, "{what}: expected a valid model:\n{text}");
    assert!(c.model.is_some(), "{what}: a valid model produces IR");
}

/// An invalid model: exit code `code`, at least one error whose code is `diag_code`.
fn expect_error(what: &str, c: &Checked, code: u8, diag_code: &str) -> String {
    let text = rendered(c);
    assert_eq!(c.exit_code(), code, "{what}: wrong exit code:\n{}", head(&text));
    assert!(c.diagnostics.has_errors(), "{what}: expected an error");
    assert!(c.model.is_none(), "{what}: no model on error");
    assert!(
        c.diagnostics.list.iter().any(|d| d.code == diag_code),
        "{what}: expected error {diag_code}, got:\n{}",
        head(&text)
    );
    text
}

fn head(s: &str) -> String {
    s.chars().take(2000).collect()
}

/// Deterministic pseudo-random bytes (xorshift), so failures reproduce.
fn noise(len: usize, mut state: u64) -> Vec<u8> {
    (0..len)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 24) as u8
        })
        .collect()
}

fn text_path() -> &'static Path {
    Path::new("hostile.snn")
}

#[test]
fn empty_file_is_valid() {
    isolated("empty_file_is_valid", || {
        let path = scratch("empty.snn", b"");
        expect_valid("empty file", &check_file(&path));
        expect_valid("empty text", &check_text(text_path(), ""));
    });
}

#[test]
fn binary_garbage() {
    isolated("binary_garbage", || {
        // Arbitrary bytes: not UTF-8 (and with NULs): refused before parsing.
        let path = scratch("garbage.bin", &noise(64 << 10, 0x9e37_79b9_7f4a_7c15));
        let c = check_file(&path);
        let text = rendered(&c);
        assert!(c.exit_code() != 0 && c.diagnostics.has_errors(), "garbage accepted:\n{text}");
        assert!(text.contains("E0002") || text.contains("E0003"), "{text}");
        // Printable garbage is valid UTF-8 and reaches the parser.
        let printable: String = noise(64 << 10, 42).into_iter().map(|b| (b' ' + b % 95) as char).collect();
        expect_error("printable garbage", &check_text(text_path(), &printable), 1, "E0101");
        // Valid UTF-8 with control characters and NUL.
        let controls: String = noise(4096, 7).into_iter().map(|b| char::from(b % 32)).collect();
        let c = check_text(text_path(), &controls);
        assert!(c.exit_code() != 0 || c.model.is_some(), "{}", rendered(&c));
    });
}

#[test]
fn non_utf8_bytes() {
    isolated("non_utf8_bytes", || {
        let path = scratch("latin1.snn", b"ensemble a { neurons = 100 }\n// caf\xe9\n");
        let c = check_file(&path);
        // The root file is readable but not text: an invalid model (exit code 1).
        let text = expect_error("Latin-1 root file", &c, 1, "E0002");
        assert!(text.contains("2:7"), "the message gives the position of the bad byte:\n{text}");
        // In a used library it is the same.
        scratch("latin1_lib.snn", b"const k = 1 // \xff\xfe\n");
        let root = scratch("uses_latin1.snn", b"use \"latin1_lib.snn\"\nensemble a { neurons = 100 }\n");
        expect_error("Latin-1 library", &check_file(&root), 1, "E0002");
        // A NUL byte in otherwise valid UTF-8.
        let path = scratch("nul.snn", b"ensemble a { neurons = 100 }\n\0\n");
        let c = check_file(&path);
        assert!(c.exit_code() != 0, "{}", rendered(&c));
        assert!(c.diagnostics.list.iter().any(|d| d.code == "E0003"), "{}", rendered(&c));
    });
}

#[test]
fn ten_megabytes_of_comments() {
    isolated("ten_megabytes_of_comments", || {
        let line = "// a comment line, long enough that ten megabytes are not too many lines\n";
        let mut text = line.repeat((10 << 20) / line.len() + 1);
        text.push_str("ensemble a { neurons = 10 }\n/* and a block comment at the end */\n");
        assert!(text.len() > 10 << 20);
        let path = scratch("comments.snn", text.as_bytes());
        expect_valid("10 MB of comments", &check_file(&path));
    });
}

#[test]
fn many_const_lines() {
    isolated("many_const_lines", || {
        // 1 MB of definitions (10 MB of them takes ~20 s in a debug build).
        let mut text: String = (0..50_000).map(|i| format!("const c{i} = {i} + 1\n")).collect();
        text.push_str("ensemble a { neurons = c49999 }\n");
        assert!(text.len() > 1 << 20);
        // One typo at the end: the suggestion search over 50 000 names must stay fast.
        text.push_str("ensemble b { neurons = c4999x }\n");
        let out = expect_error("50 000 constants and a typo", &check_text(text_path(), &text), 1, "E0301");
        assert_eq!(out.matches("error[").count(), 1, "only the typo is an error:\n{out}");
    });
}

#[test]
fn file_over_the_size_limit() {
    isolated("file_over_the_size_limit", || {
        let mut text = vec![b' '; snnc::front::MAX_FILE_BYTES + 1];
        text[0] = b'\n';
        let path = scratch("huge.snn", &text);
        let c = check_file(&path);
        std::fs::remove_file(&path).unwrap();
        expect_error("file over the size limit", &c, 1, "E0003");
    });
}

#[test]
fn nested_parentheses() {
    isolated("nested_parentheses", || {
        let n = 100_000;
        let text =
            format!("const x = {}1{}\nensemble a {{ neurons = 10, radius = x }}\n", "(".repeat(n), ")".repeat(n));
        expect_error("100 000 nested parentheses", &check_text(text_path(), &text), 1, "E0102");
        // Unbalanced, and mixed bracket kinds.
        let text = format!("const x = {}", "([{".repeat(n / 3));
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", rendered(&c));
        let text = format!("group g {}", "{ group g ".repeat(n));
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", rendered(&c));
    });
}

#[test]
fn unary_minus_signs() {
    isolated("unary_minus_signs", || {
        let n = 100_000;
        let text = format!("const x = {}1\nensemble a {{ neurons = 10, radius = x }}\n", "-".repeat(n));
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", head(&rendered(&c)));
        let text = format!("const x = {}true\n", "!".repeat(n));
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", head(&rendered(&c)));
    });
}

#[test]
fn million_term_sum() {
    isolated("million_term_sum", || {
        let mut text = String::from("const x = 1");
        text.push_str(&"+1".repeat(999_999));
        text.push_str("\nensemble a { neurons = 10, radius = x }\n");
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", head(&rendered(&c)));
    });
}

#[test]
fn long_postfix_chain() {
    isolated("long_postfix_chain", || {
        let n = 100_000;
        for (what, piece, n) in [("members", ".b", n), ("indices", "[0]", n / 4), ("calls", "()", n / 4)] {
            let text = format!("const x = a{}\n", piece.repeat(n));
            let c = check_text(text_path(), &text);
            assert_eq!(c.exit_code(), 1, "{what}: {}", head(&rendered(&c)));
        }
    });
}

#[test]
fn if_expression_chain() {
    isolated("if_expression_chain", || {
        let text = format!(
            "const x = {}1\nensemble a {{ neurons = 10, radius = x }}\n",
            "if true then 1 else ".repeat(100_000)
        );
        let c = check_text(text_path(), &text);
        assert_eq!(c.exit_code(), 1, "{}", head(&rendered(&c)));
    });
}

/// `x => x => … 1` with 50 000 lambdas: nesting without brackets is bounded too
/// (regression: it used to overflow the CLI's 256 MiB stack in the AST builder).
#[test]
fn lambda_chain() {
    isolated_with_stack("lambda_chain", CLI_STACK, || {
        let text = format!("const f = {}1\n", "x => ".repeat(50_000));
        let c = check_text(text_path(), &text);
        let _ = rendered(&c);
        assert_eq!(c.exit_code(), 1);
    });
}

/// A chain of 20 000 `else if`: bounded like nesting (regression: it overflowed the
/// stack in the AST builder).
#[test]
fn else_if_chain() {
    isolated_with_stack("else_if_chain", CLI_STACK, || {
        let text = format!("if false {{}}{}\n", " else if false {}".repeat(20_000));
        let c = check_text(text_path(), &text);
        let _ = rendered(&c);
        assert!(c.exit_code() <= 1);
    });
}

#[test]
fn huge_sizes() {
    isolated("huge_sizes", || {
        let c = check_text(text_path(), "ensemble a { neurons = 10^12 }\n");
        expect_error("10^12 neurons", &c, 1, "E0404");
        let c = check_text(text_path(), "ensemble a { neurons = 1e308 * 10 }\n");
        assert_eq!(c.exit_code(), 1, "{}", rendered(&c));
        let c = check_text(text_path(), "ensemble a { neurons = 100, dims = 10^9 }\n");
        expect_error("10^9 dims", &c, 1, "E0404");
        let c = check_text(text_path(), "input x[10^15]\n");
        expect_error("10^15 channels", &c, 1, "E0404");
        let c = check_text(text_path(), "for i in 0..10^12 { }\n");
        expect_error("10^12 iterations", &c, 1, "E0404");
        let c = check_text(text_path(), "population p { shape = [100000, 100000, 100000], neuron = lif() }\n");
        expect_error("huge population", &c, 1, "E0404");
        let c =
            check_text(text_path(), "const v = [1, 2]\nconst x = v[10^18]\nensemble a { neurons = 10, radius = x }\n");
        assert_eq!(c.exit_code(), 1, "{}", rendered(&c));
    });
}

/// Nested loops stop at the 2·10⁶-iteration limit, reported once (not once per level).
/// (2.7·10¹⁰ iterations were asked for.)
#[test]
fn nested_loops_hit_the_iteration_limit() {
    isolated("nested_loops_hit_the_iteration_limit", || {
        // 2.7e10 iterations: stopped at the limit.
        let c = check_text(text_path(), "for i in 0..3000 { for j in 0..3000 { for k in 0..3000 { } } }\n");
        expect_error("nested loops", &c, 1, "E0404");
    });
}

/// Inlining that doubles per level: `fn f(x) = g(x) + g(x)` nested 60 deep is 2⁶⁰ steps
/// (it reached 8 GB), an argument used twice builds a tree of 2⁴⁰ nodes, and constant
/// folding alone does 2⁶⁰ calls; each stops at the evaluation budget, reported once.
#[test]
fn inlining_that_doubles_per_level_is_bounded() {
    isolated("inlining_that_doubles_per_level_is_bounded", || {
        let mut fns = String::from("fn f0(x) = x + x\n");
        for i in 1..=60 {
            fns += &format!("fn f{i}(x) = f{}(x) + f{}(x)\n", i - 1, i - 1);
        }
        let node = format!("{fns}input a\nnode n {{ size_in = 1, function = (t, x) => f60(x) }}\na -> n\n");
        let text = expect_error("calls doubling per level", &check_text(text_path(), &node), 1, "E0404");
        assert!(text.contains("steps to evaluate"), "{}", head(&text));
        assert_eq!(text.matches("error[").count(), 1, "reported once:\n{}", head(&text));
        let folded = format!("{fns}ensemble e {{ neurons = 10, radius = f60(1) }}\n");
        expect_error("constant folding doubling per level", &check_text(text_path(), &folded), 1, "E0404");
        let arg = format!(
            "fn h(y) = y + y\ninput a\nnode n {{ size_in = 1, function = (t, x) => {}x{} }}\na -> n\n",
            "h(".repeat(40),
            ")".repeat(40)
        );
        expect_error("an argument used twice per level", &check_text(text_path(), &arg), 1, "E0404");
        // Under the budget but too large to evaluate every step: 2¹⁷ operations.
        let big = format!(
            "fn h(y) = y + y\ninput a\nnode n {{ size_in = 1, function = (t, x) => {}x{} }}\na -> n\n",
            "h(".repeat(17),
            ")".repeat(17)
        );
        let text = expect_error("a function of 2^17 operations", &check_text(text_path(), &big), 1, "E0404");
        assert!(text.contains("lowers to 262143 operations"), "{}", head(&text));
    });
}

/// A binary tree of empty template instances, 30 deep (2³⁰ instances; it reached 6.6 GB):
/// instances count as objects.
#[test]
fn a_tree_of_empty_template_instances_is_bounded() {
    isolated("a_tree_of_empty_template_instances_is_bounded", || {
        let mut m = String::from("template t0() { }\n");
        for i in 1..=30 {
            m += &format!("template t{i}() {{ net l = t{}()  net r = t{}() }}\n", i - 1, i - 1);
        }
        m += "net root = t30()\n";
        let text = expect_error("template tree", &check_text(text_path(), &m), 1, "E0404");
        assert!(text.contains("more than 1000000 objects"), "{}", head(&text));
        assert_eq!(text.matches("error[").count(), 1, "reported once:\n{}", head(&text));
    });
}

/// A `where` rule is evaluated for every pair: pairs × its size is bounded for the model.
#[test]
fn a_huge_where_rule_is_refused_before_it_runs() {
    isolated("a_huge_where_rule_is_refused_before_it_runs", || {
        let m = format!(
            "fn h(y) = y + y\npopulation p {{ size = 3000, neuron = lif() }}\n\
             synapses s: p -> p {{ where = (i, j) => {0}i.x - j.x{1} > 1 }}\n\
             synapses r: p -> p {{ where = (i, j) => {0}i.x - j.x{1} > 2 }}\n",
            "h(".repeat(8),
            ")".repeat(8)
        );
        let text = expect_error("9·10⁶ pairs × 1 000 operations", &check_text(text_path(), &m), 1, "E0404");
        assert!(text.contains("synapse rules would evaluate more than"), "{}", head(&text));
        assert_eq!(text.matches("error[").count(), 1, "reported once:\n{}", head(&text));
    });
}

/// Checking is linear in the number of objects (the neuron total was summed over every
/// ensemble for each new one: 200 000 one-neuron ensembles took 55 s). A ratio of times,
/// not a time: four times the ensembles take about four times as long, quadratic sixteen.
#[test]
fn checking_is_linear_in_the_number_of_ensembles() {
    isolated("checking_is_linear_in_the_number_of_ensembles", || {
        let model = |n: usize| (0..n).map(|i| format!("ensemble e{i} {{ neurons = 1 }}\n")).collect::<String>();
        let (small, big) = (model(25_000), model(100_000));
        let time = |text: &str| {
            let t = std::time::Instant::now();
            expect_valid("one-neuron ensembles", &check_text(text_path(), text));
            t.elapsed().as_secs_f64()
        };
        let t_small = time(&small).min(time(&small));
        let t_big = time(&big);
        assert!(
            t_big < 10.0 * t_small,
            "4× the ensembles took {:.1}× as long ({t_small:.2} s, {t_big:.2} s)",
            t_big / t_small
        );
    });
}

#[test]
fn long_identifier_and_line() {
    isolated("long_identifier_and_line", || {
        let name = "a".repeat(1 << 20);
        let text = format!("ensemble {name} {{ neurons = 10 }}\nzz -> {name}\n{name} -> {name}\n");
        let out = expect_error("1 MB identifier", &check_text(text_path(), &text), 1, "E0301");
        assert!(out.len() < 16 << 20, "rendering stays proportionate");
    });
}

/// A 50 000-character typo next to its correct name: suggestions skip names this long
/// (regression: the edit-distance table made it take minutes).
#[test]
fn long_identifier_typo() {
    isolated("long_identifier_typo", || {
        let name = "a".repeat(50_000);
        let text = format!("ensemble {name} {{ neurons = 10 }}\n{name}x -> {name}\n");
        expect_error("50 000-character typo", &check_text(text_path(), &text), 1, "E0301");
    });
}

#[test]
fn error_flood_is_capped() {
    isolated("error_flood_is_capped", || {
        let text = "fingr -> nowhere\n".repeat(10_000);
        let c = check_text(text_path(), &text);
        let _ = expect_error("10 000 errors", &c, 1, "E0301");
        assert!(c.diagnostics.error_count() <= snnc::diag::MAX_ERRORS, "{} errors", c.diagnostics.error_count());
    });
}

#[test]
fn long_use_chain() {
    isolated("long_use_chain", || {
        let n = 300;
        for i in 0..n {
            let body = if i + 1 < n {
                format!("use \"chain_{}.snn\"\nconst k{i} = 1\n", i + 1)
            } else {
                "const last = 1\n".into()
            };
            scratch(&format!("chain_{i}.snn"), body.as_bytes());
        }
        let root = scratch("chain_root.snn", b"use \"chain_0.snn\"\nensemble a { neurons = 10 }\n");
        expect_valid("a chain of 300 used files", &check_file(&root));
    });
}

#[test]
fn directory_as_file() {
    isolated("directory_as_file", || {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
        let c = check_file(dir);
        let text = expect_error("a directory", &c, 2, "E0001");
        assert!(text.contains("directory"), "{text}");
    });
}

#[test]
fn missing_file() {
    isolated("missing_file", || {
        let c = check_file(Path::new("definitely/not/here.snn"));
        let text = expect_error("a missing file", &c, 2, "E0001");
        assert!(text.contains("no such file"), "{text}");
    });
}

/// A few cases through the real `snnc` binary, if it has been built (`cargo build -p
/// snnc-cli`; `cargo test --workspace` builds it for the CLI's tests), else skipped
/// (failed under CI); `cargo test -p snnc-tests` does not build it, so a stale binary is
/// possible.
#[test]
fn through_the_binary() {
    let root = workspace();
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let bin = target.join("debug").join(if cfg!(windows) { "snnc.exe" } else { "snnc" });
    if !bin.exists() {
        let reason = format!("{} not built (cargo build -p snnc-cli)", bin.display());
        snnc_tests::skip("through_the_binary", &reason);
        return;
    }
    let run = |file: &Path| {
        let out = Command::new(&bin).arg("check").arg(file).current_dir(&root).output().unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
    };
    let (code, err) = run(Path::new("definitely/not/here.snn"));
    assert_eq!(code, Some(2), "missing file: {err}");
    assert!(err.contains("error[E0001]"), "{err}");

    let empty = scratch("binary_empty.snn", b"");
    let (code, err) = run(&empty);
    assert_eq!(code, Some(0), "empty file: {err}");

    let (code, err) = run(Path::new("tests/malformed/unknown_name_typo.snn"));
    assert_eq!(code, Some(1), "{err}");
    assert!(err.starts_with("tests/malformed/unknown_name_typo.snn:"), "{err}");

    let deep = scratch("binary_minus.snn", format!("const x = {}1\n", "-".repeat(100_000)).as_bytes());
    let (code, err) = run(&deep);
    assert_eq!(code, Some(1), "100 000 minus signs: {}", head(&err));
}
