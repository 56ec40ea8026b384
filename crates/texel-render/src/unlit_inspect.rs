//! The texel inspector of an unlit sampler-lab scene (Address modes,
//! Filtering, Texture coordinates), written once: the scene's quads or
//! triangles drawn again with its `fs_inspect` through the inspection pass
//! (one uniform per draw and group of words, the pixel zoomed onto the
//! 2 x 2 target), and the report with the CPU reference on the texture the
//! pixel shows, sampled as the draw's sampler does.

use std::borrow::Cow;
use std::ops::Range;

use glam::Mat4;
use texel_core::d3d12_sampler::{SamplerDesc, Texture2d};
use texel_core::inspect::{INSPECT_MODES, Report};

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::inspect_pass::{InspectTarget, PendingPixel, mode_uniforms, zoom_onto};

/// One thing the scene drew, as the inspection pass draws it again.
pub struct InspectDraw<'a> {
    /// Index into the inspector's pipelines (`fs_inspect` with the draw's vertex stage).
    pub pipeline: usize,
    /// The draw's textures and samplers (group 1).
    pub textures: &'a wgpu::BindGroup,
    pub vertices: Range<u32>,
}

/// What a pixel's object shows, for the report: its name, its material,
/// the texture as the shader reads it (sRGB decoded) and the sampler.
pub struct Sampled<'a> {
    pub object: Cow<'a, str>,
    pub material: &'a str,
    pub texture: Cow<'a, Texture2d>,
    pub sampler: SamplerDesc,
}

/// The inspection pass of an unlit scene whose draws take one uniform `U` (group 0).
pub struct UnlitInspector<U> {
    scene: &'static str,
    pipelines: Vec<wgpu::RenderPipeline>,
    uniform_layout: wgpu::BindGroupLayout,
    /// `[draw][mode]`, made as draws appear.
    uniforms: Vec<Vec<(wgpu::Buffer, wgpu::BindGroup)>>,
    target: InspectTarget,
    uniform: std::marker::PhantomData<U>,
}

impl<U: bytemuck::Pod + Default> UnlitInspector<U> {
    /// `pipelines` are the scene's inspect pipelines (see `unlit::inspect_pipeline`);
    /// `uniform_layout` is its group 0.
    pub fn new(
        gpu: &GpuContext,
        scene: &'static str,
        pipelines: Vec<wgpu::RenderPipeline>,
        uniform_layout: &wgpu::BindGroupLayout,
    ) -> Self {
        Self {
            scene,
            pipelines,
            uniform_layout: uniform_layout.clone(),
            uniforms: Vec::new(),
            target: InspectTarget::new(gpu, scene),
            uniform: std::marker::PhantomData,
        }
    }

    /// Draws `draws` again for `pixel` of a picture of `size` and starts
    /// reading it back. `uniform(draw, mode, zoom)` is draw `draw`'s uniform
    /// for group of words `mode`, its clip-space output moved by `zoom`.
    pub fn run(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
        draws: &[InspectDraw<'_>],
        uniform: impl Fn(usize, u32, Mat4) -> U,
    ) -> PendingPixel {
        while self.uniforms.len() < draws.len() {
            let what = format!("draw{}", self.uniforms.len());
            let made = mode_uniforms(gpu, self.scene, &what, &self.uniform_layout, &U::default());
            self.uniforms.push(made);
        }
        let zoom = zoom_onto(pixel, size);
        for (draw, modes) in self.uniforms.iter().enumerate().take(draws.len()) {
            for (mode, (buffer, _)) in modes.iter().enumerate() {
                gpu.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&uniform(draw, mode as u32, zoom)));
            }
        }
        let (pipelines, uniforms) = (&self.pipelines, &self.uniforms);
        self.target.run(gpu, pixel, size, |pass, mode| {
            for (draw, modes) in draws.iter().zip(uniforms) {
                let (Some(pipeline), Some((_, group))) = (pipelines.get(draw.pipeline), modes.get(mode)) else {
                    continue;
                };
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, group, &[]);
                pass.set_bind_group(1, draw.textures, &[]);
                pass.draw(draw.vertices.clone(), 0..1);
            }
        })
    }
}

/// The report of an unlit scene's pixel: `sampled(object)` says what the
/// pass's object index shows. `Ok(None)` where nothing was drawn.
pub fn report<'a>(
    pending: &PendingPixel,
    words: &[[u32; 4]; INSPECT_MODES],
    sampled: impl FnOnce(u32) -> Result<Sampled<'a>, RenderError>,
) -> Result<Option<Report>, RenderError> {
    let Some(data) = crate::inspect_pass::pixel_data(words) else { return Ok(None) };
    let shown = sampled(data.object)?;
    let context = texel_core::inspect::Context {
        object: &shown.object,
        material_name: shown.material,
        texture: &shown.texture,
        srgb: true,
        sampler: &shown.sampler,
        lighting: None,
    };
    crate::inspect_pass::report(pending, data, &context)
}

/// A mip chain as the shader reads it (sRGB decoded), for the CPU reference.
pub fn cpu_texture(chain: &texel_core::mip::MipChain) -> Result<Texture2d, RenderError> {
    Texture2d::from_mip_chain(chain, texel_core::mip::ColorSpace::Srgb)
        .map_err(|e| RenderError::Readback(format!("the texture could not be read for the CPU reference: {e}")))
}
