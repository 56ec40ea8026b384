//! Uniform blocks shared by the lit scenes. Each mirrors a struct in
//! `shaders/lighting.wgsl`; the size assertions keep the two in step.

use bytemuck::{Pod, Zeroable};
use glam::Mat4;
use texel_core::lighting::{DirectionalLight, Material};
use texel_core::state::ColourSpace;

/// The book's `Light` (directional lights use strength and direction only).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct LightUniform {
    pub strength: [f32; 3],
    pub falloff_start: f32,
    pub direction: [f32; 3],
    pub falloff_end: f32,
    pub position: [f32; 3],
    pub spot_power: f32,
}
const _: () = assert!(size_of::<LightUniform>() == 48);

impl From<&DirectionalLight> for LightUniform {
    fn from(light: &DirectionalLight) -> Self {
        Self { strength: light.strength, direction: light.direction, ..Self::default() }
    }
}

pub const LIGHT_COUNT: usize = 3;

/// The book's `cbPass`, trimmed to what the lit shaders read.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct PassUniform {
    pub clip_from_world: [[f32; 4]; 4],
    pub eye_position: [f32; 3],
    pub time: f32,
    pub ambient_light: [f32; 4],
    pub lights: [LightUniform; LIGHT_COUNT],
    /// x: 1 as the book (the shader's result is the stored byte), 0
    /// sRGB-correct (the target encodes it); y: which words the inspection
    /// pass writes (`texel_core::inspect`); zw unused.
    pub output: [f32; 4],
}
const _: () = assert!(size_of::<PassUniform>() == 256);

impl PassUniform {
    pub fn new(
        clip_from_world: Mat4,
        eye: glam::Vec3,
        time: f32,
        ambient_light: [f32; 4],
        lights: &[DirectionalLight; LIGHT_COUNT],
        colour_space: ColourSpace,
    ) -> Self {
        Self {
            clip_from_world: clip_from_world.to_cols_array_2d(),
            eye_position: eye.to_array(),
            time,
            ambient_light,
            lights: lights.each_ref().map(LightUniform::from),
            output: [if colour_space.is_srgb() { 0.0 } else { 1.0 }, 0.0, 0.0, 0.0],
        }
    }
}

/// The book's `cbPerObject`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct ObjectUniform {
    pub world_from_object: [[f32; 4]; 4],
    /// `gTexTransform`.
    pub tex_transform: [[f32; 4]; 4],
    /// x: the render item's index, y: its material's (what the inspection pass writes).
    pub ids: [u32; 4],
}
const _: () = assert!(size_of::<ObjectUniform>() == 144);

/// The book's `cbMaterial`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MaterialUniform {
    pub diffuse_albedo: [f32; 4],
    pub fresnel_r0: [f32; 3],
    pub roughness: f32,
    /// `gMatTransform`.
    pub mat_transform: [[f32; 4]; 4],
}
const _: () = assert!(size_of::<MaterialUniform>() == 96);

impl MaterialUniform {
    pub fn new(material: &Material, mat_transform: Mat4) -> Self {
        Self {
            diffuse_albedo: material.diffuse_albedo,
            fresnel_r0: material.fresnel_r0,
            roughness: material.roughness,
            mat_transform: mat_transform.to_cols_array_2d(),
        }
    }
}
