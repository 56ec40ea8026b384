//! Textures made by our own code, so nothing is downloaded or embedded.

use crate::image::{ImageError, RgbaImage, srgb};
use glam::{Vec2, Vec3};

/// Integer hash to [0, 1) (a small avalanche hash, good enough for texture noise).
fn hash(x: i32, y: i32, seed: u32) -> f32 {
    let mut h =
        (x as u32).wrapping_mul(0x8da6_b343) ^ (y as u32).wrapping_mul(0xd816_3841) ^ seed.wrapping_mul(0xcb1a_b31f);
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
    (0..4).map(|octave| value_noise(p * (1 << octave) as f32, seed + octave) / (1 << octave) as f32).sum::<f32>()
        / 1.875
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

/// A tiling texture from a per-texel colour function of uv in [0, 1).
fn tiling_texture(size: u32, texel: impl Fn(Vec2) -> Vec3) -> Result<RgbaImage, ImageError> {
    let mut image = RgbaImage::new(size, size)?;
    for y in 0..size {
        for x in 0..size {
            let uv = (Vec2::new(x as f32, y as f32) + 0.5) / size as f32;
            let [r, g, b] = texel(uv).to_array().map(srgb::linear_to_byte);
            image.put(x, y, [r, g, b, 255]);
        }
    }
    Ok(image)
}

/// Noise that tiles with period 1 in uv (wrapped lattice), so WRAP shows no seams.
fn tiling_noise(uv: Vec2, cells: u32, seed: u32) -> f32 {
    let p = uv * cells as f32;
    let cell = p.floor();
    let f = p - cell;
    let s = f * f * (Vec2::splat(3.0) - 2.0 * f);
    let wrap = |v: i32| v.rem_euclid(cells as i32);
    let (x, y) = (cell.x as i32, cell.y as i32);
    let h = |dx: i32, dy: i32| hash(wrap(x + dx), wrap(y + dy), seed);
    let top = h(0, 0) + (h(1, 0) - h(0, 0)) * s.x;
    let bottom = h(0, 1) + (h(1, 1) - h(0, 1)) * s.x;
    top + (bottom - top) * s.y
}

fn tiling_fbm(uv: Vec2, cells: u32, seed: u32) -> f32 {
    (0..4).map(|o| tiling_noise(uv, cells << o, seed + o) / (1 << o) as f32).sum::<f32>() / 1.875
}

/// Grass for the Hills demo's land (tiles seamlessly).
pub fn grass(size: u32) -> Result<RgbaImage, ImageError> {
    tiling_texture(size, |uv| {
        let blades = tiling_fbm(uv, 32, 5);
        let patches = tiling_fbm(uv, 4, 6);
        Vec3::new(0.05, 0.16, 0.03).lerp(Vec3::new(0.22, 0.42, 0.08), 0.55 * blades + 0.45 * patches)
    })
}

/// Water for the Waves demo (tiles seamlessly; the scroll shows its ripples moving).
pub fn water(size: u32) -> Result<RgbaImage, ImageError> {
    tiling_texture(size, |uv| {
        let ripples = tiling_fbm(uv, 8, 21);
        let glints = smoothstep(0.62, 0.75, tiling_fbm(uv + Vec2::splat(0.37), 16, 22));
        Vec3::new(0.02, 0.10, 0.30).lerp(Vec3::new(0.10, 0.35, 0.60), ripples) + Vec3::splat(0.35 * glints)
    })
}

/// Grey stone (`stone0` of the Shapes demo).
pub fn stone(size: u32) -> Result<RgbaImage, ImageError> {
    tiling_texture(size, |uv| {
        let grain = tiling_fbm(uv, 16, 31);
        let blotches = tiling_fbm(uv, 4, 32);
        Vec3::splat(0.12 + 0.25 * grain + 0.15 * blotches) * Vec3::new(1.0, 0.97, 0.93)
    })
}

/// Running-bond bricks with mortar (`bricks0`): 4 rows, 2 bricks a row.
pub fn bricks(size: u32) -> Result<RgbaImage, ImageError> {
    tiling_texture(size, |uv| {
        let rows = 4.0;
        let row = (uv.y * rows).floor();
        let shift = if row as i32 % 2 == 0 { 0.0 } else { 0.25 };
        let u = (uv.x + shift).rem_euclid(1.0) * 2.0;
        let (brick_u, brick_v) = (u.fract(), (uv.y * rows).fract());
        let id = (row as i32) * 2 + u.floor() as i32;
        let mortar = brick_u.min(1.0 - brick_u) * 2.0 < 0.06 || brick_v.min(1.0 - brick_v) < 0.06;
        if mortar {
            return Vec3::splat(0.35 + 0.1 * tiling_fbm(uv, 32, 41));
        }
        let tone = 0.8 + 0.4 * hash(id, 1, 42);
        Vec3::new(0.38, 0.10, 0.06) * tone * (0.8 + 0.4 * tiling_fbm(uv, 32, 43))
    })
}

/// Square floor tiles with grout (`tile0`): 4 x 4 tiles.
pub fn tile(size: u32) -> Result<RgbaImage, ImageError> {
    tiling_texture(size, |uv| {
        let cell = uv * 4.0;
        let f = cell.fract();
        let edge = f.x.min(1.0 - f.x).min(f.y).min(1.0 - f.y);
        if edge < 0.04 {
            return Vec3::splat(0.25);
        }
        let id = (cell.x.floor() as i32) + 4 * (cell.y.floor() as i32);
        let tone = 0.85 + 0.15 * hash(id, 2, 51);
        Vec3::new(0.75, 0.72, 0.66)
            * tone
            * (0.9 + 0.1 * tiling_fbm(uv, 16, 52))
            * (0.75 + 0.25 * smoothstep(0.04, 0.1, edge))
    })
}

// Height fields and normal maps for the bricks and tile colour textures: the
// same layouts (rows, shift, joint widths, tile grid) so grooves sit exactly
// under the mortar and grout of the colour maps.

/// How deep the mortar grooves of [`bricks_height`] are, in texture widths
/// (height 0 to 1 spans this much when the normal map is made).
pub const BRICKS_DEPTH: f32 = 0.012;
/// How deep the grout lines of [`tile_height`] are, in texture widths.
pub const TILE_DEPTH: f32 = 0.008;

/// Distance from a brick's nearest edge in the units [`bricks`] tests its
/// mortar in (a quarter of the texture: one row's height), and the brick id.
/// Below 0.06 is mortar, exactly as in the colour texture.
fn brick_edge(uv: Vec2) -> (f32, i32) {
    let rows = 4.0;
    let row = (uv.y * rows).floor();
    let shift = if row as i32 % 2 == 0 { 0.0 } else { 0.25 };
    let u = (uv.x + shift).rem_euclid(1.0) * 2.0;
    let (brick_u, brick_v) = (u.fract(), (uv.y * rows).fract());
    let id = (row as i32) * 2 + u.floor() as i32;
    (((brick_u.min(1.0 - brick_u)) * 2.0).min(brick_v.min(1.0 - brick_v)), id)
}

/// Mortar half width in [`brick_edge`] units (the colour texture's 0.06).
const MORTAR: f32 = 0.06;

/// Height of the brick wall at `uv` (tiles with period 1): about 0.1 in the
/// mortar, rising over a rounded bevel to about 0.9 on the brick faces, with
/// a little noise on both.
pub fn bricks_height(uv: Vec2) -> f32 {
    let (edge, id) = brick_edge(uv);
    let face = smoothstep(MORTAR, MORTAR + 0.05, edge);
    let mortar = 0.05 + 0.1 * tiling_fbm(uv, 32, 44);
    // Each brick sits a little higher or lower than its neighbours.
    // Gentle undulation plus fine grit: fired clay is not smooth.
    let brick = 0.7 + 0.1 * hash(id, 3, 46) + 0.12 * tiling_fbm(uv, 16, 45) + 0.08 * tiling_fbm(uv, 64, 49);
    mortar + (brick - mortar) * face
}

/// Gloss (normal-map alpha) of the brick wall: dull mortar, glossier bricks.
pub fn bricks_gloss(uv: Vec2) -> f32 {
    let (edge, _) = brick_edge(uv);
    if edge < MORTAR {
        return 0.15 + 0.1 * tiling_fbm(uv, 32, 47);
    }
    0.65 + 0.3 * tiling_fbm(uv, 16, 48)
}

/// Distance from a tile's nearest edge in tile units, as [`tile`] measures
/// it; below 0.04 is grout.
fn tile_edge(uv: Vec2) -> f32 {
    let f = (uv * 4.0).fract();
    f.x.min(1.0 - f.x).min(f.y).min(1.0 - f.y)
}

/// Grout half width in [`tile_edge`] units (the colour texture's 0.04).
const GROUT: f32 = 0.04;

/// Height of the tiled floor at `uv` (period 1): grout near 0, tiles near 1
/// with rounded edges over the band the colour map darkens (0.04 to 0.1).
pub fn tile_height(uv: Vec2) -> f32 {
    let edge = tile_edge(uv);
    let grout = 0.05 * tiling_fbm(uv, 32, 53);
    let tile = 0.96 + 0.04 * tiling_fbm(uv, 8, 54);
    grout + (tile - grout) * smoothstep(GROUT, 0.1, edge)
}

/// Gloss of the tiled floor: matte grout, glazed tiles.
pub fn tile_gloss(uv: Vec2) -> f32 {
    if tile_edge(uv) < GROUT {
        return 0.1 + 0.05 * tiling_fbm(uv, 32, 55);
    }
    0.9 + 0.1 * tiling_fbm(uv, 8, 56)
}

/// `size x size` samples of `f` at texel centres ((x + 0.5) / size), row-major,
/// top row first: the layout [`crate::normal_map::from_height`] reads.
pub fn height_field(size: u32, f: impl Fn(Vec2) -> f32) -> Result<Vec<f32>, ImageError> {
    // Refuse sizes whose image would not fit before allocating anything.
    RgbaImage::byte_len(size, size).ok_or(ImageError::TooLarge { width: size, height: size })?;
    let mut samples = Vec::with_capacity(size as usize * size as usize);
    for y in 0..size {
        for x in 0..size {
            samples.push(f((Vec2::new(x as f32, y as f32) + 0.5) / size as f32));
        }
    }
    Ok(samples)
}

/// A tiling normal map (RGBA8, linear data, DirectX convention) from a
/// height function `depth` texture widths deep and a gloss function.
fn normal_map_from(
    size: u32,
    depth: f32,
    height: impl Fn(Vec2) -> f32,
    gloss: impl Fn(Vec2) -> f32,
) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    use crate::normal_map::{encode_image, from_height};
    let heights = height_field(size, height)?;
    // A groove `depth` texture widths deep is `depth * size` texels deep.
    let normals = from_height(&heights, size, size, depth * size as f32, true)?;
    encode_image(&normals, &height_field(size, gloss)?, size, size)
}

