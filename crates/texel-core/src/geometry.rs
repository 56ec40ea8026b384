//! The rest of the book's `GeometryGenerator`: grid, subdivided box,
//! cylinder, sphere, and the Hills demo's height function. Every mesh has
//! normals, tangents (along +u) and uvs, with clockwise front faces.

use crate::mesh::{MeshData, Vertex, create_box};
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// `CreateGrid(width, depth, m, n)`: `m` rows along z, `n` columns along x,
/// centred on the origin in the xz-plane, texture coordinates
/// `(j / (n - 1), i / (m - 1))` as on the lecture's slide.
pub fn create_grid(width: f32, depth: f32, m: u32, n: u32) -> MeshData {
    let (m, n) = (m.max(2), n.max(2));
    let (half_width, half_depth) = (0.5 * width, 0.5 * depth);
    let (dx, dz) = (width / (n - 1) as f32, depth / (m - 1) as f32);
    let mut vertices = Vec::with_capacity((m * n) as usize);
    for i in 0..m {
        let z = half_depth - i as f32 * dz;
        for j in 0..n {
            let x = -half_width + j as f32 * dx;
            vertices.push(Vertex::new([x, 0.0, z], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], grid_uv(i, j, m, n)));
        }
    }
    let mut indices = Vec::with_capacity(((m - 1) * (n - 1) * 6) as usize);
    for i in 0..m - 1 {
        for j in 0..n - 1 {
            let (a, b, c, d) = (i * n + j, i * n + j + 1, (i + 1) * n + j, (i + 1) * n + j + 1);
            indices.extend_from_slice(&[a, b, c, c, b, d]);
        }
    }
    MeshData { vertices, indices }
}

/// The grid's texture-coordinate rule for vertex (i, j) of an m x n grid:
/// `u_ij = j / (n - 1)`, `v_ij = i / (m - 1)` (the lecture's slide).
pub fn grid_uv(i: u32, j: u32, m: u32, n: u32) -> [f32; 2] {
    let (du, dv) = (1.0 / (n.max(2) - 1) as f32, 1.0 / (m.max(2) - 1) as f32);
    [j as f32 * du, i as f32 * dv]
}

/// The (i, j) of the m x n grid vertex nearest the mesh coordinate `uv`.
pub fn grid_vertex_at(uv: [f32; 2], m: u32, n: u32) -> (u32, u32) {
    let (m, n) = (m.max(2), n.max(2));
    let index = |c: f32, count: u32| ((c * (count - 1) as f32).round().max(0.0) as u32).min(count - 1);
    (index(uv[1], m), index(uv[0], n))
}

fn midpoint(a: &Vertex, b: &Vertex) -> Vertex {
    let mix = |p: [f32; 3], q: [f32; 3]| (Vec3::from(p) + Vec3::from(q)) * 0.5;
    Vertex {
        position: mix(a.position, b.position).to_array(),
        normal: mix(a.normal, b.normal).normalize_or_zero().to_array(),
        tangent: mix(a.tangent, b.tangent).normalize_or_zero().to_array(),
        uv: ((Vec2::from(a.uv) + Vec2::from(b.uv)) * 0.5).to_array(),
    }
}

/// The book's `Subdivide`: each triangle becomes four (midpoints of its edges).
pub fn subdivide(mesh: &MeshData) -> MeshData {
    let mut out = MeshData { vertices: Vec::new(), indices: Vec::new() };
    for [v0, v1, v2] in mesh.triangles() {
        let (m0, m1, m2) = (midpoint(v0, v1), midpoint(v1, v2), midpoint(v0, v2));
        let base = out.vertices.len() as u32;
        out.vertices.extend_from_slice(&[*v0, *v1, *v2, m0, m1, m2]);
        for [a, b, c] in [[0, 3, 5], [3, 4, 5], [5, 4, 2], [3, 1, 4]] {
            out.indices.extend_from_slice(&[base + a, base + b, base + c]);
        }
    }
    out
}

/// `CreateBox(width, height, depth, numSubdivisions)` (the book caps subdivisions at 6).
pub fn create_subdivided_box(width: f32, height: f32, depth: f32, subdivisions: u32) -> MeshData {
    (0..subdivisions.min(6)).fold(create_box(width, height, depth), |mesh, _| subdivide(&mesh))
}

