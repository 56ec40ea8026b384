//! Formats: the DXGI number the GPU side maps to a wgpu format, the BC kind,
//! the block geometry an uploader needs, and (internally) which decoder runs.

use dds::header::{Dx9PixelFormat, FourCC, Header, MaskPixelFormat, PixelFormatFlags};
use serde::{Deserialize, Serialize};

use super::error::{DdsError, DxgiWhy, FourCcWhy, Unsupported};
use super::limits::{div_ceil, mul};

/// A `DXGI_FORMAT` value, the number D3D and the DX10 header use.
///
/// `DdsFile::dxgi_format` is the format whose texels are bit-for-bit the
/// file's *and* mean the same; legacy formats with no such twin (luminance,
/// 24-bit RGB, RXGB, odd bit masks) report [`DxgiFormat::UNKNOWN`] and must
/// go through the CPU decode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct DxgiFormat(pub u32);

#[allow(missing_docs)]
impl DxgiFormat {
    pub const UNKNOWN: DxgiFormat = DxgiFormat(0);
    pub const R32G32B32A32_FLOAT: DxgiFormat = DxgiFormat(2);
    pub const R32G32B32_FLOAT: DxgiFormat = DxgiFormat(6);
    pub const R16G16B16A16_FLOAT: DxgiFormat = DxgiFormat(10);
    pub const R16G16B16A16_UNORM: DxgiFormat = DxgiFormat(11);
    pub const R16G16B16A16_SNORM: DxgiFormat = DxgiFormat(13);
    pub const R32G32_FLOAT: DxgiFormat = DxgiFormat(16);
    pub const R10G10B10A2_UNORM: DxgiFormat = DxgiFormat(24);
    pub const R11G11B10_FLOAT: DxgiFormat = DxgiFormat(26);
    pub const R8G8B8A8_UNORM: DxgiFormat = DxgiFormat(28);
    pub const R8G8B8A8_UNORM_SRGB: DxgiFormat = DxgiFormat(29);
    pub const R8G8B8A8_SNORM: DxgiFormat = DxgiFormat(31);
    pub const R16G16_FLOAT: DxgiFormat = DxgiFormat(34);
    pub const R16G16_UNORM: DxgiFormat = DxgiFormat(35);
    pub const R16G16_SNORM: DxgiFormat = DxgiFormat(37);
    pub const R32_FLOAT: DxgiFormat = DxgiFormat(41);
    pub const R8G8_UNORM: DxgiFormat = DxgiFormat(49);
    pub const R8G8_SNORM: DxgiFormat = DxgiFormat(51);
    pub const R16_FLOAT: DxgiFormat = DxgiFormat(54);
    pub const R16_UNORM: DxgiFormat = DxgiFormat(56);
    pub const R16_SNORM: DxgiFormat = DxgiFormat(58);
    pub const R8_UNORM: DxgiFormat = DxgiFormat(61);
    pub const R8_SNORM: DxgiFormat = DxgiFormat(63);
    pub const A8_UNORM: DxgiFormat = DxgiFormat(65);
    pub const R9G9B9E5_SHAREDEXP: DxgiFormat = DxgiFormat(67);
    pub const BC1_UNORM: DxgiFormat = DxgiFormat(71);
    pub const BC1_UNORM_SRGB: DxgiFormat = DxgiFormat(72);
    pub const BC2_UNORM: DxgiFormat = DxgiFormat(74);
    pub const BC2_UNORM_SRGB: DxgiFormat = DxgiFormat(75);
    pub const BC3_UNORM: DxgiFormat = DxgiFormat(77);
    pub const BC3_UNORM_SRGB: DxgiFormat = DxgiFormat(78);
    pub const BC4_UNORM: DxgiFormat = DxgiFormat(80);
    pub const BC4_SNORM: DxgiFormat = DxgiFormat(81);
    pub const BC5_UNORM: DxgiFormat = DxgiFormat(83);
    pub const BC5_SNORM: DxgiFormat = DxgiFormat(84);
    pub const B5G6R5_UNORM: DxgiFormat = DxgiFormat(85);
    pub const B5G5R5A1_UNORM: DxgiFormat = DxgiFormat(86);
    pub const B8G8R8A8_UNORM: DxgiFormat = DxgiFormat(87);
    pub const B8G8R8X8_UNORM: DxgiFormat = DxgiFormat(88);
    pub const B8G8R8A8_UNORM_SRGB: DxgiFormat = DxgiFormat(91);
    pub const B8G8R8X8_UNORM_SRGB: DxgiFormat = DxgiFormat(93);
    pub const BC6H_UF16: DxgiFormat = DxgiFormat(95);
    pub const BC6H_SF16: DxgiFormat = DxgiFormat(96);
    pub const BC7_UNORM: DxgiFormat = DxgiFormat(98);
    pub const BC7_UNORM_SRGB: DxgiFormat = DxgiFormat(99);
    pub const B4G4R4A4_UNORM: DxgiFormat = DxgiFormat(115);
}

