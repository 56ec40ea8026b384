//! The normal-map scene's texel readout: the texel under the cursor, its
//! decoded tangent-space vector and the world normal (docs/ARCHITECTURE.md, "The texel inspector").

use texel_render::GpuContext;
use texel_topics::registry;

fn gpu() -> GpuContext {
    texel_render::testing::gpu("the normal-map readout test")
}

fn value<'a>(rows: &'a [(String, String)], name: &str) -> &'a str {
    rows.iter().find(|(n, _)| n == name).map_or("", |(_, v)| v.as_str())
}

#[test]
fn the_readout_names_the_object_and_the_vectors_under_the_cursor() {
    let gpu = gpu();
    let entry = registry::find("normal-map").expect("scene");
    let mut scene = (entry.create)(&gpu).expect("create");
    // The book's layout from (0, 2, -15): the mirror globe at the centre, the grid at the bottom.
    let globe = scene.hover([0.5, 0.5], 16.0 / 9.0, 0.0);
    assert!(value(&globe, "object").starts_with("globe (mirror0)"), "{globe:?}");
    assert!(value(&scene.hover([0.5, 0.97], 16.0 / 9.0, 0.0), "object").starts_with("grid"));
    texel_render::scene::assign(scene.as_mut(), &texel_topics::ch19::normal_map::STAND).expect("stand");
    // The stand's view has the wall at the upper left and the floor at the bottom.
    let wall = scene.hover([0.25, 0.35], 16.0 / 9.0, 0.0);
    assert!(value(&wall, "object").starts_with("wall"), "{wall:?}");
    assert!(value(&wall, "stored rgba").starts_with('['), "{wall:?}");
    assert!(value(&wall, "vertex normal N").contains("-1.000"), "the wall faces -z: {wall:?}");
    let floor = scene.hover([0.5, 0.97], 16.0 / 9.0, 0.0);
    assert!(value(&floor, "object").starts_with("floor"), "{floor:?}");
    assert!(scene.hover([0.5, 0.02], 16.0 / 9.0, 0.0).is_empty(), "the sky has no texel");
    // Switching normal mapping off gives the vertex normal as the world normal.
    let mut state = scene.state_json();
    state["normal_map"]["enabled"] = serde_json::json!(false);
    scene.set_state_json(state).expect("state");
    let flat = scene.hover([0.25, 0.35], 16.0 / 9.0, 0.0);
    assert_eq!(value(&flat, "world normal"), value(&flat, "vertex normal N"), "{flat:?}");
    let _ = scene.as_mut();
}

/// The book's first-person camera: W walks 10 units a second, a drag turns
/// it; with the orbit camera the scene leaves both to the app's orbit.
#[test]
fn the_first_person_camera_walks_and_looks() {
    let gpu = gpu();
    let entry = registry::find("normal-map").expect("scene");
    let mut scene = (entry.create)(&gpu).expect("create");
    assert!(scene.state_mut().camera_mut().is_none(), "no orbit camera while the first-person one is in use");
    assert!(scene.walk(1.0, 0.0, 0.2));
    let position = &scene.state_json()["first_person"]["position"];
    assert_eq!(position, &serde_json::json!([0.0, 2.0, -13.0]), "2 units in a fifth of a second");
    // A drag of 360 points to the right over a 720-point picture turns 90 degrees right.
    assert!(scene.drag([0.25, 0.5], [0.75, 0.5], [720.0, 400.0], true));
    let yaw = scene.state_json()["first_person"]["yaw"].as_f64().unwrap_or(0.0);
    assert!((yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-5, "yaw {yaw}");
    texel_render::scene::assign(scene.as_mut(), &texel_topics::ch19::normal_map::STAND).expect("stand");
    assert!(!scene.walk(1.0, 0.0, 0.5), "the orbit camera does not walk");
    assert!(!scene.drag([0.25, 0.5], [0.75, 0.5], [720.0, 400.0], true));
    assert!(scene.state_mut().camera_mut().is_some());
}
