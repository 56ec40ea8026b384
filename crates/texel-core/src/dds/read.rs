//! Parsing: the header, the layout of every surface, and every limit,
//! all checked before anything larger than a few mip-level sizes is allocated.

use dds::header::{Caps2, Header, MiscFlags, ParseOptions, ResourceDimension};
use serde::{Deserialize, Serialize};

use super::error::{DdsError, HeaderProblem, Part, SurfaceName, depth_text, from_header_error, not_dds};
use super::format::{BcFormat, BlockInfo, DxgiFormat, FormatDesc, Storage, describe};
use super::limits::{DdsLimits, add, max_mip_levels, mip_dimension, mul, to_usize};

/// Which header a file has (or a writer should write).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HeaderKind {
    /// The original DirectDraw header: a FourCC (DXT1, ATI2, ...) or bit masks.
    Legacy,
    /// The 20-byte `DDS_HEADER_DXT10` extension naming a DXGI format.
    Dx10,
}

impl HeaderKind {
    pub fn name(self) -> &'static str {
        match self {
            HeaderKind::Legacy => "legacy",
            HeaderKind::Dx10 => "dx10",
        }
    }
}

/// What kind of resource the file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TextureKind {
    /// A DX10 `TEXTURE1D` (height 1), possibly an array.
    Texture1d,
    /// A 2D texture, possibly an array.
    Texture2d,
    /// A cube map (6 faces), or a cube map array (DX10 `array_size` cubes).
    Cube,
    /// A 3D texture: `depth` slices per level, halving with the mips.
    Volume,
}

/// Cube face names in file order (D3D's `D3D11_TEXTURECUBE_FACE` order).
pub const CUBE_FACE_NAMES: [&str; 6] = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"];

/// The header table of a file: what `texel dds info --json` prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DdsInfo {
    pub width: u32,
    pub height: u32,
    /// 1 unless `is_volume`.
    pub depth: u32,
    pub mip_levels: u32,
    /// Array elements: textures, or whole cubes for a cube map array (1 for a single cube).
    pub array_size: u32,
    /// Faces per array element: 6 for cube maps (fewer for a partial legacy cube), else 1.
    pub faces: u32,
    /// The DXGI name, e.g. `"BC7_UNORM_SRGB"`; legacy formats without a DXGI twin
    /// carry a D3D9-style name with " (legacy)", e.g. `"A8L8 (legacy)"`.
    pub format: String,
    /// The DXGI number, 0 where the texels have no exact DXGI twin.
    pub dxgi_format: u32,
    /// `"1D"`, `"2D"`, `"cube"` or `"3D"`.
    pub dimension: &'static str,
    pub is_cube: bool,
    pub is_volume: bool,
    /// The legacy header's FourCC ("DXT1", "ATI2", or "D3DFMT 113"); `None`
    /// for DX10 headers and bit-mask formats.
    pub legacy_fourcc: Option<String>,
    /// `"legacy"` or `"dx10"`.
    pub header: &'static str,
    /// Bytes of one layer / face per mip level (for volumes the whole 3D level).
    pub bytes_per_level: Vec<u64>,
    /// Bytes of all surfaces (the data section without trailing bytes).
    pub total_bytes: u64,
    /// Bytes after the last surface, ignored.
    pub trailing_bytes: u64,
    /// RGBA8 bytes of every texel divided by `total_bytes` (BC1: 8, BC7: 4, RGBA8: 1).
    pub compression_ratio: f64,
    pub is_srgb: bool,
    pub is_block_compressed: bool,
    /// Decodes to RGBA32F (HDR): BC6H, half and float formats, R11G11B10, R9G9B9E5.
    pub is_float: bool,
    /// Signed normalized: shown as (v + 1) / 2.
    pub is_snorm: bool,
    /// Texel packing for uploads; `None` for bi-planar YUV.
    pub block: Option<BlockInfo>,
    /// `"rgba8"` or `"rgba32f"`: what [`DdsFile::decode`] returns.
    pub decodes_to: &'static str,
}

/// A parsed and validated DDS file: header, layout and the bytes of every
/// surface. Decoding happens on demand, one surface at a time.
#[derive(Clone, Debug)]
pub struct DdsFile {
    /// Magic, header(s) and data section; trailing bytes dropped.
    bytes: Vec<u8>,
    layout: Layout,
}

