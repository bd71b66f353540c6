//! Comments are skipped by the grammar; the formatter recovers them from the text so that
//! `snnc fmt` never loses one. Each comment is reported with its span and whether code
//! precedes it on its line (a trailing comment) or not (a comment on its own line).

use crate::source::{FileId, Span};

#[derive(Debug, Clone)]
pub struct Comment {
    pub text: String,
    pub span: Span,
    /// Code stands before the comment on the same line.
    pub trailing: bool,
}

pub fn collect(file: FileId, text: &str) -> Vec<Comment> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut code_on_line = false;
    while i < b.len() {
        match b[i] {
            b'\n' => {
                code_on_line = false;
                i += 1;
            }
            b'"' => {
                code_on_line = true;
                i += 1;
                while i < b.len() && b[i] != b'"' && b[i] != b'\n' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                let start = i;
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                let end = i.min(b.len());
                out.push(Comment {
                    text: text[start..end].trim_end().to_string(),
                    span: Span::new(file, start, end),
                    trailing: code_on_line,
                });
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let start = i;
                i += 2;
                while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                    i += 1;
                }
                i = (i + 2).min(b.len());
                out.push(Comment {
                    text: text[start..i].to_string(),
                    span: Span::new(file, start, i),
                    trailing: code_on_line,
                });
                code_on_line = true;
            }
            c => {
                if !c.is_ascii_whitespace() {
                    code_on_line = true;
                }
                i += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_line_block_and_trailing_comments_but_not_strings() {
        let src = "// lead\nconst a = 1 // tail\nuse \"x//y\" /* b */\n";
        let c = collect(FileId(0), src);
        let texts: Vec<(&str, bool)> = c.iter().map(|c| (c.text.as_str(), c.trailing)).collect();
        assert_eq!(texts, [("// lead", false), ("// tail", true), ("/* b */", true)]);
    }
}