impl DxgiFormat {
    /// The name without the `DXGI_FORMAT_` prefix, e.g. `"BC7_UNORM_SRGB"`;
    /// `"DXGI_FORMAT 200"` for numbers that name nothing.
    pub fn name(self) -> String {
        match dds::header::DxgiFormat::try_from(self.0) {
            Ok(known) => dxgi_name(known),
            Err(_) => format!("DXGI_FORMAT {}", self.0),
        }
    }
}

impl std::fmt::Display for DxgiFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

/// The `dds` crate prints `BC7_UNORM (98)`; we want `BC7_UNORM`.
fn dxgi_name(format: dds::header::DxgiFormat) -> String {
    let debug = format!("{format:?}");
    match debug.split_once(" (") {
        Some((name, _)) => name.to_owned(),
        None => debug,
    }
}

/// The block-compressed formats, as an uploader maps them to GPU formats
/// (combine with [`DdsFile::is_srgb`](super::DdsFile::is_srgb) for BC1-3 and BC7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BcFormat {
    Bc1,
    Bc2,
    Bc3,
    Bc4Unorm,
    Bc4Snorm,
    Bc5Unorm,
    Bc5Snorm,
    /// BC6H unsigned half floats (`BC6H_UF16`).
    Bc6hUfloat,
    /// BC6H signed half floats (`BC6H_SF16`).
    Bc6hSfloat,
    Bc7,
}

impl BcFormat {
    /// 8 for BC1 and BC4, 16 for the others; every block is 4 x 4 texels.
    pub fn bytes_per_block(self) -> u32 {
        match self {
            BcFormat::Bc1 | BcFormat::Bc4Unorm | BcFormat::Bc4Snorm => 8,
            _ => 16,
        }
    }

    /// "BC1" .. "BC7".
    pub fn family(self) -> &'static str {
        match self {
            BcFormat::Bc1 => "BC1",
            BcFormat::Bc2 => "BC2",
            BcFormat::Bc3 => "BC3",
            BcFormat::Bc4Unorm | BcFormat::Bc4Snorm => "BC4",
            BcFormat::Bc5Unorm | BcFormat::Bc5Snorm => "BC5",
            BcFormat::Bc6hUfloat | BcFormat::Bc6hSfloat => "BC6H",
            BcFormat::Bc7 => "BC7",
        }
    }

    /// The BC kind of a DXGI format (typeless and sRGB variants included).
    pub fn from_dxgi(format: DxgiFormat) -> Option<BcFormat> {
        Some(match format.0 {
            70..=72 => BcFormat::Bc1,
            73..=75 => BcFormat::Bc2,
            76..=78 => BcFormat::Bc3,
            79 | 80 => BcFormat::Bc4Unorm,
            81 => BcFormat::Bc4Snorm,
            82 | 83 => BcFormat::Bc5Unorm,
            84 => BcFormat::Bc5Snorm,
            94 | 95 => BcFormat::Bc6hUfloat,
            96 => BcFormat::Bc6hSfloat,
            97..=99 => BcFormat::Bc7,
            _ => return None,
        })
    }
}

