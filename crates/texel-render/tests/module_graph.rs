//! texel-render's modules form no cycle (docs/ARCHITECTURE.md, "Module
//! order"): every `crate::...` path in a module's files is an arrow to that
//! module, and the arrows must admit an order. Scene-facing types
//! (`scene.rs`) name no scene, and only the registry knows the scenes.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable source folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

/// The module a source file belongs to: `lit`, `probe`, `scenes::normal_map`, ...
fn module_of(src: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(src).expect("inside src");
    let parts: Vec<String> = relative.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_owned()).collect();
    match parts.as_slice() {
        [one] => one.clone(),
        [first, second, ..] if first == "scenes" && second != "mod" => format!("scenes::{second}"),
        [first, ..] => first.clone(),
        [] => String::new(),
    }
}

/// Every `crate::a` or `crate::scenes::b` path in `text` (comments included:
/// a doc link is a dependency a reader follows too), as module names.
fn references(text: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let mut rest = text;
    while let Some(at) = rest.find("crate::") {
        rest = &rest[at + "crate::".len()..];
        let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
        if name == "scenes" {
            let after = &rest["scenes".len()..];
            let sub: String = after
                .strip_prefix("::")
                .unwrap_or("")
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            found.insert(if sub.is_empty() { name } else { format!("scenes::{sub}") });
        } else if !name.is_empty() {
            found.insert(name);
        }
    }
    found
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in files {
        let module = module_of(&src, &file);
        if module == "lib" {
            continue;
        }
        let text = std::fs::read_to_string(&file).expect("readable source");
        let refs = graph.entry(module.clone()).or_default();
        refs.extend(references(&text).into_iter().filter(|r| *r != module && !r.starts_with(&format!("{module}::"))));
    }
    // `scenes/mod.rs` declares every scene module: `use crate::scenes;` then
    // `scenes::crate_box::ENTRY` reaches a scene through it.
    let scenes: Vec<String> = graph.keys().filter(|m| m.starts_with("scenes::")).cloned().collect();
    graph.entry("scenes".to_owned()).or_default().extend(scenes);
    graph
}

#[test]
fn modules_form_no_cycle() {
    let graph = graph();
    // Kahn's algorithm: repeatedly take the modules whose references are all taken.
    let mut order = Vec::new();
    let mut left: BTreeMap<String, BTreeSet<String>> = graph.clone();
    loop {
        let ready: Vec<String> = left
            .iter()
            .filter(|(_, refs)| refs.iter().all(|r| !left.contains_key(r) || order.contains(r)))
            .map(|(m, _)| m.clone())
            .filter(|m| !order.contains(m))
            .collect();
        if ready.is_empty() {
            break;
        }
        for module in ready {
            left.remove(&module);
            order.push(module);
        }
    }
    println!("module order: {}", order.join(" <- "));
    assert!(left.is_empty(), "these modules depend on each other in a cycle: {left:#?}");
}

#[test]
fn only_the_registry_knows_the_scenes() {
    for (module, refs) in graph() {
        if module == "registry" || module == "scenes" || module.starts_with("scenes::") {
            continue;
        }
        let named: Vec<&String> = refs.iter().filter(|r| r.starts_with("scenes")).collect();
        assert!(named.is_empty(), "{module} names scenes {named:?}; only registry.rs may");
    }
}

#[test]
fn scenes_do_not_use_each_other() {
    for (module, refs) in graph() {
        if let Some(scene) = module.strip_prefix("scenes::") {
            let others: Vec<&String> =
                refs.iter().filter(|r| r.starts_with("scenes::") && r.as_str() != module).collect();
            assert!(others.is_empty(), "scene {scene} uses {others:?}: share code through lit_world / gpu instead");
            assert!(!refs.contains("registry"), "scene {scene} uses the registry");
        }
    }
}
