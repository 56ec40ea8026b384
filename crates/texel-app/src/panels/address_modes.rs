//! The Address modes scene's own options: the texture-coordinate range, the
//! five-up view and the [0, 1] outline. (AddressU/V and the border colour
//! are in the sampler panel.)

use texel_core::scenes::address_modes::{AddressLayout, AddressModesState};

/// The coordinate range the sliders offer: wide enough to show many copies.
const UV_RANGE: std::ops::RangeInclusive<f32> = -4.0..=5.0;

pub const PANEL: super::OptionsPanel = super::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<AddressModesState>() else { return false };
        super::section(ui, "Address modes", |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

pub fn ui(ui: &mut egui::Ui, state: &mut AddressModesState) {
    ui.horizontal(|ui| {
        ui.radio_value(&mut state.layout, AddressLayout::Single, "One quad (sampler's AddressU/V)");
        ui.radio_value(&mut state.layout, AddressLayout::FiveUp, "All five side by side");
    });
    for (axis, index) in [("u", 0), ("v", 1)] {
        ui.horizontal(|ui| {
            ui.add(egui::Slider::new(&mut state.uv_min[index], UV_RANGE).text(format!("{axis} from")).step_by(0.25));
            ui.add(egui::Slider::new(&mut state.uv_max[index], UV_RANGE).text("to").step_by(0.25));
        });
    }
    if ui.button("Book's range: -1 to 2").clicked() {
        state.uv_min = [-1.0, -1.0];
        state.uv_max = [2.0, 2.0];
    }
    ui.checkbox(&mut state.outline_unit_square, "Outline the [0, 1] square (the texture itself)");
    ui.weak("Outside [0, 1] the address mode decides which texel a coordinate reads.");
}
