//! The book's Crate demo (chapter 9): a lit unit box with a wood texture.
//! The topic's parts, in this folder: its state (`state.rs`), its scene
//! (`scene/`, with its shader and inspector), its options panel and its
//! goldens (`goldens/`); docs/ARCHITECTURE.md, "How to add a topic".

mod state;
pub use state::*;
pub mod exercises;
pub mod lessons;
pub mod mip_exercise;
pub mod words;

#[cfg(feature = "ui")]
pub mod panel;
#[cfg(feature = "render")]
pub mod scene;

crate::topic::topic_parts! {
    id: "crate",
    folder: "ch09/crate_box",
    state: CrateState,
    lessons: lessons::LESSONS,
    exercises: exercises::EXERCISES,
    panel: panel::PANEL,
}
