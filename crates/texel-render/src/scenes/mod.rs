//! One folder per scene: `mod.rs` and `shader.wgsl`.

pub mod crate_box;