/// `CreateCylinder(bottomRadius, topRadius, height, sliceCount, stackCount)`,
/// centred on the origin along y, with caps.
pub fn create_cylinder(bottom_radius: f32, top_radius: f32, height: f32, slices: u32, stacks: u32) -> MeshData {
    let (slices, stacks) = (slices.max(3), stacks.max(1));
    let mut mesh = MeshData::default();
    let stack_height = height / stacks as f32;
    let radius_step = (top_radius - bottom_radius) / stacks as f32;
    let ring_count = stacks + 1;
    for i in 0..ring_count {
        let y = -0.5 * height + i as f32 * stack_height;
        let r = bottom_radius + i as f32 * radius_step;
        for j in 0..=slices {
            let theta = j as f32 * TAU / slices as f32;
            let (s, c) = theta.sin_cos();
            let tangent = Vec3::new(-s, 0.0, c);
            let bitangent = Vec3::new((bottom_radius - top_radius) * c, -height, (bottom_radius - top_radius) * s);
            let normal = tangent.cross(bitangent).normalize();
            mesh.vertices.push(Vertex::new(
                [r * c, y, r * s],
                normal.to_array(),
                tangent.to_array(),
                [j as f32 / slices as f32, 1.0 - i as f32 / stacks as f32],
            ));
        }
    }
    let ring_vertices = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            mesh.indices.extend_from_slice(&[
                i * ring_vertices + j,
                (i + 1) * ring_vertices + j,
                (i + 1) * ring_vertices + j + 1,
                i * ring_vertices + j,
                (i + 1) * ring_vertices + j + 1,
                i * ring_vertices + j + 1,
            ]);
        }
    }
    add_cylinder_cap(&mut mesh, top_radius, height, slices, true);
    add_cylinder_cap(&mut mesh, bottom_radius, height, slices, false);
    mesh
}

fn add_cylinder_cap(mesh: &mut MeshData, radius: f32, height: f32, slices: u32, top: bool) {
    let base = mesh.vertices.len() as u32;
    let (y, ny) = if top { (0.5 * height, 1.0) } else { (-0.5 * height, -1.0) };
    for j in 0..=slices {
        let (s, c) = (j as f32 * TAU / slices as f32).sin_cos();
        let (x, z) = (radius * c, radius * s);
        // Cap texture coordinates scale with the height, as the book's do.
        mesh.vertices.push(Vertex::new(
            [x, y, z],
            [0.0, ny, 0.0],
            [1.0, 0.0, 0.0],
            [x / height + 0.5, z / height + 0.5],
        ));
    }
    mesh.vertices.push(Vertex::new([0.0, y, 0.0], [0.0, ny, 0.0], [1.0, 0.0, 0.0], [0.5, 0.5]));
    let center = mesh.vertices.len() as u32 - 1;
    for j in 0..slices {
        if top {
            mesh.indices.extend_from_slice(&[center, base + j + 1, base + j]);
        } else {
            mesh.indices.extend_from_slice(&[center, base + j, base + j + 1]);
        }
    }
}

/// `CreateSphere(radius, sliceCount, stackCount)`: latitude/longitude, uv =
/// (theta / 2pi, phi / pi).
pub fn create_sphere(radius: f32, slices: u32, stacks: u32) -> MeshData {
    let (slices, stacks) = (slices.max(3), stacks.max(2));
    let mut mesh = MeshData::default();
    mesh.vertices.push(Vertex::new([0.0, radius, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0]));
    for i in 1..stacks {
        let phi = i as f32 * PI / stacks as f32;
        for j in 0..=slices {
            let theta = j as f32 * TAU / slices as f32;
            let (sin_phi, cos_phi) = phi.sin_cos();
            let (sin_theta, cos_theta) = theta.sin_cos();
            let position = Vec3::new(radius * sin_phi * cos_theta, radius * cos_phi, radius * sin_phi * sin_theta);
            let tangent = Vec3::new(-sin_theta, 0.0, cos_theta);
            mesh.vertices.push(Vertex::new(
                position.to_array(),
                position.normalize().to_array(),
                tangent.to_array(),
                [theta / TAU, phi / PI],
            ));
        }
    }
    mesh.vertices.push(Vertex::new([0.0, -radius, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0]));
    let ring = slices + 1;
    for j in 1..=slices {
        mesh.indices.extend_from_slice(&[0, j + 1, j]);
    }
    let base = 1;
    for i in 0..stacks - 2 {
        for j in 0..slices {
            mesh.indices.extend_from_slice(&[
                base + i * ring + j,
                base + i * ring + j + 1,
                base + (i + 1) * ring + j,
                base + (i + 1) * ring + j,
                base + i * ring + j + 1,
                base + (i + 1) * ring + j + 1,
            ]);
        }
    }
    let south = mesh.vertices.len() as u32 - 1;
    let last_ring = south - ring;
    for j in 0..slices {
        mesh.indices.extend_from_slice(&[south, last_ring + j, last_ring + j + 1]);
    }
    mesh
}

