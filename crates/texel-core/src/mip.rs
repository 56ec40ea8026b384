//! Mip chains. Colour textures are averaged in linear light: averaging the
//! sRGB-encoded bytes would darken every level (a black/white checker would
//! turn 128 grey instead of 188).

use crate::image::{ImageError, RgbaImage, srgb};

/// How the bytes of a texture relate to light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorSpace {
    /// Colour maps (`*_UNORM_SRGB`): decode, average, encode. Alpha stays linear.
    Srgb,
    /// Data maps (normal maps, masks): average the stored values.
    Linear,
}

/// `floor(log2(max(width, height))) + 1`: the full chain down to 1 x 1.
pub fn full_mip_count(width: u32, height: u32) -> u32 {
    32 - width.max(height).max(1).leading_zeros()
}

/// Size of level `level` of a `width x height` texture (never below 1).
pub fn level_size(width: u32, height: u32, level: u32) -> (u32, u32) {
    let shrink = |d: u32| d.checked_shr(level).unwrap_or(0).max(1);
    (shrink(width), shrink(height))
}

#[derive(Clone, Debug, PartialEq)]
pub struct MipChain {
    /// Level 0 first, each level half the size of the one before (rounded down, at least 1).
    pub levels: Vec<RgbaImage>,
}

impl MipChain {
    /// The full chain of `base`, each level a 2 x 2 box filter of the one above
    /// (odd sizes clamp the footprint to the edge).
    pub fn generate(base: RgbaImage, space: ColorSpace) -> Result<Self, ImageError> {
        let count = full_mip_count(base.width, base.height);
        let mut levels = Vec::with_capacity(count as usize);
        levels.push(base);
        for _ in 1..count {
            let previous = levels.last().expect("the chain starts with the base level");
            let next = downsample(previous, space)?;
            levels.push(next);
        }
        Ok(Self { levels })
    }

    pub fn base(&self) -> &RgbaImage {
        &self.levels[0]
    }
}

fn downsample(src: &RgbaImage, space: ColorSpace) -> Result<RgbaImage, ImageError> {
    let (width, height) = ((src.width / 2).max(1), (src.height / 2).max(1));
    let mut dst = RgbaImage::new(width, height)?;
    let decode = |byte: u8, channel: usize| match (space, channel) {
        (ColorSpace::Srgb, 0..=2) => srgb::byte_to_linear(byte),
        _ => f32::from(byte) / 255.0,
    };
    let encode = |value: f32, channel: usize| match (space, channel) {
        (ColorSpace::Srgb, 0..=2) => srgb::linear_to_byte(value),
        _ => (value.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
    };
    for y in 0..height {
        for x in 0..width {
            let mut sum = [0.0f32; 4];
            for (sx, sy) in [(2 * x, 2 * y), (2 * x + 1, 2 * y), (2 * x, 2 * y + 1), (2 * x + 1, 2 * y + 1)] {
                let texel = src.get(sx, sy);
                for (c, total) in sum.iter_mut().enumerate() {
                    *total += decode(texel[c], c);
                }
            }
            dst.put(x, y, std::array::from_fn(|c| encode(sum[c] * 0.25, c)));
        }
    }
    Ok(dst)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker(size: u32) -> RgbaImage {
        let mut image = RgbaImage::new(size, size).expect("small");
        for y in 0..size {
            for x in 0..size {
                let on = (x + y) % 2 == 0;
                image.put(x, y, if on { [255, 255, 255, 255] } else { [0, 0, 0, 255] });
            }
        }
        image
    }

    #[test]
    fn level_counts_and_sizes() {
        assert_eq!(full_mip_count(1, 1), 1);
        assert_eq!(full_mip_count(256, 256), 9);
        assert_eq!(full_mip_count(300, 17), 9);
        assert_eq!(level_size(300, 17, 4), (18, 1));
        assert_eq!(level_size(300, 17, 40), (1, 1));
        let chain = MipChain::generate(checker(8), ColorSpace::Srgb).expect("chain");
        let sizes: Vec<_> = chain.levels.iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, vec![(8, 8), (4, 4), (2, 2), (1, 1)]);
    }

    #[test]
    fn colour_levels_are_averaged_in_linear_light() {
        let chain = MipChain::generate(checker(4), ColorSpace::Srgb).expect("chain");
        // Half white, half black is 0.5 linear, which sRGB encodes as 188, not 128.
        assert_eq!(chain.levels[1].get(0, 0), [188, 188, 188, 255]);
        assert_eq!(chain.levels[2].get(0, 0), [188, 188, 188, 255]);
    }

    #[test]
    fn data_levels_average_the_stored_values() {
        let chain = MipChain::generate(checker(2), ColorSpace::Linear).expect("chain");
        assert_eq!(chain.levels[1].get(0, 0), [128, 128, 128, 255]);
    }

    #[test]
    fn odd_sizes_reach_one_by_one() {
        let chain = MipChain::generate(RgbaImage::new(5, 3).expect("small"), ColorSpace::Srgb).expect("chain");
        let sizes: Vec<_> = chain.levels.iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, vec![(5, 3), (2, 1), (1, 1)]);
    }
}
