//! Decoding one surface to RGBA8 or RGBA32F.
//!
//! Channel mapping (what D3D's sampler returns for a missing channel: 0 for
//! colour, 1 for alpha):
//!
//! | format | decoded as |
//! |---|---|
//! | RGBA / BGRA / BGRX / 565 / 5551 / 4444 / 10-10-10-2 | (r, g, b, a); X and missing alpha read 1 |
//! | R8, R16, R1, BC4 | (r, 0, 0, 1) |
//! | R8G8, R16G16, BC5 | (r, g, 0, 1) |
//! | A8 | (0, 0, 0, a) |
//! | legacy luminance L8, L16, A8L8, A4L4 | (l, l, l, a), a = 1 without alpha |
//! | legacy RXGB (BC3 with red in alpha) | (a, g, b, 1) |
//! | SNORM formats | v in [-1, 1] shown as (v + 1) / 2, so a missing colour channel (0) reads 0.5 |
//! | BC6H, *_FLOAT, R11G11B10, R9G9B9E5, XR_BIAS | RGBA32F, missing alpha 1 |
//! | sRGB formats | the stored (sRGB-encoded) bytes, `srgb: true` |
//! | DXT2 / DXT4 (premultiplied) | the stored values, not un-premultiplied |
//!
//! BC1-BC7 decode with `bcdec_rs` (spec-exact: BC2/BC3 colour is always
//! four-colour); everything else with the `dds` crate, except legacy bit
//! masks it does not list and luminance, which are decoded here.

use crate::d3d12_sampler::{Level, Texture2d};
use crate::image::{RgbaImage, srgb};

use super::error::{DdsError, Part};
use super::format::{BcFormat, Codec, Mask};
use super::limits::{div_ceil, mul, to_usize};
use super::read::{DdsFile, TextureKind};

/// One decoded 2D surface, row-major, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct DecodedImage {
    pub width: u32,
    pub height: u32,
    pub pixels: DecodedPixels,
}

/// The texels of a [`DecodedImage`], 4 values each.
#[derive(Clone, Debug, PartialEq)]
pub enum DecodedPixels {
    /// UNORM and SNORM formats. `srgb`: the bytes are sRGB-encoded (`*_SRGB`).
    Rgba8 { srgb: bool, pixels: Vec<u8> },
    /// BC6H and float formats, linear light, unclamped.
    RgbaF32 { pixels: Vec<f32> },
}

impl DecodedImage {
    /// An 8-bit image for PNG output and previews: RGBA8 as stored; floats
    /// times `2^exposure`, clamped and sRGB-encoded (alpha linear).
    pub fn to_rgba_image(&self, exposure: f32) -> Result<RgbaImage, DdsError> {
        let pixels = match &self.pixels {
            DecodedPixels::Rgba8 { pixels, .. } => pixels.clone(),
            DecodedPixels::RgbaF32 { pixels } => {
                let scale = exposure.exp2();
                pixels
                    .chunks_exact(4)
                    .flat_map(|px| {
                        let colour = |v: f32| srgb::linear_to_byte(if v.is_finite() { v * scale } else { 0.0 });
                        let alpha = (px[3].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
                        [colour(px[0]), colour(px[1]), colour(px[2]), alpha]
                    })
                    .collect()
            }
        };
        RgbaImage::from_pixels(self.width, self.height, pixels)
            .map_err(|e| DdsError::Decode { format: "the decoded image".into(), reason: e.to_string() })
    }
}

impl DdsFile {
    /// Decodes depth slice `slice` (0 unless a volume) of mip `mip` of array
    /// layer `layer`, cube face `face` (0 unless a cube map).
    pub fn decode(&self, layer: u32, face: u32, mip: u32, slice: u32) -> Result<DecodedImage, DdsError> {
        let layout = self.layout();
        let format = &layout.format;
        let level = self.surface_bytes(layer, face, mip)?;
        let (width, height, depth) = layout.mip_size(mip);
        if slice >= depth {
            return Err(DdsError::OutOfRange { what: Part::DepthSlice, index: slice, count: depth });
        }
        let slice_bytes = format.storage.surface_bytes(width, height)?;
        let start = to_usize(mul(slice_bytes, u64::from(slice), "a slice offset")?)?;
        let end =
            start.checked_add(to_usize(slice_bytes)?).ok_or(DdsError::TooLargeForMemory { bytes: slice_bytes })?;
        let data =
            level.get(start..end).ok_or(DdsError::OutOfRange { what: Part::DepthSlice, index: slice, count: depth })?;
        let texels = to_usize(mul(u64::from(width), u64::from(height), "the texels of a surface")?)?;
        let values = texels.checked_mul(4).ok_or(DdsError::TooLargeForMemory { bytes: u64::MAX })?;

        let pixels = match format.codec {
            Codec::Bc { bc, rxgb } => decode_bc(bc, rxgb, data, width, height, values, format.srgb),
            Codec::Crate { format: crate_format, channels } => {
                let surface = Surface { data, width, height, values };
                decode_with_crate((crate_format, channels), format, &surface)
                    .map_err(|reason| DdsError::Decode { format: format.name.clone(), reason })?
            }
            Codec::Mask(mask) => decode_mask(&mask, data, values),
        };
        Ok(DecodedImage { width, height, pixels })
    }