/// The Hills demo's land: y = 0.3 (z sin 0.1x + x cos 0.1z).
pub fn hills_height(x: f32, z: f32) -> f32 {
    0.3 * (z * (0.1 * x).sin() + x * (0.1 * z).cos())
}

/// The analytic normal of [`hills_height`]: (-df/dx, 1, -df/dz), normalised.
pub fn hills_normal(x: f32, z: f32) -> Vec3 {
    Vec3::new(
        -0.03 * z * (0.1 * x).cos() - 0.3 * (0.1 * z).cos(),
        1.0,
        -0.3 * (0.1 * x).sin() + 0.03 * x * (0.1 * z).sin(),
    )
    .normalize()
}

/// The land: a grid displaced by [`hills_height`], with analytic normals and
/// tangents (the surface's x direction, orthogonalised against the normal).
pub fn create_hills(width: f32, depth: f32, m: u32, n: u32) -> MeshData {
    let mut mesh = create_grid(width, depth, m, n);
    for v in &mut mesh.vertices {
        let [x, _, z] = v.position;
        v.position[1] = hills_height(x, z);
        let normal = hills_normal(x, z);
        let along_x = Vec3::new(1.0, 0.3 * (0.1 * z * (0.1 * x).cos() + (0.1 * z).cos()), 0.0);
        v.normal = normal.to_array();
        v.tangent = (along_x - along_x.dot(normal) * normal).normalize().to_array();
    }
    mesh
}

