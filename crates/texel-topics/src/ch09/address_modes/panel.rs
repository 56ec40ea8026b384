//! The Address modes scene's own options: the texture-coordinate range, the
//! five-up view and the [0, 1] outline. (AddressU/V and the border colour
//! are in the sampler panel.)

use crate::ch09::address_modes::{AddressLayout, AddressModesState};

/// The coordinate range the sliders offer: wide enough to show many copies.
const UV_RANGE: std::ops::RangeInclusive<f32> = -4.0..=5.0;

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<AddressModesState>() else { return false };
        texel_ui::widgets::section(ui, super::words::ui().section_address_modes, |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

pub fn ui(ui: &mut egui::Ui, state: &mut AddressModesState) {
    ui.horizontal(|ui| {
        ui.radio_value(&mut state.layout, AddressLayout::Single, super::words::ui().address_single);
        ui.radio_value(&mut state.layout, AddressLayout::FiveUp, super::words::ui().address_five_up);
    });
    for (axis, index) in [("u", 0), ("v", 1)] {
        ui.horizontal(|ui| {
            ui.add(
                egui::Slider::new(&mut state.uv_min[index], UV_RANGE)
                    .text(texel_ui::i18n::fill(super::words::ui().address_from, &[&axis]))
                    .step_by(0.25),
            );
            ui.add(
                egui::Slider::new(&mut state.uv_max[index], UV_RANGE).text(super::words::ui().address_to).step_by(0.25),
            );
        });
    }
    if ui.button(super::words::ui().address_books_range).clicked() {
        state.uv_min = [-1.0, -1.0];
        state.uv_max = [2.0, 2.0];
    }
    ui.checkbox(&mut state.outline_unit_square, super::words::ui().address_outline);
    ui.weak(super::words::ui().address_note);
}
