//! Syntax errors: a scan for unclosed strings, comments and brackets before pest runs,
//! and pest's errors as diagnostics that say what was expected, in the user's words.

use super::{is_keyword_text, Rule, MAX_NESTING};
use crate::diag::Diagnostic;
use crate::source::{FileId, Span};

/// A scan before pest: unterminated strings and block comments, unbalanced or too deeply
/// nested brackets. Its messages name the opening bracket or quote, which pest's
/// "expected …" at the far end of the file cannot.
pub(super) fn check_nesting(file: FileId, text: &str) -> Result<(), Diagnostic> {
    let bytes = text.as_bytes();
    let at = |i: usize| Span::new(file, i, i + 1);
    let mut open: Vec<(u8, usize)> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let start = i;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    if bytes[i] == b'\\' {
                        // Only the escapes `fmt` writes back the same: an unknown one would
                        // silently lose its backslash.
                        match text[i + 1..].chars().next() {
                            Some('n' | 't' | '"' | '\\') => {}
                            Some(c) if c != '\n' => {
                                return Err(Diagnostic::error("E0104", format!("unknown escape `\\{c}` in a string"))
                                    .at(Span::new(file, i, i + 1 + c.len_utf8()), "not an escape")
                                    .help("the escapes are \\n, \\t, \\\" and \\\\ (a backslash itself)"));
                            }
                            _ => {}
                        }
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
                if i >= bytes.len() || bytes[i] != b'"' {
                    return Err(Diagnostic::error("E0103", "unterminated string")
                        .at(at(start), "this string is not closed on its line")
                        .help("close it with `\"`; strings cannot span lines"));
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let start = i;
                i += 2;
                while i + 1 < bytes.len() && !(bytes[i] == b'*' && bytes[i + 1] == b'/') {
                    i += 1;
                }
                if i + 1 >= bytes.len() {
                    return Err(Diagnostic::error("E0103", "unterminated block comment")
                        .at(Span::new(file, start, start + 2), "this comment is never closed")
                        .help("close it with `*/`"));
                }
                i += 1;
                if splits_quantity(text, start, i + 1) {
                    return Err(Diagnostic::error("E0101", "a comment stands between a number and its unit")
                        .at(Span::new(file, start, i + 1), "the unit must follow the number directly")
                        .help("write the unit right after the number (`2 s`) and the comment before or after both"));
                }
            }
            c @ (b'(' | b'[' | b'{') => {
                open.push((c, i));
                if open.len() > MAX_NESTING {
                    return Err(Diagnostic::error("E0102", "brackets are nested too deeply")
                        .at(at(i), format!("more than {MAX_NESTING} levels deep here"))
                        .help("split the expression with `const` or `fn` definitions"));
                }
            }
            c @ (b')' | b']' | b'}') => {
                let want = match c {
                    b')' => b'(',
                    b']' => b'[',
                    _ => b'{',
                };
                match open.pop() {
                    Some((o, _)) if o == want => {}
                    Some((o, pos)) => {
                        return Err(Diagnostic::error(
                            "E0101",
                            format!("mismatched brackets: `{}` closes `{}`", c as char, o as char),
                        )
                        .at(at(i), format!("expected `{}`", closer(o) as char))
                        .also(at(pos), "opened here"))
                    }
                    None => {
                        return Err(Diagnostic::error("E0101", format!("unexpected `{}`", c as char))
                            .at(at(i), "no bracket is open here"))
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    if let Some(&(o, pos)) = open.last() {
        return Err(Diagnostic::error("E0101", format!("unclosed `{}`", o as char))
            .at(at(pos), format!("opened here; expected `{}` before the end of the file", closer(o) as char)));
    }
    Ok(())
}

/// Does the block comment `text[start..end]` stand between a number and a unit on one
/// line (`2 /* c */ s`)? Without this, `2` ends the expression and `s` starts a new
/// statement, and the error comes a line later. `3 /* c */ s = 1` (a property `s`) is fine.
fn splits_quantity(text: &str, start: usize, end: usize) -> bool {
    let before = text[..start].trim_end_matches([' ', '\t']);
    let token_start = before.rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.')).map_or(0, |p| p + 1);
    let token = &before[token_start..];
    let is_number = token.starts_with(|c: char| c.is_ascii_digit())
        && token.replace('_', "").parse::<f64>().is_ok()
        && !text[..token_start].ends_with(|c: char| c.is_alphanumeric() || c == '_');
    if !is_number || text[start..end].contains('\n') {
        return false;
    }
    let after = text[end..].trim_start_matches([' ', '\t']);
    let Some(unit) = ["kHz", "Hz", "ms", "us", "s"].into_iter().find(|u| after.starts_with(u)) else { return false };
    let rest = &after[unit.len()..];
    let ident_follows = rest.starts_with(|c: char| c.is_alphanumeric() || c == '_');
    let rest = rest.trim_start_matches([' ', '\t']);
    let property = rest.starts_with('=') && !rest.starts_with("==") && !rest.starts_with("=>");
    !ident_follows && !property
}

fn closer(open: u8) -> u8 {
    match open {
        b'(' => b')',
        b'[' => b']',
        _ => b'}',
    }
}

pub(super) fn syntax_error(file: FileId, e: pest::error::Error<Rule>) -> Diagnostic {
    use pest::error::{ErrorVariant, InputLocation};
    let (start, end) = match e.location {
        InputLocation::Pos(p) => (p, p),
        InputLocation::Span((a, b)) => (a, b),
    };
    let (message, label) = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut want: Vec<&str> = positives.iter().filter_map(|r| describe(*r)).collect();
            want.sort_unstable();
            want.dedup();
            // After a complete expression an operator or a call could always follow; saying
            // so only hides what is really missing.
            if want.iter().any(|w| *w != "`(`" && *w != "an operator") {
                want.retain(|w| *w != "`(`" && *w != "an operator");
            }
            let found = found_at(e.line(), e.line_col.clone());
            let keyword = found.strip_prefix('`').and_then(|f| f.strip_suffix('`')).filter(|w| is_keyword_text(w));
            let msg = match keyword {
                Some(k) if want.contains(&"a name") => format!("`{k}` is a keyword and cannot be used as a name"),
                _ if want.is_empty() => format!("unexpected {found}"),
                _ => format!("expected {}, found {found}", join_or(&want)),
            };
            (msg, "unexpected here".to_string())
        }
        // pest's own guard against deep recursion (e.g. 100 000 chained `if … else if`).
        ErrorVariant::CustomError { message } if message.contains("stack limit") => {
            return Diagnostic::error("E0102", "the text is nested too deeply")
                .at(Span::new(file, start, start + 1), "too deep here")
                .help("split it with `const` or `fn` definitions");
        }
        ErrorVariant::CustomError { message } => (message.clone(), String::new()),
    };
    // Point at one character so the label lands where the parser stopped.
    let end = end.max(start + 1);
    let d = Diagnostic::error("E0101", message.clone()).at(Span::new(file, start, end), label);
    if ["`s`", "`ms`", "`us`", "`Hz`", "`kHz`"].iter().any(|u| message.ends_with(&format!("found {u}"))) {
        return d.help("a unit must follow its number on the same line: `5 ms`");
    }
    d
}

fn found_at(line: &str, lc: pest::error::LineColLocation) -> String {
    let col = match lc {
        pest::error::LineColLocation::Pos((_, c)) | pest::error::LineColLocation::Span((_, c), _) => c,
    };
    match line.chars().nth(col - 1) {
        None | Some('\n') | Some('\r') => "end of line".to_string(),
        Some(c) if c.is_alphanumeric() || c == '_' => {
            let word: String = line.chars().skip(col - 1).take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            format!("`{word}`")
        }
        // Invisible or look-alike characters (a zero-width space pasted from a web page, a
        // no-break space, a control character) are named by their code point.
        Some(c) if c.is_control() || c.is_whitespace() || unicode_width::UnicodeWidthChar::width(c) == Some(0) => {
            format!("the invisible character U+{:04X}", c as u32)
        }
        Some(c) if !c.is_ascii() => format!("`{c}` (U+{:04X})", c as u32),
        Some(c) => format!("`{c}`"),
    }
}

fn join_or(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// What a rule means to a user, for "expected …" messages; `None` hides helper rules.
fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::EOI => "end of file",
        Rule::ident | Rule::name => "a name",
        Rule::expr | Rule::arg | Rule::named_arg => "an expression",
        Rule::endpoint => "a connection endpoint",
        Rule::string | Rule::str_inner => "a string",
        Rule::number | Rule::quantity => "a number",
        Rule::unit => "a unit (s, ms, us, Hz, kHz)",
        Rule::props | Rule::block => "`{`",
        Rule::prop => "a property `name = value`",
        Rule::call_args => "`(`",
        Rule::size => "`[size]`",
        Rule::range => "a range `a..b`",
        Rule::tparam => "a template parameter",
        Rule::op_or
        | Rule::op_and
        | Rule::op_eq
        | Rule::op_ne
        | Rule::op_lt
        | Rule::op_le
        | Rule::op_gt
        | Rule::op_ge
        | Rule::op_add
        | Rule::op_sub
        | Rule::op_mul
        | Rule::op_div
        | Rule::op_rem
        | Rule::op_pow => "an operator",
        Rule::model_decl
        | Rule::use_decl
        | Rule::table_decl
        | Rule::dataset_decl
        | Rule::const_decl
        | Rule::param_decl
        | Rule::fn_decl
        | Rule::template_decl
        | Rule::group_decl
        | Rule::ensemble_decl
        | Rule::node_decl
        | Rule::population_decl
        | Rule::synapses_decl
        | Rule::input_decl
        | Rule::output_decl
        | Rule::net_decl
        | Rule::probe_decl
        | Rule::train_decl
        | Rule::conn_decl
        | Rule::for_stmt
        | Rule::if_stmt => "a declaration",
        Rule::kw_in => "`in`",
        Rule::arrow => "`->`",
        Rule::kw_then => "`then`",
        Rule::kw_else => "`else`",
        _ => return None,
    })
}