/// A box whose faces' uvs run over `units_per_repeat` world units per 0..1
/// (instead of 0..1 per face), subdivided twice so the TBN view has
/// vertices inside each face. Tangents stay along +u.
pub fn create_wall(size: [f32; 3], units_per_repeat: f32) -> MeshData {
    let [width, height, depth] = size;
    let mut mesh = create_subdivided_box(width, height, depth, 2);
    for vertex in &mut mesh.vertices {
        let n = Vec3::from(vertex.normal).abs();
        // The face's extent along its u and v directions, from which axis it faces.
        let (along_u, along_v) = if n.z > 0.5 {
            (width, height)
        } else if n.y > 0.5 {
            (width, depth)
        } else {
            (depth, height)
        };
        vertex.uv = [vertex.uv[0] * along_u / units_per_repeat, vertex.uv[1] * along_v / units_per_repeat];
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::triangle_tangent;

    fn assert_well_formed(name: &str, mesh: &MeshData) {
        assert!(mesh.indices.len() % 3 == 0, "{name}: index count");
        assert!(mesh.indices.iter().all(|&i| (i as usize) < mesh.vertices.len()), "{name}: index range");
        for v in &mesh.vertices {
            let (n, t) = (Vec3::from(v.normal), Vec3::from(v.tangent));
            assert!((n.length() - 1.0).abs() < 1e-4, "{name}: normal {n} not unit");
            assert!((t.length() - 1.0).abs() < 1e-4, "{name}: tangent {t} not unit");
            assert!(n.dot(t).abs() < 1e-3, "{name}: tangent {t} not orthogonal to normal {n}");
        }
    }

    /// Front faces are clockwise seen from outside: (b - a) x (c - a) points along the normals.
    fn assert_clockwise(name: &str, mesh: &MeshData) {
        for [a, b, c] in mesh.triangles() {
            let (pa, pb, pc) = (Vec3::from(a.position), Vec3::from(b.position), Vec3::from(c.position));
            let face = (pb - pa).cross(pc - pa);
            if face.length() < 1e-9 {
                continue;
            }
            let normal = Vec3::from(a.normal) + Vec3::from(b.normal) + Vec3::from(c.normal);
            assert!(face.dot(normal) > 0.0, "{name}: a triangle winds the wrong way");
        }
    }

    /// Analytic tangents follow increasing u wherever the uvs are not degenerate.
    /// A sphere's poles have no u direction (every meridian meets there), so
    /// their vertices, with the book's arbitrary (1, 0, 0), are left out.
    fn assert_tangents_follow_u(name: &str, mesh: &MeshData) {
        let is_pole = |v: &Vertex| v.normal[1].abs() == 1.0 && v.position[0] == 0.0 && v.position[2] == 0.0;
        for triangle in mesh.triangles() {
            let Some(from_uv) = triangle_tangent(triangle) else {
                continue;
            };
            for v in triangle.into_iter().filter(|v| !is_pole(v)) {
                assert!(Vec3::from(v.tangent).dot(from_uv) > 0.5, "{name}: tangent opposes the uv direction");
            }
        }
    }

    #[test]
    fn grid_uv_follows_the_slide_at_corners_and_centre() {
        let grid = create_grid(20.0, 30.0, 5, 3);
        assert_eq!((grid.vertices.len(), grid.indices.len()), (15, 4 * 2 * 6));
        let uv = |i: usize, j: usize| grid.vertices[i * 3 + j].uv;
        assert_eq!(uv(0, 0), [0.0, 0.0]);
        assert_eq!(uv(0, 2), [1.0, 0.0]);
        assert_eq!(uv(4, 0), [0.0, 1.0]);
        assert_eq!(uv(4, 2), [1.0, 1.0]);
        assert_eq!(uv(2, 1), [0.5, 0.5]);
        assert_eq!(grid.vertices[0].position, [-10.0, 0.0, 15.0]);
        assert_eq!(grid.vertices[14].position, [10.0, 0.0, -15.0]);
        assert_well_formed("grid", &grid);
        assert_clockwise("grid", &grid);
        assert_tangents_follow_u("grid", &grid);
    }

    #[test]
    fn meshes_have_the_books_counts() {
        let cylinder = create_cylinder(0.5, 0.3, 3.0, 20, 20);
        assert_eq!(cylinder.vertices.len(), 21 * 21 + 2 * 22);
        assert_eq!(cylinder.indices.len(), 20 * 20 * 6 + 2 * 20 * 3);
        let sphere = create_sphere(0.5, 20, 20);
        assert_eq!(sphere.vertices.len(), 19 * 21 + 2);
        assert_eq!(sphere.indices.len(), 20 * 3 * 2 + 18 * 20 * 6);
        let boxed = create_subdivided_box(1.0, 1.0, 1.0, 2);
        assert_eq!(boxed.indices.len(), 36 * 16);
        for (name, mesh) in [("cylinder", &cylinder), ("sphere", &sphere), ("box", &boxed)] {
            assert_well_formed(name, mesh);
            assert_clockwise(name, mesh);
        }
        assert_tangents_follow_u("cylinder", &cylinder);
        assert_tangents_follow_u("sphere", &sphere);
        assert_tangents_follow_u("box", &boxed);
    }

    #[test]
    fn hills_normals_match_finite_differences() {
        let h = 1e-2;
        for (x, z) in [(0.0, 0.0), (12.5, -40.0), (-70.0, 33.0), (79.0, 79.0)] {
            let dfdx = (hills_height(x + h, z) - hills_height(x - h, z)) / (2.0 * h);
            let dfdz = (hills_height(x, z + h) - hills_height(x, z - h)) / (2.0 * h);
            let numeric = Vec3::new(-dfdx, 1.0, -dfdz).normalize();
            assert!(numeric.dot(hills_normal(x, z)) > 0.99999, "at ({x}, {z}): {numeric} vs {}", hills_normal(x, z));
        }
        let land = create_hills(160.0, 160.0, 50, 50);
        assert_well_formed("hills", &land);
        assert_clockwise("hills", &land);
        assert_tangents_follow_u("hills", &land);
    }

    #[test]
    fn wall_bricks_keep_their_size_on_every_face() {
        let wall = create_wall([6.0, 3.0, 0.5], 1.5);
        let max_uv = |axis: Vec3| {
            wall.vertices
                .iter()
                .filter(|v| Vec3::from(v.normal).dot(axis) > 0.5)
                .fold([0.0f32; 2], |m, v| [m[0].max(v.uv[0]), m[1].max(v.uv[1])])
        };
        assert_eq!(max_uv(Vec3::NEG_Z), [4.0, 2.0]);
        assert_eq!(max_uv(Vec3::Y), [4.0, 0.5 / 1.5]);
        assert_eq!(max_uv(Vec3::X), [0.5 / 1.5, 2.0]);
    }

    #[test]
    fn the_grid_follows_the_slides_uv_rule() {
        let (m, n) = (4, 5);
        let grid = create_grid(8.0, 6.0, m, n);
        for i in 0..m {
            for j in 0..n {
                assert_eq!(grid.vertices[(i * n + j) as usize].uv, grid_uv(i, j, m, n));
                assert_eq!(grid_vertex_at(grid_uv(i, j, m, n), m, n), (i, j));
            }
        }
        assert_eq!(grid_uv(3, 4, m, n), [1.0, 1.0]);
        assert_eq!(grid_vertex_at([0.49, 0.2], m, n), (1, 2));
    }
}
