//! The Filtering scene's own options: which texture the plane shows, the LOD
//! heat map, the magnification close-up and the tiling. (Filters, LOD bias
//! and clamps, MaxAnisotropy are in the sampler panel.)

use crate::ch09::filtering::{FilteringState, FilteringTexture};

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<FilteringState>() else { return false };
        texel_ui::widgets::section(ui, super::words::ui().section_filtering, |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

pub fn ui(ui: &mut egui::Ui, state: &mut FilteringState) {
    ui.horizontal(|ui| {
        ui.label(super::words::ui().filtering_plane_texture);
        ui.radio_value(&mut state.texture, FilteringTexture::Checker, super::words::ui().filtering_checker);
        ui.radio_value(&mut state.texture, FilteringTexture::ColouredMips, super::words::ui().filtering_coloured_mips);
        ui.radio_value(&mut state.texture, FilteringTexture::Opened, super::words::ui().filtering_your_file);
    });
    if state.texture == FilteringTexture::ColouredMips {
        ui.weak(super::words::ui().filtering_mip_colours);
    }
    ui.checkbox(&mut state.lod_heat_map, super::words::ui().filtering_heat_map)
        .on_hover_text(super::words::ui().filtering_heat_map_hover);
    ui.checkbox(&mut state.close_up, super::words::ui().filtering_close_up);
    ui.add(
        egui::Slider::new(&mut state.tiling, 1.0..=400.0).logarithmic(true).text(super::words::ui().filtering_tiling),
    );
}
