//! Every scene whose `options_mut` has options finds its panel in the app's
//! table (`panels::OPTION_PANELS`), as the app looks it up: a scene added to
//! the registry with options but no panel line fails here. Needs a GPU to
//! create the scenes (lavapipe by default, `TEXEL_ADAPTER` picks another).

use egui_kittest::Harness;
use texel_app::file_open::{FileOpener, Inbox};
use texel_app::panels::option_panels;
use texel_topics::registry::scenes;

#[test]
fn every_scene_with_options_has_a_panel() {
    let gpu = texel_render::testing::gpu("the option-panel test");
    let mut with_options = Vec::new();
    for entry in scenes() {
        let mut scene = (entry.create)(&gpu).unwrap_or_else(|err| panic!("{} could not start: {err}", entry.name));
        if scene.options_mut().is_none() {
            continue;
        }
        with_options.push(entry.name);
        let inbox = Inbox::default();
        let mut found = None;
        let mut harness = Harness::new_ui(|ui| {
            let mut path = String::new();
            let mut files = FileOpener { inbox: &inbox, path: &mut path };
            if let Some(options) = scene.options_mut() {
                found = option_panels().position(|panel| (panel.show)(ui, &mut *options, &mut files));
            }
        });
        harness.run();
        drop(harness);
        assert!(found.is_some(), "scene {} has options but no panel in panels::OPTION_PANELS", entry.name);
    }
    // Address modes, Filtering, Normal mapping and the DDS viewer have their own options.
    assert!(with_options.len() >= 4, "{with_options:?}");
}
