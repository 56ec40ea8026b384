//! The "How to add a scene" checklist of docs/ARCHITECTURE.md, kept honest:
//! every registered scene has a golden image for each of its golden states,
//! a row in README's Scenes table, and a shader among those naga validates
//! (`tests/wgsl.rs` validates `registry::all_shaders()`).

use std::path::Path;
use texel_topics::registry::{all_shaders, scenes};

fn repository() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

#[test]
fn every_scene_has_its_goldens() {
    let missing: Vec<String> = scenes()
        .flat_map(|entry| {
            entry.goldens.states.iter().map(move |state| texel_topics::registry::golden_path(entry.name, state.name))
        })
        .filter(|file| !file.is_file())
        .map(|file| file.display().to_string())
        .collect();
    assert!(scenes().all(|entry| !entry.goldens.states.is_empty()), "a scene lists no golden states");
    assert!(missing.is_empty(), "goldens missing: {missing:?} (cargo xtask bless, then look at them)");
}

#[test]
fn every_scene_has_a_readme_row() {
    let readme = std::fs::read_to_string(repository().join("README.md")).expect("README.md");
    for entry in scenes() {
        assert!(
            readme.lines().any(|line| line.starts_with(&format!("| `{}` |", entry.name))),
            "README.md's Scenes table has no row `| `{}` | ... |`",
            entry.name
        );
    }
}

#[test]
fn every_scene_shader_is_validated() {
    let shaders = all_shaders();
    for entry in scenes() {
        let source = (entry.shader_source)();
        assert!(source.contains("fn "), "{}'s shader_source is empty", entry.name);
        assert!(
            shaders.iter().any(|(name, checked)| *name == entry.name && checked.as_ref() == source),
            "{}'s shader is not among registry::all_shaders(), so naga does not check it",
            entry.name
        );
    }
}

#[test]
fn the_architecture_notes_exist_and_the_readme_links_them() {
    let notes = std::fs::read_to_string(repository().join("docs/ARCHITECTURE.md")).expect("docs/ARCHITECTURE.md");
    assert!(notes.contains("## How to add a scene"));
    let readme = std::fs::read_to_string(repository().join("README.md")).expect("README.md");
    assert!(readme.contains("docs/ARCHITECTURE.md"), "README.md links docs/ARCHITECTURE.md");
}
