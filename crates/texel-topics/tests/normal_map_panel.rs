//! The Normal-map panel driven as a user would (egui_kittest), without a GPU.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_topics::ch19::normal_map::{CameraMode, NormalMapLayout, NormalMapOptions, NormalMapState, NormalMapView};

fn harness(options: NormalMapOptions) -> Harness<'static, NormalMapOptions> {
    Harness::new_ui_state(
        |ui, options: &mut NormalMapOptions| texel_topics::ch19::normal_map::panel::ui(ui, options),
        options,
    )
}

#[test]
fn without_and_with_normal_mapping() {
    let mut harness = harness(NormalMapOptions::default());
    harness.run();
    harness.get_by_label("Without normal mapping").click();
    harness.run();
    assert!(!harness.state().enabled);
    harness.get_by_label_contains("bumpedNormalW = pin.NormalW");
    harness.get_by_label("With normal mapping").click();
    harness.run();
    assert!(harness.state().enabled);
}

#[test]
fn every_view_is_a_radio_button_named_as_in_the_lecture() {
    let mut harness = harness(NormalMapOptions::default());
    harness.run();
    for view in NormalMapView::ALL {
        harness.get_by_label(texel_topics::ch19::normal_map::panel::view_label(view)).click();
        harness.run();
        assert_eq!(harness.state().view, view);
    }
    harness.get_by_label_contains("n × 0.5 + 0.5");
}

#[test]
fn switches_and_the_convention_note() {
    let mut harness = harness(NormalMapOptions::default());
    harness.run();
    harness.get_by_label_contains("the DirectX convention");
    // One click a frame, as a user would.
    for label in [
        "Flip green (OpenGL-convention map)",
        "Two-channel map (BC5 / RG): z = √(1 − x² − y²)",
        "Show T, B, N",
        "Key light orbits",
    ] {
        harness.get_by_label(label).click();
        harness.run();
    }
    let options = harness.state();
    assert!(
        options.flip_green && options.two_channel && options.show_tbn && options.light_orbit,
        "the book's light is fixed; orbiting is the switch"
    );
    harness.get_by_label_contains("T red, B green, N blue");
    // The slider and its text both carry the name.
    assert!(harness.query_all_by_label("key light angle at time 0").count() >= 1, "orbiting: the angle is at time 0");
}

#[test]
fn the_books_layout_and_the_stand_each_bring_their_camera() {
    let text = texel_core::lecture::catalogue::EN.book;
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut NormalMapState| {
            texel_topics::ch19::normal_map::panel::layout_ui(ui, state, texel_core::lecture::catalogue::EN.book)
        },
        NormalMapState::default(),
    );
    harness.run();
    assert_eq!(harness.state().normal_map.layout, NormalMapLayout::Book);
    harness.get_by_label_contains("W/A/S/D walk");
    harness.get_by_label_contains("(0.00, 2.00, -15.00)");
    harness.get_by_label(text.layout_stand).click();
    harness.run();
    assert_eq!(harness.state().normal_map.layout, NormalMapLayout::Stand);
    assert_eq!(harness.state().normal_map.camera, CameraMode::Orbit);
    harness.get_by_label(text.reflections).click();
    harness.run();
    assert!(!harness.state().normal_map.reflections);
    harness.get_by_label(text.layout_book).click();
    harness.run();
    assert_eq!(harness.state().normal_map.camera, CameraMode::FirstPerson);
}
