//! The lecture's 1D magnification example: a strip of N texels sampled at
//! one texture coordinate u, point and linear, with the numbers taken from
//! the CPU reference sampler (so the panel, `texel sample` and the GPU tests
//! agree). The slide multiplies `256 x 0.126484375 = 32.38`; Direct3D puts
//! texel centres at half-integers, so linear filtering blends around
//! `u * N - 0.5 = 31.88`.

use crate::d3d12_sampler::{AddressMode, Filter, Level, Lod, SampleError, SamplerDesc, Texture2d, sample};

/// The slide's strip and coordinate.
pub const SLIDE_SIZE: u32 = 256;
pub const SLIDE_U: f64 = 0.126484375;
/// Longest strip the example builds (a texel is 16 bytes on the CPU).
pub const MAX_SIZE: u32 = 16384;

/// One tap of the example: which texel, and its weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripTap {
    pub texel: u32,
    pub weight: f32,
}

/// What the lecture computes for a strip of `size` texels at `u`.
#[derive(Clone, Debug, PartialEq)]
pub struct StripExample {
    pub size: u32,
    pub u: f64,
    /// `u x N`, the slide's product (32.38 on the slide).
    pub scaled: f64,
    /// `u x N - 0.5`, where linear filtering blends (31.88 on the slide).
    pub centred: f64,
    /// Point (nearest): the one texel the reference sampler reads.
    pub point: StripTap,
    /// Linear: the two texels and their weights (31 at 0.12, 32 at 0.88).
    pub linear: [StripTap; 2],
}

/// Errors of the example: a strip too long, or a coordinate that is no number.
#[derive(Debug, thiserror::Error)]
pub enum StripError {
    #[error("a strip has 1 to {MAX_SIZE} texels, not {0}")]
    Size(u32),
    #[error(transparent)]
    Sample(#[from] SampleError),
    #[error("the reference sampler took {0} taps where the example expects {1}")]
    Taps(usize, usize),
}

/// The strip: texel i holds i / N in red, so a tap is told by its value too.
fn strip(size: u32) -> Result<Texture2d, StripError> {
    let texels = (0..size).map(|i| [i as f32 / size as f32, 0.0, 0.0, 1.0]).collect();
    let level = Level::new(size, 1, texels).map_err(SampleError::from)?;
    Ok(Texture2d::new(vec![level]).map_err(SampleError::from)?)
}

fn taps(texture: &Texture2d, filter: Filter, u: f64) -> Result<Vec<StripTap>, StripError> {
    // CLAMP: the example is about the texels inside the strip.
    let desc = SamplerDesc {
        filter,
        address_u: AddressMode::Clamp,
        address_v: AddressMode::Clamp,
        address_w: AddressMode::Clamp,
        ..SamplerDesc::default()
    };
    let result = sample(texture, &desc, [u as f32, 0.5], Lod::Explicit(0.0), 0.0)?;
    // A 1-texel-high strip: the two rows a linear tap reads are the same row; add them up per texel.
    let mut found: Vec<StripTap> = Vec::new();
    for tap in result.report.taps.iter().filter(|tap| tap.weight > 0.0) {
        let texel = tap.texel.map_or(0, |[x, _]| x);
        match found.iter_mut().find(|t| t.texel == texel) {
            Some(existing) => existing.weight += tap.weight,
            None => found.push(StripTap { texel, weight: tap.weight }),
        }
    }
    found.sort_by_key(|tap| tap.texel);
    Ok(found)
}

impl StripExample {
    /// The numbers for a strip of `size` texels sampled at `u` (level 0, magnified).
    pub fn new(size: u32, u: f64) -> Result<Self, StripError> {
        if size == 0 || size > MAX_SIZE {
            return Err(StripError::Size(size));
        }
        let texture = strip(size)?;
        let point = taps(&texture, Filter::MinMagMipPoint, u)?;
        let linear = taps(&texture, Filter::MinMagMipLinear, u)?;
        let [point] = point.as_slice() else { return Err(StripError::Taps(point.len(), 1)) };
        // Exactly on a texel centre linear filtering reads one texel with weight 1.
        let linear = match linear.as_slice() {
            [a, b] => [*a, *b],
            [a] => [*a, StripTap { texel: a.texel, weight: 0.0 }],
            other => return Err(StripError::Taps(other.len(), 2)),
        };
        let scaled = u * f64::from(size);
        Ok(Self { size, u, scaled, centred: scaled - 0.5, point: *point, linear })
    }

    /// The slide's example: 256 texels at u = 0.126484375.
    pub fn slide() -> Result<Self, StripError> {
        Self::new(SLIDE_SIZE, SLIDE_U)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slides_numbers_come_from_the_reference_sampler() {
        let example = StripExample::slide().expect("the slide's example");
        assert!((example.scaled - 32.38).abs() < 1e-9, "{}", example.scaled);
        assert!((example.centred - 31.88).abs() < 1e-9);
        assert_eq!(example.point.texel, 32);
        assert_eq!((example.linear[0].texel, example.linear[1].texel), (31, 32));
        assert!((example.linear[0].weight - 0.12).abs() < 1e-4, "{:?}", example.linear);
        assert!((example.linear[1].weight - 0.88).abs() < 1e-4, "{:?}", example.linear);
    }

    #[test]
    fn any_size_and_coordinate() {
        let example = StripExample::new(8, 0.5).expect("8 texels");
        // 0.5 x 8 = 4: nearest is texel 4; linear blends 3 and 4 half and half.
        assert_eq!(example.point.texel, 4);
        assert_eq!((example.linear[0].texel, example.linear[1].texel), (3, 4));
        assert!((example.linear[0].weight - 0.5).abs() < 1e-6);
        // On a texel centre: one texel, weight 1.
        let centre = StripExample::new(4, 0.375).expect("4 texels");
        assert_eq!(centre.linear[0], StripTap { texel: 1, weight: 1.0 });
        assert!(matches!(StripExample::new(0, 0.5), Err(StripError::Size(0))));
        assert!(StripExample::new(16, f64::NAN).is_err());
    }
}
