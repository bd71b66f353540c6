//! Which functions an LLVM IR module's code can reach from given roots, and whether any
//! of them can panic: the check behind "`step` has no panicking path".
//!
//! Every Rust panic (bounds checks, `unwrap`, overflow checks, `panic!`) and every abort
//! ends in a call of a `noreturn` function (`core::panicking::*`, `abort`, `llvm.trap`),
//! so a function whose optimised IR reaches no `noreturn` callee cannot panic. The IR
//! must be the whole program after fat LTO, so that std, libm and the runtime are in it
//! and only the C library stays external.

use std::collections::{HashMap, HashSet, VecDeque};

/// One function (or global variable) of the module.
#[derive(Debug, Default)]
struct Func {
    defined: bool,
    noreturn: bool,
    /// Symbols its body mentions: callees, and functions whose address it takes
    /// (dispatch tables), so that indirect calls are followed too.
    refs: Vec<String>,
    /// Callees of its calls marked `noreturn` at the call site.
    noreturn_calls: Vec<String>,
}

pub struct Module {
    funcs: HashMap<String, Func>,
}

/// What a root reaches that it must not: a `noreturn` function (a panic, an abort), or
/// a function outside the module, each with a call path from a root.
#[derive(Debug, PartialEq)]
pub enum Finding {
    NoReturn { path: Vec<String> },
    External { path: Vec<String> },
}

impl Module {
    pub fn parse(ir: &str) -> Module {
        let mut groups: HashMap<&str, bool> = HashMap::new();
        for line in ir.lines() {
            if let Some(rest) = line.strip_prefix("attributes #") {
                if let Some((id, attrs)) = rest.split_once(" = ") {
                    groups.insert(id, has_word(attrs, "noreturn"));
                }
            }
        }
        let noreturn_attrs = |s: &str| has_word(s, "noreturn") || attr_groups(s).any(|g| groups.get(g) == Some(&true));
        let mut funcs: HashMap<String, Func> = HashMap::new();
        let mut current: Option<String> = None;
        for line in ir.lines() {
            if let Some(name) = &current {
                if line == "}" {
                    current = None;
                    continue;
                }
                let f = funcs.entry(name.clone()).or_default();
                let code = line.split(", !dbg").next().unwrap_or(line);
                f.refs.extend(symbols(code).map(str::to_string));
                let call = code.trim_start();
                let is_call = ["call ", "tail call ", "musttail call ", "notail call ", "invoke "]
                    .iter()
                    .any(|k| call.starts_with(k) || call.contains(&format!("= {k}")));
                if is_call {
                    if let (Some(callee), Some(close)) = (symbols(code).next(), code.rfind(')')) {
                        if noreturn_attrs(&code[close..]) {
                            f.noreturn_calls.push(callee.to_string());
                        }
                    }
                }
                continue;
            }
            // A global variable: what its initialiser points to (such as the function a
            // dispatch slot starts with) is reached by every function that uses it.
            if let Some(rest) = line.strip_prefix('@') {
                if let Some(name) = symbols(line).next() {
                    let init = rest.get(name.len()..).unwrap_or("");
                    let g = funcs.entry(name.to_string()).or_default();
                    g.defined = true;
                    g.refs.extend(symbols(init).filter(|s| *s != name).map(str::to_string));
                }
                continue;
            }
            let (define, declare) = (line.starts_with("define "), line.starts_with("declare "));
            if !(define || declare) {
                continue;
            }
            let Some(name) = symbols(line).next().map(str::to_string) else { continue };
            // Attributes follow the parameter list: after its closing parenthesis.
            let after = line.find(&format!("@{name}(")).or_else(|| line.find(&format!("@\"{name}\"(")));
            let attrs = after.and_then(|at| matching_paren(&line[at..]).map(|close| &line[at + close..])).unwrap_or("");
            let f = funcs.entry(name.clone()).or_default();
            f.noreturn |= noreturn_attrs(attrs);
            if define {
                f.defined = true;
                current = Some(name);
            }
        }
        Module { funcs }
    }

    /// Defined functions whose (mangled) name contains `part`.
    pub fn defined_matching(&self, part: &str) -> Vec<String> {
        let mut v: Vec<String> =
            self.funcs.iter().filter(|(n, f)| f.defined && n.contains(part)).map(|(n, _)| n.clone()).collect();
        v.sort();
        v
    }

    /// Every function `roots` reach (themselves included).
    pub fn reachable(&self, roots: &[String]) -> HashSet<String> {
        let mut seen: HashSet<String> = roots.iter().cloned().collect();
        let mut queue: VecDeque<String> = roots.iter().cloned().collect();
        while let Some(name) = queue.pop_front() {
            for r in self.funcs.get(&name).map_or(&[][..], |f| &f.refs[..]) {
                if self.funcs.contains_key(r) && seen.insert(r.clone()) {
                    queue.push_back(r.clone());
                }
            }
        }
        seen
    }