/// Everything the header says, validated.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Layout {
    pub header_kind: HeaderKind,
    pub format: FormatDesc,
    pub kind: TextureKind,
    pub width: u32,
    pub height: u32,
    pub depth: u32,
    pub mip_levels: u32,
    pub array_size: u32,
    /// Indices (0..6, file order) of the cube faces present; `[0]` for non-cubes.
    pub face_list: Vec<u8>,
    pub data_offset: u64,
    /// Per mip: bytes of one element's level (whole 3D level for volumes).
    pub level_bytes: Vec<u64>,
    /// Per mip: offset of that level inside one element.
    pub level_offsets: Vec<u64>,
    pub element_bytes: u64,
    pub total_bytes: u64,
    pub trailing_bytes: u64,
    pub decoded_bytes: u64,
    pub limits: DdsLimits,
}

fn read_u32(bytes: &[u8], offset: usize) -> u32 {
    match bytes.get(offset..offset + 4) {
        Some(&[a, b, c, d]) => u32::from_le_bytes([a, b, c, d]),
        _ => 0,
    }
}

const MAGIC: &[u8; 4] = b"DDS ";
const LEGACY_HEADER_END: u64 = 128;
const DX10_HEADER_END: u64 = 148;

impl Layout {
    pub(crate) fn read(bytes: &[u8], limits: &DdsLimits) -> Result<Layout, DdsError> {
        let len = bytes.len() as u64;
        if bytes.is_empty() {
            return Err(DdsError::Empty);
        }
        let start = &bytes[..bytes.len().min(4)];
        if start != &MAGIC[..start.len()] {
            return Err(not_dds(start));
        }
        if len < LEGACY_HEADER_END {
            return Err(DdsError::TruncatedHeader { len });
        }
        // Pixel-format flags at 4 + 76, FourCC at 4 + 80.
        let has_four_cc = read_u32(bytes, 80) & 0x4 != 0;
        let dx10 = has_four_cc && read_u32(bytes, 84) == u32::from_le_bytes(*b"DX10");
        if dx10 && len < DX10_HEADER_END {
            return Err(DdsError::MissingDx10Header { len });
        }
        // Permissive without a file length: tolerate the known writer bugs in
        // header fields (pixel-format size 0, bad alpha mode, volume array size),
        // but never guess mip counts or array sizes from the file length.
        let options = ParseOptions::new_permissive(None);
        let header = Header::read(&mut &bytes[..], &options).map_err(|e| from_header_error(&e))?;
        let raw_depth = read_u32(bytes, 4 + 20);

        let (kind, header_kind, array_size, face_list, mut height) = match &header {
            Header::Dx10(dx10) => {
                let cube = dx10.misc_flag.contains(MiscFlags::TEXTURE_CUBE);
                let kind = match (dx10.resource_dimension, cube) {
                    (ResourceDimension::Texture2D, true) => TextureKind::Cube,
                    (_, true) => {
                        return Err(DdsError::invalid_header(HeaderProblem::CubeNot2d));
                    }
                    (ResourceDimension::Texture1D, false) => TextureKind::Texture1d,
                    (ResourceDimension::Texture2D, false) => TextureKind::Texture2d,
                    (ResourceDimension::Texture3D, false) => TextureKind::Volume,
                };
                // Some writers put 0 for "not an array" (DirectXTex PR 490).
                let array_size = if kind == TextureKind::Volume { 1 } else { dx10.array_size.max(1) };
                let faces = if cube { (0..6).collect() } else { vec![0] };
                (kind, HeaderKind::Dx10, array_size, faces, header.height())
            }
            Header::Dx9(dx9) => {
                let cube = dx9.caps2.contains(Caps2::CUBE_MAP);
                let volume = dx9.caps2.contains(Caps2::VOLUME);
                if cube && volume {
                    return Err(DdsError::invalid_header(HeaderProblem::CubeAndVolume));
                }
                let faces: Vec<u8> = if cube {
                    (0..6u8).filter(|face| dx9.caps2.bits() & (0x400 << face) != 0).collect()
                } else {
                    vec![0]
                };
                if faces.is_empty() {
                    return Err(DdsError::invalid_header(HeaderProblem::CubeNoFaces));
                }
                let kind = if cube {
                    TextureKind::Cube
                } else if volume {
                    TextureKind::Volume
                } else {
                    TextureKind::Texture2d
                };
                (kind, HeaderKind::Legacy, 1, faces, header.height())
            }
        };
        if kind == TextureKind::Texture1d {
            height = 1;
        }
        let width = header.width();
        let is_volume = kind == TextureKind::Volume;
        let depth = if is_volume { raw_depth } else { 1 };
        let dt = depth_text(depth, is_volume);
        if width == 0 || height == 0 || depth == 0 {
            return Err(DdsError::ZeroSize { width, height, depth, depth_text: dt });
        }
        if width.max(height).max(depth) > limits.max_dimension {
            return Err(DdsError::TooLarge { width, height, depth, depth_text: dt, max: limits.max_dimension });
        }
        let mip_levels = header.mipmap_count().get();
        let max_mips = max_mip_levels(width, height, depth);
        if mip_levels > max_mips {
            return Err(DdsError::TooManyMips {
                mips: mip_levels,
                size: format!("{width} x {height}{dt}"),
                max: max_mips,
            });
        }
        let elements = u64::from(array_size) * face_list.len() as u64;
        if elements > u64::from(limits.max_array_layers) {
            let cube_faces = (kind == TextureKind::Cube).then_some(face_list.len() as u32);
            return Err(DdsError::TooManyLayers {
                layers: elements,
                array_size,
                cube_faces,
                max: limits.max_array_layers,
            });
        }

        let format = describe(&header)?;
        let decoded_texel_bytes: u64 = if format.float { 16 } else { 4 };
        let mut level_bytes = Vec::with_capacity(mip_levels as usize);
        let mut level_offsets = Vec::with_capacity(mip_levels as usize);
        let mut element_bytes = 0u64;
        let mut element_texels = 0u64;
        for level in 0..mip_levels {
            let (w, h, d) = (mip_dimension(width, level), mip_dimension(height, level), mip_dimension(depth, level));
            let slice = format.storage.surface_bytes(w, h)?;
            let bytes = mul(slice, u64::from(d), "the size of one mip level")?;
            level_offsets.push(element_bytes);
            level_bytes.push(bytes);
            element_bytes = add(element_bytes, bytes, "the size of one layer")?;
            let texels = mul(u64::from(w) * u64::from(h), u64::from(d), "the texels of one level")?;
            element_texels = add(element_texels, texels, "the texels of one layer")?;
        }
        let total_bytes = mul(element_bytes, elements, "the size of all surfaces")?;
        let decoded_bytes =
            mul(mul(element_texels, elements, "the texels of all surfaces")?, decoded_texel_bytes, "the decoded size")?;
        if decoded_bytes > limits.max_decoded_bytes {
            return Err(DdsError::DecodedTooLarge { bytes: decoded_bytes, max: limits.max_decoded_bytes });
        }

        let data_offset = if header_kind == HeaderKind::Dx10 { DX10_HEADER_END } else { LEGACY_HEADER_END };
        let available = len - data_offset;
        let mut layout = Layout {
            header_kind,
            format,
            kind,
            width,
            height,
            depth,
            mip_levels,
            array_size,
            face_list,
            data_offset,
            level_bytes,
            level_offsets,
            element_bytes,
            total_bytes,
            trailing_bytes: 0,
            decoded_bytes,
            limits: limits.clone(),
        };
        if total_bytes > available {
            return Err(layout.truncation(available));
        }
        layout.trailing_bytes = available - total_bytes;
        Ok(layout)
    }

