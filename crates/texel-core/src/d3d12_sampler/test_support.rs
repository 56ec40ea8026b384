//! Texture and sampler fixtures shared by the sampler's unit tests.

use super::{AddressMode, Filter, Level, SamplerDesc, Texture2d};

pub(super) const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
pub(super) const BORDER: [f32; 4] = [0.25, 0.5, 0.75, 1.0];

pub(super) fn close(a: f32, b: f32, tolerance: f32) -> bool {
    (a - b).abs() <= tolerance
}

pub(super) fn assert_color(actual: [f32; 4], expected: [f32; 4]) {
    for c in 0..4 {
        assert!(close(actual[c], expected[c], 1e-5), "channel {c}: {actual:?} vs {expected:?}");
    }
}

/// A 1-row texture whose texel x holds (x, 0, 0, 1), so values name texels.
pub(super) fn ramp(width: u32) -> Texture2d {
    let texels = (0..width).map(|x| [x as f32, 0.0, 0.0, 1.0]).collect();
    Texture2d::new(vec![Level::new(width, 1, texels).unwrap()]).unwrap()
}

/// A `size` x `size` chain down to 1x1, level i filled with (i, 0, 0, 1).
pub(super) fn coloured_mips(size: u32) -> Texture2d {
    let mut levels = Vec::new();
    let mut extent = size;
    let mut index = 0.0;
    loop {
        levels.push(Level::solid(extent, extent, [index, 0.0, 0.0, 1.0]).unwrap());
        if extent == 1 {
            break;
        }
        extent /= 2;
        index += 1.0;
    }
    Texture2d::new(levels).unwrap()
}

pub(super) fn desc(filter: Filter, address: AddressMode) -> SamplerDesc {
    SamplerDesc { filter, address_u: address, address_v: address, border_color: BORDER, ..SamplerDesc::default() }
}
