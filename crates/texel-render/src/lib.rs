//! Texel Lab renderer: one render path for the browser, the desktop app,
//! the command line and the tests.
//!
//! A [`scene::Scene`] draws into a [`target::RenderTarget`] (sRGB colour +
//! depth). The app shows that target in its viewport, the CLI and the tests
//! read the same target back with [`target::read_back`].
//!
//! Modules depend in one direction (docs/ARCHITECTURE.md): context, error,
//! target, gpu, shaders, textures and samplers -> the shared scene parts
//! (`lit`, `lit_world`, `unlit`) -> `scenes/*` -> `registry`.

pub mod baseline;
pub mod caps;
pub mod code;
pub mod context;
pub mod dds_upload;
pub mod error;
pub mod gpu;
pub mod gpu_timer;
pub mod grid_overlay;
pub mod inspect_pass;
pub mod lit;
pub mod lit_world;
pub mod material_texture;
pub mod opened;
/// Native only: the tests and `texel sample` read samples back.
#[cfg(not(target_arch = "wasm32"))]
pub mod probe;
pub mod readback;
pub mod sampling;
pub mod scene;
pub mod shaders;
pub mod student_shader;
pub mod target;
/// Native only: the one way the tests get a GPU.
#[cfg(not(target_arch = "wasm32"))]
pub mod testing;
pub mod texture;
pub mod texture_file;
pub mod uniforms;
pub mod unlit;
pub mod unlit_inspect;

pub use context::{Capabilities, GpuContext};
pub use error::RenderError;
pub use scene::Caps;
pub use scene::{FrameInfo, Scene, SceneEntry};
pub use target::RenderTarget;
