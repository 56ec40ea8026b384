//! The one table of scenes, and the only module that knows every scene: the
//! app's picker, the CLI's `--scene`, deep links, the naga test and the
//! golden tests all read it. A new scene is its folder under `scenes/`
//! plus one line here (see docs/ARCHITECTURE.md, "How to add a scene").

use crate::error::RenderError;
use crate::scene::SceneEntry;
use crate::scenes;
use std::borrow::Cow;

pub static SCENES: &[SceneEntry] = &[
    scenes::crate_box::ENTRY,
    scenes::shapes::ENTRY,
    scenes::hills_waves::ENTRY,
    scenes::normal_map::ENTRY,
    scenes::texture_coordinates::ENTRY,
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

/// Every complete shader the renderer compiles, by name: each scene's, the
/// display blit's and (natively) the probe's. The naga test validates each
/// and checks that every `.wgsl` file is part of one.
pub fn all_shaders() -> Vec<(&'static str, Cow<'static, str>)> {
    let mut shaders = vec![
        ("display_blit", Cow::Borrowed(crate::shaders::DISPLAY_BLIT)),
        ("baseline", Cow::Borrowed(crate::baseline::SHADER)),
        ("grid_overlay", Cow::Owned(crate::grid_overlay::shader_source())),
        ("normal-map-sky", Cow::Owned(scenes::normal_map::sky::shader_source())),
    ];
    #[cfg(not(target_arch = "wasm32"))]
    shaders.push(("probe", Cow::Owned(crate::probe::shader_source())));
    for entry in SCENES {
        shaders.push((entry.name, Cow::Owned((entry.shader_source)())));
    }
    shaders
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
