//! The DXGI formats the lecture lists, and one stored byte pattern read
//! every way a format's channel type reads it (UNORM, SNORM, UINT, SINT,
//! sRGB), as Direct3D's conversion rules say.

use crate::image::srgb;

/// How a format's channels turn stored bits into what a shader sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelType {
    Float,
    Unorm,
    Snorm,
    Uint,
    Sint,
    /// Bits with no type yet: a view (SRV/RTV) gives them one.
    Typeless,
    /// UNORM whose RGB are sRGB-encoded: decoded to linear when sampled.
    UnormSrgb,
    /// 4 x 4 texel blocks (block compression), decoded by the sampler.
    BlockCompressed,
}

impl ChannelType {
    /// The suffix that names it in DXGI: `UNORM`, `_SRGB`, `BC`, ...
    pub fn short_name(self) -> &'static str {
        match self {
            ChannelType::Float => "FLOAT",
            ChannelType::Unorm => "UNORM",
            ChannelType::Snorm => "SNORM",
            ChannelType::Uint => "UINT",
            ChannelType::Sint => "SINT",
            ChannelType::Typeless => "TYPELESS",
            ChannelType::UnormSrgb => "UNORM_SRGB",
            ChannelType::BlockCompressed => "BC",
        }
    }
}

/// One row of the lecture's format table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormatRow {
    /// The DXGI name without `DXGI_FORMAT_`.
    pub name: &'static str,
    /// Bits per texel (BC: the block's bits / 16 texels).
    pub bits_per_texel: f32,
    pub channels: &'static str,
    pub channel_type: ChannelType,
}

/// The formats the lecture's slides show, in their order.
pub const SLIDE_FORMATS: &[FormatRow] = &[
    FormatRow { name: "R32G32B32_FLOAT", bits_per_texel: 96.0, channels: "RGB", channel_type: ChannelType::Float },
    FormatRow { name: "R16G16B16A16_UNORM", bits_per_texel: 64.0, channels: "RGBA", channel_type: ChannelType::Unorm },
    FormatRow { name: "R32G32_UINT", bits_per_texel: 64.0, channels: "RG", channel_type: ChannelType::Uint },
    FormatRow { name: "R8G8B8A8_UNORM", bits_per_texel: 32.0, channels: "RGBA", channel_type: ChannelType::Unorm },
    FormatRow { name: "R8G8B8A8_SNORM", bits_per_texel: 32.0, channels: "RGBA", channel_type: ChannelType::Snorm },
    FormatRow { name: "R8G8B8A8_SINT", bits_per_texel: 32.0, channels: "RGBA", channel_type: ChannelType::Sint },
    FormatRow { name: "R8G8B8A8_UINT", bits_per_texel: 32.0, channels: "RGBA", channel_type: ChannelType::Uint },
    // The book's uncompressed DDS files store B, G, R, A (or X, unused) in memory order: the
    // formats of its textures and of many back buffers.
    FormatRow { name: "B8G8R8A8_UNORM", bits_per_texel: 32.0, channels: "BGRA", channel_type: ChannelType::Unorm },
    FormatRow { name: "B8G8R8X8_UNORM", bits_per_texel: 32.0, channels: "BGRX", channel_type: ChannelType::Unorm },
    FormatRow { name: "R16G16B16A16_FLOAT", bits_per_texel: 64.0, channels: "RGBA", channel_type: ChannelType::Float },
    FormatRow {
        name: "R8G8B8A8_TYPELESS",
        bits_per_texel: 32.0,
        channels: "RGBA",
        channel_type: ChannelType::Typeless,
    },
    FormatRow {
        name: "R8G8B8A8_UNORM_SRGB",
        bits_per_texel: 32.0,
        channels: "RGBA",
        channel_type: ChannelType::UnormSrgb,
    },
    FormatRow {
        name: "BC1_UNORM",
        bits_per_texel: 4.0,
        channels: "RGB(A1)",
        channel_type: ChannelType::BlockCompressed,
    },
    FormatRow { name: "BC2_UNORM", bits_per_texel: 8.0, channels: "RGBA", channel_type: ChannelType::BlockCompressed },
    FormatRow { name: "BC3_UNORM", bits_per_texel: 8.0, channels: "RGBA", channel_type: ChannelType::BlockCompressed },
    FormatRow { name: "BC4_UNORM", bits_per_texel: 4.0, channels: "R", channel_type: ChannelType::BlockCompressed },
    FormatRow { name: "BC5_UNORM", bits_per_texel: 8.0, channels: "RG", channel_type: ChannelType::BlockCompressed },
    FormatRow {
        name: "BC6H_UF16",
        bits_per_texel: 8.0,
        channels: "RGB (HDR)",
        channel_type: ChannelType::BlockCompressed,
    },
    FormatRow { name: "BC7_UNORM", bits_per_texel: 8.0, channels: "RGBA", channel_type: ChannelType::BlockCompressed },
];

