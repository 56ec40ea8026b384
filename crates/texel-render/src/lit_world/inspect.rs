//! The texel inspector's pass for a lit world (`crate::inspect_pass`):
//! the items drawn again with `fs_inspect`, one pass uniform per group of
//! words; and the report, the CPU reference and the lighting beside them.

use super::LitWorld;
use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;
use crate::inspect_pass::{InspectFrame, InspectTarget, PendingPixel, zoom_onto};
use crate::lit::UniformBuffer;
use crate::material_texture::Variant;
use crate::sampling::plan_for;
use crate::uniforms::PassUniform;
use glam::{Mat4, Vec3};
use texel_core::inspect::{INSPECT_MODES, Report};

pub(super) struct Inspector {
    passes: Vec<(UniformBuffer<PassUniform>, wgpu::BindGroup)>,
    target: InspectTarget,
}

impl LitWorld {
    /// Whether this world's shader has the inspection pass.
    pub fn can_inspect(&self) -> bool {
        self.pipeline.inspect.is_some()
    }

    fn inspector(&mut self, gpu: &GpuContext) -> &Inspector {
        let (scene, layout) = (self.scene, &self.pipeline.pass_layout);
        let extra = self.pass_extra.clone();
        self.inspector.get_or_insert_with(|| {
            let label = |what: &str| gpu::label(scene, what);
            let passes = (0..INSPECT_MODES)
                .map(|mode| {
                    let rig = texel_core::lighting::three_point_rig([0.0; 3]);
                    let initial = PassUniform::new(Mat4::IDENTITY, Vec3::ZERO, 0.0, [0.0; 4], &rig, Default::default());
                    let pass = UniformBuffer::new(gpu, &label(&format!("inspect::pass_{mode}")), initial);
                    let mut buffers = vec![&pass.buffer];
                    buffers.extend(extra.as_ref());
                    let bind_group = gpu::buffers_bind_group(
                        gpu,
                        &label(&format!("inspect::pass_{mode}_bind_group")),
                        layout,
                        &buffers,
                    );
                    (pass, bind_group)
                })
                .collect();
            Inspector { passes, target: InspectTarget::new(gpu, scene) }
        })
    }

    /// Draws the inspection pass for `pixel` of a picture of `size`, drawn
    /// just before with `frame`, and starts reading it back. `None` when the
    /// shader has no inspection pass.
    pub fn inspect(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
        frame: &InspectFrame,
    ) -> Option<PendingPixel> {
        let pipeline = self.pipeline.inspect.clone()?;
        let view = &frame.view;
        let space = super::colour_space_at(view, pixel[0], size.0);
        let clip_from_world = zoom_onto(pixel, size) * frame.clip_from_world;
        self.inspector(gpu);
        let inspector = self.inspector.as_mut()?;
        for (mode, (pass, _)) in inspector.passes.iter_mut().enumerate() {
            let mut uniform =
                PassUniform::new(clip_from_world, frame.eye, frame.time, view.ambient_light, &frame.lights, space);
            uniform.output[1] = mode as f32;
            pass.set(gpu, uniform);
        }
        let inspector = self.inspector.as_ref()?;
        let plan = plan_for(&gpu.caps, &view.sampler);
        let mut pending = inspector.target.run(gpu, pixel, size, |pass, mode| {
            pass.set_pipeline(&pipeline);
            if let Some((_, bind_group)) = inspector.passes.get(mode) {
                pass.set_bind_group(0, bind_group, &[]);
            }
            self.draw_items(pass, view, space, &plan);
        });
        pending.frame = Some(frame.clone());
        Some(pending)
    }

    /// The report of an inspected pixel: `Ok(None)` where no item was drawn
    /// (the sky, the background).
    pub fn report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        let frame = pending.frame.as_ref().ok_or_else(|| RenderError::Readback("the pixel has no frame".to_owned()))?;
        let Some(data) = crate::inspect_pass::pixel_data(words) else { return Ok(None) };
        let (item, _) = self.objects.get(data.object as usize).ok_or_else(|| {
            RenderError::Readback(format!("the pass named item {}, which does not exist", data.object))
        })?;
        let slot = self
            .materials
            .get(item.material)
            .ok_or_else(|| RenderError::Readback(format!("item {} has no material", item.name)))?;
        let view = &frame.view;
        let space = super::colour_space_at(view, pending.pixel[0], pending.size.0);
        let texture = slot.diffuse.cpu_texture(Variant::new(space, view.mip_levels(slot.name)))?;
        let material = view.material(slot.name);
        let context = texel_core::inspect::Context {
            object: item.name,
            material_name: slot.name,
            texture: &texture,
            srgb: space.is_srgb(),
            sampler: &view.sampler,
            lighting: self.book_lighting.then_some(texel_core::inspect::LightingInput {
                material: &material,
                ambient_light: view.ambient_light,
                lights: &frame.lights,
                eye: frame.eye,
            }),
        };
        crate::inspect_pass::report(pending, data, &context)
    }
}
