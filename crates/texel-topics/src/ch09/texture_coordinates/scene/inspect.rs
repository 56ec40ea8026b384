//! The Texture coordinates scene's texel inspector: the triangle drawn
//! again with `fs_inspect` through the inspection pass (one frame uniform
//! per group of words, with the zoom onto the pixel), and the report with
//! the CPU reference at the interpolated (u, v).

use super::{FrameUniform, SCENE, TextureCoordinatesScene};
use texel_core::inspect::{INSPECT_MODES, Report};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::inspect_pass::{InspectTarget, PendingPixel, zoom_onto};
use texel_render::sampling::plan_for;
use texel_render::unlit;

pub(super) struct Inspector {
    pipeline: wgpu::RenderPipeline,
    frames: Vec<(wgpu::Buffer, wgpu::BindGroup)>,
    target: InspectTarget,
}

impl Inspector {
    fn new(gpu: &GpuContext, scene: &TextureCoordinatesScene) -> Self {
        let label = |what: &str| gpu::label(SCENE, what);
        let layouts = [&scene.frame_layout, &scene.texture_layout];
        let pipeline =
            unlit::inspect_pipeline(gpu, &label("inspect::pipeline"), &scene.module, &layouts, "vs_main", false);
        let frames = texel_render::inspect_pass::mode_uniforms(
            gpu,
            SCENE,
            "frame",
            &scene.frame_layout,
            &FrameUniform::default(),
        );
        Self { pipeline, frames, target: InspectTarget::new(gpu, SCENE) }
    }
}

impl TextureCoordinatesScene {
    pub(super) fn start_inspection(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
    ) -> Option<PendingPixel> {
        if self.inspector.is_none() {
            self.inspector = Some(Inspector::new(gpu, self));
        }
        let frame = self.frame_uniform(size);
        let zoom = zoom_onto(pixel, size).to_cols_array_2d();
        let plan = plan_for(&gpu.caps, &self.state.sampler);
        let inspector = self.inspector.as_ref()?;
        for (mode, (buffer, _)) in inspector.frames.iter().enumerate() {
            let uniform = FrameUniform { options: [frame.options[0], frame.options[1], mode as u32, 0], zoom, ..frame };
            gpu.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&uniform));
        }
        let textures = self.texture.bind_group(&plan.native)?;
        Some(inspector.target.run(gpu, pixel, size, |pass, mode| {
            let Some((_, frame)) = inspector.frames.get(mode) else { return };
            pass.set_pipeline(&inspector.pipeline);
            pass.set_bind_group(0, frame, &[]);
            pass.set_bind_group(1, textures, &[]);
            pass.draw(0..3, 0..1);
        }))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        let Some(data) = texel_render::inspect_pass::pixel_data(words) else { return Ok(None) };
        if self.opened {
            return Err(texel_render::inspect_pass::opened_file_has_no_cpu_copy());
        }
        let context = texel_core::inspect::Context {
            object: "triangle",
            material_name: "letter texture",
            texture: &self.cpu_texture,
            srgb: true,
            sampler: &self.state.sampler,
            lighting: None,
        };
        texel_render::inspect_pass::report(pending, data, &context)
    }
}
