//! Texel Lab's topics, one folder each (docs/ARCHITECTURE.md, "How to add
//! a topic"): `ch09/<topic>/` and `ch19/<topic>/` hold the topic's state,
//! its scene (feature `render`), its options panel (feature `ui`), its
//! lessons and its goldens. [`TOPICS`] is the one list that knows them all: the app's
//! picker, the CLI's `--scene`, links, the model, the naga test and the
//! golden tests read it.

pub mod ch09;
pub mod ch19;
pub mod exercise;
/// Checks by picture, drawn on the student's GPU.
#[cfg(feature = "render")]
pub mod judge;
pub mod lesson;
#[cfg(feature = "render")]
pub mod registry;
mod topic;

pub use exercise::{Exercise, ExerciseText};
pub use lesson::{Lesson, LessonExtra, LessonNotes, LessonText, Note};
pub use topic::{Topic, TopicWords};

/// Every topic, in the scene picker's order. A new topic is its folder and one line here.
pub static TOPICS: &[&dyn Topic] = &[
    &ch09::crate_box::Topic,
    &ch09::shapes::Topic,
    &ch09::hills_waves::Topic,
    &ch19::normal_map::Topic,
    &ch09::texture_coordinates::Topic,
    &ch09::address_modes::Topic,
    &ch09::filtering::Topic,
    &ch09::dds_viewer::Topic,
];

/// Every lesson, in the slides' order (each topic holds its own).
pub fn lessons() -> &'static [&'static Lesson] {
    lesson::all()
}

/// Every exercise, in the book's order (each topic holds its own).
pub fn exercises() -> &'static [&'static Exercise] {
    exercise::all()
}

/// The topic called `id`.
pub fn find(id: &str) -> Option<&'static dyn Topic> {
    TOPICS.iter().copied().find(|topic| topic.id() == id)
}

/// The topics' ids, for "known are: ..." messages.
pub fn ids() -> Vec<&'static str> {
    TOPICS.iter().map(|topic| topic.id()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_link_safe_and_match_their_folders() {
        let mut ids = ids();
        assert!(ids.iter().all(|id| id.chars().all(|c| c.is_ascii_lowercase() || c == '-')));
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), TOPICS.len());
        for topic in TOPICS {
            let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(topic.folder());
            assert!(folder.join("mod.rs").is_file(), "{}: no {}", topic.id(), folder.display());
            assert_eq!(topic.default_state(), topic.new_state().to_json());
        }
        assert!(find("no-such-topic").is_none());
    }
}
