//! Phones: below 600 points the app lays the settings out as a sheet, and
//! every control in it is at least 44 points tall (what a finger hits).

use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use texel_app::panels::{self, layout};
use texel_core::camera::OrbitCamera;
use texel_core::state::book_default_sampler;

#[test]
fn a_phone_is_narrower_than_600_points() {
    assert!(layout::is_phone(390.0));
    assert!(layout::is_phone(599.0));
    assert!(!layout::is_phone(1280.0));
    assert!(!layout::is_phone(800.0));
}

struct Controls {
    camera: OrbitCamera,
    sampler: texel_core::d3d12_sampler::SamplerDesc,
}

#[test]
fn every_control_in_the_phone_sheet_is_finger_sized() {
    let mut harness = Harness::builder().with_size(egui::vec2(390.0, 2400.0)).build_ui_state(
        |ui, controls: &mut Controls| {
            layout::touch_style(ui);
            let default = OrbitCamera::default();
            panels::camera::ui(ui, &mut controls.camera, &default);
            let support =
                texel_core::sampler_plan::BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
            panels::sampler::ui(ui, &mut controls.sampler, support);
        },
        Controls { camera: OrbitCamera::default(), sampler: book_default_sampler() },
    );
    harness.run();
    let mut checked = 0;
    for role in [Role::Button, Role::CheckBox, Role::RadioButton, Role::Slider, Role::ComboBox, Role::SpinButton] {
        for node in harness.query_all_by_role(role) {
            let rect = node.rect();
            assert!(
                rect.height() >= layout::TOUCH_SIZE - 0.5,
                "{role:?} {:?} is {:.1} points tall",
                node.accesskit_node().label(),
                rect.height()
            );
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} controls found");
}
