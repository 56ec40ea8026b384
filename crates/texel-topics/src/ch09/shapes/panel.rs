//! The Shapes scene's own option: the floor grid's uv rule drawn on its vertices.

use crate::ch09::shapes::ShapesState;
use texel_ui::widgets::grid_uv_ui;

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<ShapesState>() else { return false };
        texel_ui::widgets::section(ui, texel_ui::lecture_text().grid_title, |ui| grid_uv_ui(ui, &mut state.grid_uv));
        true
    },
    opens_files: false,
};