/// How glossy the normal maps' alpha (the gloss mask) is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Gloss {
    /// As the book's bricks2_nmap.dds and tile_nmap.dds: about 0.5 on the
    /// bricks and tiles ([`BOOK_GLOSS_SCALE`] of the glazed values).
    #[default]
    Book,
    /// The site's glazed maps: about 0.8 on the bricks and 0.95 on the tiles.
    Glazed,
}

/// The book's gloss as a share of the glazed maps': tiles 0.9..1.0 become
/// 0.50..0.55, bricks 0.65..0.95 become 0.36..0.52, mortar and grout stay dull.
pub const BOOK_GLOSS_SCALE: f32 = 0.55;

impl Gloss {
    fn scale(self) -> f32 {
        match self {
            Gloss::Book => BOOK_GLOSS_SCALE,
            Gloss::Glazed => 1.0,
        }
    }
}

/// The normal map of [`bricks`] (`bricks0`'s `_nmap`): mortar grooves with
/// bevelled brick edges, glazed gloss in alpha. Upload as UNORM (not sRGB)
/// and make its mips with [`crate::normal_map::mip_chain`].
pub fn bricks_normal_map(size: u32) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    bricks_normal_map_with(size, Gloss::Glazed)
}

/// [`bricks_normal_map`] with the gloss of `gloss`.
pub fn bricks_normal_map_with(size: u32, gloss: Gloss) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    normal_map_from(size, BRICKS_DEPTH, bricks_height, |uv| gloss.scale() * bricks_gloss(uv))
}

