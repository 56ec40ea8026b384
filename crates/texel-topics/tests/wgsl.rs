//! Every WGSL shader the renderer compiles parses and validates with naga,
//! and every `.wgsl` file of the topics and of texel-render's shared code
//! is part of one of them.

use std::path::Path;

// The shaders are compiled from copies without comments (texel-render's build script).
include!("../../texel-render/wgsl_strip.rs");

fn validate(name: &str, source: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| format!("{name}: {}", e.emit_to_string(source)))?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .map_err(|e| format!("{name}: {}", e.emit_to_string(source)))?;
    Ok(())
}

fn wgsl_files(dir: &Path, found: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable source folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            wgsl_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "wgsl") {
            found.push(path);
        }
    }
}

#[test]
fn every_shader_validates_with_naga() {
    let shaders = texel_topics::registry::all_shaders();
    let failures: Vec<String> = shaders.iter().filter_map(|(name, source)| validate(name, source).err()).collect();
    assert!(failures.is_empty(), "invalid WGSL:\n{}", failures.join("\n"));
}

#[test]
fn every_wgsl_file_is_compiled_somewhere() {
    let shaders = texel_topics::registry::all_shaders();
    let mut files = Vec::new();
    let topics = Path::new(env!("CARGO_MANIFEST_DIR"));
    wgsl_files(&topics.join("src"), &mut files);
    let topic_files = files.len();
    wgsl_files(&topics.join("../texel-render/src"), &mut files);
    assert!(
        topic_files >= 6 && files.len() > topic_files + 3,
        "expected the topics' and the shared shaders, found {files:?}"
    );
    for file in files {
        let text = strip_comments(&std::fs::read_to_string(&file).expect("readable shader"));
        assert!(
            shaders.iter().any(|(_, source)| source.contains(text.trim())),
            "{} is not part of any shader in texel_topics::registry::all_shaders(), so nothing validates it",
            file.display()
        );
    }
}