    /// Every mip of one 2D surface (array `layer`, cube `face`) as the CPU
    /// reference sampler's texture: linear-light RGBA floats (sRGB formats
    /// decoded to linear; UNORM / 255; SNORM as displayed, (v + 1) / 2;
    /// floats as stored).
    pub fn to_texture2d(&self, layer: u32, face: u32) -> Result<Texture2d, DdsError> {
        let layout = self.layout();
        if layout.kind == TextureKind::Volume {
            return Err(DdsError::Decode {
                format: layout.format.name.clone(),
                reason: "a 3D texture has no single 2D mip chain; decode its slices one by one".into(),
            });
        }
        let mut bytes = 0u64;
        for mip in 0..layout.mip_levels {
            let (w, h, _) = layout.mip_size(mip);
            bytes = bytes.saturating_add(u64::from(w) * u64::from(h) * 16);
        }
        if bytes > layout.limits.max_decoded_bytes {
            return Err(DdsError::DecodedTooLarge { bytes, max: layout.limits.max_decoded_bytes });
        }
        let mut levels = Vec::with_capacity(layout.mip_levels as usize);
        for mip in 0..layout.mip_levels {
            let image = self.decode(layer, face, mip, 0)?;
            let texels: Vec<[f32; 4]> = match &image.pixels {
                DecodedPixels::Rgba8 { srgb: true, pixels } => pixels
                    .chunks_exact(4)
                    .map(|p| {
                        [
                            srgb::byte_to_linear(p[0]),
                            srgb::byte_to_linear(p[1]),
                            srgb::byte_to_linear(p[2]),
                            f32::from(p[3]) / 255.0,
                        ]
                    })
                    .collect(),
                DecodedPixels::Rgba8 { srgb: false, pixels } => {
                    pixels.chunks_exact(4).map(|p| [0, 1, 2, 3].map(|c| f32::from(p[c]) / 255.0)).collect()
                }
                DecodedPixels::RgbaF32 { pixels } => pixels.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect(),
            };
            let level = Level::new(image.width, image.height, texels)
                .map_err(|e| DdsError::Decode { format: layout.format.name.clone(), reason: e.to_string() })?;
            levels.push(level);
        }
        Texture2d::new(levels)
            .map_err(|e| DdsError::Decode { format: layout.format.name.clone(), reason: e.to_string() })
    }
}

/// SNORM8 bits to the displayed UNORM8 value of (v + 1) / 2, as the `dds`
/// crate maps it (-128 and -127 are both -1).
pub(crate) fn snorm8_to_unorm8(bits: u8) -> u8 {
    let norm = (i16::from(bits as i8).max(-127) + 127) as u16; // 0..=254
    ((norm * 258 + 2) >> 8) as u8
}

/// Decodes a BC surface block by block; edge blocks are clipped to the
/// surface (sizes that are not multiples of 4).
fn decode_bc(
    bc: BcFormat,
    rxgb: bool,
    data: &[u8],
    width: u32,
    height: u32,
    values: usize,
    srgb: bool,
) -> DecodedPixels {
    let block_bytes = bc.bytes_per_block() as usize;
    let blocks_x = div_ceil(u64::from(width), 4) as usize;
    let (w, h) = (width as usize, height as usize);
    let is_float = matches!(bc, BcFormat::Bc6hUfloat | BcFormat::Bc6hSfloat);
    let mut bytes_out = if is_float { Vec::new() } else { vec![0u8; values] };
    let mut floats_out = if is_float { vec![0f32; values] } else { Vec::new() };
    for (index, block) in data.chunks_exact(block_bytes).enumerate() {
        let (bx, by) = ((index % blocks_x.max(1)) * 4, (index / blocks_x.max(1)) * 4);
        if is_float {
            let mut rgb = [0f32; 48];
            bcdec_rs::bc6h_float(block, &mut rgb, 12, bc == BcFormat::Bc6hSfloat);
            for_each_texel(bx, by, w, h, |texel, out| {
                let p = &rgb[texel * 3..texel * 3 + 3];
                if let Some(dst) = floats_out.get_mut(out * 4..out * 4 + 4) {
                    dst.copy_from_slice(&[p[0], p[1], p[2], 1.0]);
                }
            });
            continue;
        }
        let mut rgba = [0u8; 64];
        match bc {
            BcFormat::Bc1 => bcdec_rs::bc1(block, &mut rgba, 16),
            BcFormat::Bc2 => bcdec_rs::bc2(block, &mut rgba, 16),
            BcFormat::Bc3 => bcdec_rs::bc3(block, &mut rgba, 16),
            BcFormat::Bc7 => bcdec_rs::bc7(block, &mut rgba, 16),
            BcFormat::Bc4Unorm | BcFormat::Bc4Snorm => {
                let signed = bc == BcFormat::Bc4Snorm;
                let mut red = [0u8; 16];
                bcdec_rs::bc4(block, &mut red, 4, signed);
                for (texel, &r) in red.iter().enumerate() {
                    let px = if signed { [snorm8_to_unorm8(r), 128, 128, 255] } else { [r, 0, 0, 255] };
                    rgba[texel * 4..texel * 4 + 4].copy_from_slice(&px);
                }
            }
            BcFormat::Bc5Unorm | BcFormat::Bc5Snorm => {
                let signed = bc == BcFormat::Bc5Snorm;
                let mut rg = [0u8; 32];
                bcdec_rs::bc5(block, &mut rg, 8, signed);
                for texel in 0..16 {
                    let (r, g) = (rg[texel * 2], rg[texel * 2 + 1]);
                    let px = if signed { [snorm8_to_unorm8(r), snorm8_to_unorm8(g), 128, 255] } else { [r, g, 0, 255] };
                    rgba[texel * 4..texel * 4 + 4].copy_from_slice(&px);
                }
            }
            BcFormat::Bc6hUfloat | BcFormat::Bc6hSfloat => {}
        }
        if rxgb {
            for px in rgba.chunks_exact_mut(4) {
                px[0] = px[3];
                px[3] = 255;
            }
        }
        for_each_texel(bx, by, w, h, |texel, out| {
            if let Some(dst) = bytes_out.get_mut(out * 4..out * 4 + 4) {
                dst.copy_from_slice(&rgba[texel * 4..texel * 4 + 4]);
            }
        });
    }
    if is_float {
        DecodedPixels::RgbaF32 { pixels: floats_out }
    } else {
        DecodedPixels::Rgba8 { srgb, pixels: bytes_out }
    }
}

/// Calls `f(texel in block 0..16, texel index in the surface)` for the texels
/// of the 4 x 4 block at (`bx`, `by`) that lie inside the `w x h` surface.
fn for_each_texel(bx: usize, by: usize, w: usize, h: usize, mut f: impl FnMut(usize, usize)) {
    for y in 0..4 {
        for x in 0..4 {
            let (px, py) = (bx + x, by + y);
            if px < w && py < h {
                f(y * 4 + x, py * w + px);
            }
        }
    }
}

/// One surface's bytes and what they decode to: `values` = 4 per texel.
struct Surface<'a> {
    data: &'a [u8],
    width: u32,
    height: u32,
    values: usize,
}

