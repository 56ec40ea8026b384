//! The Filtering scene's own options: which texture the plane shows, the LOD
//! heat map, the magnification close-up and the tiling. (Filters, LOD bias
//! and clamps, MaxAnisotropy are in the sampler panel.)

use texel_core::scenes::filtering::{FilteringState, FilteringTexture};

pub const PANEL: super::OptionsPanel = super::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<FilteringState>() else { return false };
        super::section(ui, "Filtering", |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

pub fn ui(ui: &mut egui::Ui, state: &mut FilteringState) {
    ui.horizontal(|ui| {
        ui.label("Plane texture");
        ui.radio_value(&mut state.texture, FilteringTexture::Checker, "Checkerboard");
        ui.radio_value(&mut state.texture, FilteringTexture::ColouredMips, "Coloured mips");
        ui.radio_value(&mut state.texture, FilteringTexture::Opened, "Your file");
    });
    if state.texture == FilteringTexture::ColouredMips {
        ui.weak(
            "Level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 purple: the colour says which level is read.",
        );
    }
    ui.checkbox(&mut state.lod_heat_map, "LOD heat map").on_hover_text(
        "Colour by the LOD after MipLODBias, MinLOD and MaxLOD: white magnified, then the level colours",
    );
    ui.checkbox(&mut state.close_up, "Magnification close-up (8 x 8 texels)");
    ui.add(egui::Slider::new(&mut state.tiling, 1.0..=400.0).logarithmic(true).text("copies across the plane"));
}
