//! Chapter 9, Texturing: the book's Crate, TexColumns and TexWaves demos,
//! and the lecture's own scenes for texture coordinates, address modes,
//! filtering and the DDS files.

pub mod address_modes;
pub mod crate_box;
pub mod dds_viewer;
pub mod filtering;
pub mod hills_waves;
pub mod shapes;
pub mod texture_coordinates;
