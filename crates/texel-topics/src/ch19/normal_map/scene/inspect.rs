//! The normal-map scene's texel readout: the normal-map texel under the
//! cursor, found by a CPU ray pick against the scene's meshes.

use super::NormalMapScene;
use glam::{Mat4, Vec3};
use texel_core::mesh::MeshData;
use texel_render::lit_world::WorldObject;

/// The normal-map texel under the cursor (level 0, nearest texel): as
/// stored, decoded to tangent space, and turned into the world normal the
/// lighting uses, with the interpolated vertex normal and tangent.
pub(super) fn texel_under(scene: &NormalMapScene, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
    let view = &scene.state.view;
    let Some((origin, direction)) =
        texel_core::pick::ray_through(scene.state.viewpoint().clip_from_world(aspect), at.into())
    else {
        return Vec::new();
    };
    let layout = scene.state.normal_map.layout;
    let items: Vec<&WorldObject> = scene.world.objects().filter(|item| super::layout_of(item) == layout).collect();
    let meshes: Vec<(&MeshData, Mat4)> = items
        .iter()
        .filter_map(|item| scene.cpu_meshes.get(item.mesh).map(|mesh| (mesh, item.world_from_object)))
        .collect();
    let Some(hit) = texel_core::pick::pick(&meshes, origin, direction) else {
        return Vec::new();
    };
    let Some(item) = items.get(hit.object) else {
        return Vec::new();
    };
    let Some(image) = scene.normal_images.get(item.material) else {
        return Vec::new();
    };
    let material_name = scene.world.material_name(item.material).unwrap_or("?");
    // texC = (uv, 0, 1) * gTexTransform * gMatTransform, as the vertex shader.
    let tex = view.texture_transforms.object(item.name).matrix_at(time);
    let mat = view.texture_transforms.material(material_name).matrix_at(time);
    let uv = (mat * tex).transform_point3(hit.uv.extend(0.0)).truncate();
    // WRAP addressing and the nearest texel of level 0.
    let texel =
        |coordinate: f32, size: u32| ((coordinate.rem_euclid(1.0) * size as f32) as u32).min(size.saturating_sub(1));
    let (x, y) = (texel(uv.x, image.width), texel(uv.y, image.height));
    let stored = image.get(x, y);
    let readout = crate::ch19::normal_map::texel_readout(stored, &scene.state.normal_map, hit.tangent, hit.normal);
    let v = |v: Vec3| format!("({:+.3}, {:+.3}, {:+.3})", v.x, v.y, v.z);
    vec![
        ("object".to_owned(), format!("{} ({material_name})", item.name)),
        (
            "uv".to_owned(),
            format!("({:.4}, {:.4}) -> texel ({x}, {y}) of {} x {}", uv.x, uv.y, image.width, image.height),
        ),
        ("stored rgba".to_owned(), format!("{:?}", readout.stored)),
        ("n_tangent = 2c - 1".to_owned(), v(readout.tangent_space)),
        ("vertex normal N".to_owned(), v(hit.normal)),
        ("vertex tangent T".to_owned(), v(hit.tangent)),
        ("world normal".to_owned(), v(readout.world)),
        ("gloss (alpha)".to_owned(), format!("{:.3}", readout.gloss)),
    ]
}