/// How texels are packed: `block_width x block_height` texels in
/// `bytes_per_block` bytes (1 x 1 for plain uncompressed formats, 4 x 4 for
/// BC, 2 x 1 for the packed 4:2:2 formats, 8 x 1 for `R1_UNORM`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct BlockInfo {
    pub block_width: u32,
    pub block_height: u32,
    pub bytes_per_block: u32,
}

impl BlockInfo {
    /// Bytes of one tightly packed row of blocks of a `width`-texel-wide surface.
    pub fn bytes_per_row(&self, width: u32) -> u64 {
        div_ceil(u64::from(width), u64::from(self.block_width)) * u64::from(self.bytes_per_block)
    }

    /// Rows of blocks in a `height`-texel-tall surface.
    pub fn rows(&self, height: u32) -> u64 {
        div_ceil(u64::from(height), u64::from(self.block_height))
    }
}

/// How a surface's bytes are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Storage {
    Blocks(BlockInfo),
    /// Bi-planar YUV (NV12, P010, P016): only the `dds` crate knows the size.
    Planar(dds::PixelInfo),
}

impl Storage {
    fn from_pixel_info(info: dds::PixelInfo) -> Storage {
        match info {
            dds::PixelInfo::Fixed { bytes_per_pixel } => Storage::Blocks(BlockInfo {
                block_width: 1,
                block_height: 1,
                bytes_per_block: u32::from(bytes_per_pixel),
            }),
            dds::PixelInfo::Block(block) => {
                let (width, height) = block.size();
                Storage::Blocks(BlockInfo {
                    block_width: u32::from(width).max(1),
                    block_height: u32::from(height).max(1),
                    bytes_per_block: u32::from(block.bytes_per_block()),
                })
            }
            planar @ dds::PixelInfo::BiPlanar(_) => Storage::Planar(planar),
        }
    }

    /// Bytes of one tightly packed `width x height` surface.
    pub(crate) fn surface_bytes(&self, width: u32, height: u32) -> Result<u64, DdsError> {
        match self {
            Storage::Blocks(block) => {
                let rows = block.rows(height);
                mul(block.bytes_per_row(width), rows, "the size of one surface")
            }
            Storage::Planar(info) => info
                .surface_bytes(dds::Size::new(width, height))
                .ok_or_else(|| DdsError::SizeOverflow { what: "the size of one surface".to_owned() }),
        }
    }
}

/// A legacy bit-mask pixel format decoded by our own code: luminance
/// formats (L8, A8L8, L16, A4L4) and RGB/alpha masks the `dds` crate does
/// not list (X1R5G5B5, X4R4G4B4, R3G3B2, A8R3G3B2, X8B8G8R8, ...).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Mask {
    pub bytes_per_texel: u32,
    /// R (or L), G, B, A.
    pub masks: [u32; 4],
    pub luminance: bool,
}

/// Which decoder runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Codec {
    /// `bcdec_rs`, spec-exact (BC2/BC3 colour always four-colour).
    Bc {
        bc: BcFormat,
        rxgb: bool,
    },
    /// The `dds` crate's decoder, to its native channels.
    Crate {
        format: dds::Format,
        channels: dds::Channels,
    },
    Mask(Mask),
}

/// Everything about a file's format.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FormatDesc {
    pub dxgi: DxgiFormat,
    pub name: String,
    pub codec: Codec,
    pub storage: Storage,
    pub srgb: bool,
    /// Decodes to RGBA32F (BC6H, float and shared-exponent formats).
    pub float: bool,
    /// Signed normalized: decoded values v in [-1, 1] are shown as (v + 1) / 2.
    pub snorm: bool,
    pub legacy_fourcc: Option<String>,
}