    /// Everything `roots` reach that they must not; `allowed` external functions (and
    /// LLVM's intrinsics) may be called.
    pub fn findings(&self, roots: &[String], allowed: &[&str]) -> Vec<Finding> {
        let mut parent: HashMap<&str, &str> = HashMap::new();
        let mut seen: HashSet<&str> = roots.iter().map(String::as_str).collect();
        let mut queue: VecDeque<&str> = roots.iter().map(String::as_str).collect();
        let mut out = Vec::new();
        let path = |parent: &HashMap<&str, &str>, end: &str| {
            let mut p = vec![end.to_string()];
            let mut at = end;
            while let Some(&up) = parent.get(at) {
                p.push(up.to_string());
                at = up;
            }
            p.reverse();
            p
        };
        while let Some(name) = queue.pop_front() {
            let Some(f) = self.funcs.get(name) else { continue };
            if f.noreturn {
                out.push(Finding::NoReturn { path: path(&parent, name) });
                continue;
            }
            if !f.defined {
                if !name.starts_with("llvm.") && !allowed.contains(&name) {
                    out.push(Finding::External { path: path(&parent, name) });
                }
                continue;
            }
            for callee in &f.noreturn_calls {
                let mut p = path(&parent, name);
                p.push(callee.clone());
                out.push(Finding::NoReturn { path: p });
            }
            for r in &f.refs {
                if let Some((key, _)) = self.funcs.get_key_value(r.as_str()) {
                    if seen.insert(key) {
                        parent.insert(key, name);
                        queue.push_back(key);
                    }
                }
            }
        }
        out
    }
}

/// `word` as a whole word of `s`.
fn has_word(s: &str, word: &str) -> bool {
    s.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).any(|w| w == word)
}

/// The attribute group numbers (`#12`) mentioned in `s`.
fn attr_groups(s: &str) -> impl Iterator<Item = &str> {
    s.split('#').skip(1).map(|t| t.split(|c: char| !c.is_ascii_digit()).next().unwrap_or("")).filter(|g| !g.is_empty())
}

/// The global symbols (`@name` or `@"quoted name"`) in a line of IR, without the `@`.
fn symbols(line: &str) -> impl Iterator<Item = &str> {
    let mut rest = line;
    std::iter::from_fn(move || loop {
        let at = rest.find('@')?;
        let after = &rest[at + 1..];
        if let Some(q) = after.strip_prefix('"') {
            let end = q.find('"')?;
            rest = &q[end + 1..];
            return Some(&q[..end]);
        }
        let len = after.find(|c: char| !(c.is_ascii_alphanumeric() || "$._-".contains(c))).unwrap_or(after.len());
        rest = &after[len..];
        if len > 0 {
            return Some(&after[..len]);
        }
    })
}

/// Offset just past the parenthesis closing the first one opened in `s`.
fn matching_paren(s: &str) -> Option<usize> {
    let mut depth = 0;
    for (i, c) in s.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(i + 1);
                }
            }
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const IR: &str = r#"
@SLOT = internal global ptr @kernel, align 8
@"quoted slot" = internal global ptr @"version$avx2", align 8

define void @step_body(ptr %n) unnamed_addr #0 {
start:
  %f = load ptr, ptr @SLOT, align 8
  call void %f(ptr %n), !dbg !7
  ret void
}

define void @step_two(ptr %n) unnamed_addr #0 {
  %f = load ptr, ptr @"quoted slot", align 8
  ret void
}

define internal void @"version$avx2"(ptr %n) unnamed_addr #0 {
  %x = call double @llvm.fabs.f64(double 1.0)
  ret void
}

define internal void @kernel(i64 %i) unnamed_addr #0 {
  %c = icmp ult i64 %i, 200
  br i1 %c, label %ok, label %panic
panic:
  tail call void @panic_bounds_check(i64 %i, i64 200, ptr @loc) #3, !dbg !9
  unreachable
ok:
  ret void
}

define void @safe(i64 %i) unnamed_addr #0 {
  %y = call i64 @strlen(ptr null)
  ret void
}

declare void @panic_bounds_check(i64, i64, ptr) unnamed_addr #2
declare i64 @strlen(ptr)
declare double @llvm.fabs.f64(double)

attributes #0 = { nounwind "target-cpu"="x86-64" }
attributes #2 = { cold noinline noreturn nounwind }
attributes #3 = { noreturn }
"#;

    #[test]
    fn a_bounds_check_is_found_with_its_call_path() {
        let m = Module::parse(IR);
        let roots = m.defined_matching("step_body");
        assert_eq!(roots, ["step_body"]);
        let found = m.findings(&roots, &[]);
        let path: Vec<String> = ["step_body", "SLOT", "kernel", "panic_bounds_check"].map(String::from).to_vec();
        // Once as a noreturn call site, once as a noreturn function reached.
        assert_eq!(found, [Finding::NoReturn { path: path.clone() }, Finding::NoReturn { path }]);
    }

    #[test]
    fn intrinsics_and_allowed_externals_pass_others_are_reported() {
        let m = Module::parse(IR);
        let version = vec!["version$avx2".to_string()];
        assert!(m.findings(&version, &[]).is_empty(), "llvm.fabs is an intrinsic");
        // Functions are reached through the globals that hold their addresses.
        assert!(m.reachable(&["step_body".into()]).contains("kernel"));
        assert!(m.reachable(&["step_two".into()]).contains("version$avx2"));
        let safe = vec!["safe".to_string()];
        assert_eq!(m.findings(&safe, &[]), [Finding::External { path: vec!["safe".into(), "strlen".into()] }]);
        assert!(m.findings(&safe, &["strlen"]).is_empty());
    }

    #[test]
    fn symbols_are_read_plain_and_quoted() {
        let s: Vec<&str> = symbols(r#"call void @a.b$c(ptr @"x y"), !dbg !3"#).collect();
        assert_eq!(s, ["a.b$c", "x y"]);
    }
}
