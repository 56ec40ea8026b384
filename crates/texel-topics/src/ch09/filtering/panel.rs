//! The Filtering scene's own options: which texture the plane shows, the LOD
//! heat map, the magnification close-up and the tiling. (Filters, LOD bias
//! and clamps, MaxAnisotropy are in the sampler panel.)

use crate::ch09::filtering::{FilteringState, FilteringTexture};

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<FilteringState>() else { return false };
        texel_ui::widgets::section(ui, super::words::ui().section_filtering, |ui| self::ui(ui, state));
        texel_ui::widgets::section(ui, super::words::ui().srv_title, |ui| view_ui(ui, state));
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

/// The plane's SRV: MostDetailedMip, MipLevels and ResourceMinLODClamp, and which levels they expose.
pub fn view_ui(ui: &mut egui::Ui, state: &mut FilteringState) {
    use crate::ch09::filtering::PLANE_MIP_LEVELS;
    use texel_core::words::template::fill;
    let words = super::words::ui();
    let last = PLANE_MIP_LEVELS - 1;
    let srv = &mut state.srv;
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("MostDetailedMip");
        ui.add(egui::DragValue::new(&mut srv.most_detailed_mip).range(0..=last)).labelled_by(label.id);
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(words.srv_mip_levels);
        ui.add(egui::DragValue::new(&mut srv.mip_levels).range(-1..=PLANE_MIP_LEVELS as i32)).labelled_by(label.id);
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("ResourceMinLODClamp");
        ui.add(
            egui::DragValue::new(&mut srv.resource_min_lod_clamp).range(0.0..=last as f32).speed(0.05).max_decimals(2),
        )
        .labelled_by(label.id);
    });
    let levels = srv.levels(PLANE_MIP_LEVELS);
    let side = 256u32 >> levels.start;
    ui.label(fill(words.srv_sees, &[&levels.start, &(levels.end - 1), &PLANE_MIP_LEVELS, &side]));
    let clamp = srv.min_lod_in_view();
    if clamp > 0.0 {
        ui.label(fill(words.srv_clamp, &[&format!("{clamp:.2}")]));
    }
    ui.weak(words.srv_note);
    if !srv.is_whole() && ui.button(words.srv_reset).clicked() {
        *srv = texel_core::srv_view::SrvView::default();
    }
}