/// The channel type a DXGI name (with or without `DXGI_FORMAT_`) has, by its
/// suffix: what the DDS viewer links an opened file's format to.
pub fn channel_type_of(name: &str) -> Option<ChannelType> {
    let name = name.trim_start_matches("DXGI_FORMAT_");
    if name.starts_with("BC") {
        return Some(ChannelType::BlockCompressed);
    }
    let suffix = |s: &str| name.ends_with(s);
    Some(if suffix("_UNORM_SRGB") {
        ChannelType::UnormSrgb
    } else if suffix("_UNORM") {
        ChannelType::Unorm
    } else if suffix("_SNORM") {
        ChannelType::Snorm
    } else if suffix("_UINT") {
        ChannelType::Uint
    } else if suffix("_SINT") {
        ChannelType::Sint
    } else if suffix("_FLOAT") {
        ChannelType::Float
    } else if suffix("_TYPELESS") {
        ChannelType::Typeless
    } else {
        return None;
    })
}

/// UNORM: `x / 255`, 0..1.
pub fn unorm8(x: u8) -> f32 {
    f32::from(x) / 255.0
}

/// SNORM: the byte as two's complement, `max(x / 127, -1)` (-128 and -127 are both -1).
pub fn snorm8(x: u8) -> f32 {
    (f32::from(x as i8) / 127.0).max(-1.0)
}

/// SINT: the byte as two's complement.
pub fn sint8(x: u8) -> i32 {
    i32::from(x as i8)
}

/// UINT: the byte as it is.
pub fn uint8(x: u8) -> u32 {
    u32::from(x)
}

/// `_SRGB` colour channels: UNORM, then the sRGB curve to linear.
pub fn srgb8(x: u8) -> f32 {
    srgb::byte_to_linear(x)
}

/// Four stored bytes read through each 8-bit channel type, and all four as
/// one 32-bit word (what a TYPELESS resource viewed as R32 would give).
#[derive(Clone, Debug, PartialEq)]
pub struct BytePattern {
    pub bytes: [u8; 4],
    pub unorm: [f32; 4],
    pub snorm: [f32; 4],
    pub uint: [u32; 4],
    pub sint: [i32; 4],
    /// RGB through the sRGB curve; alpha is never sRGB-encoded.
    pub srgb: [f32; 4],
    /// Little-endian `R32_UINT` and `R32_FLOAT` of the same bytes.
    pub r32_uint: u32,
    pub r32_float: f32,
}

impl BytePattern {
    /// The four bytes read through B8G8R8A8_UNORM: the shader still gets
    /// (R, G, B, A), taken from bytes 2, 1, 0 and 3.
    pub fn bgra_unorm(&self) -> [f32; 4] {
        let [b, g, r, a] = self.unorm;
        [r, g, b, a]
    }

    pub fn new(bytes: [u8; 4]) -> Self {
        let mut srgb = bytes.map(srgb8);
        srgb[3] = unorm8(bytes[3]);
        Self {
            bytes,
            unorm: bytes.map(unorm8),
            snorm: bytes.map(snorm8),
            uint: bytes.map(uint8),
            sint: bytes.map(sint8),
            srgb,
            r32_uint: u32::from_le_bytes(bytes),
            r32_float: f32::from_le_bytes(bytes),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_decode_as_the_d3d_rules_say() {
        assert_eq!(unorm8(255), 1.0);
        assert_eq!(unorm8(0), 0.0);
        assert!((unorm8(128) - 128.0 / 255.0).abs() < 1e-7);
        assert_eq!(snorm8(0x7f), 1.0);
        assert_eq!(snorm8(0x81), -1.0);
        assert_eq!(snorm8(0x80), -1.0, "-128 clamps to -1");
        assert_eq!(snorm8(0), 0.0);
        assert!((snorm8(64) - 64.0 / 127.0).abs() < 1e-7);
        assert_eq!((sint8(0xff), uint8(0xff)), (-1, 255));
        assert_eq!((sint8(0x80), uint8(0x80)), (-128, 128));
        // The sRGB curve: 0.5 stored is about 0.214 linear; the ends stay.
        assert!((srgb8(128) - 0.2158605).abs() < 1e-5, "{}", srgb8(128));
        assert_eq!((srgb8(0), srgb8(255)), (0.0, 1.0));
        assert!((srgb8(10) - 10.0 / 255.0 / 12.92).abs() < 1e-7, "the linear toe");
    }

    #[test]
    fn one_pattern_every_way() {
        let p = BytePattern::new([0x00, 0x80, 0xff, 0x40]);
        assert_eq!(p.uint, [0, 128, 255, 64]);
        assert_eq!(p.sint, [0, -128, -1, 64]);
        assert_eq!(p.snorm[1], -1.0);
        assert_eq!(p.srgb[3], p.unorm[3], "alpha is linear in _SRGB formats");
        assert_eq!(p.r32_uint, 0x40ff_8000);
        assert_eq!(p.r32_float, f32::from_bits(0x40ff_8000));
        assert_eq!(p.bgra_unorm(), [1.0, unorm8(0x80), 0.0, unorm8(0x40)], "B8G8R8A8: red is the third byte");
    }

    #[test]
    fn the_table_and_the_suffix_rule_agree() {
        for row in SLIDE_FORMATS {
            assert_eq!(channel_type_of(row.name), Some(row.channel_type), "{}", row.name);
        }
        assert_eq!(channel_type_of("DXGI_FORMAT_BC7_UNORM_SRGB"), Some(ChannelType::BlockCompressed));
        assert_eq!(channel_type_of("B8G8R8A8_UNORM_SRGB"), Some(ChannelType::UnormSrgb));
        assert_eq!(channel_type_of("UNKNOWN"), None);
    }
}
