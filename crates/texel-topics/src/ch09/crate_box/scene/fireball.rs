//! The Crate drawn with a student's texture lookup (exercises 9.3 and 9.4):
//! chapter 9's Default.hlsl with `exercise_colour(uv, time)` where it
//! samples gDiffuseMap, and group 3 holding the fire texture, its mask and
//! their sampler (`fireball.wgsl`). The student's code is checked by naga
//! (`texel_render::student_shader`) before it reaches the GPU; while it
//! fails, the last code that worked keeps drawing.

use crate::ch09::crate_box::exercises::FIRE_ONLY;
use glam::Mat4;
use texel_core::mip::MipChain;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::lit::{GpuMesh, Layers, LitShader};
use texel_render::lit_world::student::StudentSlot;
use texel_render::lit_world::{LitWorld, WorldMaterial, WorldObject};
use texel_render::material_texture::TextureSource;
use texel_render::student_shader;

const DECLARATIONS: &str = texel_render::wgsl!("ch09/crate_box/scene/fireball.wgsl");
/// The book's texture lookup in chapter 9's shader, and the student's in its place.
const BOOK_LOOKUP: &str = "let sample = d3d12_sample(pin.uv);";
const STUDENT_LOOKUP: &str = "let sample = exercise_colour(pin.uv, pass_data.time);";
/// 256 texels a side, with a full mip chain: the fireball is minified on the far faces.
const FLARE_SIZE: u32 = 256;

/// The scene's shader that the student's code follows: everything but
/// `exercise_colour`.
pub fn prelude() -> String {
    let default = texel_render::shaders::DEFAULT.replace(BOOK_LOOKUP, STUDENT_LOOKUP);
    texel_render::shaders::lit(&format!("{DECLARATIONS}\n{default}"))
}

/// The whole shader with 9.3's starting code (what the naga test validates).
pub fn first_source() -> String {
    format!("{}\n{FIRE_ONLY}", prelude())
}

/// The Crate as the shader exercises draw it: its world, parked here
/// while the book's Crate is drawn (and the book's parked here while this
/// one is: the scene swaps them, so the inspector, the files and the code
/// facts follow the world on screen).
pub struct Fireball {
    pub parked: LitWorld,
    /// The code last given and how it fared.
    pub slot: StudentSlot,
}

impl Fireball {
    /// The box and its wood (`wood`, group 2, which the student may read
    /// too), drawn first with 9.3's starting code.
    pub fn new(gpu: &GpuContext, wood: TextureSource) -> Result<Self, RenderError> {
        let prelude = prelude();
        let first = student_shader::check(&prelude, FIRE_ONLY)
            .map_err(|err| RenderError::Shader(format!("the fireball shader: {err}")))?;
        let views = [flare_view(gpu, "flare")?, flare_view(gpu, "flare_alpha")?];
        let sampler =
            texel_render::gpu::linear_wrap_sampler(gpu, &texel_render::gpu::label("crate_fireball", "sampler"));
        let layers = Layers { views, sampler };
        let shader = LitShader { inspect: false, layers: Some(layers), ..LitShader::chapter_9() };
        let slot = StudentSlot::new(first.source.clone(), prelude).drawing(FIRE_ONLY, first.hlsl);
        let shader = LitShader { source: first.source, ..shader };
        let mesh = texel_core::geometry::create_subdivided_box(1.0, 1.0, 1.0, 3);
        let world = LitWorld::with_shader(
            gpu,
            "crate_fireball",
            &shader,
            vec![GpuMesh::new(gpu, &texel_render::gpu::label("crate_fireball", "box"), &mesh)],
            vec![WorldMaterial { name: "wood_crate", texture: wood, normal_map: None }],
            vec![WorldObject { name: "box", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY }],
        );
        Ok(Self { parked: world, slot })
    }
}

fn flare_view(gpu: &GpuContext, which: &str) -> Result<wgpu::TextureView, RenderError> {
    let image = match which {
        "flare" => texel_core::fireball::flare(FLARE_SIZE),
        _ => texel_core::fireball::flare_alpha(FLARE_SIZE),
    }?;
    let chain = MipChain::generate(image, texel_core::mip::ColorSpace::Srgb)?;
    let label = texel_render::gpu::label("crate_fireball", which);
    let texture = texel_render::gpu::upload_chain(gpu, &label, &chain.levels, false)
        .ok_or_else(|| RenderError::Shader(format!("{which}: no levels")))?;
    Ok(texture.create_view(&wgpu::TextureViewDescriptor::default()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ch09::crate_box::exercises::{FIREBALL, TURNING};

    #[test]
    fn the_prelude_calls_the_students_function_and_every_given_code_checks() {
        assert!(prelude().contains(STUDENT_LOOKUP), "chapter 9's shader still samples as {BOOK_LOOKUP}");
        for code in [FIRE_ONLY, FIREBALL, TURNING] {
            student_shader::check(&prelude(), code).unwrap_or_else(|err| panic!("{err}\n{code}"));
        }
    }
}
