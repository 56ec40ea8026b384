//! One topic of the lecture, as the list of topics holds it: its id, its
//! state with the book's values (no GPU, no UI), and behind the `render`
//! and `ui` features its scene and its own options panel.

use texel_core::scenes::AnyState;
use texel_core::words::language::Language;

/// A topic's words in one language: its title and summary, and all of its
/// words (its `words.rs`) for the tests that check every language has them.
#[derive(Clone, Copy)]
pub struct TopicWords {
    pub title: &'static str,
    pub summary: &'static str,
    pub all: &'static dyn std::fmt::Debug,
}

pub trait Topic: Sync {
    /// Stable name: `#scene=` links, `texel --scene`, GPU labels.
    fn id(&self) -> &'static str;
    /// Its folder under `crates/texel-topics/src` (`ch09/crate_box`), where
    /// its goldens are (`goldens/<state>.png`).
    fn folder(&self) -> &'static str;
    /// Its words in `language` (its folder's `words.rs`).
    fn words(&self, language: Language) -> TopicWords;
    /// The lessons that open it (its folder's `lessons.rs`); [`crate::lesson::all`] orders them.
    fn lessons(&self) -> &'static [crate::Lesson] {
        &[]
    }
    /// Their words in `language`, lesson for lesson (its `words.rs`).
    fn lesson_words(&self, _language: Language) -> &'static [crate::LessonText] {
        &[]
    }
    /// A state with the book's values.
    fn new_state(&self) -> Box<dyn AnyState>;
    /// That state as JSON (what `texel state` prints, what links differ from).
    fn default_state(&self) -> serde_json::Value {
        self.new_state().to_json()
    }
    /// Its scene: the renderer, its shader and goldens.
    #[cfg(feature = "render")]
    fn scene(&self) -> &'static texel_render::SceneEntry;
    /// Its own options panel, where its state has options the shared panels do not edit.
    #[cfg(feature = "ui")]
    fn panel(&self) -> Option<&'static texel_ui::panel::OptionsPanel> {
        None
    }
}