/// The normal map of [`tile`] (`tile0`'s `_nmap`): grout lines and rounded
/// tile edges, glazed gloss in alpha.
pub fn tile_normal_map(size: u32) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    tile_normal_map_with(size, Gloss::Glazed)
}

/// [`tile_normal_map`] with the gloss of `gloss`.
pub fn tile_normal_map_with(size: u32, gloss: Gloss) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    normal_map_from(size, TILE_DEPTH, tile_height, |uv| gloss.scale() * tile_gloss(uv))
}

/// The water's two normal maps (chapter 19's water exercise): ripples
/// that tile, `which` 0 long and low, 1 short and choppy, gloss 1.
pub fn water_normal_map(size: u32, which: u32) -> Result<RgbaImage, crate::normal_map::NormalMapError> {
    let (cells, seed, depth) = if which == 0 { (4, 61, 0.1) } else { (12, 62, 0.04) };
    normal_map_from(size, depth, |uv| tiling_fbm(uv, cells, seed), |_| 1.0)
}

#[cfg(test)]
mod tiling_tests {
    use super::*;

    #[test]
    fn tiling_textures_wrap_without_seams() {
        for (name, make) in
            [("grass", grass as fn(u32) -> _), ("water", water), ("stone", stone), ("bricks", bricks), ("tile", tile)]
        {
            let image = make(64).expect("texture");
            // Opposite edges differ about as much as neighbouring columns inside.
            let diff = |x0: u32, x1: u32| -> u32 {
                (0..64)
                    .map(|y| (0..3).map(|c| image.get(x0, y)[c].abs_diff(image.get(x1, y)[c]) as u32).sum::<u32>())
                    .sum()
            };
            let seam = diff(63, 0);
            let inside = diff(31, 32).max(diff(15, 16)).max(64 * 3 * 8);
            assert!(seam <= 3 * inside, "{name}: seam {seam} vs inside {inside}");
        }
    }
}
