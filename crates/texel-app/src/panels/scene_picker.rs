//! Chooses the scene, from the one registry table.

use texel_render::{SCENES, SceneEntry};

/// Returns the entry the user picked this frame, if they picked another.
pub fn ui(ui: &mut egui::Ui, current: &str) -> Option<&'static SceneEntry> {
    let mut picked = None;
    for entry in SCENES {
        let selected = entry.name == current;
        let response = ui.selectable_label(selected, entry.title).on_hover_text(entry.summary);
        if response.clicked() && !selected {
            picked = Some(entry);
        }
    }
    picked
}
