//! The house rules of `src/`, read from the sources: no file past 700 lines, Steel only in
//! `lisp_bindings/`, the layers importing only downward, and no import cycle between the
//! modules of one folder.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const MAX_LINES: usize = 700;

/// The layers, lowest first: a module may import from its own layer and those before it.
const LAYERS: &[&[&str]] = &[
    &["panics", "examples", "memory"],
    &["geometry"],
    &["robot"],
    &["world"],
    &["physics", "render"],
    &["predicates"],
    &["containers"],
    &["costmap"],
    &["motion"],
    &["designators", "pictures"],
    &["projection"],
    &["bench_scene"],
    &["bench"],
    &["lisp_bindings"],
    &["testing"],
    &["cli"],
];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else {
            out.push(path);
        }
    }
}

/// Every folder under `dir` with Rust files, `dir`'s own subfolders first.
fn folders(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            let has_rust = fs::read_dir(&path)
                .unwrap()
                .any(|e| e.unwrap().path().extension().is_some_and(|x| x == "rs"));
            if has_rust {
                out.push(path.clone());
            }
            folders(&path, out);
        }
    }
}

/// The Rust files of `src/`: path, top-level module, code outside tests.
fn rust_sources() -> Vec<(PathBuf, String, String)> {
    src_files()
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .map(|p| {
            let code = code_outside_tests(&fs::read_to_string(&p).unwrap());
            let m = top_module(&p);
            (p, m, code)
        })
        .collect()
}

fn src_files() -> Vec<PathBuf> {
    let mut out = Vec::new();
    files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut out);
    out.sort();
    out
}

/// The top-level module a file of `src/` belongs to (`src/costmap/map.rs` -> `costmap`).
fn top_module(path: &Path) -> String {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let rel = path.strip_prefix(&src).unwrap();
    let first = rel
        .components()
        .next()
        .unwrap()
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// The source without `#[cfg(test)]` modules (tests may reach anywhere) and comments.
fn code_outside_tests(text: &str) -> String {
    let cut = text.find("#[cfg(test)]").unwrap_or(text.len());
    text[..cut]
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

#[test]
fn no_file_in_src_is_longer_than_700_lines() {
    let long: Vec<String> = src_files()
        .into_iter()
        .filter_map(|p| {
            let n = fs::read_to_string(&p).ok()?.lines().count();
            (n > MAX_LINES).then(|| format!("{} ({n} lines)", p.display()))
        })
        .collect();
    assert!(long.is_empty(), "past {MAX_LINES} lines: {long:#?}");
}

#[test]
fn only_lisp_bindings_and_the_cli_touch_steel() {
    let mut found = Vec::new();
    for (p, m, code) in rust_sources() {
        if m == "lisp_bindings" || m == "cli" || m == "main" {
            continue;
        }
        if code.contains("steel::") || code.contains("use steel") {
            found.push(p.display().to_string());
        }
    }
    assert!(found.is_empty(), "Steel outside lisp_bindings: {found:?}");
}

#[test]
fn every_module_imports_only_from_its_layer_or_below() {
    let mut wrong = Vec::new();
    for (p, m, code) in rust_sources() {
        let Some(own) = layer_of(&m) else {
            continue;
        };
        for (i, _) in code.match_indices("crate::") {
            let name: String = code[i + 7..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if let Some(l) = layer_of(&name) {
                if l > own {
                    wrong.push(format!("{} uses crate::{name}", p.display()));
                }
            }
        }
    }
    wrong.sort();
    wrong.dedup();
    assert!(wrong.is_empty(), "imports pointing up: {wrong:#?}");
}

/// The sibling modules a folder's files name: `super::x`, `crate::folder::x`, or an item
/// the folder's `mod.rs` re-exports from `x`.
fn sibling_imports(dir: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    // `costmap`, or `robot::urdf` for a folder inside another.
    let folder = dir
        .strip_prefix(&src)
        .unwrap()
        .components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect::<Vec<_>>()
        .join("::");
    let mut modules = BTreeSet::new();
    for entry in fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "rs") {
            let stem = p.file_stem().unwrap().to_string_lossy().to_string();
            if stem != "mod" {
                modules.insert(stem);
            }
        }
    }
    // Items `mod.rs` re-exports: `pub use chain::{Chain, ChainState};`.
    let mut reexported: BTreeMap<String, String> = BTreeMap::new();
    if let Ok(m) = fs::read_to_string(dir.join("mod.rs")) {
        for line in m.lines().filter(|l| l.starts_with("pub use ")) {
            let rest = line.trim_start_matches("pub use ").trim_end_matches(';');
            let Some((module, items)) = rest.split_once("::") else {
                continue;
            };
            if !modules.contains(module) {
                continue;
            }
            for item in items.trim_matches(|c| c == '{' || c == '}').split(',') {
                reexported.insert(item.trim().to_string(), module.to_string());
            }
        }
    }
    let mut graph = BTreeMap::new();
    for m in &modules {
        let text = fs::read_to_string(dir.join(format!("{m}.rs"))).unwrap();
        let code = code_outside_tests(&text);
        let mut uses = BTreeSet::new();
        for prefix in ["super::".to_string(), format!("crate::{folder}::")] {
            for (i, _) in code.match_indices(&prefix) {
                let rest = &code[i + prefix.len()..];
                let names: Vec<String> = if let Some(group) = rest.strip_prefix('{') {
                    let end = group.find('}').unwrap_or(group.len());
                    group[..end]
                        .split(',')
                        .map(|s| s.trim().split("::").next().unwrap_or("").to_string())
                        .collect()
                } else {
                    vec![rest
                        .chars()
                        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                        .collect()]
                };
                for n in names {
                    let target = if modules.contains(&n) {
                        Some(n)
                    } else {
                        reexported.get(&n).cloned()
                    };
                    if let Some(t) = target.filter(|t| t != m) {
                        uses.insert(t);
                    }
                }
            }
        }
        graph.insert(m.clone(), uses);
    }
    graph
}

/// A cycle in `graph`, if it has one, as the modules along it.
fn cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == n) {
            let mut c = path[at..].to_vec();
            c.push(n.to_string());
            return Some(c);
        }
        if done.contains(n) {
            return None;
        }
        path.push(n.to_string());
        for next in graph.get(n).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(n.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|n| visit(n, graph, &mut Vec::new(), &mut done))
}

#[test]
fn no_folder_of_src_has_an_import_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut dirs = Vec::new();
    folders(&src, &mut dirs);
    let mut cycles = Vec::new();
    for dir in dirs {
        if let Some(c) = cycle(&sibling_imports(&dir)) {
            cycles.push(format!("{}: {}", dir.display(), c.join(" -> ")));
        }
    }
    assert!(cycles.is_empty(), "import cycles: {cycles:#?}");
}

#[test]
fn the_cycle_check_finds_a_cycle() {
    let graph: BTreeMap<String, BTreeSet<String>> = [
        ("a", vec!["b"]),
        ("b", vec!["c"]),
        ("c", vec!["a"]),
        ("d", vec![]),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.into_iter().map(String::from).collect()))
    .collect();
    assert_eq!(
        cycle(&graph),
        Some(vec!["a".into(), "b".into(), "c".into(), "a".into()])
    );
    let mut acyclic = graph.clone();
    acyclic.get_mut("c").unwrap().clear();
    assert_eq!(cycle(&acyclic), None);
}
