//! The sky cube map of the normal-map scene (the book's NormalMap demo
//! loads `snowcube1024.dds`; ours is made in code): six faces in D3D order
//! (+X, -X, +Y, -Y, +Z, -Z), a blue sky with clouds, a sun opposite the key
//! light, and the ground below the horizon. Written as a real DDS cube map,
//! so the renderer uploads it through the same DDS path as a user's file.

use crate::dds::{DdsError, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds};
use crate::image::{ImageError, RgbaImage, srgb};
use crate::lighting::KEY_LIGHT_DIRECTIONS;
use glam::{Vec2, Vec3};

/// The world direction through texel (s, t) of cube face `face`, s and t in
/// -1..1 across the face (s right, t down), with D3D's face orientations.
pub fn face_direction(face: usize, s: f32, t: f32) -> Vec3 {
    match face {
        0 => Vec3::new(1.0, -t, -s),
        1 => Vec3::new(-1.0, -t, s),
        2 => Vec3::new(s, 1.0, t),
        3 => Vec3::new(s, -1.0, -t),
        4 => Vec3::new(s, -t, 1.0),
        _ => Vec3::new(-s, -t, -1.0),
    }
    .normalize()
}

fn hash(x: i32, y: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343) ^ (y as u32).wrapping_mul(0xd816_3841);
    h ^= h >> 13;
    h = h.wrapping_mul(0x5bd1_e995);
    h ^= h >> 15;
    (h & 0x00ff_ffff) as f32 / 16_777_216.0
}

fn noise(p: Vec2) -> f32 {
    let cell = p.floor();
    let f = p - cell;
    let s = f * f * (Vec2::splat(3.0) - 2.0 * f);
    let (x, y) = (cell.x as i32, cell.y as i32);
    let top = hash(x, y) + (hash(x + 1, y) - hash(x, y)) * s.x;
    let bottom = hash(x, y + 1) + (hash(x + 1, y + 1) - hash(x, y + 1)) * s.x;
    top + (bottom - top) * s.y
}

fn clouds(p: Vec2) -> f32 {
    (0..5).map(|o| noise(p * (1 << o) as f32 + Vec2::splat(17.0 * o as f32)) / (1 << o) as f32).sum::<f32>() / 1.9375
}

/// The sky's colour (linear light) in world direction `dir`.
pub fn sky_colour(dir: Vec3) -> Vec3 {
    let sun = -Vec3::from(KEY_LIGHT_DIRECTIONS[0]).normalize();
    let up = dir.y;
    let zenith = Vec3::new(0.10, 0.25, 0.65);
    let horizon = Vec3::new(0.62, 0.74, 0.90);
    let ground = Vec3::new(0.22, 0.20, 0.18);
    let mut colour = if up >= 0.0 {
        let mut sky = horizon.lerp(zenith, up.powf(0.6));
        // Clouds: noise on a plane above the camera.
        let plane = Vec2::new(dir.x, dir.z) / (up + 0.15) * 1.5;
        let cover = ((clouds(plane) - 0.48) * 3.0).clamp(0.0, 1.0) * (up * 4.0).min(1.0);
        sky = sky.lerp(Vec3::splat(0.95), cover * 0.8);
        sky
    } else {
        ground.lerp(horizon * 0.6, (1.0 + up * 8.0).clamp(0.0, 1.0))
    };
    let towards_sun = dir.dot(sun).max(0.0);
    colour += Vec3::new(1.0, 0.9, 0.7) * (towards_sun.powf(400.0) * 4.0 + towards_sun.powf(12.0) * 0.25);
    colour
}

/// The six faces, `size` texels a side, sRGB-encoded bytes.
pub fn faces(size: u32) -> Result<Vec<RgbaImage>, ImageError> {
    (0..6)
        .map(|face| {
            let mut image = RgbaImage::new(size, size)?;
            for y in 0..size {
                for x in 0..size {
                    let s = 2.0 * (x as f32 + 0.5) / size as f32 - 1.0;
                    let t = 2.0 * (y as f32 + 0.5) / size as f32 - 1.0;
                    let [r, g, b] = sky_colour(face_direction(face, s, t)).to_array().map(srgb::linear_to_byte);
                    image.put(x, y, [r, g, b, 255]);
                }
            }
            Ok(image)
        })
        .collect()
}

/// The sky as a DDS cube map with its mips: `R8G8B8A8_UNORM_SRGB` when
/// `srgb` (sRGB-correct), `R8G8B8A8_UNORM` otherwise (as the book's files).
pub fn cube_dds(size: u32, srgb: bool) -> Result<Vec<u8>, DdsError> {
    let faces = faces(size).map_err(|e| DdsError::encode(e.to_string()))?;
    let options = EncodeOptions {
        format: EncodeFormat::Rgba8,
        srgb,
        mips: true,
        header: HeaderKind::Dx10,
        cube: true,
        quality: EncodeQuality::Normal,
    };
    encode_dds(&faces, &options)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_point_the_d3d_way() {
        assert!((face_direction(0, 0.0, 0.0) - Vec3::X).length() < 1e-6);
        assert!((face_direction(2, 0.0, 0.0) - Vec3::Y).length() < 1e-6);
        assert!((face_direction(5, 0.0, 0.0) - Vec3::NEG_Z).length() < 1e-6);
        // +Z face: s right is +x, t down is -y.
        assert!(face_direction(4, 1.0, 1.0).x > 0.0 && face_direction(4, 1.0, 1.0).y < 0.0);
    }

    #[test]
    fn the_cube_dds_reads_back_as_a_cube_in_its_format() {
        for srgb in [false, true] {
            let bytes = cube_dds(16, srgb).expect("written");
            let file = crate::dds::DdsFile::parse(&bytes, &crate::dds::DdsLimits::default()).expect("read");
            assert!(file.is_cube());
            assert_eq!((file.width(), file.mip_levels(), file.is_srgb()), (16, 5, srgb));
        }
        // The sky is brighter above than below.
        assert!(sky_colour(Vec3::Y).length() > sky_colour(Vec3::NEG_Y).length());
    }
}
