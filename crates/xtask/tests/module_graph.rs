//! No import circles anywhere in the workspace (docs/ARCHITECTURE.md, "Module
//! order"). Each crate's source files make a tree of modules; every
//! `crate::`, `super::` and `self::` path in a module's code (its `use` lines,
//! `{}` groups included, and paths written in place) is an arrow from that
//! module to the module the path names. For every module, the arrows between
//! its children (an arrow from anywhere inside child `a` to anywhere inside
//! child `b`) must admit an order: a child may use its parent and a parent
//! its children, but two siblings never use each other, directly or through
//! a third. Comments and `#[cfg(test)] mod tests { .. }` blocks are left out:
//! a test module may reach anywhere.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type ModulePath = Vec<String>;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn rust_files(dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

/// The module a file of `src/` is: `a/b.rs` and `a/b/mod.rs` are `a::b`;
/// `lib.rs`, `main.rs` and `bin/*.rs` are roots (the empty path).
fn module_of(src: &Path, file: &Path) -> Option<ModulePath> {
    let relative = file.strip_prefix(src).ok()?;
    let mut parts: Vec<String> = relative.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let last = parts.pop()?;
    if parts.first().is_some_and(|p| p == "bin") {
        return Some(Vec::new());
    }
    let stem = last.trim_end_matches(".rs").to_owned();
    if parts.is_empty() && (stem == "lib" || stem == "main") {
        return Some(Vec::new());
    }
    if stem != "mod" {
        parts.push(stem);
    }
    Some(parts)
}

