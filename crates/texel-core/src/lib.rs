//! Texel Lab core: everything that does not need a GPU or a UI.
//!
//! The renderer, the app, the CLI and the tests all read the same plain data
//! from here: scene state (serde), cameras, meshes, lecture constants,
//! procedural textures and their mip chains.

pub mod camera;
pub mod d3d12_sampler;
pub mod dds;
pub mod exercise;
pub mod fireball;
pub mod geometry;
pub mod image;
pub mod inspect;
pub mod lab;
pub mod lecture;
pub mod lighting;
pub mod link;
pub mod mesh;
pub mod mip;
pub mod normal_map;
pub mod pick;
pub mod procedural;
pub mod random;
pub mod sampler_plan;
pub mod scenes;
pub mod sky;
pub mod srv_view;
pub mod state;
pub mod tangent;
pub mod tbn;
pub mod texture_transform;
pub mod waves;
pub mod words;

pub use camera::OrbitCamera;
pub use image::RgbaImage;
