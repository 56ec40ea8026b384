//! The frame benchmark's baseline (`texel bench`): one full-screen textured
//! quad (a triangle covering the target) with a mip-mapped 1024 x 1024
//! texture and a trilinear wrap sampler, drawn into the same kind of target
//! as every scene. A scene's GPU and CPU time are reported beside it and as
//! a ratio to it, so figures from different GPUs compare.

use crate::context::GpuContext;
use crate::gpu;
use crate::target::RenderTarget;

/// The WGSL the baseline compiles (the naga test checks it with the rest).
pub const SHADER: &str = crate::wgsl!("baseline.wgsl");
const SIDE: u32 = 1024;

pub struct BaselineQuad {
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
}

impl BaselineQuad {
    pub fn new(gpu: &GpuContext) -> Result<Self, crate::RenderError> {
        let chain = texel_core::lab::checker_chain(SIDE)?;
        let space = texel_core::mip::ColorSpace::Srgb;
        let texture = crate::texture::upload_mip_chain(gpu, "texel_render::baseline::texture", &chain, space)?;
        let view = texture.view;
        let sampler = gpu.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("texel_render::baseline::sampler"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        let layout = gpu::bind_group_layout(
            gpu,
            "baseline",
            "bind_group_layout",
            &[gpu::texture_entry(0, true), gpu::sampler_entry(1)],
        );
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("texel_render::baseline::bind_group"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) },
                wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&sampler) },
            ],
        });
        let module = gpu::shader_module(gpu, "texel_render::baseline::shader", SHADER);
        let pipeline =
            crate::unlit::pipeline(gpu, "texel_render::baseline::pipeline", &module, &[&layout], "vs_main", false);
        Ok(Self { pipeline, bind_group })
    }

    /// Clears `target` and draws the quad over all of it.
    pub fn render(&self, encoder: &mut wgpu::CommandEncoder, target: &RenderTarget) {
        let mut pass = target.begin_clear_pass(encoder, "texel_render::baseline::pass", wgpu::Color::BLACK);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
