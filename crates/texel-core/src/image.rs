//! A plain RGBA8 image: what procedural textures produce, what readback
//! returns and what the CLI writes.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first, 4 bytes a texel.
    pub pixels: Vec<u8>,
}

#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ImageError {
    #[error("an image of {width} x {height} texels needs {expected} bytes, got {actual}")]
    WrongLength { width: u32, height: u32, expected: usize, actual: usize },
    #[error("an image of {width} x {height} texels is too large for this machine's memory")]
    TooLarge { width: u32, height: u32 },
}

impl RgbaImage {
    /// Byte length of a `width x height` RGBA8 image, or `None` where it
    /// overflows `usize` (which is 32 bits on wasm32).
    pub fn byte_len(width: u32, height: u32) -> Option<usize> {
        usize::try_from(width).ok()?.checked_mul(usize::try_from(height).ok()?)?.checked_mul(4)
    }

    pub fn new(width: u32, height: u32) -> Result<Self, ImageError> {
        let len = Self::byte_len(width, height).ok_or(ImageError::TooLarge { width, height })?;
        Ok(Self { width, height, pixels: vec![0; len] })
    }

    pub fn from_pixels(width: u32, height: u32, pixels: Vec<u8>) -> Result<Self, ImageError> {
        let expected = Self::byte_len(width, height).ok_or(ImageError::TooLarge { width, height })?;
        if pixels.len() != expected {
            return Err(ImageError::WrongLength { width, height, expected, actual: pixels.len() });
        }
        Ok(Self { width, height, pixels })
    }

    fn offset(&self, x: u32, y: u32) -> usize {
        (y as usize * self.width as usize + x as usize) * 4
    }

    /// The texel at (x, y). Callers index inside the image; out-of-range
    /// coordinates are clamped to the edge rather than panicking.
    pub fn get(&self, x: u32, y: u32) -> [u8; 4] {
        let x = x.min(self.width.saturating_sub(1));
        let y = y.min(self.height.saturating_sub(1));
        let i = self.offset(x, y);
        match self.pixels.get(i..i + 4) {
            Some(p) => [p[0], p[1], p[2], p[3]],
            None => [0; 4],
        }
    }

    pub fn put(&mut self, x: u32, y: u32, rgba: [u8; 4]) {
        if x < self.width && y < self.height {
            let i = self.offset(x, y);
            self.pixels[i..i + 4].copy_from_slice(&rgba);
        }
    }
}

/// sRGB transfer functions (IEC 61966-2-1), as D3D and WebGPU apply them to
/// `*_SRGB` formats.
pub mod srgb {
    pub fn to_linear(encoded: f32) -> f32 {
        if encoded <= 0.04045 { encoded / 12.92 } else { ((encoded + 0.055) / 1.055).powf(2.4) }
    }

    pub fn from_linear(linear: f32) -> f32 {
        let linear = linear.clamp(0.0, 1.0);
        if linear <= 0.003_130_8 { linear * 12.92 } else { 1.055 * linear.powf(1.0 / 2.4) - 0.055 }
    }

    pub fn byte_to_linear(byte: u8) -> f32 {
        to_linear(f32::from(byte) / 255.0)
    }

    pub fn linear_to_byte(linear: f32) -> u8 {
        // Round to nearest, as the D3D float -> UNORM conversion rules ask.
        (from_linear(linear) * 255.0 + 0.5) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips_every_byte() {
        for byte in 0..=255u8 {
            assert_eq!(srgb::linear_to_byte(srgb::byte_to_linear(byte)), byte);
        }
    }

    #[test]
    fn sizes_are_checked() {
        assert_eq!(RgbaImage::byte_len(u32::MAX, u32::MAX), None);
        assert!(RgbaImage::new(u32::MAX, u32::MAX).is_err());
        assert_eq!(RgbaImage::byte_len(3, 2), Some(24));
        assert!(matches!(RgbaImage::from_pixels(2, 2, vec![0; 15]), Err(ImageError::WrongLength { .. })));
    }

    #[test]
    fn out_of_range_access_is_harmless() {
        let mut image = RgbaImage::new(2, 2).expect("small image");
        image.put(5, 5, [1, 2, 3, 4]);
        image.put(1, 1, [9, 8, 7, 6]);
        assert_eq!(image.get(7, 7), [9, 8, 7, 6]);
    }
}
