//! The T, B and N vectors of a mesh's vertices as coloured line segments
//! (the normal-map scene's TBN view), built exactly as the pixel shader
//! builds its tangent frame.

use crate::mesh::MeshData;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use std::collections::HashSet;

/// TBN lines start this far off the surface, so T and B (which lie in it)
/// are not hidden by the depth test of the surface they belong to.
const TBN_LIFT: f32 = 0.01;

/// One end of a TBN line (`TbnVertexIn` in `shader.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct TbnVertex {
    /// The mesh vertex, world space, lifted off the surface.
    pub base: [f32; 3],
    /// Unit T, B or N, world space.
    pub direction: [f32; 3],
    pub colour: [f32; 3],
    /// 0 at the vertex, 1 at the line's far end (scaled by the length uniform).
    pub far_end: f32,
}
const _: () = assert!(size_of::<TbnVertex>() == 40);

/// The T, B, N lines of `mesh` placed by `world_from_object`: two vertices
/// per line, three lines per distinct vertex (seams and subdivision repeat
/// vertices; one set of lines each is enough). T is Gram-Schmidt-ed against
/// N and B = N x T, exactly as the pixel shader builds them.
pub fn tbn_lines(mesh: &MeshData, world_from_object: Mat4) -> Vec<TbnVertex> {
    let mut seen = HashSet::new();
    let mut lines = Vec::new();
    for vertex in &mesh.vertices {
        // Quantised: a sphere's seam column repeats its first one only up to
        // rounding (sin 2pi is not exactly 0).
        let quantise = |v: [f32; 3]| v.map(|c| (c * 1e4).round() as i32);
        let key = (quantise(vertex.position), quantise(vertex.normal));
        if !seen.insert(key) {
            continue;
        }
        let n = world_from_object.transform_vector3(Vec3::from(vertex.normal)).normalize_or(Vec3::Y);
        let t = crate::tangent::gram_schmidt(world_from_object.transform_vector3(Vec3::from(vertex.tangent)), n);
        let b = crate::tangent::bitangent(n, t);
        let base = world_from_object.transform_point3(Vec3::from(vertex.position)) + TBN_LIFT * n;
        for (direction, colour) in [(t, [1.0, 0.0, 0.0]), (b, [0.0, 1.0, 0.0]), (n, [0.0, 0.0, 1.0])] {
            for far_end in [0.0, 1.0] {
                lines.push(TbnVertex { base: base.to_array(), direction: direction.to_array(), colour, far_end });
            }
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::create_sphere;

    #[test]
    fn tbn_lines_are_orthonormal_and_one_set_per_vertex() {
        let sphere = create_sphere(1.0, 8, 6);
        let lines = tbn_lines(&sphere, Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)));
        // The seam repeats one column of vertices (same position and normal): drawn once.
        let distinct = sphere.vertices.len() - (6 - 1);
        assert_eq!(lines.len(), distinct * 6);
        for frame in lines.chunks_exact(6) {
            let [t, b, n] = [frame[0].direction, frame[2].direction, frame[4].direction].map(Vec3::from);
            assert!((t.length() - 1.0).abs() < 1e-5 && (n.length() - 1.0).abs() < 1e-5);
            assert!(t.dot(n).abs() < 1e-5 && b.dot(n).abs() < 1e-5 && t.dot(b).abs() < 1e-5);
            assert_eq!((frame[0].far_end, frame[1].far_end), (0.0, 1.0));
        }
    }
}