impl FormatDesc {
    pub(crate) fn bc(&self) -> Option<BcFormat> {
        match self.codec {
            Codec::Bc { bc, .. } => Some(bc),
            _ => None,
        }
    }
}

/// FourCC as text: "DXT1", or the D3DFMT number some old writers put there.
pub(crate) fn four_cc_text(four_cc: FourCC) -> String {
    let bytes = four_cc.0.to_le_bytes();
    if bytes.iter().all(|b| b.is_ascii_graphic() || *b == b' ') {
        bytes.iter().map(|&b| char::from(b)).collect()
    } else {
        format!("D3DFMT {}", four_cc.0)
    }
}

/// Works out the format of a parsed header, or says why it cannot be shown.
pub(crate) fn describe(header: &Header) -> Result<FormatDesc, DdsError> {
    match header {
        Header::Dx10(dx10) => {
            let dxgi = DxgiFormat(u32::from(dx10.dxgi_format));
            let name = dxgi.name();
            let srgb = dx10.dxgi_format.is_srgb();
            if let Some(bc) = BcFormat::from_dxgi(dxgi) {
                return Ok(bc_desc(bc, dxgi, name, srgb, None, false));
            }
            match dds::Format::from_header(header) {
                Ok(format) => Ok(crate_desc(format, dxgi, name, srgb, None)),
                Err(_) => Err(unsupported_dxgi(&name)),
            }
        }
        Header::Dx9(dx9) => match &dx9.pixel_format {
            Dx9PixelFormat::FourCC(four_cc) => {
                let four_cc = *four_cc;
                let text = four_cc_text(four_cc);
                let fourcc = Some(text.clone());
                let bc = match &four_cc.0.to_le_bytes() {
                    b"DXT1" => Some((BcFormat::Bc1, false)),
                    b"DXT2" | b"DXT3" => Some((BcFormat::Bc2, false)),
                    b"DXT4" | b"DXT5" => Some((BcFormat::Bc3, false)),
                    b"RXGB" => Some((BcFormat::Bc3, true)),
                    b"ATI1" | b"BC4U" => Some((BcFormat::Bc4Unorm, false)),
                    b"BC4S" => Some((BcFormat::Bc4Snorm, false)),
                    b"ATI2" | b"BC5U" => Some((BcFormat::Bc5Unorm, false)),
                    b"BC5S" => Some((BcFormat::Bc5Snorm, false)),
                    _ => None,
                };
                if let Some((bc, rxgb)) = bc {
                    let (dxgi, name) = if rxgb {
                        (DxgiFormat::UNKNOWN, "BC3_UNORM_RXGB".to_owned())
                    } else {
                        let dxgi = legacy_dxgi(header);
                        (dxgi, dxgi.name())
                    };
                    return Ok(bc_desc(bc, dxgi, name, false, fourcc, rxgb));
                }
                match dds::Format::from_four_cc(four_cc) {
                    Some(format) => {
                        let dxgi = legacy_dxgi(header);
                        let name = if dxgi == DxgiFormat::UNKNOWN { format!("{format:?}") } else { dxgi.name() };
                        Ok(crate_desc(format, dxgi, name, false, fourcc))
                    }
                    None => Err(unsupported_four_cc(&text)),
                }
            }
            Dx9PixelFormat::Mask(mask) => describe_mask(header, mask),
        },
    }
}

fn legacy_dxgi(header: &Header) -> DxgiFormat {
    header.to_dx10().map_or(DxgiFormat::UNKNOWN, |dx10| DxgiFormat(u32::from(dx10.dxgi_format)))
}

