//! Writing DDS files: legacy or DX10 headers, mip chains, arrays and cube
//! maps, in RGBA8 / BGRA8 or BC1 / BC3 / BC5 / BC7 (encoded on the CPU by
//! `block_compression`).

use std::num::NonZeroU32;

use block_compression::{BC7Settings, CompressionVariant, encode::compress_rgba8};
use dds::header::{Dx9Header, Dx9PixelFormat, Dx10Header, DxgiFormat as CrateDxgi, FourCC, Header};
use serde::{Deserialize, Serialize};

use crate::image::RgbaImage;
use crate::mip::{ColorSpace, MipChain, level_size};

use super::error::DdsError;
use super::limits::{add, max_mip_levels, mul, to_usize};
use super::read::HeaderKind;

/// The formats the writer produces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EncodeFormat {
    /// `R8G8B8A8_UNORM(_SRGB)`; legacy: masks A8B8G8R8.
    Rgba8,
    /// `B8G8R8A8_UNORM(_SRGB)`; legacy: masks A8R8G8B8 (D3D9's favourite).
    Bgra8,
    /// `BC1_UNORM(_SRGB)` / `DXT1`: RGB, 8 bytes a block (alpha is dropped).
    Bc1,
    /// `BC3_UNORM(_SRGB)` / `DXT5`: RGBA, 16 bytes a block.
    Bc3,
    /// `BC5_UNORM` / `ATI2`: two channels (red, green), for normal maps.
    Bc5,
    /// `BC7_UNORM(_SRGB)`: RGBA, 16 bytes a block; DX10 header only.
    Bc7,
}

impl EncodeFormat {
    pub const ALL: [EncodeFormat; 6] = [
        EncodeFormat::Rgba8,
        EncodeFormat::Bgra8,
        EncodeFormat::Bc1,
        EncodeFormat::Bc3,
        EncodeFormat::Bc5,
        EncodeFormat::Bc7,
    ];

    /// The CLI name: "rgba8", "bgra8", "bc1", "bc3", "bc5", "bc7".
    pub fn cli_name(self) -> &'static str {
        match self {
            EncodeFormat::Rgba8 => "rgba8",
            EncodeFormat::Bgra8 => "bgra8",
            EncodeFormat::Bc1 => "bc1",
            EncodeFormat::Bc3 => "bc3",
            EncodeFormat::Bc5 => "bc5",
            EncodeFormat::Bc7 => "bc7",
        }
    }

    /// Parses a CLI name (case-insensitive; "dxt1", "dxt5", "ati2" too).
    pub fn from_name(name: &str) -> Option<EncodeFormat> {
        Some(match name.to_ascii_lowercase().as_str() {
            "rgba8" | "rgba" => EncodeFormat::Rgba8,
            "bgra8" | "bgra" => EncodeFormat::Bgra8,
            "bc1" | "dxt1" => EncodeFormat::Bc1,
            "bc3" | "dxt5" => EncodeFormat::Bc3,
            "bc5" | "ati2" => EncodeFormat::Bc5,
            "bc7" => EncodeFormat::Bc7,
            _ => return None,
        })
    }

    pub fn is_block_compressed(self) -> bool {
        !matches!(self, EncodeFormat::Rgba8 | EncodeFormat::Bgra8)
    }
}

/// BC7 search effort (BC1 / BC3 / BC5 have a single setting).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EncodeQuality {
    Fast,
    Normal,
    Slow,
}

/// How [`encode_dds`] and [`write_dds`] write a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EncodeOptions {
    pub format: EncodeFormat,
    /// The texels are sRGB-encoded colour: mips are averaged in linear light
    /// and a DX10 header records `*_SRGB` (BC5 has no sRGB form: refused). A
    /// legacy header cannot record sRGB, so such a file reads back as UNORM.
    pub srgb: bool,
    /// [`encode_dds`] only: generate the full mip chain down to 1 x 1.
    pub mips: bool,
    pub header: HeaderKind,
    /// The images are cube faces in D3D order (+X, -X, +Y, -Y, +Z, -Z), six
    /// per cube; more than six make a cube map array (DX10 only).
    pub cube: bool,
    pub quality: EncodeQuality,
}

