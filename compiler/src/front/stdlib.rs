//! The standard templates, shipped inside the compiler so that a model anywhere (not
//! just in this checkout) can `use "std/oscillator.snn"`. The files live in
//! `compiler/std/`; a test keeps this list equal to that folder.

/// The prefix of a `use` path that names a standard template.
pub const PREFIX: &str = "std/";

/// `(file name, text)` of every standard template.
pub const TEMPLATES: &[(&str, &str)] = &[
    ("contact.snn", include_str!("../../std/contact.snn")),
    ("integrator.snn", include_str!("../../std/integrator.snn")),
    ("oscillator.snn", include_str!("../../std/oscillator.snn")),
    ("pi_controller.snn", include_str!("../../std/pi_controller.snn")),
    ("primitives.snn", include_str!("../../std/primitives.snn")),
];

/// The text of the standard template `name` (`oscillator.snn`).
pub fn get(name: &str) -> Option<&'static str> {
    TEMPLATES.iter().find(|(n, _)| *n == name).map(|(_, text)| *text)
}

/// The names a `use "std/…"` may give, for a help line.
pub fn names() -> String {
    TEMPLATES.iter().map(|(n, _)| format!("`{PREFIX}{n}`")).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_list_is_the_std_folder() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("std");
        let mut on_disk: Vec<(String, String)> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "snn"))
            .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read_to_string(&p).unwrap()))
            .collect();
        on_disk.sort();
        let listed: Vec<(String, String)> = TEMPLATES.iter().map(|(n, t)| (n.to_string(), t.to_string())).collect();
        assert_eq!(listed, on_disk, "compiler/src/front/stdlib.rs must list every file of compiler/std/");
    }

    #[test]
    fn lookup() {
        assert!(get("oscillator.snn").unwrap().contains("template"));
        assert!(get("nope.snn").is_none());
        assert!(names().contains("`std/primitives.snn`"));
    }
}
