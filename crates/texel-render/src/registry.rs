//! The one table of scenes: the app's picker, the CLI's `--scene`, deep
//! links and the golden tests all read it. A new scene is its folder under
//! `scenes/` plus one line here.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::scene::Scene;
use crate::scenes;

pub struct SceneEntry {
    /// Stable name used on the command line and in links.
    pub name: &'static str,
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
    pub create: fn(&GpuContext) -> Result<Box<dyn Scene>, RenderError>,
    pub default_state: fn() -> serde_json::Value,
    /// The complete WGSL the scene compiles (validated by the naga test).
    pub shader_source: fn() -> String,
    /// States the golden tests render: a name and `path=value` assignments.
    pub golden_states: &'static [(&'static str, &'static [&'static str])],
    /// Animation time (seconds) at which the goldens are rendered.
    pub golden_time: f32,
}

impl std::fmt::Debug for SceneEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SceneEntry").field("name", &self.name).finish_non_exhaustive()
    }
}

pub static SCENES: &[SceneEntry] = &[
    scenes::crate_box::ENTRY,
    scenes::shapes::ENTRY,
    scenes::hills_waves::ENTRY,
    scenes::normal_map::ENTRY,
    scenes::address_modes::ENTRY,
    scenes::filtering::ENTRY,
    scenes::dds_viewer::ENTRY,
];

pub fn find(name: &str) -> Result<&'static SceneEntry, RenderError> {
    SCENES.iter().find(|entry| entry.name == name).ok_or_else(|| RenderError::UnknownScene {
        name: name.to_owned(),
        known: SCENES.iter().map(|entry| entry.name).collect::<Vec<_>>().join(", "),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_link_safe() {
        let mut names: Vec<_> = SCENES.iter().map(|e| e.name).collect();
        assert!(names.iter().all(|n| n.chars().all(|c| c.is_ascii_lowercase() || c == '-')));
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SCENES.len());
        assert!(find("no-such-scene").is_err());
    }
}
