//! The "as the book" panels driven as a user would (egui_kittest), without
//! a GPU: the colour space with its reason, each material's constants and
//! mip levels beside the book's with a reset, the lens, the waves' constants
//! and the box presets.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::panels;
use texel_core::scenes::SceneState;
use texel_core::state::{ColourSpace, LitView, MipLevels};
use texel_topics::ch09::hills_waves::HillsWavesState;
use texel_topics::ch09::shapes::ShapesState;

fn text() -> &'static texel_core::words::book_text::BookText {
    texel_core::lecture::catalogue::EN.book
}

#[test]
fn colour_space_switch_split_view_and_the_reason() {
    let mut harness = Harness::new_ui_state(
        |ui, view: &mut LitView| panels::book::colour_ui(ui, view, &[text().follows_book], text()),
        ShapesState::default().view,
    );
    harness.run();
    assert_eq!(harness.state().colour_space, ColourSpace::Book, "the book's by default");
    harness.get_by_label(text().follows_book);
    harness.get_by_label_contains("modern engines light in linear space");
    harness.get_by_label_contains("DXGI_FORMAT_R8G8B8A8_UNORM");
    harness.get_by_label(text().colour_srgb).click();
    harness.run();
    assert_eq!(harness.state().colour_space, ColourSpace::SrgbCorrect);
    harness.get_by_label_contains("R8G8B8A8_UNORM_SRGB");
    harness.get_by_label(text().split_view).click();
    harness.run();
    assert!(harness.state().split_view);
}

#[test]
fn materials_show_the_books_values_and_reset_to_them() {
    let book = ShapesState::default().view;
    let mut edited = book.clone();
    if let Some(tile) = edited.materials.get_mut("tile0") {
        tile.roughness = 0.9;
    }
    let mut harness = Harness::new_ui_state(
        move |ui, view: &mut LitView| panels::book::materials_ui(ui, view, &book, text()),
        edited,
    );
    harness.run();
    for name in ["bricks0", "stone0", "tile0"] {
        harness.get_by_label(name).click();
        harness.run();
    }
    assert!(
        harness.query_all_by_label_contains("book: 0.3").count() >= 2,
        "stone0 and tile0 show the book's roughness"
    );
    harness.get_by_label_contains("single mip level");
    harness.get_all_by_label(text().mips_full).next().expect("a mip switch").click();
    harness.run();
    assert_eq!(harness.state().mip_levels("bricks0"), MipLevels::Full);
    // Only the changed values have a reset: tile0's roughness and bricks0's mips.
    let resets: Vec<_> = harness.get_all_by_label(text().reset).collect();
    assert_eq!(resets.len(), 2);
    resets[1].click();
    harness.run();
    assert_eq!(harness.state().material("tile0").roughness, 0.3);
}

#[test]
fn waves_constants_and_the_box_presets() {
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut HillsWavesState| texel_topics::ch09::hills_waves::panel_waves::ui(ui, state, text()),
        HillsWavesState::default(),
    );
    harness.run();
    for name in [text().waves_speed, text().waves_damping, text().waves_dt, text().waves_interval] {
        harness.get_by_label(name);
    }
    harness.get_by_label_contains("30 steps a second");
    // The book's stepping is on; the switch takes the fixed step.
    harness.get_by_label(text().waves_book_stepping).click();
    harness.run();
    assert_eq!(harness.state().waves.stepping, texel_core::waves::Stepping::Fixed);
    harness.get_by_label(text().waves_book_stepping).click();
    harness.run();
    assert_eq!(harness.state().waves.stepping, texel_core::waves::Stepping::Book);
    harness.get_by_label(text().box_book).click();
    harness.run();
    assert_eq!(harness.state().box_position, [3.0, 2.0, -9.0]);
    assert_eq!(harness.state().view.material("wood_crate").roughness, 0.25);
    harness.get_by_label(text().box_slide).click();
    harness.run();
    assert_eq!(harness.state().box_position, [3.0, 5.0, -9.0]);
    assert_eq!(harness.state().view.texture_transforms.object("box").scale, [2.0, 3.0]);
    let mut state = harness.state().clone();
    state.sanitize();
    assert_eq!(&state, harness.state());
}

/// The camera section's switch: the book demo's zoom by default, the smooth zoom a click away.
#[test]
fn the_camera_feel_switch() {
    use texel_core::camera::{Feel, OrbitCamera};
    let mut harness = Harness::new_ui_state(
        |ui, camera: &mut OrbitCamera| panels::camera::ui(ui, camera, &OrbitCamera::default()),
        OrbitCamera::default(),
    );
    harness.run();
    assert_eq!(harness.state().feel, Feel::Book);
    let label = texel_app::i18n::fill(texel_app::i18n::ui().camera_book_feel, &[&0.05f32]);
    harness.get_by_label(&label).click();
    harness.run();
    assert_eq!(harness.state().feel, Feel::Smooth);
    harness.get_by_label_contains("jumps out to 5 on its first zoom");
}