impl Default for EncodeOptions {
    fn default() -> Self {
        EncodeOptions {
            format: EncodeFormat::Bc7,
            srgb: true,
            mips: true,
            header: HeaderKind::Dx10,
            cube: false,
            quality: EncodeQuality::Normal,
        }
    }
}

/// Encodes `layers` (array layers, or cube faces when `options.cube`), each
/// given as its level 0, with mips generated as `options.mips` asks.
pub fn encode_dds(layers: &[RgbaImage], options: &EncodeOptions) -> Result<Vec<u8>, DdsError> {
    let space = if options.srgb { ColorSpace::Srgb } else { ColorSpace::Linear };
    let mut surfaces = Vec::with_capacity(layers.len());
    for image in layers {
        check_image(image)?;
        let chain = if options.mips {
            MipChain::generate(image.clone(), space).map_err(|e| DdsError::encode(e.to_string()))?.levels
        } else {
            vec![image.clone()]
        };
        surfaces.push(chain);
    }
    write_dds(&surfaces, options)
}

/// Writes already-built surfaces: `surfaces[element][mip]`, elements being
/// array layers (or cube faces, six per cube, when `options.cube`), each
/// with the same number of levels, level `m` of size `max(1, size >> m)`.
/// `options.mips` is ignored: the levels given are the levels written.
pub fn write_dds(surfaces: &[Vec<RgbaImage>], options: &EncodeOptions) -> Result<Vec<u8>, DdsError> {
    let first = surfaces
        .first()
        .and_then(|levels| levels.first())
        .ok_or_else(|| DdsError::encode("there is no image to write"))?;
    let (width, height) = (first.width, first.height);
    if width == 0 || height == 0 {
        return Err(DdsError::encode(format!("a {width} x {height} image has no texels")));
    }
    let mip_levels = surfaces[0].len() as u32;
    if mip_levels > max_mip_levels(width, height, 1) {
        return Err(DdsError::encode(format!(
            "{mip_levels} mip levels given, but a {width} x {height} texture has at most {}",
            max_mip_levels(width, height, 1)
        )));
    }
    for (element, levels) in surfaces.iter().enumerate() {
        if levels.len() as u32 != mip_levels {
            return Err(DdsError::encode(format!(
                "layer {element} has {} mip levels, layer 0 has {mip_levels}",
                levels.len()
            )));
        }
        for (level, image) in levels.iter().enumerate() {
            check_image(image)?;
            let expected = level_size(width, height, level as u32);
            if (image.width, image.height) != expected {
                return Err(DdsError::encode(format!(
                    "layer {element} level {level} is {} x {}, but it must be {} x {}",
                    image.width, image.height, expected.0, expected.1
                )));
            }
        }
    }
    let elements = surfaces.len() as u32;
    if options.cube {
        if !elements.is_multiple_of(6) {
            return Err(DdsError::encode(format!("a cube map needs six faces per cube, {elements} images given")));
        }
        if width != height {
            return Err(DdsError::encode(format!("cube faces must be square, these are {width} x {height}")));
        }
    }
    if options.format == EncodeFormat::Bc5 && options.srgb {
        return Err(DdsError::encode(
            "BC5 holds two data channels (normal maps) and has no sRGB form: pass srgb = false",
        ));
    }

    let mut out = Vec::new();
    let header = build_header(width, height, mip_levels, elements, options)?;
    header.write(&mut out).map_err(|e| DdsError::encode(e.to_string()))?;
    if options.cube {
        // DDSCAPS_COMPLEX belongs on every cube map (the dds crate sets it only with mips).
        if let Some(caps) = out.get_mut(108) {
            *caps |= 0x08;
        }
    }
    let mut total = out.len() as u64;
    for levels in surfaces {
        for image in levels {
            total = add(total, surface_len(options.format, image.width, image.height)?, "the file size")?;
        }
    }
    out.reserve(to_usize(total)?.saturating_sub(out.len()));
    for levels in surfaces {
        for image in levels {
            encode_surface(image, options, &mut out)?;
        }
    }
    Ok(out)
}

