//! Every way reading or writing a DDS file can fail, as typed facts; each
//! is worded, in any language, by `DdsError::message` (the `message`
//! module) into a message a student can act on.

/// Why a DDS file was refused, or why writing one failed: the facts, which
/// [`DdsError::message`] words in a language (one template a refusal, in the
/// catalogue's [`DdsErrorText`](crate::words::dds_error_text::DdsErrorText)).
///
/// The `Display` text is the English message, meant to be shown as it is,
/// as the CLI's one-line error.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum DdsError {
    Empty,
    NotDds {
        /// The first bytes, printable characters only.
        found: String,
        /// What the file looks like instead.
        hint: NotDdsHint,
    },
    TruncatedHeader {
        len: u64,
    },
    MissingDx10Header {
        len: u64,
    },
    InvalidHeader {
        reason: HeaderProblem,
    },
    ZeroSize {
        width: u32,
        height: u32,
        depth: u32,
        depth_text: String,
    },
    TooLarge {
        width: u32,
        height: u32,
        depth: u32,
        depth_text: String,
        max: u32,
    },
    TooManyMips {
        mips: u32,
        size: String,
        max: u32,
    },
    /// `layers` slices: `array_size` layers, or as many cubes of `cube_faces` faces.
    TooManyLayers {
        layers: u64,
        array_size: u32,
        cube_faces: Option<u32>,
        max: u32,
    },
    UnsupportedFormat {
        what: Unsupported,
    },
    Truncated {
        format: String,
        surface: SurfaceName,
        needed: u64,
        left: u64,
    },
    /// `what`: which size overflowed, in the reader's own (English) words.
    SizeOverflow {
        what: String,
    },
    DecodedTooLarge {
        bytes: u64,
        max: u64,
    },
    TooLargeForMemory {
        bytes: u64,
    },
    OutOfRange {
        what: Part,
        index: u32,
        count: u32,
    },
    /// `reason`: the decoder's own words.
    Decode {
        format: String,
        reason: String,
    },
    /// `reason`: the writer's own words.
    Encode {
        reason: String,
    },
}

impl std::error::Error for DdsError {}

/// What a file that is not a DDS file looks like instead, by its first bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotDdsHint {
    Nothing,
    Png,
    Jpeg,
    Ktx,
    Gif,
    Bmp,
    Radiance,
    /// `dds ` or `DDS` without the space: the magic's case or its space.
    MagicCase,
}

/// What is wrong with a DDS header.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum HeaderProblem {
    /// The size field (always 124).
    HeaderSize(u32),
    /// The pixel format's size field (always 32).
    PixelFormatSize(u32),
    /// The legacy pixel format's bits per texel.
    RgbBitCount(u32),
    /// A DXGI format number that does not exist.
    DxgiFormat(u32),
    ResourceDimension(u32),
    AlphaMode(u32),
    /// A volume's array size (must be 1).
    VolumeArraySize(u32),
    /// The file ends inside its header.
    Ends,
    /// A cube map that is not a 2D texture.
    CubeNot2d,
    CubeAndVolume,
    /// A legacy cube map naming none of its faces.
    CubeNoFaces,
    /// The header reader's own words.
    Other(String),
}

/// Why a format cannot be decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Unsupported {
    /// A signed (bump map) or YUV legacy format, `bits` a texel, with its bit `masks`.
    LegacySigned { bits: u32, masks: String },
    /// Legacy bit `masks` that name no usable channel.
    LegacyMasks { bits: u32, masks: String },
    /// A DXGI format Texel Lab does not decode.
    Dxgi { name: String, why: DxgiWhy },
    /// A legacy FourCC Texel Lab does not decode.
    FourCc { code: String, why: FourCcWhy },
}

/// What kind of DXGI format an undecodable one is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DxgiWhy {
    Nothing,
    Integer,
    DepthStencil,
    Typeless,
}

/// What family an undecodable FourCC belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FourCcWhy {
    Nothing,
    Atc,
    Astc,
    Etc,
    Pvrtc,
}

/// Which surface of a file: "level 3", "layer 2, level 3", "face 4 (+Z),
/// level 0", "cube 1 face 0 (+X), level 2", or all the data.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SurfaceName {
    Level { level: u32 },
    Layer { layer: u64, level: u32 },
    Face { face: u64, name: &'static str, level: u32 },
    CubeFace { cube: u64, face: u64, name: &'static str, level: u32 },
    Data,
}

/// The part of a file a request named that the file does not have.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    ArrayLayer,
    CubeFace,
    MipLevel,
    DepthSlice,
}

