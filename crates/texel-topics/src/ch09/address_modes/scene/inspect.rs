//! The Address modes scene's texel inspector (texel-render's unlit
//! inspector): each quad drawn again with `fs_inspect`, and the report with
//! the CPU reference addressing the taps as the quad's sampler does.

use super::{AddressModesScene, PanelUniform, SCENE};
use glam::Vec4;
use std::borrow::Cow;
use texel_core::inspect::{INSPECT_MODES, Report};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::inspect_pass::{PendingPixel, opened_file_has_no_cpu_copy};
use texel_render::sampling::plan_for;
use texel_render::unlit;
use texel_render::unlit_inspect::{InspectDraw, Sampled, UnlitInspector, cpu_texture, report};

pub(super) type Inspector = UnlitInspector<PanelUniform>;

impl AddressModesScene {
    pub(super) fn start_inspection(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
    ) -> Option<PendingPixel> {
        if self.inspector.is_none() {
            let layouts = [&self.panel_layout, &self.texture_layout];
            let label = gpu::label(SCENE, "inspect::pipeline");
            let pipeline = unlit::inspect_pipeline(gpu, &label, &self.module, &layouts, "vs_main", false);
            self.inspector = Some(UnlitInspector::new(gpu, SCENE, vec![pipeline], &self.panel_layout));
        }
        let uniforms = self.panel_uniforms(size);
        let plans: Vec<_> = self.panel_samplers().iter().map(|desc| plan_for(&gpu.caps, desc).native).collect();
        let (mut draws, mut quads) = (Vec::new(), Vec::new());
        for (quad, (panel, native)) in self.panels.iter().zip(&plans).enumerate() {
            if let Some(textures) = panel.texture.bind_group(native) {
                draws.push(InspectDraw { pipeline: 0, textures, vertices: 0..6 });
                quads.push(quad);
            }
        }
        let inspector = self.inspector.as_mut()?;
        Some(inspector.run(gpu, size, pixel, &draws, |draw, mode, zoom| {
            let quad = quads.get(draw).copied().unwrap_or_default();
            let uniform = uniforms.get(quad).copied().unwrap_or_default();
            let top_left = zoom * Vec4::new(uniform.rect[0], uniform.rect[1], 0.0, 1.0);
            let bottom_right = zoom * Vec4::new(uniform.rect[2], uniform.rect[3], 0.0, 1.0);
            PanelUniform {
                rect: [top_left.x, top_left.y, bottom_right.x, bottom_right.y],
                options: [uniform.options[0], mode, quad as u32, 0],
                ..uniform
            }
        }))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        report(pending, words, |quad| {
            let chain = self.cpu_chain.as_ref().ok_or_else(opened_file_has_no_cpu_copy)?;
            let sampler =
                self.panel_samplers().get(quad as usize).copied().ok_or_else(|| {
                    RenderError::Readback(format!("the pass named quad {quad}, which does not exist"))
                })?;
            let mode = |mode: texel_core::d3d12_sampler::AddressMode| {
                mode.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_")
            };
            let object = format!("quad {quad} ({} x {})", mode(sampler.address_u), mode(sampler.address_v));
            Ok(Sampled {
                object: Cow::Owned(object),
                material: "letter texture",
                texture: Cow::Owned(cpu_texture(chain)?),
                sampler,
            })
        })
    }
}