/// A volume (3D) texture of RGBA8 depth slices, one mip level, DX10 header:
/// the slices in order, as Direct3D stores a 3D texture's level 0.
pub fn write_volume_dds(slices: &[RgbaImage], srgb: bool) -> Result<Vec<u8>, DdsError> {
    let first = slices.first().ok_or_else(|| DdsError::encode("a volume needs at least one slice"))?;
    let (width, height) = (first.width, first.height);
    if width == 0 || height == 0 {
        return Err(DdsError::encode(format!("a {width} x {height} slice has no texels")));
    }
    for (index, slice) in slices.iter().enumerate() {
        check_image(slice)?;
        if (slice.width, slice.height) != (width, height) {
            return Err(DdsError::encode(format!(
                "slice {index} is {} x {}, slice 0 is {width} x {height}",
                slice.width, slice.height
            )));
        }
    }
    let depth = u32::try_from(slices.len()).map_err(|_| DdsError::encode("too many slices"))?;
    let dxgi = if srgb { CrateDxgi::R8G8B8A8_UNORM_SRGB } else { CrateDxgi::R8G8B8A8_UNORM };
    let mut out = Vec::new();
    Header::Dx10(Dx10Header::new_volume(width, height, depth, dxgi))
        .write(&mut out)
        .map_err(|e| DdsError::encode(e.to_string()))?;
    for slice in slices {
        out.extend_from_slice(&slice.pixels);
    }
    Ok(out)
}

fn check_image(image: &RgbaImage) -> Result<(), DdsError> {
    let expected = RgbaImage::byte_len(image.width, image.height);
    if expected != Some(image.pixels.len()) {
        return Err(DdsError::encode(format!(
            "a {} x {} image needs {} bytes of RGBA8, it has {}",
            image.width,
            image.height,
            expected.map_or_else(|| "more".to_owned(), |n| n.to_string()),
            image.pixels.len()
        )));
    }
    Ok(())
}

fn build_header(
    width: u32,
    height: u32,
    mip_levels: u32,
    elements: u32,
    options: &EncodeOptions,
) -> Result<Header, DdsError> {
    let mipmap_count = NonZeroU32::new(mip_levels).ok_or_else(|| DdsError::encode("no mip levels"))?;
    match options.header {
        HeaderKind::Dx10 => {
            let srgb = options.srgb;
            let dxgi = match options.format {
                EncodeFormat::Rgba8 if srgb => CrateDxgi::R8G8B8A8_UNORM_SRGB,
                EncodeFormat::Rgba8 => CrateDxgi::R8G8B8A8_UNORM,
                EncodeFormat::Bgra8 if srgb => CrateDxgi::B8G8R8A8_UNORM_SRGB,
                EncodeFormat::Bgra8 => CrateDxgi::B8G8R8A8_UNORM,
                EncodeFormat::Bc1 if srgb => CrateDxgi::BC1_UNORM_SRGB,
                EncodeFormat::Bc1 => CrateDxgi::BC1_UNORM,
                EncodeFormat::Bc3 if srgb => CrateDxgi::BC3_UNORM_SRGB,
                EncodeFormat::Bc3 => CrateDxgi::BC3_UNORM,
                EncodeFormat::Bc5 => CrateDxgi::BC5_UNORM,
                EncodeFormat::Bc7 if srgb => CrateDxgi::BC7_UNORM_SRGB,
                EncodeFormat::Bc7 => CrateDxgi::BC7_UNORM,
            };
            let mut header = if options.cube {
                Dx10Header::new_cube_map(width, height, dxgi)
            } else {
                Dx10Header::new_image(width, height, dxgi)
            };
            header.mipmap_count = mipmap_count;
            header.array_size = if options.cube { elements / 6 } else { elements };
            Ok(Header::Dx10(header))
        }
        HeaderKind::Legacy => {
            if options.cube && elements != 6 {
                return Err(DdsError::encode("a legacy header holds one cube map; cube map arrays need a DX10 header"));
            }
            if !options.cube && elements != 1 {
                return Err(DdsError::encode("a legacy header holds one texture; texture arrays need a DX10 header"));
            }
            let pixel_format: Dx9PixelFormat = match options.format {
                EncodeFormat::Rgba8 => {
                    dds::Format::R8G8B8A8_UNORM.try_into().map_err(|()| DdsError::encode("no legacy RGBA8 masks"))?
                }
                EncodeFormat::Bgra8 => {
                    dds::Format::B8G8R8A8_UNORM.try_into().map_err(|()| DdsError::encode("no legacy BGRA8 masks"))?
                }
                EncodeFormat::Bc1 => FourCC::DXT1.into(),
                EncodeFormat::Bc3 => FourCC::DXT5.into(),
                EncodeFormat::Bc5 => FourCC::ATI2.into(),
                EncodeFormat::Bc7 => {
                    return Err(DdsError::encode("BC7 has no legacy FourCC: write it with a DX10 header"));
                }
            };
            let mut header = if options.cube {
                Dx9Header::new_cube_map(width, height, pixel_format)
            } else {
                Dx9Header::new_image(width, height, pixel_format)
            };
            header.mipmap_count = mipmap_count;
            Ok(Header::Dx9(header))
        }
    }
}

