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
    /// The presenter's notes on them in `language`, lesson for lesson (its `words.rs`).
    fn lesson_notes(&self, _language: Language) -> &'static [crate::LessonNotes] {
        &[]
    }
    /// The book's exercises done in it (its folder's `exercises.rs`); [`crate::exercise::all`] orders them.
    fn exercises(&self) -> &'static [crate::Exercise] {
        &[]
    }
    /// Their words in `language`, exercise for exercise (its `words.rs`).
    fn exercise_words(&self, _language: Language) -> &'static [crate::ExerciseText] {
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

/// A topic folder's `ID`, `Topic` and its `impl Topic`, from the parts the
/// checklist names (docs/ARCHITECTURE.md, "How to add a topic"): its
/// `words::of` (and `words::lessons`, `words::exercises` where it has
/// lessons or exercises), its state's `Default`, `scene::ENTRY`, and its
/// panel where it has one.
macro_rules! topic_parts {
    (
        id: $id:literal,
        folder: $folder:literal,
        state: $state:ty
        $(, lessons: $lessons:expr)?
        $(, exercises: $exercises:expr)?
        $(, panel: $panel:expr)?
        $(,)?
    ) => {
        /// The topic's id: `#scene=` links, `--scene`, GPU labels.
        pub const ID: &str = $id;

        /// The topic, as the list of topics (`crate::TOPICS`) holds it.
        pub struct Topic;

        impl $crate::Topic for Topic {
            fn id(&self) -> &'static str {
                ID
            }

            fn folder(&self) -> &'static str {
                $folder
            }

            fn words(&self, language: texel_core::words::language::Language) -> $crate::TopicWords {
                let words = words::of(language);
                $crate::TopicWords { title: words.title, summary: words.summary, all: words }
            }

            $(
                fn lessons(&self) -> &'static [$crate::Lesson] {
                    $lessons
                }

                fn lesson_words(&self, language: texel_core::words::language::Language) -> &'static [$crate::LessonText] {
                    words::lessons(language)
                }

                fn lesson_notes(&self, language: texel_core::words::language::Language) -> &'static [$crate::LessonNotes] {
                    words::notes(language)
                }
            )?

            $(
                fn exercises(&self) -> &'static [$crate::Exercise] {
                    $exercises
                }

                fn exercise_words(
                    &self,
                    language: texel_core::words::language::Language,
                ) -> &'static [$crate::ExerciseText] {
                    words::exercises(language)
                }
            )?

            fn new_state(&self) -> Box<dyn texel_core::scenes::AnyState> {
                Box::new(<$state>::default())
            }

            #[cfg(feature = "render")]
            fn scene(&self) -> &'static texel_render::SceneEntry {
                &scene::ENTRY
            }

            $(
                #[cfg(feature = "ui")]
                fn panel(&self) -> Option<&'static texel_ui::panel::OptionsPanel> {
                    Some(&$panel)
                }
            )?
        }
    };
}

pub(crate) use topic_parts;
