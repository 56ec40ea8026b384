//! Normal maps: the lecture's texel encoding, normals from height fields,
//! mip chains renormalised per level, and the gloss mask in alpha.
//!
//! # Encoding
//! A texel stores a unit tangent-space vector `n` in r, g, b as
//! `c = (n + 1) / 2` (rounded to the nearest of 256 steps); the shader
//! decodes with `n = 2c - 1` (the lecture's "Normal Mapping (2)"). Normal maps
//! are data: upload them as `*_UNORM`, never `*_UNORM_SRGB`, and filter them
//! as stored values. Alpha is the gloss mask the book's shader multiplies
//! into its shininess (`(1 - roughness) * normalMapSample.a`): low in
//! mortar and grout, high on bricks and tiles.
//!
//! # Tangent-space axes (the convention of this crate)
//! - +x (red) is the tangent `T`, along **+u**: to the right in the image.
//! - +y (green) is the bitangent `B = N x T` of the lecture, which on the
//!   book's left-handed, clockwise meshes points along **+v**: *down* the
//!   image, since v (and the texel row) grows downward. See
//!   [`crate::tangent`] for why.
//! - +z (blue) is the surface normal `N`, out of the surface.
//!
//! This is the DirectX normal-map convention (also called "Y-" or
//! "green down"): in the map a bump's lower half (larger v) has green above
//! 128 and its upper half below. OpenGL-convention ("Y+", green up) maps
//! store -y instead; [`flip_green`] converts between the two, which is the
//! panel's "flip green" switch.
//!
//! The world-space normal is `n.x T + n.y B + n.z N`
//! ([`crate::tangent::tangent_to_world`]), the shader's `mul(normalT, TBN)`.

