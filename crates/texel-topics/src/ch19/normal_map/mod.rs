//! Normal mapping (chapter 19): the book's NormalMap demo and a close-up stand.
//! The topic's parts, in this folder: its state (`state.rs`), its scene
//! (`scene/`, with its shader and inspector), its options panel and its
//! goldens (`goldens/`); docs/ARCHITECTURE.md, "How to add a topic".

mod state;
pub use state::*;
pub mod lessons;
pub mod words;

#[cfg(feature = "ui")]
pub mod panel;
#[cfg(feature = "ui")]
pub mod panel_code;
#[cfg(feature = "render")]
pub mod scene;

/// The topic's id: `#scene=` links, `--scene`, GPU labels.
pub const ID: &str = "normal-map";

/// The topic, as the list of topics (`crate::TOPICS`) holds it.
pub struct Topic;

impl crate::Topic for Topic {
    fn id(&self) -> &'static str {
        ID
    }

    fn folder(&self) -> &'static str {
        "ch19/normal_map"
    }

    fn words(&self, language: texel_core::words::language::Language) -> crate::TopicWords {
        let words = words::of(language);
        crate::TopicWords { title: words.title, summary: words.summary, all: words }
    }

    fn lessons(&self) -> &'static [crate::Lesson] {
        lessons::LESSONS
    }

    fn lesson_words(&self, language: texel_core::words::language::Language) -> &'static [crate::LessonText] {
        words::lessons(language)
    }

    fn new_state(&self) -> Box<dyn texel_core::scenes::AnyState> {
        Box::new(NormalMapState::default())
    }

    #[cfg(feature = "render")]
    fn scene(&self) -> &'static texel_render::SceneEntry {
        &scene::ENTRY
    }
    #[cfg(feature = "ui")]
    fn panel(&self) -> Option<&'static texel_ui::panel::OptionsPanel> {
        Some(&panel::PANEL)
    }
}
