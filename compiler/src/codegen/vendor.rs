//! The runtime crates, shipped inside the compiler, so that a crate generated outside
//! this workspace builds there: `snnc compile --out ../my_controller/net` writes
//! `net/vendor/snnc-runtime/` (and `snnc-ros2/`, the optional node) next to the network
//! and depends on them by path. Neither crate is on a registry, and a copy of the exact
//! sources this compiler generated code against cannot drift from it.
//!
//! The sources are the workspace's own files (`include_str!`; a test keeps the lists
//! equal to the folders). Their manifests inherit from the workspace (`version.workspace
//! = true`, `libm.workspace = true`); [`manifest`] resolves those against the workspace
//! manifest, so the vendored crates name the same versions and features.

use crate::diag::Diagnostic;
use std::path::{Path, PathBuf};

/// One vendored crate: its package name, manifest and sources (path inside the crate).
pub struct Vendored {
    pub name: &'static str,
    pub manifest: &'static str,
    pub files: &'static [(&'static str, &'static str)],
}

macro_rules! sources {
    ($root:literal: $($file:literal),* $(,)?) => {
        &[$(($file, include_str!(concat!("../../../", $root, "/", $file)))),*]
    };
}

const WORKSPACE_MANIFEST: &str = include_str!("../../../Cargo.toml");

/// The runtime, then the ROS 2 node crate (which depends on it).
pub const CRATES: &[Vendored] = &[
    Vendored {
        name: "snnc-runtime",
        manifest: include_str!("../../../runtime/Cargo.toml"),
        files: sources!("runtime":
            "src/blob.rs", "src/decode.rs", "src/files.rs", "src/filters.rs", "src/lanes.rs", "src/lib.rs", "src/lif.rs",
            "src/model.rs", "src/real.rs", "src/replay.rs", "src/spikes.rs", "src/synapse.rs", "src/zeroed.rs",
        ),
    },
    Vendored {
        name: "snnc-ros2",
        manifest: include_str!("../../../runtime/ros2/Cargo.toml"),
        files: sources!("runtime/ros2":
            "src/binding.rs", "src/config.rs", "src/dds.rs", "src/guard.rs", "src/lib.rs", "src/msg.rs",
            "src/netns.rs", "src/node.rs", "src/robot.rs", "src/stats.rs", "src/testmodel.rs",
        ),
    },
];

/// The folder, inside a generated crate, that holds the vendored crates.
pub const DIR: &str = "vendor";

/// Write every vendored crate into `<crate_dir>/vendor/<name>/`; returns the files.
pub fn write(
    crate_dir: &Path,
    mut write: impl FnMut(&Path, &[u8]) -> Result<(), Diagnostic>,
) -> Result<Vec<PathBuf>, Diagnostic> {
    let mut files = Vec::new();
    for krate in CRATES {
        let dir = crate_dir.join(DIR).join(krate.name);
        let manifest = manifest(krate)?;
        files.push(dir.join("Cargo.toml"));
        write(files.last().unwrap(), manifest.as_bytes())?;
        for (path, text) in krate.files {
            files.push(dir.join(path));
            write(files.last().unwrap(), text.as_bytes())?;
        }
    }
    Ok(files)
}