    /// The error for a data section of only `available` bytes: names the
    /// first surface that does not fit.
    fn truncation(&self, available: u64) -> DdsError {
        let element_bytes = self.element_bytes.max(1);
        let element = available / element_bytes;
        let mut left = available % element_bytes;
        for (level, &needed) in self.level_bytes.iter().enumerate() {
            if needed > left {
                return DdsError::Truncated {
                    format: self.format.name.clone(),
                    surface: self.surface_name(element, level as u32),
                    needed,
                    left,
                };
            }
            left -= needed;
        }
        DdsError::Truncated {
            format: self.format.name.clone(),
            surface: SurfaceName::Data,
            needed: self.total_bytes,
            left: available,
        }
    }

    /// "level 3", "layer 2, level 3", "face 4 (+Z), level 0", "cube 1 face 0 (+X), level 2".
    pub(crate) fn surface_name(&self, element: u64, level: u32) -> SurfaceName {
        let faces = self.face_list.len().max(1) as u64;
        match self.kind {
            TextureKind::Cube => {
                let face = self.face_list.get((element % faces) as usize).copied().unwrap_or(0);
                let name = CUBE_FACE_NAMES.get(usize::from(face)).copied().unwrap_or("?");
                if self.array_size > 1 {
                    SurfaceName::CubeFace { cube: element / faces, face: element % faces, name, level }
                } else {
                    SurfaceName::Face { face: element % faces, name, level }
                }
            }
            _ if self.array_size > 1 => SurfaceName::Layer { layer: element, level },
            _ => SurfaceName::Level { level },
        }
    }

