//! The side panel's sections, driven as a user would (egui_kittest), without a GPU.

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use texel_app::panels;
use texel_core::camera::OrbitCamera;
use texel_core::sampler::{BasicAddress, BasicFilter, SamplerChoice};

#[test]
fn sampler_panel_picks_filter_and_address_and_names_the_static_sampler() {
    let mut harness = Harness::new_ui_state(|ui, sampler: &mut SamplerChoice| panels::sampler::ui(ui, sampler, true), SamplerChoice::default());
    harness.get_by_label("Point").click();
    harness.run();
    harness.get_by_label("Clamp").click();
    harness.run();
    assert_eq!(*harness.state(), SamplerChoice { filter: BasicFilter::Point, address: BasicAddress::Clamp });
    harness.get_by_label("Static sampler: s1 pointClamp");
}

#[test]
fn sampler_panel_explains_the_anisotropy_rule_and_missing_support() {
    let mut harness = Harness::new_ui_state(|ui, sampler: &mut SamplerChoice| panels::sampler::ui(ui, sampler, false), SamplerChoice::default());
    harness.run();
    harness.get_by_label_contains("no anisotropic filtering");
}

#[test]
fn camera_panel_resets_to_the_scenes_default() {
    let default = OrbitCamera::default();
    let moved = OrbitCamera { radius: 9.0, theta: 0.5, ..default };
    let mut harness = Harness::new_ui_state(move |ui, camera: &mut OrbitCamera| panels::camera::ui(ui, camera, &default), moved);
    harness.run();
    assert_eq!(harness.state().radius, 9.0);
    harness.get_by_label("Reset camera").click();
    harness.run();
    assert_eq!(*harness.state(), default);
}

#[test]
fn tiling_panel_keeps_tiling_positive() {
    let mut harness = Harness::new_ui_state(|ui, tiling: &mut [f32; 2]| panels::texture::tiling_ui(ui, tiling), [-3.0, 2.0]);
    harness.run();
    // A zero or negative scale would collapse or mirror the texture: the panel clamps it.
    assert_eq!(*harness.state(), [0.01, 2.0]);
}
