//! Tangent space: the lecture's Gram-Schmidt and bitangent helpers, and a
//! per-triangle tangent generator for meshes that come without tangents
//! (a loaded model, a mesh a student builds), in the spirit of MikkTSpace.
//!
//! # Conventions
//! The book's meshes are left-handed with clockwise front faces, and the
//! shader builds its frame as `B = cross(N, T)` (`NormalSampleToWorldSpace`).
//! With `T` along +u that `B` points along **+v** on every ordinary chart: on
//! a grid in the xz-plane `N = +y`, `T = +x`, `N x T = -z`, and v grows
//! towards -z. So tangent-space +y is +v, which is *down* the image (v grows
//! downward): the DirectX ("Y-") normal-map convention, see
//! [`crate::normal_map`].
//!
//! A chart whose uvs are mirrored (u or v reversed relative to the winding)
//! has `cross(N, T)` pointing along -v; its handedness `w` is -1 and the
//! true bitangent is `w * cross(N, T)`. The vertex format of the book has no
//! `w` (it assumes no mirroring), which is why [`generate`] returns it.
//!
//! # Differences from MikkTSpace
//! - No vertex splitting. MikkTSpace splits a vertex whose triangles disagree
//!   on handedness (a mirror seam) or whose tangents diverge sharply, so each
//!   corner gets its own tangent. Here every vertex gets exactly one tangent,
//!   accumulated over all triangles that use it, so the output lines up with
//!   the existing vertex buffer; a mirror seam drawn with one shared vertex
//!   keeps the handedness of the majority of its (angle-weighted) triangles.
//! - Vertices are identified by index, not by welding equal positions,
//!   normals and uvs: meshes that duplicate seam vertices (the book's sphere
//!   and cylinder) keep them apart, as MikkTSpace does.
//! - Degenerate triangles (zero area, or uvs without a u direction) are
//!   skipped rather than given the neighbours' tangent; a vertex left with
//!   nothing gets an arbitrary vector perpendicular to its normal (as the
//!   book does at a sphere's poles).
//! - Only the tangent is returned: the bitangent is rebuilt as
//!   `w * cross(N, T)`, never stored with its own length (MikkTSpace's
//!   optional magnitudes are not computed).

use crate::mesh::MeshData;
use glam::{Vec2, Vec3};

/// The lecture's Gram-Schmidt step: the part of `t0` perpendicular to the
/// unit normal `n`, normalised: `T = normalize(T0 - (T0 . N) N)`.
///
/// Interpolated tangents and normals are no longer orthogonal, so the shader
/// repeats this per pixel. Where `t0` is (nearly) parallel to `n` there is no
/// tangent direction left, and any unit vector perpendicular to `n` is
/// returned ([`perpendicular`]) so callers always get a usable frame.
pub fn gram_schmidt(t0: Vec3, n: Vec3) -> Vec3 {
    let t = t0 - t0.dot(n) * n;
    let length = t.length();
    // Relative threshold: a t0 within ~1e-5 rad of n has no reliable direction.
    if length.is_finite() && length > 1e-5 * t0.length() && length > 1e-20 { t / length } else { perpendicular(n) }
}

/// The lecture's bitangent `B = N x T` (the shader's `cross(N, T)`), which is
/// +v for a chart with handedness +1. For a mirrored chart multiply by `w`.
pub fn bitangent(n: Vec3, t: Vec3) -> Vec3 {
    n.cross(t)
}

/// Handedness of a frame: +1 when `cross(N, T)` points the same way as the
/// uv chart's bitangent `b` (its dP/dv), -1 when the chart is mirrored.
/// A `b` perpendicular to `cross(N, T)` (no information) counts as +1.
pub fn handedness(n: Vec3, t: Vec3, b: Vec3) -> f32 {
    if bitangent(n, t).dot(b) < 0.0 { -1.0 } else { 1.0 }
}

/// A tangent-space vector in world space: `n_t * [T; B; N]`, the shader's
/// `mul(normalT, TBN)` with the rows T, B, N.
pub fn tangent_to_world(n_t: Vec3, t: Vec3, b: Vec3, n: Vec3) -> Vec3 {
    n_t.x * t + n_t.y * b + n_t.z * n
}

/// Some unit vector perpendicular to `n` (deterministic): Gram-Schmidt of the
/// coordinate axis least aligned with `n`. A zero or non-finite `n` gives +x.
pub fn perpendicular(n: Vec3) -> Vec3 {
    let n = n.normalize_or_zero();
    if n == Vec3::ZERO {
        return Vec3::X;
    }
    let a = n.abs();
    let axis = if a.x <= a.y && a.x <= a.z {
        Vec3::X
    } else if a.y <= a.z {
        Vec3::Y
    } else {
        Vec3::Z
    };
    // The least aligned axis is at least ~55 degrees from n, so this never degenerates.
    (axis - axis.dot(n) * n).normalize()
}