use crate::image::{ImageError, RgbaImage};
use crate::mip::{MipChain, full_mip_count};
use glam::Vec3;

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum NormalMapError {
    #[error("a {width} x {height} map needs {expected} samples, got {actual}")]
    SizeMismatch { width: u32, height: u32, expected: usize, actual: usize },
    #[error("a height field needs at least one texel, got {width} x {height}")]
    Empty { width: u32, height: u32 },
    #[error("normal-map strength must be finite, got {0}")]
    BadStrength(f32),
    #[error("height sample {index} is not a finite number")]
    NonFiniteHeight { index: usize },
    #[error(transparent)]
    Image(#[from] ImageError),
}

/// One stored channel to [-1, 1]: `2c - 1` with `c = byte / 255`.
pub fn decode_channel(byte: u8) -> f32 {
    2.0 * (f32::from(byte) / 255.0) - 1.0
}

/// [-1, 1] to one stored channel: `(x + 1) / 2`, rounded to the nearest byte
/// (the D3D float -> UNORM rule). Out-of-range values clamp; NaN stores 0.0 (128).
pub fn encode_channel(x: f32) -> u8 {
    let x = if x.is_nan() { 0.0 } else { x.clamp(-1.0, 1.0) };
    ((x + 1.0) * 0.5 * 255.0 + 0.5) as u8
}

/// A texel's rgb as the shader decodes it (`2c - 1`), not renormalised: 8-bit
/// steps make its length differ from 1 by up to about 0.007.
pub fn decode(rgb: [u8; 3]) -> Vec3 {
    Vec3::from(rgb.map(decode_channel))
}

/// A tangent-space vector as rgb. `(0, 0, 1)` gives `(128, 128, 255)`.
pub fn encode(n: Vec3) -> [u8; 3] {
    n.to_array().map(encode_channel)
}

/// A whole texel: the normal in rgb, `gloss` (0..1) in alpha.
pub fn encode_texel(n: Vec3, gloss: f32) -> [u8; 4] {
    let [r, g, b] = encode(n);
    let gloss = if gloss.is_nan() { 0.0 } else { gloss.clamp(0.0, 1.0) };
    [r, g, b, (gloss * 255.0 + 0.5) as u8]
}

/// The decoded, renormalised normal of a texel ((0, 0, 1) for a zero vector).
pub fn decode_texel_normal(texel: [u8; 4]) -> Vec3 {
    decode([texel[0], texel[1], texel[2]]).normalize_or(Vec3::Z)
}

/// Converts between the DirectX (green down) and OpenGL (green up)
/// conventions in place: `g' = 255 - g`, which decodes to exactly `-y`
/// (`2(255 - g)/255 - 1 = -(2g/255 - 1)`), leaving x, z and alpha alone.
pub fn flip_green(image: &mut RgbaImage) {
    for texel in image.pixels.chunks_exact_mut(4) {
        texel[1] = 255 - texel[1];
    }
}

/// One texel with its green flipped (see [`flip_green`]).
pub fn flip_green_texel(texel: [u8; 4]) -> [u8; 4] {
    [texel[0], 255 - texel[1], texel[2], texel[3]]
}

/// z of a unit normal from its x and y, for two-channel maps (BC5, RG8) that
/// store only x and y: `sqrt(max(0, 1 - x^2 - y^2))`. The tangent-space
/// normal always points out of the surface, so z is never negative; where
/// filtering or quantisation pushed x^2 + y^2 past 1, z is 0, not NaN.
pub fn reconstruct_z(x: f32, y: f32) -> f32 {
    (1.0 - x * x - y * y).max(0.0).sqrt()
}

/// A unit normal from a two-channel texel's r and g (BC5 / RG8 UNORM).
pub fn decode_two_channel(r: u8, g: u8) -> Vec3 {
    let (x, y) = (decode_channel(r), decode_channel(g));
    Vec3::new(x, y, reconstruct_z(x, y)).normalize_or(Vec3::Z)
}

fn checked_count(width: u32, height: u32) -> Result<usize, NormalMapError> {
    if width == 0 || height == 0 {
        return Err(NormalMapError::Empty { width, height });
    }
    usize::try_from(width)
        .ok()
        .zip(usize::try_from(height).ok())
        .and_then(|(w, h)| w.checked_mul(h))
        .ok_or(NormalMapError::Image(ImageError::TooLarge { width, height }))
}

/// Tangent-space normals of a height field (row-major, top row first, one
/// sample per texel; rows grow along +v), in the convention of the module
/// docs: `n = normalize(-strength dh/dx, -strength dh/dy, 1)`, with dh/dx and
/// dh/dy central differences per texel (x along +u, y along +v, i.e. down).
///
/// `strength` is how many texel widths a height step of 1.0 rises: a height
/// field in 0..1 whose full range is `d` texture widths deep wants
/// `strength = d * width`. With `wrap`, differences at the edges reach round
/// to the opposite edge (for tiling textures, so the map has no seam);
/// without, they are one-sided there.
///
/// Why the minus signs: the surface `P = x T + y B + s h N` has
/// `dP/dx x dP/dy = N - s h_x T - s h_y B` (T x B = N, B x N = T, N x T = B),
/// so the normal leans away from uphill: a bump's normals point away from
/// its centre, to +x on its right side and +y (down the image) below it.
pub fn from_height(
    heights: &[f32],
    width: u32,
    height: u32,
    strength: f32,
    wrap: bool,
) -> Result<Vec<Vec3>, NormalMapError> {
    let count = checked_count(width, height)?;
    if heights.len() != count {
        return Err(NormalMapError::SizeMismatch { width, height, expected: count, actual: heights.len() });
    }
    if !strength.is_finite() {
        return Err(NormalMapError::BadStrength(strength));
    }
    if let Some(index) = heights.iter().position(|h| !h.is_finite()) {
        return Err(NormalMapError::NonFiniteHeight { index });
    }
    let (w, h) = (width as usize, height as usize);
    // The two neighbours along one axis and the distance between them in texels.
    let neighbours = |i: usize, n: usize| -> (usize, usize, f32) {
        if n == 1 {
            (0, 0, 1.0)
        } else if wrap {
            ((i + n - 1) % n, (i + 1) % n, 2.0)
        } else {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(n - 1));
            (lo, hi, (hi - lo) as f32)
        }
    };
    let mut normals = Vec::with_capacity(count);
    for y in 0..h {
        let (up, down, dy) = neighbours(y, h);
        for x in 0..w {
            let (left, right, dx) = neighbours(x, w);
            let dh_dx = (heights[y * w + right] - heights[y * w + left]) / dx;
            let dh_dy = (heights[down * w + x] - heights[up * w + x]) / dy;
            normals.push(Vec3::new(-strength * dh_dx, -strength * dh_dy, 1.0).normalize_or(Vec3::Z));
        }
    }
    Ok(normals)
}

