//! Hills and Waves' own options: the land grid's uv rule drawn on its
//! vertices, the waves' seed and disturbances, and the wave solver's constants.

use crate::ch09::hills_waves::HillsWavesState;
use texel_ui::widgets::grid_uv_ui;

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let text = texel_ui::lecture_text();
        let Some(state) = options.downcast_mut::<HillsWavesState>() else { return false };
        texel_ui::widgets::section(ui, text.grid_title, |ui| {
            grid_uv_ui(ui, &mut state.grid_uv);
            ui.horizontal(|ui| {
                let label = ui.label(text.waves_seed);
                ui.add(egui::DragValue::new(&mut state.seed)).labelled_by(label.id);
            });
            ui.checkbox(&mut state.disturbances, text.waves_disturbances);
        });
        texel_ui::widgets::section(ui, text.book.waves_title, |ui| super::panel_waves::ui(ui, state, text.book));
        true
    },
    opens_files: false,
};