/// dP/du and dP/dv of one triangle (not normalised), from its positions and
/// uvs: the solution of `e1 = du1 T + dv1 B`, `e2 = du2 T + dv2 B`.
/// `None` when the uvs are degenerate (collinear, repeated or non-finite),
/// so the triangle has no u and v directions.
pub fn triangle_uv_frame(positions: [Vec3; 3], uvs: [Vec2; 3]) -> Option<(Vec3, Vec3)> {
    let (e1, e2) = (positions[1] - positions[0], positions[2] - positions[0]);
    let (d1, d2) = (uvs[1] - uvs[0], uvs[2] - uvs[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    // Relative to the terms it is made of, so tiny but valid uv steps (a
    // 1000 x 1000 grid) are kept while collinear uvs (rounding residue) are not.
    let scale = (d1.x * d2.y).abs() + (d2.x * d1.y).abs();
    if !det.is_finite() || det.abs() <= 16.0 * f32::EPSILON * scale {
        return None;
    }
    let dp_du = (e1 * d2.y - e2 * d1.y) / det;
    let dp_dv = (e2 * d1.x - e1 * d2.x) / det;
    (dp_du.is_finite() && dp_dv.is_finite()).then_some((dp_du, dp_dv))
}

/// Per-vertex tangents for `mesh` from its positions, normals and uvs:
/// `[x, y, z, w]` with a unit `xyz` perpendicular to the vertex normal, along
/// +u, and `w` = ±1 the handedness ([`handedness`]), so the bitangent is
/// `w * cross(N, T)`.
///
/// Per triangle, dP/du and dP/dv come from the uv derivatives
/// ([`triangle_uv_frame`]); at each corner they are projected into the plane
/// of that vertex's normal, normalised, and added weighted by the corner's
/// angle (so a vertex's result does not depend on how the surface around it
/// is cut into triangles); the sum is Gram-Schmidt-ed against the normal.
/// Indices out of range, zero-area triangles and degenerate uvs are skipped;
/// a vertex with a zero normal uses its triangles' geometric normal. The
/// result always has one entry per vertex and never panics on bad input.
/// See the module docs for how this differs from MikkTSpace.
pub fn generate(mesh: &MeshData) -> Vec<[f32; 4]> {
    let vertices = &mesh.vertices;
    let count = vertices.len();
    let mut tangents = vec![Vec3::ZERO; count];
    let mut bitangents = vec![Vec3::ZERO; count];
    // Area-weighted face normals, only used where a vertex's own normal is unusable.
    let mut face_normals = vec![Vec3::ZERO; count];
    let normal_of = |i: usize| Vec3::from(vertices[i].normal).normalize_or_zero();

    for triangle in mesh.indices.chunks_exact(3) {
        let corners = [triangle[0] as usize, triangle[1] as usize, triangle[2] as usize];
        if corners.iter().any(|&i| i >= count) {
            continue;
        }
        let p = corners.map(|i| Vec3::from(vertices[i].position));
        let uv = corners.map(|i| Vec2::from(vertices[i].uv));
        let area_normal = (p[1] - p[0]).cross(p[2] - p[0]);
        if !area_normal.is_finite() || area_normal == Vec3::ZERO {
            continue;
        }
        for &i in &corners {
            face_normals[i] += area_normal;
        }
        let Some((dp_du, dp_dv)) = triangle_uv_frame(p, uv) else {
            continue;
        };
        for k in 0..3 {
            let i = corners[k];
            let angle = corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            if angle <= 0.0 {
                continue;
            }
            let n = match normal_of(i) {
                Vec3::ZERO => area_normal.normalize_or(Vec3::Y),
                n => n,
            };
            tangents[i] += angle * (dp_du - dp_du.dot(n) * n).normalize_or_zero();
            bitangents[i] += angle * (dp_dv - dp_dv.dot(n) * n).normalize_or_zero();
        }
    }

    (0..count)
        .map(|i| {
            let n = match normal_of(i) {
                Vec3::ZERO => face_normals[i].normalize_or(Vec3::Y),
                n => n,
            };
            // A sum that cancels out (a pole, where every meridian meets) has no
            // direction; gram_schmidt then falls back to a perpendicular vector.
            let t = gram_schmidt(tangents[i], n);
            let w = handedness(n, t, bitangents[i]);
            [t.x, t.y, t.z, w]
        })
        .collect()
}

/// The angle at corner `a` of triangle (a, b, c), 0 when an edge is degenerate.
fn corner_angle(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let (u, v) = ((b - a).normalize_or_zero(), (c - a).normalize_or_zero());
    if u == Vec3::ZERO || v == Vec3::ZERO {
        return 0.0;
    }
    // atan2 of |u x v| and u . v stays accurate for thin triangles, where acos does not.
    u.cross(v).length().atan2(u.dot(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gram_schmidt_removes_the_normal_part() {
        let n = Vec3::new(0.0, 1.0, 0.0);
        assert!((gram_schmidt(Vec3::new(2.0, 3.0, 0.0), n) - Vec3::X).length() < 1e-6);
        let t = gram_schmidt(n * 5.0, n);
        assert!((t.length() - 1.0).abs() < 1e-6 && t.dot(n).abs() < 1e-6);
        let t = gram_schmidt(Vec3::NAN, n);
        assert!((t.length() - 1.0).abs() < 1e-6 && t.dot(n).abs() < 1e-6);
    }

    #[test]
    fn perpendicular_is_unit_and_orthogonal() {
        for n in
            [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::Y, Vec3::new(1.0, 2.0, 3.0).normalize(), Vec3::splat(1.0).normalize()]
        {
            let t = perpendicular(n);
            assert!((t.length() - 1.0).abs() < 1e-6 && t.dot(n).abs() < 1e-6, "{n} -> {t}");
        }
        assert_eq!(perpendicular(Vec3::ZERO), Vec3::X);
    }
}
