//! Textures made by our own code, so nothing is downloaded or embedded.

use crate::image::{srgb, ImageError, RgbaImage};
use glam::{Vec2, Vec3};

/// Integer hash to [0, 1) (a small avalanche hash, good enough for texture noise).
fn hash(x: i32, y: i32, seed: u32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343) ^ (y as u32).wrapping_mul(0xd816_3841) ^ seed.wrapping_mul(0xcb1a_b31f);
    h ^= h >> 13;
    h = h.wrapping_mul(0x5bd1_e995);
    h ^= h >> 15;
    (h & 0x00ff_ffff) as f32 / 16_777_216.0
}

/// Smooth value noise in [0, 1).
fn value_noise(p: Vec2, seed: u32) -> f32 {
    let cell = p.floor();
    let f = p - cell;
    let s = f * f * (Vec2::splat(3.0) - 2.0 * f);
    let (x, y) = (cell.x as i32, cell.y as i32);
    let top = hash(x, y, seed) + (hash(x + 1, y, seed) - hash(x, y, seed)) * s.x;
    let bottom = hash(x, y + 1, seed) + (hash(x + 1, y + 1, seed) - hash(x, y + 1, seed)) * s.x;
    top + (bottom - top) * s.y
}

fn fbm(p: Vec2, seed: u32) -> f32 {
    (0..4).map(|octave| value_noise(p * (1 << octave) as f32, seed + octave) / (1 << octave) as f32).sum::<f32>() / 1.875
}

fn smoothstep(edge0: f32, edge1: f32, x: f32) -> f32 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Where a crate texel lies: on which board, and where across and along it.
struct Board {
    id: u32,
    /// 0..1 across the board's width (0 and 1 are its edges).
    across: f32,
    /// Distance along the grain, in texture units.
    along: f32,
}

/// Width of the frame boards around the face, in uv.
const FRAME: f32 = 0.12;
/// Half width of the diagonal brace, in uv.
const BRACE: f32 = 0.065;
/// Side of the square metal plate in each corner, in uv.
const PLATE: f32 = 0.15;
/// Number of horizontal boards filling the face inside the frame.
const INNER_BOARDS: f32 = 4.0;

fn crate_board(uv: Vec2) -> Board {
    let (u, v) = (uv.x, uv.y);
    if v < FRAME || v > 1.0 - FRAME {
        let top = v < FRAME;
        let across = if top { v / FRAME } else { (v - (1.0 - FRAME)) / FRAME };
        return Board { id: if top { 1 } else { 2 }, across, along: u };
    }
    if u < FRAME || u > 1.0 - FRAME {
        let left = u < FRAME;
        let across = if left { u / FRAME } else { (u - (1.0 - FRAME)) / FRAME };
        return Board { id: if left { 3 } else { 4 }, across, along: v };
    }
    // The brace runs from the bottom-left to the top-right corner (u = 1 - v).
    let offset = (u - (1.0 - v)) * std::f32::consts::FRAC_1_SQRT_2;
    if offset.abs() < BRACE {
        return Board { id: 5, across: (offset + BRACE) / (2.0 * BRACE), along: (u + 1.0 - v) * 0.7 };
    }
    let inner = (v - FRAME) / (1.0 - 2.0 * FRAME) * INNER_BOARDS;
    Board { id: 10 + inner.floor() as u32, across: inner.fract(), along: u }
}

fn wood_color(board: &Board) -> Vec3 {
    let seed = board.id * 7919;
    let tone = hash(board.id as i32, 3, 11);
    // Grain: stripes along the board, wobbling with low-frequency noise.
    let wobble = fbm(Vec2::new(board.along * 3.0, board.across * 0.7), seed) * 4.0;
    let rings = 0.5 + 0.5 * (std::f32::consts::TAU * (board.across * 3.0 + wobble)).sin();
    let fibres = fbm(Vec2::new(board.along * 40.0, board.across * 4.0), seed + 1);
    let light = Vec3::new(0.62, 0.42, 0.22);
    let dark = Vec3::new(0.36, 0.22, 0.10);
    let mut color = dark.lerp(light, 0.35 + 0.45 * rings.powf(1.5) + 0.2 * fibres);
    color *= 0.85 + 0.3 * tone;
    // Bevelled edges and the dark gap between boards.
    let edge = board.across.min(1.0 - board.across);
    color *= 0.35 + 0.65 * smoothstep(0.0, 0.08, edge);
    color
}

fn metal_plate(uv: Vec2) -> Option<Vec3> {
    let corner = Vec2::new(if uv.x < 0.5 { 0.0 } else { 1.0 }, if uv.y < 0.5 { 0.0 } else { 1.0 });
    let local = (uv - corner).abs();
    if local.x > PLATE || local.y > PLATE {
        return None;
    }
    let mut color = Vec3::splat(0.42 + 0.12 * fbm(uv * 60.0, 99));
    let edge = (PLATE - local.x).min(PLATE - local.y).min(local.x).min(local.y);
    color *= 0.55 + 0.45 * smoothstep(0.0, 0.012, edge);
    for rivet in [Vec2::new(0.045, 0.045), Vec2::new(0.105, 0.045), Vec2::new(0.045, 0.105)] {
        let d = (local - rivet).length();
        if d < 0.014 {
            // A domed rivet: brighter towards the top-left highlight.
            let highlight = 1.0 - ((local - rivet) + Vec2::splat(0.005)).length() / 0.02;
            color = Vec3::splat(0.35 + 0.5 * highlight.clamp(0.0, 1.0));
        }
    }
    Some(color)
}

/// The lecture's wooden crate (in the spirit of the book's WoodCrate01): a
/// frame of boards, a diagonal brace, grain, and metal corner plates.
/// Returned as sRGB bytes, alpha 255.
pub fn wood_crate(size: u32) -> Result<RgbaImage, ImageError> {
    let mut image = RgbaImage::new(size, size)?;
    for y in 0..size {
        for x in 0..size {
            let uv = (Vec2::new(x as f32, y as f32) + 0.5) / size as f32;
            let linear = metal_plate(uv).unwrap_or_else(|| wood_color(&crate_board(uv)));
            let [r, g, b] = linear.to_array().map(srgb::linear_to_byte);
            image.put(x, y, [r, g, b, 255]);
        }
    }
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crate_texture_is_deterministic_and_wooden() {
        let a = wood_crate(64).expect("crate");
        assert_eq!(a, wood_crate(64).expect("crate"));
        // Mostly brown: red above green above blue on average.
        let mut sum = [0u64; 3];
        for p in a.pixels.chunks_exact(4) {
            for c in 0..3 {
                sum[c] += u64::from(p[c]);
            }
        }
        assert!(sum[0] > sum[1] && sum[1] > sum[2], "{sum:?}");
        // Corners are grey metal.
        let [r, g, b, _] = a.get(2, 2);
        assert!(r.abs_diff(g) < 4 && g.abs_diff(b) < 4);
    }

    #[test]
    fn noise_stays_in_range() {
        for i in 0..500 {
            let p = Vec2::new(i as f32 * 0.37 - 50.0, i as f32 * 0.11);
            let n = fbm(p, 3);
            assert!((0.0..=1.0).contains(&n));
        }
    }
}