/// `text` without comments and string contents (so a `{` in a string or a
/// path in a doc comment does not count), keeping line structure.
fn code_only(text: &str) -> String {
    let bytes: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let next = bytes.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < bytes.len() && bytes[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < bytes.len() {
                if bytes[i] == '/' && bytes.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if bytes[i] == '*' && bytes.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if bytes[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
        } else if c == 'r' && (next == Some('"') || next == Some('#')) && !ident_char(prev(&bytes, i)) {
            // Raw string r"..." / r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while bytes.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if bytes.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                match bytes.get(j) {
                    None => break,
                    Some('"') if (0..hashes).all(|h| bytes.get(j + 1 + h) == Some(&'#')) => {
                        j += 1 + hashes;
                        break;
                    }
                    Some('\n') => out.push('\n'),
                    _ => {}
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < bytes.len() && bytes[i] != '"' {
                if bytes[i] == '\\' {
                    i += 1;
                } else if bytes[i] == '\n' {
                    out.push('\n');
                }
                i += 1;
            }
            out.push_str("\"\"");
            i += 1;
        } else if c == '\'' {
            // A char literal ('x', '\n', '{') or a lifetime ('a).
            if next == Some('\\') {
                let mut j = i + 2;
                while j < bytes.len() && bytes[j] != '\'' {
                    j += 1;
                }
                out.push_str("' '");
                i = j + 1;
            } else if bytes.get(i + 2) == Some(&'\'') {
                out.push_str("' '");
                i += 3;
            } else {
                out.push(c);
                i += 1;
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn prev(chars: &[char], i: usize) -> char {
    if i == 0 { ' ' } else { chars[i - 1] }
}

fn ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// `code` without `#[cfg(test)] mod name { .. }` blocks.
fn without_test_modules(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        let trimmed = after.trim_start();
        let is_block_mod =
            trimmed.starts_with("mod ") && trimmed.find(['{', ';']).is_some_and(|p| trimmed.as_bytes()[p] == b'{');
        if !is_block_mod {
            rest = after;
            continue;
        }
        let open = after.find('{').unwrap_or(0);
        let mut depth = 0usize;
        let mut end = after.len();
        for (offset, c) in after[open..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + offset + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

/// Reads an identifier at the start of `s`.
fn ident(s: &str) -> &str {
    let end = s.find(|c: char| !ident_char(c)).unwrap_or(s.len());
    &s[..end]
}

/// Expands the path that starts at `s` (just after a `crate`, `super` or
/// `self` keyword's position) into every full path it names: `a::{b, c::d}`
/// gives `a::b` and `a::c::d`. `prefix` is where the path starts from.
fn expand(s: &str, prefix: ModulePath, found: &mut Vec<ModulePath>) {
    let mut path = prefix;
    let mut rest = s;
    while let Some(after) = rest.strip_prefix("::") {
        let after = after.trim_start();
        if let Some(group) = after.strip_prefix('{') {
            let mut depth = 1;
            let mut item_start = 0;
            let mut items = Vec::new();
            for (offset, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            items.push(&group[item_start..offset]);
                            break;
                        }
                    }
                    ',' if depth == 1 => {
                        items.push(&group[item_start..offset]);
                        item_start = offset + 1;
                    }
                    _ => {}
                }
            }
            for item in items {
                let item = item.trim();
                let name = ident(item);
                if name.is_empty() || name == "self" {
                    found.push(path.clone());
                    continue;
                }
                let mut sub = path.clone();
                sub.push(name.to_owned());
                expand(&item[name.len()..], sub, found);
            }
            return;
        }
        let name = ident(after);
        if name.is_empty() || name == "*" {
            break;
        }
        path.push(name.to_owned());
        rest = &after[name.len()..];
    }
    found.push(path);
}

/// Every path in `code` of the module at `here` (`super` is its parent,
/// whether the file is `b.rs` or `b/mod.rs`), as absolute paths (an item's
/// path included; it is cut to a known module later).
fn references(code: &str, here: &ModulePath) -> Vec<ModulePath> {
    let mut found = Vec::new();
    let chars: Vec<(usize, char)> = code.char_indices().collect();
    for (index, &(at, _)) in chars.iter().enumerate() {
        let before = if index == 0 { ' ' } else { chars[index - 1].1 };
        if ident_char(before) || before == ':' {
            continue;
        }
        let rest = &code[at..];
        let word = ident(rest);
        let mut start: ModulePath = match word {
            "crate" => Vec::new(),
            "self" => here.clone(),
            "super" => here[..here.len().saturating_sub(1)].to_vec(),
            _ => continue,
        };
        let mut tail = &rest[word.len()..];
        if !tail.starts_with("::") {
            continue;
        }
        // super::super::...
        while let Some(next) = tail.strip_prefix("::super").filter(|t| !t.starts_with(ident_char)) {
            start.pop();
            tail = next;
        }
        expand(tail, start, &mut found);
    }
    found
}

/// One crate's arrows: module -> modules it names (cut to known modules).
fn crate_graph(src: &Path) -> (BTreeSet<ModulePath>, BTreeMap<ModulePath, BTreeSet<ModulePath>>) {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut modules: BTreeSet<ModulePath> = BTreeSet::new();
    let mut texts = Vec::new();
    for file in files {
        let Some(module) = module_of(src, &file) else { continue };
        let text = std::fs::read_to_string(&file).expect("readable source");
        modules.insert(module.clone());
        texts.push((module, text));
    }
    let mut arrows: BTreeMap<ModulePath, BTreeSet<ModulePath>> = BTreeMap::new();
    for (module, text) in texts {
        let code = without_test_modules(&code_only(&text));
        for path in references(&code, &module) {
            let mut target = path;
            while !target.is_empty() && !modules.contains(&target) {
                target.pop();
            }
            arrows.entry(module.clone()).or_default().insert(target);
        }
    }
    (modules, arrows)
}

/// The sibling circles of one crate, each as `parent: a -> b -> a`.
fn circles(src: &Path) -> Vec<String> {
    let (modules, arrows) = crate_graph(src);
    let mut problems = Vec::new();
    for parent in &modules {
        let depth = parent.len();
        let child_of = |m: &ModulePath| -> Option<String> {
            (m.len() > depth && m[..depth] == parent[..]).then(|| m[depth].clone())
        };
        let mut sibling_arrows: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (from, targets) in &arrows {
            let Some(a) = child_of(from) else { continue };
            for to in targets {
                let Some(b) = child_of(to) else { continue };
                if a != b {
                    sibling_arrows.entry(a.clone()).or_default().insert(b);
                }
            }
        }
        let name = if parent.is_empty() { "crate".to_owned() } else { parent.join("::") };
        for knot in knots(&sibling_arrows) {
            let cycle = find_cycle(&restricted(&sibling_arrows, &knot)).unwrap_or_default();
            problems.push(format!(
                "{}: in {name}: {{{}}} reach each other, e.g. {}",
                src.display(),
                knot.iter().cloned().collect::<Vec<_>>().join(", "),
                cycle.join(" -> ")
            ));
        }
    }
    problems
}

/// Everything `node` reaches in `graph`.
fn reach(node: &str, graph: &BTreeMap<String, BTreeSet<String>>) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![node.to_owned()];
    while let Some(n) = todo.pop() {
        for next in graph.get(&n).into_iter().flatten() {
            if seen.insert(next.clone()) {
                todo.push(next.clone());
            }
        }
    }
    seen
}

/// The groups of nodes that reach each other (strongly connected, more than one).
fn knots(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    let reaches: BTreeMap<&String, BTreeSet<String>> = graph.keys().map(|n| (n, reach(n, graph))).collect();
    let mut groups: Vec<BTreeSet<String>> = Vec::new();
    for (node, reached) in &reaches {
        if groups.iter().any(|g| g.contains(*node)) {
            continue;
        }
        let group: BTreeSet<String> = reached
            .iter()
            .filter(|other| reaches.get(other).is_some_and(|back| back.contains(*node)))
            .cloned()
            .chain(std::iter::once((*node).clone()))
            .collect();
        if group.len() > 1 {
            groups.push(group);
        }
    }
    groups
}

fn restricted(
    graph: &BTreeMap<String, BTreeSet<String>>,
    keep: &BTreeSet<String>,
) -> BTreeMap<String, BTreeSet<String>> {
    graph
        .iter()
        .filter(|(n, _)| keep.contains(*n))
        .map(|(n, to)| (n.clone(), to.intersection(keep).cloned().collect()))
        .collect()
}

/// A cycle in `graph`, if any, as its nodes with the first repeated at the end.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        done: &mut BTreeSet<String>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = stack.iter().position(|n| n == node) {
            let mut cycle = stack[at..].to_vec();
            cycle.push(node.to_owned());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        stack.push(node.to_owned());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, graph, done, stack) {
                return Some(cycle);
            }
        }
        stack.pop();
        done.insert(node.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        if let Some(cycle) = visit(node, graph, &mut done, &mut Vec::new()) {
            return Some(cycle);
        }
    }
    None
}

