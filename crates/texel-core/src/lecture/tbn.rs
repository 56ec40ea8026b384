//! The normal-mapping lesson's worked example: one normal-map texel taken
//! from tangent space to world space as the book's shaders do, and back
//! with the transpose of TBN.
//!
//! The surface is the stand's wall (a quad facing -z: object-space normal
//! (0, 0, -1), TangentU (1, 0, 0) along +u) turned about y by `yaw`, its
//! `gWorld`. The vertex shader takes N and T to world space with the upper
//! 3 x 3 of gWorld (`mul(vin.NormalL, (float3x3)gWorld)`,
//! `mul(vin.TangentU, (float3x3)gWorld)`); the pixel shader's
//! `NormalSampleToWorldSpace` makes T perpendicular to N again (Gram-Schmidt),
//! builds `B = cross(N, T)` and `TBN = float3x3(T, B, N)`, and takes the
//! decoded sample to world space with `mul(normalT, TBN)`. TBN's rows are
//! orthonormal, so its inverse is its transpose: `mul(TBN, normalW)` (the
//! dot products with T, B and N) gives the tangent-space vector back.

use crate::normal_map::decode;
use crate::tangent::{bitangent, gram_schmidt, tangent_to_world};
use glam::{Mat3, Vec3};

/// The wall's normal in object space.
pub const NORMAL_L: Vec3 = Vec3::new(0.0, 0.0, -1.0);
/// The wall's TangentU in object space (+u, to the right in the image).
pub const TANGENT_L: Vec3 = Vec3::new(1.0, 0.0, 0.0);

/// Each number of the example, in the order the shaders compute them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TbnExample {
    /// The upper 3 x 3 of gWorld, as rows (D3D's row vectors: `v * M`).
    pub world_rows: [Vec3; 3],
    /// `mul(vin.NormalL, (float3x3)gWorld)`, normalised as the pixel shader does.
    pub normal_w: Vec3,
    /// `mul(vin.TangentU, (float3x3)gWorld)`.
    pub tangent_w: Vec3,
    /// `normalize(T - dot(T, N) N)`.
    pub t: Vec3,
    /// `cross(N, T)`.
    pub b: Vec3,
    /// The sample decoded: `2 c / 255 - 1` per channel.
    pub normal_t: Vec3,
    /// `mul(normalT, TBN)`: normalT.x T + normalT.y B + normalT.z N.
    pub bumped_w: Vec3,
    /// `mul(TBN, bumpedW)`: (dot(T, n), dot(B, n), dot(N, n)), the transpose's way back.
    pub back_t: Vec3,
}

/// The example for the wall turned `yaw_degrees` about y and the stored texel `stored` (r, g, b).
pub fn example(yaw_degrees: f32, stored: [u8; 3]) -> TbnExample {
    // XMMatrixRotationY: rows (cos, 0, -sin), (0, 1, 0), (sin, 0, cos).
    let (sin, cos) = yaw_degrees.to_radians().sin_cos();
    let world_rows = [Vec3::new(cos, 0.0, -sin), Vec3::Y, Vec3::new(sin, 0.0, cos)];
    let times_world = |v: Vec3| v.x * world_rows[0] + v.y * world_rows[1] + v.z * world_rows[2];
    let normal_w = times_world(NORMAL_L).normalize_or(Vec3::Z);
    let tangent_w = times_world(TANGENT_L);
    let t = gram_schmidt(tangent_w, normal_w);
    let b = bitangent(normal_w, t);
    let normal_t = decode(stored);
    let bumped_w = tangent_to_world(normal_t, t, b, normal_w);
    // TBN has the rows T, B, N; its transpose has them as columns.
    let tbn_transpose = Mat3::from_cols(t, b, normal_w).transpose();
    let back_t = tbn_transpose * bumped_w;
    TbnExample { world_rows, normal_w, tangent_w, t, b, normal_t, bumped_w, back_t }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).abs().max_element() < 1e-5
    }

    /// Unturned, the wall's frame is T = +x, N = -z and B = cross(N, T) = -y
    /// (v grows down the wall), so a normal leaning to +u leans to +x.
    #[test]
    fn the_unturned_wall_has_t_x_b_down_and_n_toward_the_camera() {
        let e = example(0.0, [255, 128, 128]);
        assert!(close(e.t, Vec3::X) && close(e.b, -Vec3::Y) && close(e.normal_w, -Vec3::Z), "{e:?}");
        assert!(close(e.bumped_w, e.normal_t.x * Vec3::X - e.normal_t.y * Vec3::Y - e.normal_t.z * Vec3::Z));
        assert!((e.normal_t.x - 1.0).abs() < 1e-6 && e.normal_t.y.abs() < 0.01);
    }

    /// Turned 90 degrees, T goes to (0, 0, -1) and N to (-1, 0, 0): a sample
    /// straight out of the surface (128, 128, 255) points along world -x.
    #[test]
    fn a_quarter_turn_takes_the_frame_with_it() {
        let e = example(90.0, [128, 128, 255]);
        assert!(close(e.t, -Vec3::Z) && close(e.normal_w, -Vec3::X) && close(e.b, -Vec3::Y), "{e:?}");
        // 128 decodes to 1/255, not 0: the sample leans by that much.
        assert!((e.bumped_w.normalize() + Vec3::X).abs().max_element() < 0.01, "{:?}", e.bumped_w);
    }

    /// The transpose undoes TBN for any turn and any texel: TBN is orthonormal.
    #[test]
    fn the_transpose_takes_every_world_normal_back() {
        for yaw in [-170.0, -45.0, 0.0, 30.0, 90.0, 123.4] {
            for stored in [[0, 0, 0], [200, 128, 220], [255, 255, 255], [17, 240, 99]] {
                let e = example(yaw, stored);
                assert!(close(e.back_t, e.normal_t), "yaw {yaw}, {stored:?}: {e:?}");
                assert!((e.t.dot(e.normal_w)).abs() < 1e-6 && (e.b.length() - 1.0).abs() < 1e-6);
                assert!((e.bumped_w.length() - e.normal_t.length()).abs() < 1e-5);
            }
        }
    }
}
