//! Uploading textures. Colour maps go to sRGB formats, data maps to Unorm
//! (learn-wgpu's rule), each with its whole mip chain, through the one
//! uploader in [`crate::gpu`].

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::sampling::SampledTexture;
use texel_core::mip::{ColorSpace, MipChain};

/// A mip chain as a sampled texture: sRGB for colour, Unorm for data.
pub fn upload_mip_chain(
    gpu: &GpuContext,
    label: &str,
    chain: &MipChain,
    space: ColorSpace,
) -> Result<SampledTexture, RenderError> {
    let levels: Vec<(u32, u32, &[u8])> =
        chain.levels.iter().map(|level| (level.width, level.height, level.pixels.as_slice())).collect();
    upload_rgba8_levels(gpu, label, &levels, space == ColorSpace::Srgb)
}

/// RGBA8 levels `(width, height, bytes)`, level 0 first, as a texture the
/// scenes and the probe can sample: `srgb` picks Rgba8UnormSrgb (colour) or
/// Rgba8Unorm (data).
pub fn upload_rgba8_levels(
    gpu: &GpuContext,
    label: &str,
    levels: &[(u32, u32, &[u8])],
    srgb: bool,
) -> Result<SampledTexture, RenderError> {
    let texture = crate::gpu::upload_rgba8_levels(gpu, label, levels, srgb)
        .ok_or_else(|| RenderError::Readback("a texture needs at least one level".to_owned()))?;
    Ok(SampledTexture::new(&texture, label))
}