fn bc_desc(
    bc: BcFormat,
    dxgi: DxgiFormat,
    name: String,
    srgb: bool,
    legacy_fourcc: Option<String>,
    rxgb: bool,
) -> FormatDesc {
    FormatDesc {
        dxgi,
        name,
        codec: Codec::Bc { bc, rxgb },
        storage: Storage::Blocks(BlockInfo { block_width: 4, block_height: 4, bytes_per_block: bc.bytes_per_block() }),
        srgb,
        float: matches!(bc, BcFormat::Bc6hUfloat | BcFormat::Bc6hSfloat),
        snorm: matches!(bc, BcFormat::Bc4Snorm | BcFormat::Bc5Snorm),
        legacy_fourcc,
    }
}

fn crate_desc(
    format: dds::Format,
    dxgi: DxgiFormat,
    name: String,
    srgb: bool,
    legacy_fourcc: Option<String>,
) -> FormatDesc {
    let color = format.color();
    FormatDesc {
        dxgi,
        snorm: format!("{format:?}").contains("SNORM"),
        name,
        codec: Codec::Crate { format, channels: color.channels },
        storage: Storage::from_pixel_info(dds::PixelInfo::from(format)),
        srgb,
        float: color.precision == dds::Precision::F32,
        legacy_fourcc,
    }
}

fn describe_mask(header: &Header, mask: &MaskPixelFormat) -> Result<FormatDesc, DdsError> {
    let flags = mask.flags;
    let bits = u32::from(mask.rgb_bit_count);
    let luminance = flags.contains(PixelFormatFlags::LUMINANCE);
    if !luminance && let Ok(format) = dds::Format::from_header(header) {
        let dxgi = legacy_dxgi(header);
        let name = if dxgi == DxgiFormat::UNKNOWN { format!("{format:?} (legacy)") } else { dxgi.name() };
        return Ok(crate_desc(format, dxgi, name, false, None));
    }
    if flags.intersects(PixelFormatFlags::BUMP_DUDV | PixelFormatFlags::BUMP_LUMINANCE | PixelFormatFlags::YUV) {
        return Err(DdsError::UnsupportedFormat { what: Unsupported::LegacySigned { bits, masks: mask_text(mask) } });
    }
    let has_alpha = flags.intersects(PixelFormatFlags::ALPHAPIXELS | PixelFormatFlags::ALPHA);
    let colour = luminance || flags.contains(PixelFormatFlags::RGB);
    let masks = [
        if colour { mask.r_bit_mask } else { 0 },
        if colour && !luminance { mask.g_bit_mask } else { 0 },
        if colour && !luminance { mask.b_bit_mask } else { 0 },
        if has_alpha { mask.a_bit_mask } else { 0 },
    ];
    let fits = bits >= 32 || masks.iter().all(|m| m >> bits == 0);
    if masks.iter().all(|&m| m == 0) || !fits {
        return Err(DdsError::UnsupportedFormat { what: Unsupported::LegacyMasks { bits, masks: mask_text(mask) } });
    }
    let layout = Mask { bytes_per_texel: bits / 8, masks, luminance };
    Ok(FormatDesc {
        dxgi: DxgiFormat::UNKNOWN,
        name: format!("{} (legacy)", mask_name(&layout, bits)),
        codec: Codec::Mask(layout),
        storage: Storage::Blocks(BlockInfo { block_width: 1, block_height: 1, bytes_per_block: bits / 8 }),
        srgb: false,
        float: false,
        snorm: false,
        legacy_fourcc: None,
    })
}

fn mask_text(mask: &MaskPixelFormat) -> String {
    format!("R={:08x} G={:08x} B={:08x} A={:08x}", mask.r_bit_mask, mask.g_bit_mask, mask.b_bit_mask, mask.a_bit_mask)
}

