//! What the platform gives the app, as leaves: each module here talks to the
//! browser (or the desktop) and imports nothing of the app; the app calls
//! them with plain data. The boot code that starts the app on the page is
//! above them (`crate::web`).

#[cfg(target_arch = "wasm32")]
pub mod web;
