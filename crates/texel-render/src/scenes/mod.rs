//! One folder per scene: `mod.rs`, and `shader.wgsl` where the scene needs
//! its own (the chapter 9 demos share `shaders/default.wgsl`).

pub mod address_modes;
pub mod crate_box;
pub mod dds_viewer;
pub mod filtering;
pub mod hills_waves;
pub mod normal_map;
pub mod shapes;
pub mod texture_coordinates;