    pub(crate) fn faces(&self) -> u32 {
        self.face_list.len() as u32
    }

    /// Width, height and depth of mip `level`.
    pub(crate) fn mip_size(&self, level: u32) -> (u32, u32, u32) {
        (mip_dimension(self.width, level), mip_dimension(self.height, level), mip_dimension(self.depth, level))
    }

    /// Byte range (inside the data section) of one element's mip level.
    pub(crate) fn level_range(&self, layer: u32, face: u32, mip: u32) -> Result<(u64, u64), DdsError> {
        if layer >= self.array_size {
            return Err(DdsError::OutOfRange { what: Part::ArrayLayer, index: layer, count: self.array_size });
        }
        if face >= self.faces() {
            return Err(DdsError::OutOfRange { what: Part::CubeFace, index: face, count: self.faces() });
        }
        if mip >= self.mip_levels {
            return Err(DdsError::OutOfRange { what: Part::MipLevel, index: mip, count: self.mip_levels });
        }
        let element = u64::from(layer) * u64::from(self.faces()) + u64::from(face);
        let level = mip as usize;
        let (Some(&offset), Some(&len)) = (self.level_offsets.get(level), self.level_bytes.get(level)) else {
            return Err(DdsError::OutOfRange { what: Part::MipLevel, index: mip, count: self.mip_levels });
        };
        // Cannot overflow: element * element_bytes + offset + len <= total_bytes.
        let start = element * self.element_bytes + offset;
        Ok((start, len))
    }
}

impl DdsFile {
    /// Reads and validates a DDS file: header, format, every limit and the
    /// data length. No texel is decoded or allocated; the bytes of the
    /// surfaces are copied once (trailing bytes are not).
    pub fn parse(bytes: &[u8], limits: &DdsLimits) -> Result<DdsFile, DdsError> {
        let layout = Layout::read(bytes, limits)?;
        let end = to_usize(layout.data_offset + layout.total_bytes)?;
        let bytes =
            bytes.get(..end).map(<[u8]>::to_vec).ok_or(DdsError::TruncatedHeader { len: bytes.len() as u64 })?;
        Ok(DdsFile { bytes, layout })
    }

    /// Like [`parse`](Self::parse), without copying: takes the file's bytes.
    pub fn parse_owned(mut bytes: Vec<u8>, limits: &DdsLimits) -> Result<DdsFile, DdsError> {
        let layout = Layout::read(&bytes, limits)?;
        let end = to_usize(layout.data_offset + layout.total_bytes)?;
        bytes.truncate(end);
        Ok(DdsFile { bytes, layout })
    }

    pub(crate) fn layout(&self) -> &Layout {
        &self.layout
    }

