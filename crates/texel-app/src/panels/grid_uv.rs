//! The grid scenes' own options (Shapes' floor, Hills and Waves' land): the
//! grid's uv rule drawn on its vertices; Hills and Waves also its waves' seed.

use texel_core::scenes::hills_waves::HillsWavesState;
use texel_core::scenes::shapes::ShapesState;

pub const PANEL: super::OptionsPanel = super::OptionsPanel {
    show: |ui, options, _files| {
        let text = crate::lecture_text();
        if let Some(state) = options.downcast_mut::<ShapesState>() {
            super::section(ui, text.grid_title, |ui| grid_ui(ui, &mut state.grid_uv));
            return true;
        }
        let Some(state) = options.downcast_mut::<HillsWavesState>() else { return false };
        super::section(ui, text.grid_title, |ui| {
            grid_ui(ui, &mut state.grid_uv);
            ui.horizontal(|ui| {
                let label = ui.label(text.waves_seed);
                ui.add(egui::DragValue::new(&mut state.seed)).labelled_by(label.id);
            });
            ui.checkbox(&mut state.disturbances, text.waves_disturbances);
        });
        super::section(ui, text.book.waves_title, |ui| super::waves::ui(ui, state, text.book));
        true
    },
    opens_files: false,
};

fn grid_ui(ui: &mut egui::Ui, show: &mut bool) {
    let text = crate::lecture_text();
    ui.checkbox(show, text.grid_show);
    ui.weak(text.grid_rule);
}