/// A vendored crate's manifest, standalone: `*.workspace = true` replaced by the
/// workspace's values, path dependencies on other runtime crates pointed at their
/// vendored siblings, benches and dev-dependencies (not vendored) dropped.
pub fn manifest(krate: &Vendored) -> Result<String, Diagnostic> {
    let internal = |e: String| {
        Diagnostic::error("E0009", format!("internal error: the manifest of `{}` {e}", krate.name))
            .note("this is a bug in snnc; please report it")
    };
    let workspace: toml::Table = WORKSPACE_MANIFEST.parse().map_err(|e| internal(format!("workspace: {e}")))?;
    let ws = workspace.get("workspace").and_then(|w| w.as_table());
    let ws_package = ws.and_then(|w| w.get("package")).and_then(|p| p.as_table());
    let ws_deps = ws.and_then(|w| w.get("dependencies")).and_then(|d| d.as_table());
    let mut m: toml::Table = krate.manifest.parse().map_err(|e| internal(format!("does not parse: {e}")))?;
    m.remove("bench");
    m.remove("dev-dependencies");
    if let Some(toml::Value::Table(package)) = m.get_mut("package") {
        for (key, value) in package.iter_mut() {
            if is_inherited(value) {
                *value = ws_package
                    .and_then(|p| p.get(key))
                    .cloned()
                    .ok_or_else(|| internal(format!("inherits `package.{key}`, which the workspace lacks")))?;
            }
        }
    }
    if let Some(toml::Value::Table(deps)) = m.get_mut("dependencies") {
        for (name, dep) in deps.iter_mut() {
            if !is_inherited(dep) {
                continue;
            }
            let mut resolved = match ws_deps.and_then(|d| d.get(name)) {
                Some(toml::Value::String(version)) => {
                    toml::Table::from_iter([("version".into(), version.clone().into())])
                }
                Some(toml::Value::Table(t)) => t.clone(),
                _ => return Err(internal(format!("inherits dependency `{name}`, which the workspace lacks"))),
            };
            if resolved.remove("path").is_some() {
                resolved.insert("path".into(), format!("../{name}").into());
            }
            let toml::Value::Table(local) = dep else { unreachable!("is_inherited checks for a table") };
            for (key, value) in local.iter().filter(|(k, _)| *k != "workspace") {
                match (key.as_str(), resolved.get_mut(key), value) {
                    ("features", Some(toml::Value::Array(all)), toml::Value::Array(more)) => {
                        all.extend(more.iter().filter(|f| !all.contains(f)).cloned().collect::<Vec<_>>())
                    }
                    _ => {
                        resolved.insert(key.clone(), value.clone());
                    }
                }
            }
            *dep = toml::Value::Table(resolved);
        }
    }
    let body = toml::to_string(&m).map_err(|e| internal(format!("does not serialise: {e}")))?;
    Ok(format!(
        "# This file is @generated by snnc {}: a vendored copy of `{}`, so that the crate\n\
         # next to it builds outside the snnc workspace. Do not edit; `snnc compile` rewrites it.\n{body}",
        env!("CARGO_PKG_VERSION"),
        krate.name
    ))
}

fn is_inherited(v: &toml::Value) -> bool {
    v.as_table().and_then(|t| t.get("workspace")).and_then(|w| w.as_bool()) == Some(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn workspace() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
    }

    #[test]
    fn the_lists_are_the_runtime_folders() {
        for (krate, root) in CRATES.iter().zip(["runtime", "runtime/ros2"]) {
            let src = workspace().join(root).join("src");
            let mut on_disk: Vec<String> = std::fs::read_dir(&src)
                .unwrap()
                .map(|e| format!("src/{}", e.unwrap().file_name().to_string_lossy()))
                .collect();
            on_disk.sort();
            let listed: Vec<&str> = krate.files.iter().map(|(p, _)| *p).collect();
            assert_eq!(listed, on_disk, "codegen/vendor.rs must list every file of {root}/src");
            assert!(krate.manifest.contains(&format!("name = \"{}\"", krate.name)));
        }
    }

    #[test]
    fn manifests_stand_alone_with_the_workspace_versions() {
        let runtime: toml::Table = manifest(&CRATES[0]).unwrap().parse().unwrap();
        assert_eq!(runtime["package"]["version"].as_str(), Some(env!("CARGO_PKG_VERSION")));
        assert_eq!(runtime["dependencies"]["libm"]["version"].as_str(), Some("0.2"));
        // Local keys stay (optional), workspace keys arrive (clap's derive feature).
        let clap = &runtime["dependencies"]["clap"];
        assert_eq!(clap["optional"].as_bool(), Some(true));
        assert!(clap["features"].as_array().unwrap().iter().any(|f| f.as_str() == Some("derive")));
        assert!(runtime.get("bench").is_none());
        let ros2: toml::Table = manifest(&CRATES[1]).unwrap().parse().unwrap();
        let dep = &ros2["dependencies"]["snnc-runtime"];
        assert_eq!(dep["path"].as_str(), Some("../snnc-runtime"));
        assert_eq!(dep["features"].as_array().unwrap()[0].as_str(), Some("std"));
        let text = manifest(&CRATES[1]).unwrap();
        assert!(text.starts_with("# This file is @generated"), "{text}");
        assert!(!text.contains("workspace ="), "{text}");
    }
}