/// The D3DFMT-style name of a bit-mask layout, most significant channel
/// first: `X1R5G5B5`, `A8L8`, `A8R3G3B2`. Non-contiguous masks get `MASKED`.
fn mask_name(mask: &Mask, bits: u32) -> String {
    let letters = if mask.luminance { ['L', 'G', 'B', 'A'] } else { ['R', 'G', 'B', 'A'] };
    let mut channels: Vec<(char, u32)> =
        letters.iter().zip(mask.masks).filter(|(_, m)| *m != 0).map(|(&l, m)| (l, m)).collect();
    if channels.iter().any(|(_, m)| (m >> m.trailing_zeros()).wrapping_add(1) & (m >> m.trailing_zeros()) != 0) {
        return format!("MASKED{bits}");
    }
    channels.sort_by_key(|(_, m)| std::cmp::Reverse(*m));
    let mut name = String::new();
    let mut position = bits; // next bit below the part already named
    for (letter, m) in channels {
        let top = 32 - m.leading_zeros();
        if top < position {
            name.push_str(&format!("X{}", position - top));
        }
        name.push_str(&format!("{letter}{}", m.count_ones()));
        position = m.trailing_zeros();
    }
    if position > 0 {
        name.push_str(&format!("X{position}"));
    }
    name
}

fn unsupported_dxgi(name: &str) -> DdsError {
    let why = if name.ends_with("_UINT") || name.ends_with("_SINT") {
        DxgiWhy::Integer
    } else if name.starts_with('D') && (name.contains("_S8") || name.starts_with("D16") || name.starts_with("D32")) {
        DxgiWhy::DepthStencil
    } else if name.ends_with("_TYPELESS") {
        DxgiWhy::Typeless
    } else {
        DxgiWhy::Nothing
    };
    DdsError::UnsupportedFormat { what: Unsupported::Dxgi { name: name.to_owned(), why } }
}

fn unsupported_four_cc(text: &str) -> DdsError {
    let why = match text {
        "ATC " | "ATCA" | "ATCI" => FourCcWhy::Atc,
        "AS44" | "AS55" | "AS66" | "AS88" | "ASTC" => FourCcWhy::Astc,
        "ETC " | "ETC1" | "ETC2" | "ETCA" => FourCcWhy::Etc,
        "PTC2" | "PTC4" => FourCcWhy::Pvrtc,
        _ => FourCcWhy::Nothing,
    };
    DdsError::UnsupportedFormat { what: Unsupported::FourCc { code: text.to_owned(), why } }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dxgi_names() {
        assert_eq!(DxgiFormat::BC7_UNORM_SRGB.name(), "BC7_UNORM_SRGB");
        assert_eq!(DxgiFormat::R8G8B8A8_UNORM.name(), "R8G8B8A8_UNORM");
        assert_eq!(DxgiFormat::B4G4R4A4_UNORM.name(), "B4G4R4A4_UNORM");
        assert_eq!(DxgiFormat(250).name(), "DXGI_FORMAT 250");
        assert_eq!(BcFormat::from_dxgi(DxgiFormat::BC7_UNORM_SRGB), Some(BcFormat::Bc7));
        assert_eq!(BcFormat::from_dxgi(DxgiFormat::R8_UNORM), None);
    }

    #[test]
    fn mask_names() {
        let name = |masks, bits, luminance| mask_name(&Mask { bytes_per_texel: bits / 8, masks, luminance }, bits);
        assert_eq!(name([0x7C00, 0x3E0, 0x1F, 0], 16, false), "X1R5G5B5");
        assert_eq!(name([0xFF, 0, 0, 0xFF00], 16, true), "A8L8");
        assert_eq!(name([0xFF, 0, 0, 0], 8, true), "L8");
        assert_eq!(name([0xE0, 0x1C, 0x3, 0xFF00], 16, false), "A8R3G3B2");
        assert_eq!(name([0xFF, 0xFF00, 0xFF0000, 0], 32, false), "X8B8G8R8");
        assert_eq!(name([0x5, 0, 0, 0], 8, false), "MASKED8");
    }

    #[test]
    fn four_cc_text_is_readable() {
        assert_eq!(four_cc_text(FourCC::DXT1), "DXT1");
        assert_eq!(four_cc_text(FourCC(113)), "D3DFMT 113");
    }
}