impl DdsError {
    /// A short, stable name for the kind of refusal, for counting and logs
    /// (e.g. the corpus test's "refused by reason" table).
    pub fn kind(&self) -> &'static str {
        match self {
            DdsError::Empty => "empty",
            DdsError::NotDds { .. } => "not-dds",
            DdsError::TruncatedHeader { .. } => "truncated-header",
            DdsError::MissingDx10Header { .. } => "missing-dx10-header",
            DdsError::InvalidHeader { .. } => "invalid-header",
            DdsError::ZeroSize { .. } => "zero-size",
            DdsError::TooLarge { .. } => "too-large",
            DdsError::TooManyMips { .. } => "too-many-mips",
            DdsError::TooManyLayers { .. } => "too-many-layers",
            DdsError::UnsupportedFormat { .. } => "unsupported-format",
            DdsError::Truncated { .. } => "truncated-data",
            DdsError::SizeOverflow { .. } => "size-overflow",
            DdsError::DecodedTooLarge { .. } => "decoded-too-large",
            DdsError::TooLargeForMemory { .. } => "too-large-for-memory",
            DdsError::OutOfRange { .. } => "out-of-range",
            DdsError::Decode { .. } => "decode",
            DdsError::Encode { .. } => "encode",
        }
    }

    pub(crate) fn encode(reason: impl Into<String>) -> DdsError {
        DdsError::Encode { reason: reason.into() }
    }

    pub(crate) fn invalid_header(reason: HeaderProblem) -> DdsError {
        DdsError::InvalidHeader { reason }
    }
}

/// " x 16" for volumes, "" otherwise: how sizes read in messages.
pub(crate) fn depth_text(depth: u32, is_volume: bool) -> String {
    if is_volume { format!(" x {depth}") } else { String::new() }
}

/// Translates the `dds` crate's header errors into ours.
pub(crate) fn from_header_error(error: &dds::HeaderError) -> DdsError {
    use dds::HeaderError as H;
    let reason = match error {
        H::InvalidMagicBytes(bytes) => return not_dds(bytes),
        H::InvalidHeaderSize(size) => HeaderProblem::HeaderSize(*size),
        H::InvalidPixelFormatSize(size) => HeaderProblem::PixelFormatSize(*size),
        H::InvalidRgbBitCount(bits) => HeaderProblem::RgbBitCount(*bits),
        H::InvalidDxgiFormat(format) => HeaderProblem::DxgiFormat(*format),
        H::InvalidResourceDimension(dimension) => HeaderProblem::ResourceDimension(*dimension),
        H::InvalidAlphaMode(mode) => HeaderProblem::AlphaMode(*mode),
        H::InvalidArraySizeForTexture3D(size) => HeaderProblem::VolumeArraySize(*size),
        H::Io(_) => HeaderProblem::Ends,
        other => HeaderProblem::Other(other.to_string()),
    };
    DdsError::InvalidHeader { reason }
}

/// The refusal for a file whose first four bytes are not `DDS `.
pub(crate) fn not_dds(start: &[u8]) -> DdsError {
    let found: String =
        start.iter().take(4).filter(|b| b.is_ascii_graphic() || **b == b' ').map(|&b| char::from(b)).collect();
    let hint = if start.starts_with(b"\x89PNG") {
        NotDdsHint::Png
    } else if start.starts_with(&[0xFF, 0xD8, 0xFF]) {
        NotDdsHint::Jpeg
    } else if start.starts_with(b"\xABKTX") {
        NotDdsHint::Ktx
    } else if start.starts_with(b"GIF8") {
        NotDdsHint::Gif
    } else if start.starts_with(b"BM") {
        NotDdsHint::Bmp
    } else if start.starts_with(b"#?RADIANCE") || start.starts_with(b"#?RGBE") {
        NotDdsHint::Radiance
    } else if start.starts_with(b"dds ") || start.starts_with(b"DDS") {
        NotDdsHint::MagicCase
    } else {
        NotDdsHint::Nothing
    };
    DdsError::NotDds { found, hint }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_read_well() {
        assert_eq!(
            not_dds(b"\x89PNG\r\n").to_string(),
            "not a DDS file: it starts with 'PNG' instead of 'DDS ' (it looks like a PNG image)"
        );
        let error = DdsError::Truncated {
            format: "BC7".into(),
            surface: SurfaceName::Level { level: 3 },
            needed: 1024,
            left: 512,
        };
        assert_eq!(error.to_string(), "BC7 data is truncated: level 3 needs 1024 bytes, the file has 512 left");
        let error = DdsError::TooManyMips { mips: 255, size: "256 x 256".into(), max: 9 };
        assert_eq!(
            error.to_string(),
            "this file says it has 255 mip levels, but a 256 x 256 texture can have at most 9"
        );
        assert_eq!(DdsError::Empty.to_string(), "the file is empty");
    }
}