    pub fn width(&self) -> u32 {
        self.layout.width
    }
    pub fn height(&self) -> u32 {
        self.layout.height
    }
    /// Depth slices of level 0 (1 unless a volume).
    pub fn depth(&self) -> u32 {
        self.layout.depth
    }
    pub fn mip_levels(&self) -> u32 {
        self.layout.mip_levels
    }
    /// Array elements (whole cubes for cube maps).
    pub fn array_size(&self) -> u32 {
        self.layout.array_size
    }
    /// Faces per element: 6 for cube maps, 1 otherwise.
    pub fn faces(&self) -> u32 {
        self.layout.faces()
    }
    pub fn kind(&self) -> TextureKind {
        self.layout.kind
    }
    pub fn is_cube(&self) -> bool {
        self.layout.kind == TextureKind::Cube
    }
    pub fn is_volume(&self) -> bool {
        self.layout.kind == TextureKind::Volume
    }
    pub fn header_kind(&self) -> HeaderKind {
        self.layout.header_kind
    }
    /// The DXGI name, or a legacy name (see [`DdsInfo::format`]).
    pub fn format_name(&self) -> &str {
        &self.layout.format.name
    }
    /// The DXGI format with bit-identical texels of the same meaning, or
    /// [`DxgiFormat::UNKNOWN`] (then only the CPU decode shows it right).
    pub fn dxgi_format(&self) -> DxgiFormat {
        self.layout.format.dxgi
    }
    /// Which BC format, for a native compressed upload.
    pub fn bc_format(&self) -> Option<BcFormat> {
        self.layout.format.bc()
    }
    pub fn is_srgb(&self) -> bool {
        self.layout.format.srgb
    }
    /// Decodes to RGBA32F.
    pub fn is_float(&self) -> bool {
        self.layout.format.float
    }
    pub fn is_snorm(&self) -> bool {
        self.layout.format.snorm
    }
    /// Block geometry for computing `bytes_per_row` of an upload.
    pub fn block_info(&self) -> Option<BlockInfo> {
        match self.layout.format.storage {
            Storage::Blocks(block) => Some(block),
            Storage::Planar(_) => None,
        }
    }
    /// (width, height, depth) of mip `level`, each at least 1.
    pub fn mip_size(&self, level: u32) -> (u32, u32, u32) {
        self.layout.mip_size(level)
    }

    /// The stored bytes of one surface, tightly packed rows of blocks, for
    /// native GPU upload: one 2D level of one layer / face, or for volumes
    /// the whole 3D level (all its slices, slice after slice).
    pub fn surface_bytes(&self, layer: u32, face: u32, mip: u32) -> Result<&[u8], DdsError> {
        let (start, len) = self.layout.level_range(layer, face, mip)?;
        let start = to_usize(self.layout.data_offset + start)?;
        let end = start.checked_add(to_usize(len)?).ok_or(DdsError::TooLargeForMemory { bytes: len })?;
        self.bytes.get(start..end).ok_or(DdsError::OutOfRange {
            what: Part::MipLevel,
            index: mip,
            count: self.layout.mip_levels,
        })
    }

    /// The header table.
    pub fn info(&self) -> DdsInfo {
        let layout = &self.layout;
        let texels_rgba8 = layout.decoded_bytes / if layout.format.float { 4 } else { 1 };
        DdsInfo {
            width: layout.width,
            height: layout.height,
            depth: layout.depth,
            mip_levels: layout.mip_levels,
            array_size: layout.array_size,
            faces: layout.faces(),
            format: layout.format.name.clone(),
            dxgi_format: layout.format.dxgi.0,
            dimension: match layout.kind {
                TextureKind::Texture1d => "1D",
                TextureKind::Texture2d => "2D",
                TextureKind::Cube => "cube",
                TextureKind::Volume => "3D",
            },
            is_cube: self.is_cube(),
            is_volume: self.is_volume(),
            legacy_fourcc: layout.format.legacy_fourcc.clone(),
            header: layout.header_kind.name(),
            bytes_per_level: layout.level_bytes.clone(),
            total_bytes: layout.total_bytes,
            trailing_bytes: layout.trailing_bytes,
            compression_ratio: texels_rgba8 as f64 / layout.total_bytes.max(1) as f64,
            is_srgb: layout.format.srgb,
            is_block_compressed: layout.format.bc().is_some(),
            is_float: layout.format.float,
            is_snorm: layout.format.snorm,
            block: self.block_info(),
            decodes_to: if layout.format.float { "rgba32f" } else { "rgba8" },
        }
    }
}
