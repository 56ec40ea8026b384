// The WGSL files of a crate's `src/`, copied into OUT_DIR/wgsl without their
// comments: the site ships every shader as text in its wasm, and the
// comments are for the people reading the repository (about half the
// shaders' compressed size). Line numbers stay as they are, so a shader
// error names the same line as the file. Shared by texel-render's and
// texel-topics' build.rs (`include!`); `texel_render::wgsl!` reads the copies.

use std::path::Path;

include!("wgsl_strip.rs");

fn copy_wgsl(from: &Path, to: &Path) -> std::io::Result<()> {
    for entry in std::fs::read_dir(from)? {
        let path = entry?.path();
        let target = to.join(path.file_name().unwrap_or_default());
        if path.is_dir() {
            copy_wgsl(&path, &target)?;
        } else if path.extension().is_some_and(|ext| ext == "wgsl") {
            println!("cargo:rerun-if-changed={}", path.display());
            std::fs::create_dir_all(to)?;
            std::fs::write(&target, strip_comments(&std::fs::read_to_string(&path)?))?;
        }
    }
    Ok(())
}

fn main() -> std::io::Result<()> {
    let out = std::env::var("OUT_DIR").map_err(std::io::Error::other)?;
    println!("cargo:rerun-if-changed=src");
    copy_wgsl(Path::new("src"), &Path::new(&out).join("wgsl"))
}
