//! The Filtering scene's own options: which texture the plane shows, the LOD
//! heat map, the magnification close-up and the tiling. (Filters, LOD bias
//! and clamps, MaxAnisotropy are in the sampler panel.)

use texel_core::scenes::filtering::{FilteringState, FilteringTexture};

pub const PANEL: super::OptionsPanel = super::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<FilteringState>() else { return false };
        super::section(ui, crate::i18n::ui().section_filtering, |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

pub fn ui(ui: &mut egui::Ui, state: &mut FilteringState) {
    let text = crate::i18n::ui();
    ui.horizontal(|ui| {
        ui.label(text.filtering_plane_texture);
        ui.radio_value(&mut state.texture, FilteringTexture::Checker, text.filtering_checker);
        ui.radio_value(&mut state.texture, FilteringTexture::ColouredMips, text.filtering_coloured_mips);
        ui.radio_value(&mut state.texture, FilteringTexture::Opened, text.filtering_your_file);
    });
    if state.texture == FilteringTexture::ColouredMips {
        ui.weak(text.filtering_mip_colours);
    }
    ui.checkbox(&mut state.lod_heat_map, text.filtering_heat_map).on_hover_text(text.filtering_heat_map_hover);
    ui.checkbox(&mut state.close_up, text.filtering_close_up);
    ui.add(egui::Slider::new(&mut state.tiling, 1.0..=400.0).logarithmic(true).text(text.filtering_tiling));
}
