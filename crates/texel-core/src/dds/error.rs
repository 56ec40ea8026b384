//! Every way reading or writing a DDS file can fail, each with a message a
//! student can act on.

/// Why a DDS file was refused, or why writing one failed.
///
/// The `Display` text is meant to be shown as it is, in the viewer's panel or
/// as the CLI's one-line error.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DdsError {
    #[error("the file is empty")]
    Empty,

    #[error("not a DDS file: it starts with '{found}' instead of 'DDS '{hint}")]
    NotDds {
        /// The first bytes, printable characters only.
        found: String,
        /// What the file looks like instead, e.g. " (it looks like a PNG image)", or "".
        hint: String,
    },

    #[error(
        "the file is too short to be a DDS file: it has {len} bytes, but the magic 'DDS ' and the header alone take 128"
    )]
    TruncatedHeader { len: u64 },

    #[error(
        "the header says a DX10 header follows (FourCC 'DX10'), but the file ends after {len} bytes; a DDS file with a DX10 header has at least 148"
    )]
    MissingDx10Header { len: u64 },

    #[error("the DDS header is invalid: {reason}")]
    InvalidHeader { reason: String },

    #[error("this file says it is {width} x {height}{depth_text}: every side must be at least 1 texel")]
    ZeroSize { width: u32, height: u32, depth: u32, depth_text: String },

    #[error("this file says it is {width} x {height}{depth_text}, but the largest side allowed is {max} texels")]
    TooLarge { width: u32, height: u32, depth: u32, depth_text: String, max: u32 },

    #[error("this file says it has {mips} mip levels, but a {size} texture can have at most {max}")]
    TooManyMips { mips: u32, size: String, max: u32 },

    #[error("this file says it has {layers} texture slices ({what}), but at most {max} are allowed")]
    TooManyLayers { layers: u64, what: String, max: u32 },

    #[error("{what}")]
    UnsupportedFormat { what: String },

    #[error("{format} data is truncated: {surface} needs {needed} bytes, the file has {left} left")]
    Truncated { format: String, surface: String, needed: u64, left: u64 },

    #[error("the sizes in this header do not fit in 64-bit arithmetic: {what}")]
    SizeOverflow { what: String },

    #[error("decoding every surface of this file would take {bytes} bytes, more than the limit of {max}")]
    DecodedTooLarge { bytes: u64, max: u64 },

    #[error("this needs {bytes} bytes in one piece, more than this machine can address")]
    TooLargeForMemory { bytes: u64 },

    #[error("there is no {what} {index}: this file has {count}")]
    OutOfRange { what: &'static str, index: u32, count: u32 },

    #[error("could not decode {format}: {reason}")]
    Decode { format: String, reason: String },

    #[error("cannot write this DDS file: {reason}")]
    Encode { reason: String },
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

    pub(crate) fn invalid_header(reason: impl Into<String>) -> DdsError {
        DdsError::InvalidHeader { reason: reason.into() }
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
        H::InvalidHeaderSize(size) => {
            format!("its size field says {size} bytes, but a DDS header is always 124")
        }
        H::InvalidPixelFormatSize(size) => {
            format!("its pixel-format size field says {size} bytes, but it must be 32")
        }
        H::InvalidRgbBitCount(bits) => {
            format!("the legacy pixel format says {bits} bits per texel; only 8, 16, 24 and 32 exist")
        }
        H::InvalidDxgiFormat(format) => {
            format!("the DX10 header names DXGI format {format}, which does not exist")
        }
        H::InvalidResourceDimension(dimension) => {
            format!("the DX10 header's resource dimension is {dimension}; a texture must be 2 (1D), 3 (2D) or 4 (3D)")
        }
        H::InvalidAlphaMode(mode) => {
            format!("the DX10 header's alpha mode is {mode}; only 0 to 4 exist")
        }
        H::InvalidArraySizeForTexture3D(size) => {
            format!("a volume (3D) texture must have array size 1, this one says {size}")
        }
        H::Io(_) => "the file ends inside its header".to_owned(),
        other => other.to_string(),
    };
    DdsError::InvalidHeader { reason }
}

/// The refusal for a file whose first four bytes are not `DDS `.
pub(crate) fn not_dds(start: &[u8]) -> DdsError {
    let found: String =
        start.iter().take(4).filter(|b| b.is_ascii_graphic() || **b == b' ').map(|&b| char::from(b)).collect();
    let hint = if start.starts_with(b"\x89PNG") {
        " (it looks like a PNG image)"
    } else if start.starts_with(&[0xFF, 0xD8, 0xFF]) {
        " (it looks like a JPEG image)"
    } else if start.starts_with(b"\xABKTX") {
        " (it looks like a KTX texture)"
    } else if start.starts_with(b"GIF8") {
        " (it looks like a GIF image)"
    } else if start.starts_with(b"BM") {
        " (it looks like a BMP image)"
    } else if start.starts_with(b"#?RADIANCE") || start.starts_with(b"#?RGBE") {
        " (it looks like a Radiance HDR image)"
    } else if start.starts_with(b"dds ") || start.starts_with(b"DDS") {
        " (the magic must be exactly 'DDS ' with a capital DDS and a space)"
    } else {
        ""
    };
    DdsError::NotDds { found, hint: hint.to_owned() }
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
        let error = DdsError::Truncated { format: "BC7".into(), surface: "level 3".into(), needed: 1024, left: 512 };
        assert_eq!(error.to_string(), "BC7 data is truncated: level 3 needs 1024 bytes, the file has 512 left");
        let error = DdsError::TooManyMips { mips: 255, size: "256 x 256".into(), max: 9 };
        assert_eq!(
            error.to_string(),
            "this file says it has 255 mip levels, but a 256 x 256 texture can have at most 9"
        );
        assert_eq!(DdsError::Empty.to_string(), "the file is empty");
    }
}
