//! The Address modes scene's texel inspector: each quad drawn again with
//! `fs_inspect` through the inspection pass (one panel uniform per quad and
//! group of words, the pixel zoomed onto the 2 x 2 target), and the report
//! with the CPU reference addressing the taps as the quad's sampler does.

use super::{AddressModesScene, PanelUniform, SCENE};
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
    pipeline: wgpu::RenderPipeline,
    /// `[quad][mode]`.
    panels: Vec<Vec<(wgpu::Buffer, wgpu::BindGroup)>>,
    target: InspectTarget,
}

impl Inspector {
    fn new(gpu: &GpuContext, scene: &AddressModesScene) -> Self {
        let label = |what: &str| gpu::label(SCENE, what);
        let layouts = [&scene.panel_layout, &scene.texture_layout];
        let pipeline =
            unlit::inspect_pipeline(gpu, &label("inspect::pipeline"), &scene.module, &layouts, "vs_main", false);
        let panels = (0..scene.panels.len())
            .map(|quad| {
                let what = format!("panel{quad}");
                texel_render::inspect_pass::mode_uniforms(
                    gpu,
                    SCENE,
                    &what,
                    &scene.panel_layout,
                    &PanelUniform::default(),
                )
            })
            .collect();
        Self { pipeline, panels, target: InspectTarget::new(gpu, SCENE) }
    }
}

impl AddressModesScene {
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
        let uniforms = self.panel_uniforms(size);
        let plans: Vec<_> = self.panel_samplers().iter().map(|desc| plan_for(&gpu.caps, desc).native).collect();
        let inspector = self.inspector.as_ref()?;
        for (quad, uniform) in uniforms.iter().enumerate() {
            let top_left = zoom * Vec4::new(uniform.rect[0], uniform.rect[1], 0.0, 1.0);
            let bottom_right = zoom * Vec4::new(uniform.rect[2], uniform.rect[3], 0.0, 1.0);
            for (mode, (buffer, _)) in inspector.panels.get(quad)?.iter().enumerate() {
                let zoomed = PanelUniform {
                    rect: [top_left.x, top_left.y, bottom_right.x, bottom_right.y],
                    options: [uniform.options[0], mode as u32, quad as u32, 0],
                    ..*uniform
                };
                gpu.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&zoomed));
            }
        }
        let quads = uniforms.len();
        Some(inspector.target.run(gpu, pixel, size, |pass, mode| {
            pass.set_pipeline(&inspector.pipeline);
            for quad in 0..quads {
                let (Some(panel), Some(native), Some(modes)) =
                    (self.panels.get(quad), plans.get(quad), inspector.panels.get(quad))
                else {
                    continue;
                };
                let (Some(textures), Some((_, bind_group))) = (panel.texture.bind_group(native), modes.get(mode))
                else {
                    continue;
                };
                pass.set_bind_group(0, bind_group, &[]);
                pass.set_bind_group(1, textures, &[]);
                pass.draw(0..6, 0..1);
            }
        }))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        let Some(data) = texel_render::inspect_pass::pixel_data(words) else { return Ok(None) };
        let chain = self.cpu_chain.as_ref().ok_or_else(texel_render::inspect_pass::opened_file_has_no_cpu_copy)?;
        let texture = Texture2d::from_mip_chain(chain, ColorSpace::Srgb)
            .map_err(|e| RenderError::Readback(format!("the texture could not be read for the CPU reference: {e}")))?;
        let samplers = self.panel_samplers();
        let sampler = samplers.get(data.object as usize).ok_or_else(|| {
            RenderError::Readback(format!("the pass named quad {}, which does not exist", data.object))
        })?;
        let name = format!(
            "quad {} ({} x {})",
            data.object,
            sampler.address_u.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_"),
            sampler.address_v.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_")
        );
        let context = texel_core::inspect::Context {
            object: &name,
            material_name: "letter texture",
            texture: &texture,
            srgb: true,
            sampler,
            lighting: None,
        };
        texel_render::inspect_pass::report(pending, data, &context)
    }
}
