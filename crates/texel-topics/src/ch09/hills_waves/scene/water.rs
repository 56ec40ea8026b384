//! Chapter 19's water exercise in the Hills and Waves scene: chapter 9's
//! Default.hlsl with the water's normal bent by the student's
//! `exercise_water_normal(uv, time)` (`water.wgsl`), which reads the two
//! generated normal maps of group 3. The scene's world always has group 3;
//! the book's shader does not read it.

use texel_core::mip::MipChain;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::lit::Layers;

const DECLARATIONS: &str = texel_render::wgsl!("ch09/hills_waves/scene/water.wgsl");
/// Chapter 9's shader's normal, and the water's in its place.
const BOOK_NORMAL: &str = "let normal = normalize(pin.world_normal);";
const STUDENT_NORMAL: &str = "let normal = water_normal(pin.world_normal, pin.mesh_uv);";
/// The water's material index among the scene's materials (grass, water, wood).
const WATER_MATERIAL: u32 = 1;
/// 128 texels a side: ripples repeat four times across the water.
const NORMAL_MAP_SIZE: u32 = 128;

/// The scene's shader that the student's code follows: everything but `exercise_water_normal`.
pub fn prelude() -> String {
    let default = texel_render::shaders::DEFAULT.replace(BOOK_NORMAL, STUDENT_NORMAL);
    let constant = format!("const WATER_MATERIAL: u32 = {WATER_MATERIAL}u;");
    texel_render::shaders::lit(&format!("{constant}\n{DECLARATIONS}\n{default}"))
}

/// The two normal maps (UNORM, mips renormalised) and their linear WRAP sampler.
pub fn layers(gpu: &GpuContext) -> Result<Layers, RenderError> {
    let view = |which: u32| -> Result<wgpu::TextureView, RenderError> {
        let image = texel_core::procedural::water_normal_map(NORMAL_MAP_SIZE, which)
            .map_err(|err| RenderError::Shader(err.to_string()))?;
        let chain = MipChain::generate(image, texel_core::mip::ColorSpace::Linear)?;
        let label = texel_render::gpu::label("hills_waves", &format!("water_normal_map_{which}"));
        let texture = texel_render::gpu::upload_chain(gpu, &label, &chain.levels, false)
            .ok_or_else(|| RenderError::Shader(format!("water normal map {which}: no levels")))?;
        Ok(texture.create_view(&wgpu::TextureViewDescriptor::default()))
    };
    let sampler =
        texel_render::gpu::linear_wrap_sampler(gpu, &texel_render::gpu::label("hills_waves", "water_normal_sampler"));
    Ok(Layers { views: [view(0)?, view(1)?], sampler })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ch09::hills_waves::exercises::{ONE_MAP, TWO_MAPS};
    use texel_render::student_shader;

    #[test]
    fn the_prelude_bends_the_water_normal_and_every_given_code_checks() {
        assert!(prelude().contains(STUDENT_NORMAL), "chapter 9's shader no longer reads {BOOK_NORMAL}");
        for code in [ONE_MAP, TWO_MAPS] {
            student_shader::check(&prelude(), code).unwrap_or_else(|err| panic!("{err}\n{code}"));
        }
    }
}
