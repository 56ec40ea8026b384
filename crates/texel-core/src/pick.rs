//! What is under the cursor: a ray from a pixel through the camera, and the
//! nearest triangle it hits with the surface attributes interpolated there
//! (for the texel inspectors).

use crate::mesh::MeshData;
use glam::{Mat4, Vec2, Vec3, Vec4};

/// The surface at a hit, in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Which of the meshes given to [`pick`] was hit.
    pub object: usize,
    pub distance: f32,
    pub position: Vec3,
    /// The mesh's own texture coordinate (before any texture transform).
    pub uv: Vec2,
    pub normal: Vec3,
    pub tangent: Vec3,
}

/// The world-space ray through `at` (0..1 across the target, top-left
/// origin) for a D3D-style projection (depth 0 near, 1 far).
pub fn ray_through(clip_from_world: Mat4, at: Vec2) -> Option<(Vec3, Vec3)> {
    let world_from_clip = clip_from_world.inverse();
    if !world_from_clip.is_finite() {
        return None;
    }
    let ndc = Vec2::new(at.x * 2.0 - 1.0, 1.0 - at.y * 2.0);
    let unproject = |depth: f32| {
        let p = world_from_clip * Vec4::new(ndc.x, ndc.y, depth, 1.0);
        (p.w.abs() > f32::EPSILON).then(|| p.truncate() / p.w)
    };
    let (near, far) = (unproject(0.0)?, unproject(1.0)?);
    let direction = (far - near).try_normalize()?;
    Some((near, direction))
}

/// The nearest hit of the ray on any of `meshes` (each with its world
/// transform), both faces counted. Brute force: the lecture's meshes have a
/// few thousand triangles.
pub fn pick(meshes: &[(&MeshData, Mat4)], origin: Vec3, direction: Vec3) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    for (object, (mesh, world_from_object)) in meshes.iter().enumerate() {
        let normal_matrix = world_from_object.inverse().transpose();
        for triangle in mesh.indices.chunks_exact(3) {
            let Some(v) = triangle.iter().map(|&i| mesh.vertices.get(i as usize)).collect::<Option<Vec<_>>>() else {
                continue;
            };
            let p: Vec<Vec3> = v.iter().map(|v| world_from_object.transform_point3(Vec3::from(v.position))).collect();
            let Some((distance, b1, b2)) = intersect(origin, direction, p[0], p[1], p[2]) else {
                continue;
            };
            if best.is_some_and(|hit| hit.distance <= distance) {
                continue;
            }
            let b0 = 1.0 - b1 - b2;
            let mix3 =
                |a: [f32; 3], b: [f32; 3], c: [f32; 3]| Vec3::from(a) * b0 + Vec3::from(b) * b1 + Vec3::from(c) * b2;
            let normal =
                normal_matrix.transform_vector3(mix3(v[0].normal, v[1].normal, v[2].normal)).normalize_or_zero();
            let tangent =
                world_from_object.transform_vector3(mix3(v[0].tangent, v[1].tangent, v[2].tangent)).normalize_or_zero();
            let uv = Vec2::from(v[0].uv) * b0 + Vec2::from(v[1].uv) * b1 + Vec2::from(v[2].uv) * b2;
            best = Some(Hit { object, distance, position: origin + direction * distance, uv, normal, tangent });
        }
    }
    best
}

/// Möller-Trumbore: distance along the ray and the barycentrics of p1, p2.
fn intersect(origin: Vec3, direction: Vec3, p0: Vec3, p1: Vec3, p2: Vec3) -> Option<(f32, f32, f32)> {
    let (e1, e2) = (p1 - p0, p2 - p0);
    let h = direction.cross(e2);
    let det = e1.dot(h);
    if det.abs() < 1e-9 {
        return None;
    }
    let s = origin - p0;
    let b1 = s.dot(h) / det;
    let q = s.cross(e1);
    let b2 = direction.dot(q) / det;
    let distance = e2.dot(q) / det;
    (b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0 && distance > 0.0).then_some((distance, b1, b2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::create_grid;

    #[test]
    fn a_ray_down_onto_a_grid_hits_its_centre_with_the_grid_uv() {
        let grid = create_grid(2.0, 2.0, 3, 3);
        let hit = pick(&[(&grid, Mat4::IDENTITY)], Vec3::new(0.0, 5.0, 0.0), Vec3::NEG_Y).expect("hit");
        assert!((hit.distance - 5.0).abs() < 1e-5);
        assert!((hit.uv - Vec2::splat(0.5)).length() < 1e-5, "{:?}", hit.uv);
        assert!((hit.normal - Vec3::Y).length() < 1e-5);
        assert!(pick(&[(&grid, Mat4::IDENTITY)], Vec3::new(5.0, 5.0, 0.0), Vec3::NEG_Y).is_none());
    }

    #[test]
    fn the_ray_through_the_centre_looks_along_the_camera() {
        let camera = crate::camera::OrbitCamera::default();
        let (origin, direction) = ray_through(camera.clip_from_world(16.0 / 9.0), Vec2::splat(0.5)).expect("ray");
        let to_target = (Vec3::from(camera.target) - camera.eye()).normalize();
        assert!(direction.dot(to_target) > 0.9999, "{direction} vs {to_target}");
        assert!((origin - camera.eye()).length() < 1.5, "starts at the near plane");
    }
}
