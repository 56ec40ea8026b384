//! Tangents of every generated mesh, and the general tangent generator
//! checked against them (docs/ARCHITECTURE.md, "Colour space, materials and mips").

use glam::{Vec2, Vec3};
use texel_core::geometry::{create_cylinder, create_grid, create_hills, create_sphere, create_subdivided_box};
use texel_core::mesh::{MeshData, Vertex, create_box};
use texel_core::tangent::{self, bitangent, gram_schmidt, handedness, tangent_to_world, triangle_uv_frame};
use texel_core::waves::{WaveParams, Waves};

/// Waves with some motion in them, as a mesh in `create_grid`'s layout.
fn waves_mesh() -> MeshData {
    let params = WaveParams { rows: 40, columns: 48, ..WaveParams::default() };
    let mut waves = Waves::new(params, 11);
    waves.disturb(20, 20, 0.5);
    waves.disturb(12, 30, 0.4);
    // Let the spikes spread into smooth rings, the kind of water the demo shows.
    for _ in 0..60 {
        waves.step();
    }
    let mut vertices = Vec::new();
    waves.write_vertices(&mut vertices);
    let indices = create_grid(waves.width(), waves.depth(), params.rows, params.columns).indices;
    MeshData { vertices, indices }
}

/// Every generated mesh with the parameters its scene uses.
fn meshes() -> Vec<(&'static str, MeshData)> {
    vec![
        ("box", create_box(1.0, 1.0, 1.0)),
        ("subdivided box", create_subdivided_box(2.0, 2.0, 2.0, 3)),
        ("grid", create_grid(20.0, 30.0, 60, 40)),
        ("cylinder", create_cylinder(0.5, 0.3, 3.0, 20, 20)),
        ("sphere", create_sphere(0.5, 20, 20)),
        ("hills", create_hills(160.0, 160.0, 50, 50)),
        ("waves", waves_mesh()),
    ]
}

fn frame(triangle: [&Vertex; 3]) -> Option<(Vec3, Vec3)> {
    triangle_uv_frame(triangle.map(|v| Vec3::from(v.position)), triangle.map(|v| Vec2::from(v.uv)))
}

/// A sphere's poles: every meridian meets there, so there is no u direction.
fn is_pole(v: &Vertex) -> bool {
    v.normal[1].abs() == 1.0 && v.position[0] == 0.0 && v.position[2] == 0.0 && v.position[1] != 0.0
}

fn degrees(a: Vec3, b: Vec3) -> f32 {
    a.normalize().dot(b.normalize()).clamp(-1.0, 1.0).acos().to_degrees()
}

#[test]
fn analytic_tangents_are_unit_and_perpendicular_to_the_normals() {
    for (name, mesh) in meshes() {
        for (i, v) in mesh.vertices.iter().enumerate() {
            let (t, n) = (Vec3::from(v.tangent), Vec3::from(v.normal));
            assert!((t.length() - 1.0).abs() < 1e-4, "{name} vertex {i}: |T| = {}", t.length());
            assert!((n.length() - 1.0).abs() < 1e-4, "{name} vertex {i}: |N| = {}", n.length());
            assert!(t.dot(n).abs() < 1e-4, "{name} vertex {i}: T . N = {}", t.dot(n));
        }
    }
}

#[test]
fn analytic_tangents_follow_increasing_u_on_every_triangle() {
    for (name, mesh) in meshes() {
        let mut checked = 0;
        for triangle in mesh.triangles() {
            let Some((dp_du, _)) = frame(triangle) else {
                continue;
            };
            for v in triangle.into_iter().filter(|v| !is_pole(v)) {
                let t = Vec3::from(v.tangent);
                assert!(t.dot(dp_du) > 0.0, "{name}: tangent {t} opposes dP/du {dp_du} at {:?}", v.position);
                checked += 1;
            }
        }
        assert!(checked > mesh.vertices.len(), "{name}: only {checked} corners checked");
    }
}

#[test]
fn generated_tangents_are_unit_perpendicular_and_follow_u() {
    for (name, mesh) in meshes() {
        let generated = tangent::generate(&mesh);
        assert_eq!(generated.len(), mesh.vertices.len(), "{name}");
        for (v, g) in mesh.vertices.iter().zip(&generated) {
            let (t, n) = (Vec3::new(g[0], g[1], g[2]), Vec3::from(v.normal));
            assert!((t.length() - 1.0).abs() < 1e-4 && t.dot(n).abs() < 1e-4, "{name}: T {t}, N {n}");
            assert!(g[3] == 1.0 || g[3] == -1.0, "{name}: handedness {}", g[3]);
        }
        for (k, triangle) in mesh.indices.chunks_exact(3).enumerate() {
            let corners = [triangle[0], triangle[1], triangle[2]].map(|i| &mesh.vertices[i as usize]);
            let Some((dp_du, _)) = frame(corners) else {
                continue;
            };
            for &i in triangle.iter().filter(|&&i| !is_pole(&mesh.vertices[i as usize])) {
                let g = generated[i as usize];
                let t = Vec3::new(g[0], g[1], g[2]);
                assert!(t.dot(dp_du) > 0.0, "{name} triangle {k}: generated {t} opposes dP/du {dp_du}");
            }
        }
    }
}

