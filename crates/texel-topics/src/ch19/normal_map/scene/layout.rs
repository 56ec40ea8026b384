//! The normal-map scene's render items: the book's NormalMap demo
//! (`BuildRenderItems`) and the close-up stand, in one world; the state's
//! layout picks which are drawn.

use crate::ch19::normal_map::NormalMapLayout;
use glam::{Mat4, Vec3};
use texel_core::geometry::{create_cylinder, create_grid, create_sphere, create_subdivided_box, create_wall};
use texel_core::mesh::MeshData;
use texel_core::tbn::{TbnVertex, tbn_lines};
use texel_render::lit_world::WorldObject;

/// The materials, by index: the book's bricks0, tile0 and mirror0, and the
/// stand's stone sphere (TexColumns' stone0 with the bricks' normal map).
pub const MATERIALS: [&str; 4] = ["bricks0", "tile0", "mirror0", "stone0"];
pub const BRICKS: usize = 0;
pub const TILE: usize = 1;
const MIRROR: usize = 2;
pub const STONE: usize = 3;

/// World units one repeat of the bricks covers on every face of the stand's
/// wall, so bricks keep their shape on its narrow sides and top.
const WALL_UNITS_PER_REPEAT: f32 = 1.5;
const WALL_SIZE: [f32; 3] = [6.0, 3.0, 0.5];
const STAND_SPHERE_RADIUS: f32 = 1.0;

/// Item names of the stand; every other item is the book's.
const STAND_ITEMS: [&str; 3] = ["wall", "floor", "sphere"];

/// (object, material) pairs for the texture-transform panel.
pub const LINKS: &[(&str, &str)] = &[
    ("box", "bricks0"),
    ("globe", "mirror0"),
    ("grid", "tile0"),
    ("columns", "bricks0"),
    ("spheres", "mirror0"),
    ("wall", "bricks0"),
    ("floor", "tile0"),
    ("sphere", "stone0"),
];

pub fn layout_of(item: &WorldObject) -> NormalMapLayout {
    if STAND_ITEMS.contains(&item.name) { NormalMapLayout::Stand } else { NormalMapLayout::Book }
}

pub struct Layouts {
    pub meshes: Vec<MeshData>,
    pub objects: Vec<WorldObject>,
    /// The TBN lines of the stand's wall and sphere, then of the book's box and globe.
    pub tbn: Vec<TbnVertex>,
    /// How many of [`Self::tbn`] are the stand's.
    pub stand_tbn: usize,
}

