//! Texel Lab renderer: one render path for the browser, the desktop app,
//! the command line and the tests.
//!
//! A [`scene::Scene`] draws into a [`target::RenderTarget`] (sRGB colour +
//! depth). The app shows that target in its viewport, the CLI and the tests
//! read the same target back with [`target::read_back`].

pub mod context;
pub mod dds_upload;
pub mod error;
pub mod lit;
pub mod lit_world;
/// Native only: the tests and `texel sample` read samples back.
#[cfg(not(target_arch = "wasm32"))]
pub mod probe;
pub mod registry;
pub mod sampling;
pub mod scene;
pub mod scenes;
pub mod shaders;
pub mod target;
pub mod texture;
pub mod texture_file;
pub mod uniforms;
pub mod unlit;

pub use context::{Capabilities, GpuContext};
pub use error::RenderError;
pub use registry::{SCENES, SceneEntry};
pub use scene::{FrameInfo, Scene};
pub use target::RenderTarget;
