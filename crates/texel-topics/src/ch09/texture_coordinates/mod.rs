//! Texture coordinates: a triangle with (u, v) per vertex, its barycentric weights and interpolation.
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
    id: "texture-coordinates",
    folder: "ch09/texture_coordinates",
    state: TextureCoordinatesState,
    lessons: lessons::LESSONS,
    exercises: exercises::EXERCISES,
    panel: panel::PANEL,
}