pub fn build() -> Layouts {
    let wall = create_wall(WALL_SIZE, WALL_UNITS_PER_REPEAT);
    let stand_sphere = create_sphere(STAND_SPHERE_RADIUS, 20, 20);
    // 20 x 20 (the book's 20 x 30 made square so the 8 x 8 tiling keeps tiles square).
    let floor = create_grid(20.0, 20.0, 40, 40);
    // The book's meshes: CreateBox(1, 1, 1, 3), CreateGrid(20, 30, 60, 40),
    // CreateSphere(0.5, 20, 20), CreateCylinder(0.5, 0.3, 3, 20, 20).
    let book_box = create_subdivided_box(1.0, 1.0, 1.0, 3);
    let grid = create_grid(20.0, 30.0, 60, 40);
    let sphere = create_sphere(0.5, 20, 20);
    let cylinder = create_cylinder(0.5, 0.3, 3.0, 20, 20);

    // The wall stands on the floor behind the sphere; its front face (-z) looks at the camera.
    let wall_at = Mat4::from_translation(Vec3::new(0.0, 0.5 * WALL_SIZE[1], 2.0));
    let stand_sphere_at = Mat4::from_translation(Vec3::new(1.6, STAND_SPHERE_RADIUS, 0.0));
    // Scale(2, 1, 2) * Translation(0, 0.5, 0) in the book's row-vector order.
    let box_at = Mat4::from_translation(Vec3::new(0.0, 0.5, 0.0)) * Mat4::from_scale(Vec3::new(2.0, 1.0, 2.0));
    let globe_at = Mat4::from_translation(Vec3::new(0.0, 2.0, 0.0)) * Mat4::from_scale(Vec3::splat(2.0));
    let item = |name, mesh, material, world_from_object| WorldObject { name, mesh, material, world_from_object };
    let mut objects = vec![
        item("wall", 0, BRICKS, wall_at),
        item("floor", 1, TILE, Mat4::IDENTITY),
        item("sphere", 2, STONE, stand_sphere_at),
        item("box", 3, BRICKS, box_at),
        item("globe", 5, MIRROR, globe_at),
        item("grid", 4, TILE, Mat4::IDENTITY),
    ];
    for i in 0..5 {
        let z = -10.0 + i as f32 * 5.0;
        for x in [-5.0, 5.0] {
            objects.push(item("columns", 6, BRICKS, Mat4::from_translation(Vec3::new(x, 1.5, z))));
        }
        for x in [-5.0, 5.0] {
            objects.push(item("spheres", 5, MIRROR, Mat4::from_translation(Vec3::new(x, 3.5, z))));
        }
    }
    let mut tbn = tbn_lines(&wall, wall_at);
    tbn.extend(tbn_lines(&stand_sphere, stand_sphere_at));
    let stand_tbn = tbn.len();
    tbn.extend(tbn_lines(&book_box, box_at));
    tbn.extend(tbn_lines(&sphere, globe_at));
    Layouts { meshes: vec![wall, floor, stand_sphere, book_box, grid, sphere, cylinder], objects, tbn, stand_tbn }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_book_layout_has_the_demos_items_where_the_demo_puts_them() {
        let layouts = build();
        let book: Vec<&WorldObject> =
            layouts.objects.iter().filter(|o| layout_of(o) == NormalMapLayout::Book).collect();
        // The box, the globe, the grid, ten columns and ten spheres (the sky is drawn apart).
        assert_eq!(book.len(), 23);
        let count = |name: &str| book.iter().filter(|o| o.name == name).count();
        assert_eq!(
            (count("box"), count("globe"), count("grid"), count("columns"), count("spheres")),
            (1, 1, 1, 10, 10)
        );
        let at = |o: &WorldObject, p: Vec3| o.world_from_object.transform_point3(p);
        let the = |name: &str| book.iter().find(|o| o.name == name).copied().expect("item");
        // The box is 2 x 1 x 2, standing on the grid; the globe has radius 1 at y 2.
        assert_eq!(at(the("box"), Vec3::new(0.5, 0.5, 0.5)), Vec3::new(1.0, 1.0, 1.0));
        assert_eq!(at(the("box"), Vec3::new(-0.5, -0.5, -0.5)), Vec3::new(-1.0, 0.0, -1.0));
        assert_eq!(at(the("globe"), Vec3::new(0.0, 0.5, 0.0)), Vec3::new(0.0, 3.0, 0.0));
        let columns: Vec<Vec3> = book.iter().filter(|o| o.name == "columns").map(|o| at(o, Vec3::ZERO)).collect();
        for i in 0..5 {
            let z = -10.0 + 5.0 * i as f32;
            assert!(columns.contains(&Vec3::new(-5.0, 1.5, z)) && columns.contains(&Vec3::new(5.0, 1.5, z)));
        }
        assert!(book.iter().filter(|o| o.name == "spheres").all(|o| at(o, Vec3::ZERO).y == 3.5));
        // The book's meshes: CreateBox(1, 1, 1, 3) has 1,152 vertices, the grid 60 x 40.
        assert_eq!(layouts.meshes[the("box").mesh].vertices.len(), 1152);
        assert_eq!(layouts.meshes[the("grid").mesh].vertices.len(), 60 * 40);
        assert_eq!(MATERIALS[the("globe").material], "mirror0");
        assert_eq!(MATERIALS[the("columns").material], "bricks0");
    }
}
