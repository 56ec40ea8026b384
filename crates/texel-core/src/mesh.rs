//! Meshes as the book's `GeometryGenerator` builds them: left-handed,
//! clockwise front faces, per-vertex normal, tangent (along +u) and uv.

use bytemuck::{Pod, Zeroable};
use glam::{Vec2, Vec3};

/// One vertex as every lit scene's vertex shader reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    /// Tangent along increasing u (the book's `TangentU`).
    pub tangent: [f32; 3],
    pub uv: [f32; 2],
}
const _: () = assert!(size_of::<Vertex>() == 44);

impl Vertex {
    pub const fn new(position: [f32; 3], normal: [f32; 3], tangent: [f32; 3], uv: [f32; 2]) -> Self {
        Self { position, normal, tangent, uv }
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    pub vertices: Vec<Vertex>,
    /// Triangle list, clockwise when seen from the front (D3D's default).
    pub indices: Vec<u32>,
}

impl MeshData {
    pub fn triangles(&self) -> impl Iterator<Item = [&Vertex; 3]> {
        self.indices
            .chunks_exact(3)
            .map(|t| [&self.vertices[t[0] as usize], &self.vertices[t[1] as usize], &self.vertices[t[2] as usize]])
    }
}

/// `GeometryGenerator::CreateBox(width, height, depth, 0)`: 24 vertices so
/// every face has its own normal and its own 0..1 texture coordinates.
pub fn create_box(width: f32, height: f32, depth: f32) -> MeshData {
    let (w, h, d) = (0.5 * width, 0.5 * height, 0.5 * depth);
    let v = Vertex::new;
    let vertices = vec![
        // Front face (-z).
        v([-w, -h, -d], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0]),
        v([-w, h, -d], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 0.0]),
        v([w, h, -d], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [1.0, 0.0]),
        v([w, -h, -d], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [1.0, 1.0]),
        // Back face (+z).
        v([-w, -h, d], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [1.0, 1.0]),
        v([w, -h, d], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, 1.0]),
        v([w, h, d], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, 0.0]),
        v([-w, h, d], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [1.0, 0.0]),
        // Top face (+y).
        v([-w, h, -d], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0]),
        v([-w, h, d], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0]),
        v([w, h, d], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0]),
        v([w, h, -d], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0]),
        // Bottom face (-y).
        v([-w, -h, -d], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [1.0, 1.0]),
        v([w, -h, -d], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0]),
        v([w, -h, d], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0]),
        v([-w, -h, d], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [1.0, 0.0]),
        // Left face (-x).
        v([-w, -h, d], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0]),
        v([-w, h, d], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0]),
        v([-w, h, -d], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0]),
        v([-w, -h, -d], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [1.0, 1.0]),
        // Right face (+x).
        v([w, -h, -d], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0]),
        v([w, h, -d], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0]),
        v([w, h, d], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0]),
        v([w, -h, d], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0]),
    ];
    let indices = (0..6u32).flat_map(|face| [0, 1, 2, 0, 2, 3].map(|i| face * 4 + i)).collect();
    MeshData { vertices, indices }
}

/// Direction of increasing u across a triangle, from positions and uvs
/// (the standard per-triangle tangent; used to check the analytic ones).
pub fn triangle_tangent(triangle: [&Vertex; 3]) -> Option<Vec3> {
    let [a, b, c] = triangle.map(|v| (Vec3::from(v.position), Vec2::from(v.uv)));
    let (e1, e2) = (b.0 - a.0, c.0 - a.0);
    let (d1, d2) = (b.1 - a.1, c.1 - a.1);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det.abs() < 1e-12 {
        return None;
    }
    Some(((e1 * d2.y - e2 * d1.y) / det).normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_has_24_vertices_and_12_triangles_in_range() {
        let mesh = create_box(1.0, 1.0, 1.0);
        assert_eq!(mesh.vertices.len(), 24);
        assert_eq!(mesh.indices.len(), 36);
        assert!(mesh.indices.iter().all(|&i| (i as usize) < mesh.vertices.len()));
        for v in &mesh.vertices {
            assert!(v.position.iter().all(|c| c.abs() == 0.5));
            assert!(v.uv.iter().all(|&c| c == 0.0 || c == 1.0));
        }
    }

    #[test]
    fn box_triangles_are_clockwise_seen_from_outside() {
        // Left-handed: for a clockwise triangle seen from the front,
        // (b - a) x (c - a) points towards the viewer, i.e. along the normal.
        let mesh = create_box(1.0, 2.0, 3.0);
        for [a, b, c] in mesh.triangles() {
            let (pa, pb, pc) = (Vec3::from(a.position), Vec3::from(b.position), Vec3::from(c.position));
            let face_normal = (pb - pa).cross(pc - pa).normalize();
            assert!(face_normal.dot(Vec3::from(a.normal)) > 0.999, "triangle winds the wrong way");
            assert!(Vec3::from(a.normal).dot(pa) > 0.0, "normal points outwards");
        }
    }

    #[test]
    fn box_faces_each_cover_the_whole_texture() {
        let mesh = create_box(1.0, 1.0, 1.0);
        for face in mesh.vertices.chunks_exact(4) {
            let mut corners: Vec<[u32; 2]> = face.iter().map(|v| [v.uv[0] as u32, v.uv[1] as u32]).collect();
            corners.sort();
            assert_eq!(corners, vec![[0, 0], [0, 1], [1, 0], [1, 1]]);
        }
    }

    #[test]
    fn box_tangents_follow_u_and_are_orthonormal_to_normals() {
        let mesh = create_box(1.0, 1.0, 1.0);
        for triangle in mesh.triangles() {
            let from_uv = triangle_tangent(triangle).expect("non-degenerate uv");
            for v in triangle {
                let (t, n) = (Vec3::from(v.tangent), Vec3::from(v.normal));
                assert!((t.length() - 1.0).abs() < 1e-6 && t.dot(n).abs() < 1e-6);
                assert!(t.dot(from_uv) > 0.999, "tangent {t} vs uv direction {from_uv}");
            }
        }
    }
}