fn variant(options: &EncodeOptions, opaque: bool) -> Option<CompressionVariant> {
    Some(match options.format {
        EncodeFormat::Rgba8 | EncodeFormat::Bgra8 => return None,
        EncodeFormat::Bc1 => CompressionVariant::BC1,
        EncodeFormat::Bc3 => CompressionVariant::BC3,
        EncodeFormat::Bc5 => CompressionVariant::BC5,
        EncodeFormat::Bc7 => CompressionVariant::BC7(match (options.quality, opaque) {
            (EncodeQuality::Fast, true) => BC7Settings::opaque_very_fast(),
            (EncodeQuality::Fast, false) => BC7Settings::alpha_very_fast(),
            (EncodeQuality::Normal, true) => BC7Settings::opaque_basic(),
            (EncodeQuality::Normal, false) => BC7Settings::alpha_basic(),
            (EncodeQuality::Slow, true) => BC7Settings::opaque_slow(),
            (EncodeQuality::Slow, false) => BC7Settings::alpha_slow(),
        }),
    })
}

/// Stored bytes of one `width x height` surface in `format`.
pub(crate) fn surface_len(format: EncodeFormat, width: u32, height: u32) -> Result<u64, DdsError> {
    let (w, h) = (u64::from(width), u64::from(height));
    match format {
        EncodeFormat::Rgba8 | EncodeFormat::Bgra8 => mul(mul(w, h, "a surface")?, 4, "a surface"),
        EncodeFormat::Bc1 => mul(w.div_ceil(4) * h.div_ceil(4), 8, "a surface"),
        _ => mul(w.div_ceil(4) * h.div_ceil(4), 16, "a surface"),
    }
}

fn encode_surface(image: &RgbaImage, options: &EncodeOptions, out: &mut Vec<u8>) -> Result<(), DdsError> {
    let opaque = image.pixels.chunks_exact(4).all(|p| p[3] == 255);
    let Some(variant) = variant(options, opaque) else {
        match options.format {
            EncodeFormat::Bgra8 => out.extend(image.pixels.chunks_exact(4).flat_map(|p| [p[2], p[1], p[0], p[3]])),
            _ => out.extend_from_slice(&image.pixels),
        }
        return Ok(());
    };
    // The encoder wants whole 4 x 4 blocks: pad by repeating the edge texels,
    // so edge blocks are fitted to colours that exist (the reader clips them).
    let (pw, ph) = (image.width.div_ceil(4) * 4, image.height.div_ceil(4) * 4);
    let padded_len = to_usize(mul(u64::from(pw) * u64::from(ph), 4, "a padded surface")?)?;
    let mut padded = Vec::with_capacity(padded_len);
    for y in 0..ph {
        for x in 0..pw {
            padded.extend_from_slice(&image.get(x.min(image.width - 1), y.min(image.height - 1)));
        }
    }
    let mut blocks = vec![0u8; variant.blocks_byte_size(pw, ph)];
    compress_rgba8(variant, &padded, &mut blocks, pw, ph, pw * 4);
    if options.format == EncodeFormat::Bc1 {
        fix_bc1_equal_endpoints(&mut blocks);
    }
    out.extend_from_slice(&blocks);
    Ok(())
}

/// A BC1 block with color0 == color1 is in three-colour mode, where index 3
/// means transparent black. A solid block needs only index 0: make sure.
fn fix_bc1_equal_endpoints(blocks: &mut [u8]) {
    for block in blocks.chunks_exact_mut(8) {
        if block[0..2] == block[2..4] {
            block[4..8].fill(0);
        }
    }
}
