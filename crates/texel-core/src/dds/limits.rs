//! Caps checked before anything is allocated, and the checked size
//! arithmetic behind them (all in `u64`, converted to `usize` with
//! `try_from` only at allocation, so it holds on wasm32's 32-bit `usize`).

use serde::{Deserialize, Serialize};

use super::error::DdsError;

/// What a DDS file may ask for. Every check happens in
/// [`DdsFile::parse`](super::DdsFile::parse), before any texel is allocated.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct DdsLimits {
    /// Largest width, height or depth in texels (D3D12's 2D limit is 16384).
    pub max_dimension: u32,
    /// Most 2D slices: array layers times cube faces (D3D12 allows 2048).
    pub max_array_layers: u32,
    /// Most bytes that decoding every surface may produce (RGBA8 is 4 bytes a
    /// texel, RGBA32F 16). Also caps [`DdsFile::to_texture2d`](super::DdsFile::to_texture2d).
    pub max_decoded_bytes: u64,
}

impl Default for DdsLimits {
    fn default() -> Self {
        DdsLimits { max_dimension: 16384, max_array_layers: 2048, max_decoded_bytes: 1 << 30 }
    }
}

impl DdsLimits {
    /// Small caps for fuzzing and for files from untrusted places that only
    /// need to be previewed: 4096 texels a side, 64 slices, 64 MiB decoded.
    pub fn small() -> Self {
        DdsLimits { max_dimension: 4096, max_array_layers: 64, max_decoded_bytes: 64 << 20 }
    }
}

/// `floor(log2(max(width, height, depth))) + 1`: the full chain down to 1 x 1 x 1.
pub fn max_mip_levels(width: u32, height: u32, depth: u32) -> u32 {
    32 - width.max(height).max(depth).max(1).leading_zeros()
}

/// The size of mip `level` along one axis: halved per level, never below 1.
pub fn mip_dimension(size: u32, level: u32) -> u32 {
    size.checked_shr(level).unwrap_or(0).max(1)
}

/// `ceil(value / divisor)` in `u64` (divisor > 0).
pub(crate) fn div_ceil(value: u64, divisor: u64) -> u64 {
    value.div_ceil(divisor.max(1))
}

/// Multiplies, naming what overflowed.
pub(crate) fn mul(a: u64, b: u64, what: &str) -> Result<u64, DdsError> {
    a.checked_mul(b).ok_or_else(|| DdsError::SizeOverflow { what: what.to_owned() })
}

/// Adds, naming what overflowed.
pub(crate) fn add(a: u64, b: u64, what: &str) -> Result<u64, DdsError> {
    a.checked_add(b).ok_or_else(|| DdsError::SizeOverflow { what: what.to_owned() })
}

/// A byte count as `usize`, or a typed refusal where this machine cannot
/// address it (wasm32: anything over 4 GiB; and never over `isize::MAX`).
pub(crate) fn to_usize(bytes: u64) -> Result<usize, DdsError> {
    let size = usize::try_from(bytes).map_err(|_| DdsError::TooLargeForMemory { bytes })?;
    isize::try_from(size).map_err(|_| DdsError::TooLargeForMemory { bytes })?;
    Ok(size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mip_counts() {
        assert_eq!(max_mip_levels(1, 1, 1), 1);
        assert_eq!(max_mip_levels(256, 256, 1), 9);
        assert_eq!(max_mip_levels(129, 66, 1), 8);
        assert_eq!(max_mip_levels(1, 1, 1024), 11);
        assert_eq!(max_mip_levels(0, 0, 0), 1);
        assert_eq!(max_mip_levels(u32::MAX, 1, 1), 32);
        assert_eq!(max_mip_levels(1 << 31, 1, 1), 32);
    }

    #[test]
    fn mip_dimensions_never_reach_zero() {
        assert_eq!(mip_dimension(129, 0), 129);
        assert_eq!(mip_dimension(129, 1), 64);
        assert_eq!(mip_dimension(129, 7), 1);
        assert_eq!(mip_dimension(129, 8), 1);
        assert_eq!(mip_dimension(u32::MAX, 31), 1);
        assert_eq!(mip_dimension(u32::MAX, 32), 1);
        assert_eq!(mip_dimension(u32::MAX, 255), 1);
    }

    #[test]
    fn checked_arithmetic_refuses_overflow() {
        assert_eq!(mul(1 << 32, 1 << 31, "x"), Ok(1 << 63));
        assert!(matches!(mul(1 << 32, 1 << 32, "level 0"), Err(DdsError::SizeOverflow { .. })));
        assert!(matches!(add(u64::MAX, 1, "total"), Err(DdsError::SizeOverflow { .. })));
        assert_eq!(div_ceil(129, 4), 33);
        assert_eq!(div_ceil(128, 4), 32);
        assert_eq!(div_ceil(0, 4), 0);
        // The largest surface a header can describe, (2^32 - 1)^2 texels, is 2^60
        // blocks: 2^63 bytes of BC1 still fit u64, 2^64 of BC7 do not.
        let blocks = mul(div_ceil(u64::from(u32::MAX), 4), div_ceil(u64::from(u32::MAX), 4), "blocks").expect("fits");
        assert_eq!(mul(blocks, 8, "BC1"), Ok(1 << 63));
        assert!(mul(blocks, 16, "BC7").is_err());
    }

    #[test]
    fn usize_conversion_is_checked() {
        assert_eq!(to_usize(1024), Ok(1024));
        assert!(matches!(to_usize(u64::MAX), Err(DdsError::TooLargeForMemory { .. })));
        #[cfg(target_pointer_width = "32")]
        assert!(matches!(to_usize(1 << 32), Err(DdsError::TooLargeForMemory { .. })));
        #[cfg(target_pointer_width = "32")]
        assert!(matches!(to_usize(1 << 31), Err(DdsError::TooLargeForMemory { .. })));
    }

    #[test]
    fn defaults_are_d3d12s() {
        let limits = DdsLimits::default();
        assert_eq!(limits.max_dimension, 16384);
        assert_eq!(limits.max_array_layers, 2048);
        assert_eq!(limits.max_decoded_bytes, 1 << 30);
        assert_eq!(max_mip_levels(limits.max_dimension, 1, 1), 15);
    }
}