#[test]
fn generator_agrees_with_the_analytic_tangents_away_from_seams_and_poles() {
    for (name, mesh) in meshes() {
        let generated = tangent::generate(&mesh);
        let (mut worst, mut compared) = (0.0f32, 0);
        for (i, (v, g)) in mesh.vertices.iter().zip(&generated).enumerate() {
            // Seam vertices see triangles on one side only, so their chords lean
            // by half a slice (9 degrees at 20 slices).
            let curved_seam = matches!(name, "cylinder" | "sphere") && (v.uv[0] == 0.0 || v.uv[0] == 1.0);
            // The same at the open edges of the displaced grids, where the slope
            // is steep (up to 70 degrees at the hills' corners), and the book's
            // waves leave the fixed boundary's normals and tangents flat (its
            // Waves.cpp updates interior points only) while the triangles slope.
            let columns = match name {
                "hills" => 50,
                "waves" => 48,
                _ => usize::MAX,
            };
            let rows = mesh.vertices.len() / columns.min(mesh.vertices.len()).max(1);
            let grid_edge = columns != usize::MAX
                && (i % columns == 0 || i % columns == columns - 1 || i / columns == 0 || i / columns == rows - 1);
            if is_pole(v) || curved_seam || grid_edge {
                continue;
            }
            let angle = degrees(Vec3::new(g[0], g[1], g[2]), Vec3::from(v.tangent));
            worst = worst.max(angle);
            compared += 1;
        }
        // The cylinder and sphere tangents are averaged chords of 18-degree
        // slices; on the hills and waves the triangles also bring the slopes
        // of the neighbouring rows (2.5 degrees at worst on the hills).
        assert!(worst < 3.0, "{name}: generated tangents up to {worst} degrees from the analytic ones");
        assert!(compared > mesh.vertices.len() / 2, "{name}: compared only {compared}");
    }
}

#[test]
fn every_book_mesh_is_right_handed_except_the_cylinders_top_cap() {
    for (name, mesh) in meshes() {
        let generated = tangent::generate(&mesh);
        for (i, (v, g)) in mesh.vertices.iter().zip(&generated).enumerate() {
            // The book's top cap uses uv = (x, z) / height + 0.5 like the bottom
            // cap, but seen from above +z is "up" the image where v grows
            // downward: the chart is mirrored, so B = N x T points along -v there.
            let top_cap = name == "cylinder" && v.normal == [0.0, 1.0, 0.0];
            if is_pole(v) {
                // No frame at all where every meridian meets.
                continue;
            }
            let expected = if top_cap { -1.0 } else { 1.0 };
            assert_eq!(g[3], expected, "{name} vertex {i} at {:?}", v.position);
        }
    }
}

fn quad(uvs: [[f32; 2]; 4]) -> MeshData {
    // The grid's layout: rows along -z, columns along +x, normal +y, clockwise.
    let positions = [[-1.0, 0.0, 1.0], [1.0, 0.0, 1.0], [-1.0, 0.0, -1.0], [1.0, 0.0, -1.0]];
    let vertices = positions.iter().zip(uvs).map(|(&p, uv)| Vertex::new(p, [0.0, 1.0, 0.0], [0.0; 3], uv)).collect();
    MeshData { vertices, indices: vec![0, 1, 2, 2, 1, 3] }
}

#[test]
fn handedness_is_plus_one_on_a_plain_quad_and_minus_one_when_mirrored() {
    let plain = tangent::generate(&quad([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]));
    for g in &plain {
        assert_eq!(*g, [1.0, 0.0, 0.0, 1.0]);
    }
    // Mirrored u: the tangent turns round, cross(N, T) with it, dP/dv does not.
    let mirrored_u = tangent::generate(&quad([[1.0, 0.0], [0.0, 0.0], [1.0, 1.0], [0.0, 1.0]]));
    for g in &mirrored_u {
        assert_eq!(*g, [-1.0, 0.0, 0.0, -1.0]);
    }
    // Mirrored v: the same tangent, but dP/dv now opposes cross(N, T).
    let mirrored_v = tangent::generate(&quad([[0.0, 1.0], [1.0, 1.0], [0.0, 0.0], [1.0, 0.0]]));
    for g in &mirrored_v {
        assert_eq!(*g, [1.0, 0.0, 0.0, -1.0]);
    }
}

