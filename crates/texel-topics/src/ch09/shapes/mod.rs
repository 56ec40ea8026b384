//! The book's TexColumns demo (chapter 9): the tiled floor, the stone box, brick columns and stone spheres.
//! The topic's parts, in this folder: its state (`state.rs`), its scene
//! (`scene/`, with its shader and inspector), its options panel and its
//! goldens (`goldens/`); docs/ARCHITECTURE.md, "How to add a topic".

mod state;
pub use state::*;
pub mod exercises;
pub mod lessons;
pub mod words;

#[cfg(feature = "ui")]
pub mod panel;
#[cfg(feature = "render")]
pub mod scene;

crate::topic::topic_parts! {
    id: "shapes",
    folder: "ch09/shapes",
    state: ShapesState,
    lessons: lessons::LESSONS,
    exercises: exercises::EXERCISES,
    panel: panel::PANEL,
}
