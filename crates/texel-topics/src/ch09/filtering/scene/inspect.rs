//! The Filtering scene's texel inspector (texel-render's unlit inspector):
//! the plane and the close-up drawn again with `fs_inspect`, and the report
//! with the CPU reference on the texture the pixel shows.

use super::{FilteringScene, FrameUniform, SCENE};
use crate::ch09::filtering::FilteringTexture;
use glam::Vec4;
use std::borrow::Cow;
use texel_core::inspect::{INSPECT_MODES, Report};
use texel_core::mip::MipChain;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::inspect_pass::{PendingPixel, opened_file_has_no_cpu_copy};
use texel_render::unlit;
use texel_render::unlit_inspect::{InspectDraw, Sampled, UnlitInspector, cpu_texture, report};

pub(super) type Inspector = UnlitInspector<FrameUniform>;

/// The inspector's pipelines: the plane's and the close-up's vertex stages.
const PLANE: usize = 0;
const CLOSE_UP: usize = 1;

impl FilteringScene {
    /// The inspection pass for `pixel` of a picture of `size`, after this frame's render.
    pub(super) fn start_inspection(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
    ) -> Option<PendingPixel> {
        if self.inspector.is_none() {
            let layouts = [&self.frame_layout, &self.texture_layout];
            let pipeline = |what: &str, entry: &str, depth_test: bool| {
                let label = gpu::label(SCENE, &format!("inspect::{what}"));
                unlit::inspect_pipeline(gpu, &label, &self.module, &layouts, entry, depth_test)
            };
            let pipelines = vec![pipeline("plane", "vs_plane", true), pipeline("close_up", "vs_close_up", false)];
            self.inspector = Some(UnlitInspector::new(gpu, SCENE, pipelines, &self.frame_layout));
        }
        let frame = self.frame_uniform(size);
        let (plane_plan, plan) = self.plans(gpu);
        let mut draws = Vec::new();
        if let Some(textures) = self.plane.bind_group(&plane_plan.native) {
            draws.push(InspectDraw { pipeline: PLANE, textures, vertices: 0..6 });
        }
        if self.state.close_up
            && let Some(textures) = self.close_up.bind_group(&plan.native)
        {
            draws.push(InspectDraw { pipeline: CLOSE_UP, textures, vertices: 0..6 });
        }
        let inspector = self.inspector.as_mut()?;
        Some(inspector.run(gpu, size, pixel, &draws, |_, mode, zoom| {
            let zoomed = |x: f32, y: f32| zoom * Vec4::new(x, y, 0.0, 1.0);
            let (top_left, bottom_right) = (zoomed(frame.rect[0], frame.rect[1]), zoomed(frame.rect[2], frame.rect[3]));
            let clip_from_world = zoom * glam::Mat4::from_cols_array_2d(&frame.clip_from_world);
            FrameUniform {
                clip_from_world: clip_from_world.to_cols_array_2d(),
                rect: [top_left.x, top_left.y, bottom_right.x, bottom_right.y],
                options: [frame.options[0], mode, 0, 0],
                ..frame
            }
        }))
    }

    pub(super) fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        report(pending, words, |object| {
            let chain = if object == 1 {
                &self.magnification_chain
            } else {
                match self.state.texture {
                    FilteringTexture::Checker => &self.checker_chain,
                    FilteringTexture::ColouredMips => &self.coloured_chain,
                    FilteringTexture::Opened => return Err(opened_file_has_no_cpu_copy()),
                }
            };
            if object == 1 {
                return Ok(Sampled {
                    object: Cow::Borrowed("close-up"),
                    material: "magnification",
                    texture: Cow::Owned(cpu_texture(chain)?),
                    sampler: self.state.sampler,
                });
            }
            // The plane is sampled through its view: only the view's levels, and its clamp as a MinLOD.
            let srv = &self.state.srv;
            let levels = srv.levels(chain.levels.len() as u32);
            let object = if srv.is_whole() {
                Cow::Borrowed("ground plane")
            } else {
                let words = crate::ch09::filtering::words::ui();
                Cow::Owned(texel_core::words::template::fill(
                    words.srv_object,
                    &[&levels.start, &(levels.end - 1), &chain.levels.len()],
                ))
            };
            let seen = MipChain { levels: chain.levels[levels.start as usize..levels.end as usize].to_vec() };
            Ok(Sampled {
                object,
                material: "plane",
                texture: Cow::Owned(cpu_texture(&seen)?),
                sampler: srv.sampler_seen(&self.state.sampler),
            })
        })
    }
}
