//! What a topic's own options panel is to the app: the app shows the panel
//! of the open topic, handing it what its scene's options are (its state,
//! or the DDS viewer's file and state; the panel downcasts it to its type).

use crate::files::FileOpener;

pub struct OptionsPanel {
    /// Draws the panel's sections and returns true when `options` is its
    /// topic's state; otherwise draws nothing and returns false.
    pub show: fn(&mut egui::Ui, &mut dyn std::any::Any, &mut FileOpener<'_>) -> bool,
    /// The panel has its own file section (the app then adds no "Your texture").
    pub opens_files: bool,
}
