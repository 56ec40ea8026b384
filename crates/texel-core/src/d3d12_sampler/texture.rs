//! The CPU texture model the reference sampler reads: linear-light RGBA mip
//! levels, their validation, and decoding from RGBA8 (sRGB or linear).

use serde::{Deserialize, Serialize};

use crate::image::{RgbaImage, srgb};
use crate::mip::{ColorSpace, MipChain};

/// One mip level: linear-light RGBA, row-major, top row first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Level {
    pub width: u32,
    pub height: u32,
    pub texels: Vec<[f32; 4]>,
}

/// A 2D texture with its mip chain, level 0 first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Texture2d {
    pub levels: Vec<Level>,
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextureError {
    #[error("the texture has no mip levels")]
    NoLevels,
    #[error("mip level {level} is {width} x {height}: a level needs at least one texel")]
    EmptyLevel { level: usize, width: u32, height: u32 },
    #[error("mip level {level} is {width} x {height} and needs {expected} texels, got {actual}")]
    WrongLength { level: usize, width: u32, height: u32, expected: usize, actual: usize },
    #[error("a {width} x {height} level is too large for this machine's memory")]
    TooLarge { width: u32, height: u32 },
}

/// `width * height`, or `None` where the level could not even be allocated
/// (its byte size must fit `isize`; `usize` is 32 bits on wasm32).
fn texel_count(width: u32, height: u32) -> Option<usize> {
    let count = usize::try_from(width).ok()?.checked_mul(usize::try_from(height).ok()?)?;
    let bytes = count.checked_mul(size_of::<[f32; 4]>())?;
    isize::try_from(bytes).ok()?;
    Some(count)
}

impl Level {
    pub fn new(width: u32, height: u32, texels: Vec<[f32; 4]>) -> Result<Level, TextureError> {
        let level = Level { width, height, texels };
        level.check(0)?;
        Ok(level)
    }

    /// A level filled with one colour.
    pub fn solid(width: u32, height: u32, rgba: [f32; 4]) -> Result<Level, TextureError> {
        let count = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        Level::new(width, height, vec![rgba; count])
    }

    /// Decodes `*_UNORM_SRGB` RGBA8 bytes to linear light (alpha is never sRGB-encoded).
    pub fn from_srgb_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Level, TextureError> {
        let expected = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        let actual = bytes.len() / 4;
        if bytes.len() % 4 != 0 || actual != expected {
            return Err(TextureError::WrongLength { level: 0, width, height, expected, actual });
        }
        Level::new(width, height, bytes.chunks_exact(4).map(|px| decode_rgba8(px, ColorSpace::Srgb)).collect())
    }

    /// An RGBA8 image, decoded as its colour space says (`Srgb` decodes RGB,
    /// `Linear` divides by 255).
    pub fn from_rgba8(image: &RgbaImage, space: ColorSpace) -> Result<Level, TextureError> {
        let texels = image.pixels.chunks_exact(4).map(|px| decode_rgba8(px, space)).collect();
        Level::new(image.width, image.height, texels)
    }

    fn check(&self, level: usize) -> Result<(), TextureError> {
        let (width, height) = (self.width, self.height);
        if width == 0 || height == 0 {
            return Err(TextureError::EmptyLevel { level, width, height });
        }
        let expected = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        if self.texels.len() != expected {
            return Err(TextureError::WrongLength { level, width, height, expected, actual: self.texels.len() });
        }
        Ok(())
    }

    /// The texel at (x, y); `None` outside the level (callers address first).
    pub(super) fn texel(&self, x: u32, y: u32) -> Option<[f32; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let index = usize::try_from(y)
            .ok()?
            .checked_mul(usize::try_from(self.width).ok()?)?
            .checked_add(usize::try_from(x).ok()?)?;
        self.texels.get(index).copied()
    }
}

fn decode_rgba8(px: &[u8], space: ColorSpace) -> [f32; 4] {
    std::array::from_fn(|channel| {
        let byte = px.get(channel).copied().unwrap_or(0);
        match (space, channel) {
            (ColorSpace::Srgb, 0..=2) => srgb::byte_to_linear(byte),
            _ => f32::from(byte) / 255.0,
        }
    })
}

impl Texture2d {
    pub fn new(levels: Vec<Level>) -> Result<Texture2d, TextureError> {
        let texture = Texture2d { levels };
        texture.validate()?;
        Ok(texture)
    }

    /// A single-level texture from `*_UNORM_SRGB` RGBA8 bytes.
    pub fn from_srgb_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Texture2d, TextureError> {
        Texture2d::new(vec![Level::from_srgb_rgba8(width, height, bytes)?])
    }

    /// Every level of a generated (or loaded) RGBA8 mip chain.
    pub fn from_mip_chain(chain: &MipChain, space: ColorSpace) -> Result<Texture2d, TextureError> {
        let levels = chain.levels.iter().map(|image| Level::from_rgba8(image, space)).collect::<Result<_, _>>()?;
        Texture2d::new(levels)
    }

    /// At least one level, each non-empty with exactly width x height texels.
    /// The fields are public, so [`sample`](super::sample) checks this again.
    pub fn validate(&self) -> Result<(), TextureError> {
        if self.levels.is_empty() {
            return Err(TextureError::NoLevels);
        }
        self.levels.iter().enumerate().try_for_each(|(index, level)| level.check(index))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::test_support::{RED, close};
    use crate::d3d12_sampler::{Lod, SampleError, SamplerDesc, sample};

    #[test]
    fn malformed_textures_are_errors() {
        let sampler = SamplerDesc::default();
        let empty = Texture2d { levels: vec![] };
        assert_eq!(
            sample(&empty, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::NoLevels))
        );
        let zero = Texture2d { levels: vec![Level { width: 0, height: 4, texels: vec![] }] };
        assert!(matches!(
            sample(&zero, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::EmptyLevel { level: 0, .. }))
        ));
        let short = Texture2d { levels: vec![Level { width: 2, height: 2, texels: vec![RED; 3] }] };
        assert!(matches!(
            sample(&short, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::WrongLength { expected: 4, actual: 3, .. }))
        ));
        assert!(matches!(Level::solid(u32::MAX, u32::MAX, RED), Err(TextureError::TooLarge { .. })));
        assert!(Texture2d::from_srgb_rgba8(2, 2, &[0; 15]).is_err());
    }

    #[test]
    fn srgb_bytes_decode_to_linear_with_linear_alpha() {
        let texture = Texture2d::from_srgb_rgba8(1, 1, &[255, 128, 0, 128]).unwrap();
        let texel = texture.levels[0].texels[0];
        assert_eq!(texel[0], 1.0);
        assert!(close(texel[1], srgb::byte_to_linear(128), 1e-7));
        assert!(close(texel[1], 0.2158, 1e-3)); // sRGB 128 is about 22 % linear light
        assert_eq!(texel[2], 0.0);
        assert!(close(texel[3], 128.0 / 255.0, 1e-7));

        let image = RgbaImage::from_pixels(2, 2, vec![255; 16]).unwrap();
        let chain = MipChain::generate(image, ColorSpace::Srgb).unwrap();
        let texture = Texture2d::from_mip_chain(&chain, ColorSpace::Srgb).unwrap();
        assert_eq!(texture.levels.len(), 2);
        assert_eq!((texture.levels[1].width, texture.levels[1].height), (1, 1));
    }
}