/// A surface through the `dds` crate's decoder (`format`'s float, SNORM and sRGB say what to).
fn decode_with_crate(
    (crate_format, channels): (dds::Format, dds::Channels),
    format: &super::format::FormatDesc,
    surface: &Surface<'_>,
) -> Result<DecodedPixels, String> {
    let Surface { data, width, height, values } = *surface;
    let (float, snorm, srgb) = (format.float, format.snorm, format.srgb);
    let format = crate_format;
    let size = dds::Size::new(width, height);
    let options = dds::DecodeOptions::default();
    let mut reader = data;
    if float {
        let mut pixels = vec![0f32; values];
        let view = dds::ImageViewMut::new(bytemuck::cast_slice_mut(&mut pixels), size, dds::ColorFormat::RGBA_F32)
            .ok_or("the output buffer does not match the surface size")?;
        dds::decode(&mut reader, view, format, &options).map_err(|e| e.to_string())?;
        fix_channels(&mut pixels, channels, 0.0, 0.5, 1.0, snorm);
        Ok(DecodedPixels::RgbaF32 { pixels })
    } else {
        let mut pixels = vec![0u8; values];
        let view = dds::ImageViewMut::new(&mut pixels, size, dds::ColorFormat::RGBA_U8)
            .ok_or("the output buffer does not match the surface size")?;
        dds::decode(&mut reader, view, format, &options).map_err(|e| e.to_string())?;
        fix_channels(&mut pixels, channels, 0, 128, 255, snorm);
        Ok(DecodedPixels::Rgba8 { srgb, pixels })
    }
}