#[test]
fn the_lectures_bitangent_is_plus_v_on_the_books_grid() {
    // N = +y, T = +x on the grid, and v grows towards -z: B = N x T = -z = +v.
    let grid = create_grid(2.0, 2.0, 2, 2);
    let (dp_du, dp_dv) = frame(grid.triangles().next().expect("a triangle")).expect("uv frame");
    let (n, t) = (Vec3::Y, Vec3::X);
    assert!((dp_du.normalize() - t).length() < 1e-6);
    assert!((dp_dv.normalize() - bitangent(n, t)).length() < 1e-6);
    assert_eq!(bitangent(n, t), Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(handedness(n, t, dp_dv), 1.0);
    assert_eq!(handedness(n, t, -dp_dv), -1.0);
    // mul(normalT, TBN) takes tangent-space +z to N and +y to B.
    assert_eq!(tangent_to_world(Vec3::Z, t, bitangent(n, t), n), n);
    assert_eq!(tangent_to_world(Vec3::Y, t, bitangent(n, t), n), bitangent(n, t));
}

#[test]
fn gram_schmidt_matches_the_lecture_formula() {
    let n = Vec3::new(0.3, 0.9, -0.2).normalize();
    let t0 = Vec3::new(1.0, 0.4, 0.1);
    let expected = (t0 - t0.dot(n) * n).normalize();
    assert!((gram_schmidt(t0, n) - expected).length() < 1e-6);
    assert!(gram_schmidt(t0, n).dot(n).abs() < 1e-6);
}

#[test]
fn generator_survives_degenerate_and_hostile_input() {
    let v = |p: [f32; 3], n: [f32; 3], uv: [f32; 2]| Vertex::new(p, n, [0.0; 3], uv);
    let mesh = MeshData {
        vertices: vec![
            // A triangle whose uvs are all the same point (no u direction).
            v([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.5, 0.5]),
            v([0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.5, 0.5]),
            v([1.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.5, 0.5]),
            // A zero-area triangle with good uvs.
            v([2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0]),
            v([2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0]),
            v([2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0]),
            // A zero normal and NaN positions.
            v([0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 0.0]),
            v([f32::NAN, 0.0, 5.0], [0.0, 1.0, 0.0], [1.0, 0.0]),
            v([0.0, 1.0, 5.0], [0.0, 1.0, 0.0], [0.0, 1.0]),
            // Used by no triangle.
            v([9.0, 9.0, 9.0], [0.0, 1.0, 0.0], [0.0, 0.0]),
        ],
        // The last triangle indexes past the end; the trailing two indices are no triangle.
        indices: vec![0, 1, 2, 3, 4, 5, 6, 7, 8, 0, 1, 99, 4, 5],
    };
    let generated = tangent::generate(&mesh);
    assert_eq!(generated.len(), mesh.vertices.len());
    for (v, g) in mesh.vertices.iter().zip(&generated) {
        let t = Vec3::new(g[0], g[1], g[2]);
        assert!((t.length() - 1.0).abs() < 1e-5, "{t}");
        let n = Vec3::from(v.normal);
        if n != Vec3::ZERO {
            assert!(t.dot(n).abs() < 1e-5, "{t} vs {n}");
        }
        assert!(g[3] == 1.0 || g[3] == -1.0);
    }
    assert!(tangent::generate(&MeshData::default()).is_empty());
}

#[test]
fn angle_weighting_ignores_how_a_fan_is_cut() {
    // A flat fan around one vertex whose uv map bends (z = -s + 0.3 c^2), so
    // triangles on the right (+x) have dP/du leaning to +z and those on the
    // left to -z. Each half spans 180 degrees: with angle weights the halves
    // balance however finely each is cut; counting triangles instead would
    // let the finely cut half win and tilt the tangent by many degrees.
    use std::f32::consts::PI;
    let ring = |a: f32| {
        let (s, c) = a.sin_cos();
        Vertex::new([c, 0.0, -s + 0.3 * c * c], [0.0, 1.0, 0.0], [0.0; 3], [0.5 + 0.5 * c, 0.5 + 0.5 * s])
    };
    let fan = |cuts_right: usize, cuts_left: usize| {
        let right = (0..cuts_right).map(|k| -0.5 * PI + k as f32 * PI / cuts_right as f32);
        let left = (0..cuts_left).map(|k| 0.5 * PI + k as f32 * PI / cuts_left as f32);
        let mut vertices = vec![Vertex::new([0.0; 3], [0.0, 1.0, 0.0], [0.0; 3], [0.5, 0.5])];
        vertices.extend(right.chain(left).map(ring));
        let count = vertices.len() as u32 - 1;
        // Clockwise seen from +y (left-handed): apex, this rim point, the next.
        let indices = (0..count).flat_map(|k| [0, 1 + k, 1 + (k + 1) % count]).collect();
        let g = tangent::generate(&MeshData { vertices, indices })[0];
        Vec3::new(g[0], g[1], g[2])
    };
    let (fine_right, fine_left) = (fan(16, 2), fan(2, 16));
    let tilt = |t: Vec3| t.z.atan2(t.x).to_degrees();
    assert!(tilt(fine_right).abs() < 3.0 && tilt(fine_left).abs() < 3.0, "{fine_right} / {fine_left}");
    assert!(fine_right.x > 0.99 && fine_left.x > 0.99);
}
