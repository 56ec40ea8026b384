//! WGSL sources. Lit scenes share `lighting.wgsl` (the book's
//! LightingUtil.hlsl) and `sampling.wgsl` (D3D12 sampler semantics),
//! prepended to their own `shader.wgsl`. Which complete shaders exist is the
//! registry's to say (`registry::all_shaders`).
//!
//! Each comes through [`crate::wgsl!`]: the file as the build script copied
//! it, without its comments (`wgsl_copies.rs`), so the site ships no comment.

/// A WGSL file of the calling crate's `src/`, by its path from `src/`, as
/// its build script copied it without comments (`include!` of
/// texel-render's `wgsl_copies.rs` in the crate's build.rs).
#[macro_export]
macro_rules! wgsl {
    ($path:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/wgsl/", $path))
    };
}

pub const LIGHTING: &str = crate::wgsl!("shaders/lighting.wgsl");
/// D3D12 sampling on every backend (BORDER, MIRROR_ONCE, MipLODBias emulated).
pub const SAMPLING: &str = crate::wgsl!("shaders/sampling.wgsl");
pub const DISPLAY_BLIT: &str = crate::wgsl!("shaders/display_blit.wgsl");
/// The texel inspector's words, for each scene's `fs_inspect`.
pub const INSPECT: &str = crate::wgsl!("shaders/inspect.wgsl");
/// The book's Default.hlsl of chapter 9: prepend [`LIGHTING`] with [`lit`].
pub const DEFAULT: &str = crate::wgsl!("shaders/default.wgsl");

/// A lit scene's full shader: the shared lighting and sampling code, then its own.
pub fn lit(scene_source: &str) -> String {
    format!("{LIGHTING}\n{SAMPLING}\n{INSPECT}\n{scene_source}")
}

/// An unlit scene's shader: the sampling code, then its own.
pub fn sampled(scene_source: &str) -> String {
    format!("{SAMPLING}\n{INSPECT}\n{scene_source}")
}
