//! The sampler probe: samples a texture through `shaders/sampling.wgsl` at
//! known texture coordinates and reads the linear results back as floats.
//! The exactness tests compare it with the CPU reference sampler, and
//! `texel sample --gpu` asks it for one sample.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache, layout_entries};
use bytemuck::{Pod, Zeroable};
use texel_core::sampler_plan::SamplerPlan;
use wgpu::util::DeviceExt;

const PROBE: &str = "probe";
/// Float output, so the comparison sees the sampler's value, not an 8-bit rounding of it.
const PROBE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
const PROBE_BYTES_PER_PIXEL: u32 = 16;
/// SampleLevel requests take up to four LODs, one per block of rows.
pub const MAX_PROBE_LODS: usize = 4;

pub fn shader_source() -> String {
    crate::shaders::sampled(crate::wgsl!("probe/shader.wgsl"))
}

/// How each pixel's LOD is found.
#[derive(Clone, Debug, PartialEq)]
pub enum ProbeLod {
    /// `Sample`: derivatives from the pixel grid (`ddx = (step.x, 0)`, `ddy = (0, step.y)`).
    Implicit,
    /// `SampleLevel` with these LODs, each for an equal block of rows (1 to 4).
    Level(Vec<f32>),
    /// `SampleGrad` with the same derivatives for every pixel.
    Grad { ddx: [f32; 2], ddy: [f32; 2] },
}

/// A grid of samples: pixel (x, y) samples at `origin + (x + 0.5, y' + 0.5) * step`
/// where `y'` is the row within its LOD block (SampleLevel) or `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct ProbeRequest {
    pub width: u32,
    pub height: u32,
    pub origin: [f32; 2],
    pub step: [f32; 2],
    pub lod: ProbeLod,
}

impl ProbeRequest {
    /// The texture coordinate pixel (x, y) samples at, as the shader computes it.
    pub fn uv(&self, x: u32, y: u32) -> [f32; 2] {
        let row = y % self.rows_per_lod().max(1);
        [self.origin[0] + (x as f32 + 0.5) * self.step[0], self.origin[1] + (row as f32 + 0.5) * self.step[1]]
    }

    /// Which LOD of a SampleLevel request row `y` uses.
    pub fn lod_index(&self, y: u32) -> usize {
        ((y / self.rows_per_lod().max(1)) as usize).min(MAX_PROBE_LODS - 1)
    }

    /// The LOD block row `y` belongs to (SampleLevel).
    pub fn rows_per_lod(&self) -> u32 {
        match &self.lod {
            ProbeLod::Level(lods) => self.height.div_ceil(lods.len().clamp(1, MAX_PROBE_LODS) as u32),
            _ => self.height,
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
struct ProbeUniform {
    origin: [f32; 2],
    step: [f32; 2],
    ddx: [f32; 2],
    ddy: [f32; 2],
    lods: [f32; 4],
    mode: [u32; 4],
}
const _: () = assert!(size_of::<ProbeUniform>() == 64);

pub struct SamplerProbe {
    pipeline: wgpu::RenderPipeline,
    texture_layout: wgpu::BindGroupLayout,
    probe_buffer: wgpu::Buffer,
    probe_bind_group: wgpu::BindGroup,
    samplers: SamplerCache,
    /// The last target and its readback buffer, reused while the size stays.
    target: Option<(wgpu::Texture, wgpu::TextureView, wgpu::Buffer)>,
}

impl SamplerProbe {
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let texture_layout = gpu::bind_group_layout(gpu, PROBE, "texture_layout", &layout_entries(0));
        let probe_layout = gpu::bind_group_layout(
            gpu,
            PROBE,
            "probe_layout",
            &[gpu::uniform_entry_sized(0, wgpu::ShaderStages::FRAGMENT, None)],
        );
        let probe_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("texel_render::probe::probe_uniform"),
            contents: bytemuck::bytes_of(&ProbeUniform::default()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let probe_bind_group =
            gpu::buffers_bind_group(gpu, &gpu::label(PROBE, "probe_bind_group"), &probe_layout, &[&probe_buffer]);
        let layout =
            gpu::pipeline_layout(gpu, &gpu::label(PROBE, "pipeline_layout"), &[&texture_layout, &probe_layout]);
        let module = gpu::shader_module(gpu, &gpu::label(PROBE, "shader"), &shader_source());
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("texel_render::probe::pipeline"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: PROBE_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        });
        Self {
            pipeline,
            texture_layout,
            probe_buffer,
            probe_bind_group,
            samplers: SamplerCache::default(),
            target: None,
        }
    }

    /// A binding for `texture` that [`Self::run`] can sample.
    pub fn bind(&self, gpu: &GpuContext, texture: SampledTexture) -> SampledBinding {
        SampledBinding::new(gpu, "texel_render::probe::texture", texture)
    }

    /// Samples every pixel of `request` with `plan`; linear RGBA, row-major.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn run(
        &mut self,
        gpu: &GpuContext,
        texture: &mut SampledBinding,
        plan: &SamplerPlan,
        request: &ProbeRequest,
    ) -> Result<Vec<[f32; 4]>, RenderError> {
        let max = gpu.caps.max_texture_side;
        if request.width == 0 || request.height == 0 || request.width > max || request.height > max {
            return Err(RenderError::TargetTooLarge { width: request.width, height: request.height, max });
        }
        let mut uniform = ProbeUniform { origin: request.origin, step: request.step, ..ProbeUniform::default() };
        match &request.lod {
            ProbeLod::Implicit => uniform.mode = [0, request.height, 0, 0],
            ProbeLod::Level(lods) => {
                for (slot, lod) in uniform.lods.iter_mut().zip(lods) {
                    *slot = *lod;
                }
                uniform.mode = [1, request.rows_per_lod(), 0, 0];
            }
            ProbeLod::Grad { ddx, ddy } => {
                uniform.ddx = *ddx;
                uniform.ddy = *ddy;
                uniform.mode = [2, request.height, 0, 0];
            }
        }
        gpu.queue.write_buffer(&self.probe_buffer, 0, bytemuck::bytes_of(&uniform));
        let bind_group = texture.prepare(gpu, &mut self.samplers, &self.texture_layout, plan);

        let size_matches =
            self.target.as_ref().is_some_and(|(t, _, _)| (t.width(), t.height()) == (request.width, request.height));
        if !size_matches {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("texel_render::probe::target"),
                size: wgpu::Extent3d { width: request.width, height: request.height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: PROBE_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            let buffer = crate::target::readback_buffer(gpu, &texture, PROBE_BYTES_PER_PIXEL);
            self.target = Some((texture, view, buffer));
        }
        let Some((target, view, readback)) = &self.target else {
            return Err(RenderError::Readback("the probe target was not created".to_owned()));
        };
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_render::probe::encoder") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("texel_render::probe::pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, bind_group, &[]);
            pass.set_bind_group(1, &self.probe_bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
        gpu.queue.submit([encoder.finish()]);
        let bytes = crate::target::read_texture_into(gpu, target, PROBE_BYTES_PER_PIXEL, readback)?;
        Ok(bytes
            .chunks_exact(PROBE_BYTES_PER_PIXEL as usize)
            .map(|texel| {
                std::array::from_fn(|c| {
                    f32::from_le_bytes([texel[4 * c], texel[4 * c + 1], texel[4 * c + 2], texel[4 * c + 3]])
                })
            })
            .collect())
    }
}
