//! The side panel's sections, one file each. Each edits one facet of a
//! scene's state (camera, sampler, ...), so it works for every scene that
//! has that facet and can be tested without a GPU.

pub mod address_modes;
pub mod animation;
pub mod camera;
pub mod code;
pub mod dds_viewer;
pub mod filtering;
pub mod lighting;
pub mod normal_map;
pub mod normal_map_code;
pub mod sampler;
pub mod scene_picker;
pub mod status;
pub mod texture;

/// A collapsible section of the side panel: the shell around a panel's `ui`.
pub fn section(ui: &mut egui::Ui, title: &str, add_contents: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(title).default_open(true).show(ui, add_contents);
}
