//! The side panel's sections, one file each. Each edits one facet of a
//! scene's state (camera, sampler, ...), so it works for every scene that
//! has that facet and can be tested without a GPU.

pub mod address_modes;
pub mod animation;
pub mod book;
pub mod camera;
pub mod code;
pub mod dds_viewer;
pub mod filtering;
pub mod grid_uv;
pub mod inspector;
pub mod layout;
pub mod lecture;
pub mod lighting;
pub mod magnification_1d;
pub mod normal_lesson;
pub mod normal_map;
pub mod normal_map_code;
pub mod overlay;
pub mod sampler;
pub mod scene_picker;
pub mod status;
pub mod texture;
pub mod texture_coordinates;
pub mod waves;

/// The shared widgets and the format table are texel-ui's.
pub use texel_ui::formats;
pub use texel_ui::widgets::{section, value_row};

/// A scene's own options panel. The app shows the first one of
/// [`OPTION_PANELS`] whose `show` accepts what the scene's `options_mut`
/// returns (it downcasts to its own state type), so the app names no scene.
pub struct OptionsPanel {
    /// Draws the panel's sections and returns true when `options` is its
    /// scene's; otherwise draws nothing and returns false.
    pub show: fn(&mut egui::Ui, &mut dyn std::any::Any, &mut crate::file_open::FileOpener<'_>) -> bool,
    /// The panel has its own file section (the app then adds no "Your texture").
    pub opens_files: bool,
}

/// Every scene options panel: a new scene with options adds its line here.
pub static OPTION_PANELS: &[OptionsPanel] = &[
    address_modes::PANEL,
    filtering::PANEL,
    normal_map::PANEL,
    dds_viewer::PANEL,
    texture_coordinates::PANEL,
    grid_uv::PANEL,
];
