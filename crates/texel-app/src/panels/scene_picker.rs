//! Chooses the scene, from the one registry table.

use texel_render::SceneEntry;
use texel_topics::registry::scenes;

/// Returns the entry the user picked this frame, if they picked another.
pub fn ui(ui: &mut egui::Ui, current: &str) -> Option<&'static SceneEntry> {
    let mut picked = None;
    for entry in scenes() {
        let selected = entry.name == current;
        let (title, summary) = crate::scene_words(entry);
        let response = ui.selectable_label(selected, title).on_hover_text(summary);
        super::layout::mark(ui, &format!("scene:{}", entry.name), &response);
        if response.clicked() && !selected {
            picked = Some(entry);
        }
    }
    picked
}