/// An RGBA8 normal map from normals and a gloss mask (both row-major,
/// `width * height` long): rgb = [`encode`], alpha = gloss in 0..1.
pub fn encode_image(normals: &[Vec3], gloss: &[f32], width: u32, height: u32) -> Result<RgbaImage, NormalMapError> {
    let count = checked_count(width, height)?;
    for len in [normals.len(), gloss.len()] {
        if len != count {
            return Err(NormalMapError::SizeMismatch { width, height, expected: count, actual: len });
        }
    }
    let pixels = normals.iter().zip(gloss).flat_map(|(&n, &g)| encode_texel(n, g)).collect();
    Ok(RgbaImage::from_pixels(width, height, pixels)?)
}

/// Every texel's renormalised normal ([`decode_texel_normal`]), row-major.
pub fn decode_image(image: &RgbaImage) -> Vec<Vec3> {
    image.pixels.chunks_exact(4).map(|t| decode_texel_normal([t[0], t[1], t[2], t[3]])).collect()
}

/// The full mip chain of a normal map, renormalised per level.
///
/// Averaging the stored bytes (what [`MipChain::generate`] does with
/// [`crate::mip::ColorSpace::Linear`]) averages vectors that point different
/// ways, and the average of unit vectors is shorter than 1: a bumpy region
/// would turn into short normals, which light too dark and no longer mean a
/// direction. So each level averages the decoded vectors of a 2 x 2 box of
/// the level above, renormalises, and re-encodes; alpha (gloss) is a plain
/// average. Between levels the vectors stay in floating point, so rounding
/// does not pile up down the chain. Level 0 is `base` unchanged. Odd sizes
/// follow [`MipChain::generate`] (the footprint clamps to the edge).
pub fn mip_chain(base: RgbaImage) -> Result<MipChain, ImageError> {
    // The fields are public, so check they agree before indexing by them.
    let expected = RgbaImage::byte_len(base.width, base.height)
        .ok_or(ImageError::TooLarge { width: base.width, height: base.height })?;
    if base.pixels.len() != expected {
        return Err(ImageError::WrongLength {
            width: base.width,
            height: base.height,
            expected,
            actual: base.pixels.len(),
        });
    }
    let count = full_mip_count(base.width, base.height);
    let (mut width, mut height) = (base.width, base.height);
    let mut normals = decode_image(&base);
    let mut gloss: Vec<f32> = base.pixels.chunks_exact(4).map(|t| f32::from(t[3]) / 255.0).collect();
    let mut levels = Vec::with_capacity(count as usize);
    levels.push(base);
    for _ in 1..count {
        let (next_width, next_height) = ((width / 2).max(1), (height / 2).max(1));
        let mut next_normals = Vec::with_capacity(next_width as usize * next_height as usize);
        let mut next_gloss = Vec::with_capacity(next_normals.capacity());
        let at = |x: u32, y: u32| y.min(height - 1) as usize * width as usize + x.min(width - 1) as usize;
        for y in 0..next_height {
            for x in 0..next_width {
                let footprint =
                    [at(2 * x, 2 * y), at(2 * x + 1, 2 * y), at(2 * x, 2 * y + 1), at(2 * x + 1, 2 * y + 1)];
                let sum: Vec3 = footprint.iter().map(|&i| normals[i]).sum();
                // Four normals that cancel exactly have no direction: call it flat.
                next_normals.push(sum.normalize_or(Vec3::Z));
                next_gloss.push(footprint.iter().map(|&i| gloss[i]).sum::<f32>() * 0.25);
            }
        }
        let pixels = next_normals.iter().zip(&next_gloss).flat_map(|(&n, &g)| encode_texel(n, g)).collect();
        levels.push(RgbaImage::from_pixels(next_width, next_height, pixels)?);
        (width, height, normals, gloss) = (next_width, next_height, next_normals, next_gloss);
    }
    Ok(MipChain { levels })
}
