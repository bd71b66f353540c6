//! The Rust identifiers the generated crate derives from model names (inputs, outputs,
//! table rows, parameters, probes). Here, below the code generator, so that the checks
//! that make them unique run at `check` time: `compile` must never write a crate that
//! rustc then rejects for a duplicate name.

/// A model path or row name as a Rust identifier: lower case, runs of other characters
/// as one `_`, `x_` before a leading digit, `_` after a keyword (`type` → `type_`).
pub fn rust_ident(path: &str) -> String {
    let mut s: String =
        path.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    let s = s.trim_matches('_').to_string();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        format!("x_{s}")
    } else if syn::parse_str::<syn::Ident>(&s).is_err() {
        format!("{s}_")
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::rust_ident;

    #[test]
    fn names_become_identifiers() {
        assert_eq!(rust_ident("Right_Hand_Thumb_Flexion"), "right_hand_thumb_flexion");
        assert_eq!(rust_ident("a-b"), rust_ident("a_b"));
        assert_eq!(rust_ident("A b"), "a_b");
        assert_eq!(rust_ident("2nd"), "x_2nd");
        assert_eq!(rust_ident("type"), "type_");
        assert_eq!(rust_ident("--"), "x_");
    }
}
