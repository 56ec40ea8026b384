//! The DDS viewer: any file's header, mips, layers, faces and slices.
//! The topic's parts, in this folder: its state (`state.rs`), its scene
//! (`scene/`, with its shader and inspector), its options panel and its
//! goldens (`goldens/`); docs/ARCHITECTURE.md, "How to add a topic".

mod state;
pub use state::*;
pub mod lessons;
pub mod words;

#[cfg(feature = "ui")]
pub mod panel;
#[cfg(feature = "render")]
pub mod scene;

crate::topic::topic_parts! {
    id: "dds-viewer",
    folder: "ch09/dds_viewer",
    state: DdsViewState,
    lessons: lessons::LESSONS,
    panel: panel::PANEL,
}
