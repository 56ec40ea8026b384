//! The side panel's sections, one file each. Each edits one facet of a
//! scene's state (camera, sampler, ...), so it works for every scene that
//! has that facet and can be tested without a GPU.

pub mod animation;
pub mod book;
pub mod camera;
pub mod code;
pub mod exercise_code;
pub mod exercises;
pub mod inspector;
pub mod layout;
pub mod lecture;
pub mod lighting;
pub mod magnification_1d;
pub mod normal_lesson;
pub mod overlay;
pub mod sampler;
pub mod scene_picker;
pub mod status;
pub mod texture;

/// The shared widgets and the format table are texel-ui's.
pub use texel_ui::formats;
pub use texel_ui::widgets::{in_view, section, value_row};

/// What a topic's own options panel is (texel-ui's).
pub use texel_ui::panel::OptionsPanel;