/// The `dds` crate expands grey to (v, v, v, 1); D3D reads an R-only format
/// as (r, 0, 0, 1) and A8 as (0, 0, 0, a).
fn fix_channels<T: Copy>(pixels: &mut [T], channels: dds::Channels, zero: T, half: T, one: T, snorm: bool) {
    let missing = if snorm { half } else { zero };
    match channels {
        dds::Channels::Grayscale => pixels.chunks_exact_mut(4).for_each(|px| {
            px[1] = missing;
            px[2] = missing;
            px[3] = one;
        }),
        dds::Channels::Alpha => pixels.chunks_exact_mut(4).for_each(|px| {
            px[0] = zero;
            px[1] = zero;
            px[2] = zero;
        }),
        _ => {}
    }
}

fn decode_mask(mask: &Mask, data: &[u8], values: usize) -> DecodedPixels {
    let mut pixels = vec![0u8; values];
    let step = mask.bytes_per_texel.max(1) as usize;
    for (texel, out) in data.chunks_exact(step).zip(pixels.chunks_exact_mut(4)) {
        let bits = texel.iter().enumerate().fold(0u32, |acc, (i, &b)| acc | (u32::from(b) << (8 * i)));
        let channel = |m: u32, default: u8| {
            if m == 0 {
                return default;
            }
            let shift = m.trailing_zeros();
            let max = u64::from(m >> shift);
            let value = u64::from((bits & m) >> shift);
            ((value * 255 + max / 2) / max.max(1)).min(255) as u8
        };
        let [r, g, b, a] = mask.masks;
        let alpha = channel(a, 255);
        if mask.luminance {
            let l = channel(r, 0);
            out.copy_from_slice(&[l, l, l, alpha]);
        } else {
            out.copy_from_slice(&[channel(r, 0), channel(g, 0), channel(b, 0), alpha]);
        }
    }
    DecodedPixels::Rgba8 { srgb: false, pixels }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A BC3 block whose colour endpoints have color0 <= color1. BC3 colour is
    /// always four-colour (D3D spec); the `dds` crate 0.2 decodes it as BC1's
    /// three-colour mode (index 3 = black), which is wrong.
    #[test]
    fn bc3_with_color0_not_greater_than_color1_is_four_colour() {
        let c0: u16 = 0x001F; // pure blue (565)
        let c1: u16 = 0xF800; // pure red, numerically larger: c0 <= c1
        let mut block = [0u8; 16];
        block[0] = 255; // alpha0
        block[1] = 255; // alpha1: every alpha index gives 255
        block[8..10].copy_from_slice(&c0.to_le_bytes());
        block[10..12].copy_from_slice(&c1.to_le_bytes());
        block[12..16].copy_from_slice(&[0xFF; 4]); // every texel uses index 3
        let pixels = match decode_bc(BcFormat::Bc3, false, &block, 4, 4, 64, false) {
            DecodedPixels::Rgba8 { pixels, .. } => pixels,
            DecodedPixels::RgbaF32 { .. } => unreachable!("BC3 decodes to RGBA8"),
        };
        // Index 3 is 1/3 color0 + 2/3 color1 = (170, 0, 85), opaque; three-colour
        // mode would give transparent black (0, 0, 0, 0) or opaque black.
        for px in pixels.chunks_exact(4) {
            assert_eq!(px, [170, 0, 85, 255]);
        }
        // BC1 with the same endpoints *is* three-colour: index 3 is transparent black.
        let pixels = match decode_bc(BcFormat::Bc1, false, &block[8..], 4, 4, 64, false) {
            DecodedPixels::Rgba8 { pixels, .. } => pixels,
            DecodedPixels::RgbaF32 { .. } => unreachable!("BC1 decodes to RGBA8"),
        };
        assert_eq!(&pixels[..4], [0, 0, 0, 0]);
    }

    #[test]
    fn snorm_maps_like_the_dds_crate() {
        assert_eq!(snorm8_to_unorm8(0), 128);
        assert_eq!(snorm8_to_unorm8(127), 255);
        assert_eq!(snorm8_to_unorm8(0x81), 0); // -127
        assert_eq!(snorm8_to_unorm8(0x80), 0); // -128 is -1 too
    }

    #[test]
    fn edge_blocks_are_clipped() {
        // A 5 x 2 BC1 surface: two blocks in a row, only the first texel column of the second used.
        let mut data = [0u8; 16];
        data[0..2].copy_from_slice(&0xFFFFu16.to_le_bytes()); // white, c0 > c1 = 0
        data[8..10].copy_from_slice(&0xFFFFu16.to_le_bytes());
        let DecodedPixels::Rgba8 { pixels, .. } = decode_bc(BcFormat::Bc1, false, &data, 5, 2, 40, false) else {
            unreachable!("BC1 decodes to RGBA8")
        };
        assert_eq!(pixels.len(), 40);
        assert!(pixels.chunks_exact(4).all(|p| p == [255, 255, 255, 255]));
    }

    #[test]
    fn masks_decode_luminance_and_odd_layouts() {
        let a8l8 = Mask { bytes_per_texel: 2, masks: [0xFF, 0, 0, 0xFF00], luminance: true };
        let DecodedPixels::Rgba8 { pixels, .. } = decode_mask(&a8l8, &[0x40, 0x80], 4) else { unreachable!() };
        assert_eq!(pixels, [0x40, 0x40, 0x40, 0x80]);
        let x1r5g5b5 = Mask { bytes_per_texel: 2, masks: [0x7C00, 0x3E0, 0x1F, 0], luminance: false };
        let DecodedPixels::Rgba8 { pixels, .. } = decode_mask(&x1r5g5b5, &0x7C1Fu16.to_le_bytes(), 4) else {
            unreachable!()
        };
        assert_eq!(pixels, [255, 0, 255, 255]);
    }
}
