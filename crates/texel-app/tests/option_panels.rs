//! Each topic's own options panel takes exactly its scene's options (what
//! `Scene::options` returns: its state, or the DDS viewer's file), and no
//! other topic's panel takes them, as the app shows it: the panel of the
//! open topic on its scene. Needs a GPU to create the scenes (lavapipe by
//! default, `TEXEL_ADAPTER` picks another). That a topic has a panel
//! exactly when its state has options of its own is texel-topics' test
//! (`tests/topics.rs`), without a GPU.

use egui_kittest::Harness;
use texel_app::file_open::{FileOpener, Inbox};
use texel_topics::TOPICS;

#[test]
fn each_topics_panel_takes_its_scenes_options_and_no_other_does() {
    let gpu = texel_render::testing::gpu("the option-panel test");
    let mut with_panels = Vec::new();
    for topic in TOPICS {
        let mut scene =
            (topic.scene().create)(&gpu).unwrap_or_else(|err| panic!("{} could not start: {err}", topic.id()));
        let inbox = Inbox::default();
        let mut taken_by = Vec::new();
        let mut harness = Harness::new_ui(|ui| {
            let mut path = String::new();
            let mut files = FileOpener { inbox: &inbox, path: &mut path };
            taken_by.clear();
            for other in TOPICS {
                if let (Some(panel), Some(options)) = (other.panel(), scene.options())
                    && (panel.show)(ui, options, &mut files)
                {
                    taken_by.push(other.id());
                }
            }
        });
        harness.run();
        drop(harness);
        let expected: Vec<&str> = topic.panel().map(|_| topic.id()).into_iter().collect();
        assert_eq!(taken_by, expected, "{}'s options are taken by the panels of {taken_by:?}", topic.id());
        with_panels.extend(topic.panel().map(|_| topic.id()));
    }
    // Shapes, Hills and waves, Normal mapping, Texture coordinates, Address modes, Filtering, the DDS viewer.
    assert!(with_panels.len() >= 4, "{with_panels:?}");
}
