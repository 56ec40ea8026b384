//! The Texture coordinates scene's texel inspector (texel-render's unlit
//! inspector): the triangle drawn again with `fs_inspect`, and the report
//! with the CPU reference at the interpolated (u, v).

use super::{FrameUniform, SCENE, TextureCoordinatesScene};
use std::borrow::Cow;
use texel_core::inspect::{INSPECT_MODES, Report};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::inspect_pass::{PendingPixel, opened_file_has_no_cpu_copy};
use texel_render::sampling::plan_for;
use texel_render::unlit;
use texel_render::unlit_inspect::{InspectDraw, Sampled, UnlitInspector, report};

pub(super) type Inspector = UnlitInspector<FrameUniform>;

impl TextureCoordinatesScene {
    pub(super) fn start_inspection(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
    ) -> Option<PendingPixel> {
        if self.inspector.is_none() {
            let layouts = [&self.frame_layout, &self.texture_layout];
            let label = gpu::label(SCENE, "inspect::pipeline");
            let pipeline = unlit::inspect_pipeline(gpu, &label, &self.module, &layouts, "vs_main", false);
            self.inspector = Some(UnlitInspector::new(gpu, SCENE, vec![pipeline], &self.frame_layout));
        }
        let frame = self.frame_uniform(size);
        let plan = plan_for(&gpu.caps, &self.state.sampler);
        let textures = self.texture.bind_group(&plan.native)?;
        let draws = [InspectDraw { pipeline: 0, textures, vertices: 0..3 }];
        let inspector = self.inspector.as_mut()?;
        Some(inspector.run(gpu, size, pixel, &draws, |_, mode, zoom| FrameUniform {
            options: [frame.options[0], frame.options[1], mode, 0],
            zoom: zoom.to_cols_array_2d(),
            ..frame
        }))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        report(pending, words, |_| {
            if self.opened {
                return Err(opened_file_has_no_cpu_copy());
            }
            Ok(Sampled {
                object: Cow::Borrowed("triangle"),
                material: "letter texture",
                texture: Cow::Borrowed(&self.cpu_texture),
                sampler: self.state.sampler,
            })
        })
    }
}