fn crate_sources() -> Vec<PathBuf> {
    let mut sources: Vec<PathBuf> = std::fs::read_dir(workspace().join("crates"))
        .expect("crates folder")
        .flatten()
        .map(|e| e.path().join("src"))
        .filter(|p| p.is_dir())
        .collect();
    sources.sort();
    sources
}

#[test]
fn no_crate_has_an_import_circle() {
    let sources = crate_sources();
    assert!(sources.len() >= 8, "expected every crate of crates/, found {sources:?}");
    let problems: Vec<String> = sources.iter().flat_map(|src| circles(src)).collect();
    assert!(problems.is_empty(), "modules that use each other (break the circle):\n{}", problems.join("\n"));
}

/// The checker finds what it is meant to find, and nothing it is not.
#[test]
fn the_checker_sees_paths_groups_and_skips_comments_and_tests() {
    let here: ModulePath = vec!["a".into(), "b".into()];
    let code = without_test_modules(&code_only(
        "use crate::x::{y, z::{w, self}};\n// use crate::comment;\nlet s = \"crate::string\";\n\
         fn f() { super::sib::g(); self::child::h(); super::super::top::k(); }\n\
         #[cfg(test)]\nmod tests { use crate::hidden; }\n#[cfg(test)]\nuse crate::kept;\n",
    ));
    let found: BTreeSet<String> = references(&code, &here).iter().map(|p| p.join("::")).collect();
    let expected: BTreeSet<String> = ["x::y", "x::z::w", "x::z", "a::sib::g", "a::b::child::h", "top::k", "kept"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(found, expected);

    let mut graph = BTreeMap::new();
    graph.insert("a".to_owned(), BTreeSet::from(["b".to_owned()]));
    graph.insert("b".to_owned(), BTreeSet::from(["c".to_owned()]));
    assert_eq!(find_cycle(&graph), None);
    graph.insert("c".to_owned(), BTreeSet::from(["a".to_owned()]));
    assert_eq!(find_cycle(&graph), Some(vec!["a".into(), "b".into(), "c".into(), "a".into()]));
}
