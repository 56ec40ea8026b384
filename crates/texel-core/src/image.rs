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

/// Why an image could not be made: [`ImageError::message`] words it in a
/// language; `Display` is the English.
#[derive(Debug, PartialEq, Eq)]
pub enum ImageError {
    WrongLength { width: u32, height: u32, expected: usize, actual: usize },
    TooLarge { width: u32, height: u32 },
}

impl ImageError {
    /// The refusal in the words of `text` (the UI language's [`FileText`](crate::words::file_text::FileText)).
    pub fn message(&self, text: &crate::words::file_text::FileText) -> String {
        use crate::words::template::fill;
        match self {
            ImageError::WrongLength { width, height, expected, actual } => {
                fill(text.image_wrong_length, &[width, height, expected, actual])
            }
            ImageError::TooLarge { width, height } => fill(text.image_too_large, &[width, height]),
        }
    }
}

impl std::fmt::Display for ImageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(&crate::words::file_text::EN))
    }
}

impl std::error::Error for ImageError {}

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

    /// `to_linear(byte / 255)`, from a table made once (mip chains and
    /// decoders call it per channel; `powf` per call cost 8x the linear path).
    pub fn byte_to_linear(byte: u8) -> f32 {
        static TABLE: std::sync::OnceLock<[f32; 256]> = std::sync::OnceLock::new();
        TABLE.get_or_init(|| std::array::from_fn(|i| to_linear(i as f32 / 255.0)))[usize::from(byte)]
    }

    /// The formula `linear_to_byte` gives, one `powf` per call.
    fn linear_to_byte_exact(linear: f32) -> u8 {
        // Round to nearest, as the D3D float -> UNORM conversion rules ask.
        (from_linear(linear) * 255.0 + 0.5) as u8
    }

    /// For each byte k in 1..=255, the smallest f32 that encodes to k or
    /// more: found once by bisection over the f32 bit patterns of [0, 1]
    /// (ordered like the integers), so a lookup gives exactly the formula's
    /// byte for every input.
    fn thresholds() -> &'static [f32; 255] {
        static TABLE: std::sync::OnceLock<[f32; 255]> = std::sync::OnceLock::new();
        TABLE.get_or_init(|| {
            std::array::from_fn(|i| {
                let wanted = i as u8 + 1;
                let (mut low, mut high) = (0u32, 1.0f32.to_bits());
                // linear_to_byte_exact(0) = 0 < wanted <= 255 = linear_to_byte_exact(1).
                while high - low > 1 {
                    let middle = low + (high - low) / 2;
                    if linear_to_byte_exact(f32::from_bits(middle)) >= wanted { high = middle } else { low = middle }
                }
                f32::from_bits(high)
            })
        })
    }

    /// The sRGB-encoded byte of a linear value (clamped to [0, 1]; NaN gives 0).
    pub fn linear_to_byte(linear: f32) -> u8 {
        if linear.is_nan() {
            return 0;
        }
        thresholds().partition_point(|&threshold| threshold <= linear) as u8
    }

    #[cfg(test)]
    pub(super) fn linear_to_byte_formula(linear: f32) -> u8 {
        linear_to_byte_exact(linear)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table lookups give exactly the formulas' results: around every
    /// threshold, over a sweep of [0, 1]'s bit patterns, and outside it.
    #[test]
    fn srgb_tables_match_the_formulas() {
        for byte in 0..=255u8 {
            assert_eq!(srgb::byte_to_linear(byte).to_bits(), srgb::to_linear(f32::from(byte) / 255.0).to_bits());
        }
        let check = |x: f32| assert_eq!(srgb::linear_to_byte(x), srgb::linear_to_byte_formula(x), "at {x:e}");
        let one = 1.0f32.to_bits();
        for bits in (0..=one).step_by(997) {
            check(f32::from_bits(bits));
        }
        // Around every switch from one byte to the next (found by the formula itself).
        let mut previous = 0;
        for bits in (0..=one).step_by(1 << 12) {
            let byte = srgb::linear_to_byte_formula(f32::from_bits(bits));
            if byte != previous {
                for near in bits.saturating_sub(1 << 12)..=bits {
                    check(f32::from_bits(near));
                }
                previous = byte;
            }
        }
        for x in [-1.0, -0.0, 0.0, 1.0, 1.5, f32::INFINITY, f32::NEG_INFINITY, f32::MIN_POSITIVE, f32::NAN] {
            check(x);
        }
    }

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
