//! Address modes: WRAP, MIRROR, CLAMP, BORDER and MIRROR_ONCE on a quad with uv from -1 to 2.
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
    id: "address-modes",
    folder: "ch09/address_modes",
    state: AddressModesState,
    lessons: lessons::LESSONS,
    panel: panel::PANEL,
}
