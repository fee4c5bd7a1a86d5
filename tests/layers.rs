//! The layers of `src/` as ARCHITECTURE.md states them, from the code: every module path
//! that a line of code names (`crate::fmi::guard`, `super::model`, `$crate::fmus::...`),
//! comments left out. `cargo test --test layers -- --nocapture` prints the graph.
//!
//! - `model` and `integrator` know nothing of FMI;
//! - `fmi` (the shared layer) names no edition and no model of `fmus`;
//! - `fmi2` and `fmi3` name each other nowhere, nor `fmus`;
//! - no module reaches itself through others (the graph of files has no loop).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The module of a file below `src/`: `fmi/guard.rs` is `fmi::guard`, `fmus/wheelset/mod.rs`
/// is `fmus::wheelset`.
fn module_of(relative: &Path) -> String {
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts.join("::")
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The modules `code` names: after `crate::` the path's segments while they are modules
/// (lower case), resolved against `modules`; after `super::` relative to `parent`.
fn named(code: &str, parent: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    for (prefix, base) in [("crate::", String::new()), ("super::", parent.to_string())] {
        for (at, _) in code.match_indices(prefix) {
            let before = code[..at].chars().last();
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                continue;
            }
            let rest = &code[at + prefix.len()..];
            let mut path = base.clone();
            let mut deepest = None;
            // A group `crate::fmus::{bogie, frame}` names each of its modules.
            if let Some((head, group)) = rest.split_once("::{") {
                let head_path = head.replace(' ', "");
                if !head_path.contains(|c: char| {
                    !(c.is_ascii_lowercase() || c == '_' || c == ':' || c.is_ascii_digit())
                }) {
                    let group = group.split('}').next().unwrap_or("");
                    for name in group
                        .split(',')
                        .map(|n| n.trim().split("::").next().unwrap_or(""))
                    {
                        let full = [base.as_str(), head_path.as_str(), name]
                            .iter()
                            .filter(|p| !p.is_empty())
                            .cloned()
                            .collect::<Vec<_>>()
                            .join("::");
                        if modules.contains(&full) {
                            found.insert(full);
                        }
                    }
                }
            }
            for segment in rest.split("::") {
                let name: String = segment
                    .chars()
                    .take_while(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || *c == '_')
                    .collect();
                if name.is_empty() {
                    break;
                }
                path = if path.is_empty() {
                    name.clone()
                } else {
                    format!("{path}::{name}")
                };
                if modules.contains(&path) {
                    deepest = Some(path.clone());
                }
                if name.len() != segment.len() {
                    break;
                }
            }
            found.extend(deepest);
        }
    }
    found
}

/// Edges `(from, to)` between the modules of `src/`, a module's own parent folders left out.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = vec![];
    files(&src, &mut paths);
    let module = |p: &PathBuf| module_of(p.strip_prefix(&src).unwrap());
    let modules: BTreeSet<String> = paths.iter().map(module).collect();
    let mut edges = BTreeMap::new();
    for path in &paths {
        let from = module(path);
        let is_folder = path.ends_with("mod.rs");
        let parent = if is_folder {
            from.clone()
        } else {
            from.rsplit_once("::")
                .map_or(String::new(), |(p, _)| p.to_string())
        };
        let code: String = std::fs::read_to_string(path)
            .unwrap()
            .lines()
            .filter(|line| !line.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n");
        let to: BTreeSet<String> = named(&code, &parent, &modules)
            .into_iter()
            .filter(|to| *to != from && !from.starts_with(&format!("{to}::")))
            .collect();
        edges.insert(from, to);
    }
    edges
}

fn layer(module: &str) -> &str {
    module.split("::").next().unwrap()
}

#[test]
fn the_layers_import_only_downwards() {
    let edges = graph();
    for (from, to) in &edges {
        println!(
            "{from} -> {}",
            to.iter().cloned().collect::<Vec<_>>().join(", ")
        );
    }
    let forbidden: &[(&str, &[&str])] = &[
        ("model", &["fmi", "fmi2", "fmi3", "fmus"]),
        ("integrator", &["model", "fmi", "fmi2", "fmi3", "fmus"]),
        ("fmi", &["fmi2", "fmi3", "fmus"]),
        ("fmi2", &["fmi3", "fmus"]),
        ("fmi3", &["fmi2", "fmus"]),
    ];
    let mut wrong = vec![];
    for (from, to) in &edges {
        for (lower, above) in forbidden {
            for target in to
                .iter()
                .filter(|t| layer(from) == *lower && above.contains(&layer(t)))
            {
                wrong.push(format!("{from} -> {target}"));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "edges against the layers:\n{}",
        wrong.join("\n")
    );
    assert!(
        edges["fmus::wheelset"].contains("fmi::model"),
        "the scan sees edges"
    );
}

#[test]
fn no_module_reaches_itself() {
    let edges = graph();
    // Depth-first search for a back edge, reporting the loop it closes.
    fn visit<'a>(
        node: &'a str,
        edges: &'a BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
    ) -> Option<Vec<String>> {
        if let Some(start) = path.iter().position(|n| *n == node) {
            let mut cycle: Vec<String> = path[start..].iter().map(|n| n.to_string()).collect();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if !done.insert(node) {
            return None;
        }
        path.push(node);
        for next in edges.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, edges, path, done) {
                return Some(cycle);
            }
        }
        path.pop();
        None
    }
    let mut done = BTreeSet::new();
    for node in edges.keys() {
        if let Some(cycle) = visit(node, &edges, &mut vec![], &mut done) {
            panic!("a loop: {}", cycle.join(" -> "));
        }
    }
}

/// The scan itself: a loop and a forbidden edge are found where they are.
#[test]
fn the_scan_reads_paths_as_modules() {
    let modules: BTreeSet<String> = [
        "fmi",
        "fmi::guard",
        "fmi::icon",
        "fmi2",
        "fmi2::types",
        "fmus::frame",
    ]
    .into_iter()
    .map(String::from)
    .collect();
    let code =
        "use crate::fmi2::types::*; let x = super::guard::no_panic(f); $crate::fmus::frame::X; \
                use crate::fmi::{guard, base}; use crate::fmi::icon::{Shape, SIZE};";
    let found = named(code, "fmi", &modules);
    let expected: BTreeSet<String> = [
        "fmi2::types",
        "fmi::guard",
        "fmus::frame",
        "fmi",
        "fmi::icon",
    ]
    .into_iter()
    .map(String::from)
    .collect();
    assert_eq!(found, expected);
    assert_eq!(
        module_of(Path::new("fmus/wheelset/mod.rs")),
        "fmus::wheelset"
    );
    assert_eq!(module_of(Path::new("fmi/guard.rs")), "fmi::guard");
}
