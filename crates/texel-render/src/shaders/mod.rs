//! WGSL sources. Lit scenes share `lighting.wgsl` (the book's
//! LightingUtil.hlsl) and `sampling.wgsl` (D3D12 sampler semantics),
//! prepended to their own `shader.wgsl`. Which complete shaders exist is the
//! registry's to say (`registry::all_shaders`).

pub const LIGHTING: &str = include_str!("lighting.wgsl");
/// D3D12 sampling on every backend (BORDER, MIRROR_ONCE, MipLODBias emulated).
pub const SAMPLING: &str = include_str!("sampling.wgsl");
pub const DISPLAY_BLIT: &str = include_str!("display_blit.wgsl");
/// The texel inspector's words, for each scene's `fs_inspect`.
pub const INSPECT: &str = include_str!("inspect.wgsl");
/// The book's Default.hlsl of chapter 9: prepend [`LIGHTING`] with [`lit`].
pub const DEFAULT: &str = include_str!("default.wgsl");

/// A lit scene's full shader: the shared lighting and sampling code, then its own.
pub fn lit(scene_source: &str) -> String {
    format!("{LIGHTING}\n{SAMPLING}\n{INSPECT}\n{scene_source}")
}

/// An unlit scene's shader: the sampling code, then its own.
pub fn sampled(scene_source: &str) -> String {
    format!("{SAMPLING}\n{INSPECT}\n{scene_source}")
}
