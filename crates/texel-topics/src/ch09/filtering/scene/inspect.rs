//! The Filtering scene's texel inspector: the plane and the close-up drawn
//! again with `fs_inspect` through the inspection pass (one frame uniform
//! per group of words, the pixel zoomed onto the 2 x 2 target), and the
//! report with the CPU reference on the texture the pixel shows.

use super::{FilteringScene, FrameUniform, SCENE};
use crate::ch09::filtering::FilteringTexture;
use glam::Vec4;
use texel_core::d3d12_sampler::Texture2d;
use texel_core::inspect::{INSPECT_MODES, Report};
use texel_core::mip::ColorSpace;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::inspect_pass::{InspectTarget, PendingPixel, zoom_onto};
use texel_render::sampling::plan_for;
use texel_render::unlit;

pub(super) struct Inspector {
    plane: wgpu::RenderPipeline,
    close_up: wgpu::RenderPipeline,
    frames: Vec<(wgpu::Buffer, wgpu::BindGroup)>,
    target: InspectTarget,
}

impl Inspector {
    pub(super) fn new(gpu: &GpuContext, scene: &FilteringScene) -> Self {
        let label = |what: &str| gpu::label(SCENE, what);
        let layouts = [&scene.frame_layout, &scene.texture_layout];
        let plane = unlit::inspect_pipeline(gpu, &label("inspect::plane"), &scene.module, &layouts, "vs_plane", true);
        let close_up =
            unlit::inspect_pipeline(gpu, &label("inspect::close_up"), &scene.module, &layouts, "vs_close_up", false);
        let frames = texel_render::inspect_pass::mode_uniforms(
            gpu,
            SCENE,
            "frame",
            &scene.frame_layout,
            &FrameUniform::default(),
        );
        Self { plane, close_up, frames, target: InspectTarget::new(gpu, SCENE) }
    }
}

impl FilteringScene {
    /// The inspection pass for `pixel` of a picture of `size`, after this frame's render.
    pub(super) fn start_inspection(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
    ) -> Option<PendingPixel> {
        if self.inspector.is_none() {
            self.inspector = Some(Inspector::new(gpu, self));
        }
        let zoom = zoom_onto(pixel, size);
        let frame = self.frame_uniform(size);
        let zoomed = |x: f32, y: f32| zoom * Vec4::new(x, y, 0.0, 1.0);
        let (top_left, bottom_right) = (zoomed(frame.rect[0], frame.rect[1]), zoomed(frame.rect[2], frame.rect[3]));
        let clip_from_world = zoom * glam::Mat4::from_cols_array_2d(&frame.clip_from_world);
        let plan = plan_for(&gpu.caps, &self.state.sampler);
        let inspector = self.inspector.as_ref()?;
        for (mode, (buffer, _)) in inspector.frames.iter().enumerate() {
            let uniform = FrameUniform {
                clip_from_world: clip_from_world.to_cols_array_2d(),
                rect: [top_left.x, top_left.y, bottom_right.x, bottom_right.y],
                options: [frame.options[0], mode as u32, 0, 0],
                ..frame
            };
            gpu.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&uniform));
        }
        let close_up = self.state.close_up;
        Some(inspector.target.run(gpu, pixel, size, |pass, mode| {
            let Some((_, frame)) = inspector.frames.get(mode) else { return };
            pass.set_bind_group(0, frame, &[]);
            if let Some(textures) = self.plane.bind_group(&plan.native) {
                pass.set_pipeline(&inspector.plane);
                pass.set_bind_group(1, textures, &[]);
                pass.draw(0..6, 0..1);
            }
            if close_up && let Some(textures) = self.close_up.bind_group(&plan.native) {
                pass.set_pipeline(&inspector.close_up);
                pass.set_bind_group(1, textures, &[]);
                pass.draw(0..6, 0..1);
            }
        }))
    }

    /// The texture the object shows, as the shader reads it (sRGB decoded).
    fn cpu_texture(&self, object: u32) -> Result<Texture2d, RenderError> {
        let chain = if object == 1 {
            &self.magnification_chain
        } else {
            match self.state.texture {
                FilteringTexture::Checker => &self.checker_chain,
                FilteringTexture::ColouredMips => &self.coloured_chain,
                FilteringTexture::Opened => return Err(texel_render::inspect_pass::opened_file_has_no_cpu_copy()),
            }
        };
        Texture2d::from_mip_chain(chain, ColorSpace::Srgb)
            .map_err(|e| RenderError::Readback(format!("the texture could not be read for the CPU reference: {e}")))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        let Some(data) = texel_render::inspect_pass::pixel_data(words) else { return Ok(None) };
        let texture = self.cpu_texture(data.object)?;
        let (object, material) =
            if data.object == 1 { ("close-up", "magnification") } else { ("ground plane", "plane") };
        let context = texel_core::inspect::Context {
            object,
            material_name: material,
            texture: &texture,
            srgb: true,
            sampler: &self.state.sampler,
            lighting: None,
        };
        texel_render::inspect_pass::report(pending, data, &context)
    }
}
