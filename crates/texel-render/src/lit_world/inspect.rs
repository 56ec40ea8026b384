//! The texel inspector's pass for a lit world: the same items drawn again,
//! through a projection that puts the chosen pixel of the picture on pixel
//! (0, 0) of a 2 x 2 target at the same scale (so `dpdx` / `dpdy` are the
//! picture's), with `fs_inspect` writing the pixel's words (object, uv,
//! texC, derivatives, sample, surface, lit colour) into `Rgba32Uint`, one
//! pass per group of four words. One texel of each is copied to a buffer
//! read back with `map_async` (WebGPU, WebGL2 and native alike), so the
//! frame loop never waits for it.

use super::{LitWorld, space_index};
use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;
use crate::lit::UniformBuffer;
use crate::material_texture::Variant;
use crate::sampling::plan_for;
use crate::uniforms::PassUniform;
use glam::{Mat4, Vec3, Vec4};
use std::sync::{Arc, Mutex};
use texel_core::inspect::{INSPECT_MODES, NOTHING, PixelData, Report};
use texel_core::lighting::DirectionalLight;
use texel_core::state::LitView;

use crate::gpu::INSPECT_FORMAT;
const SIDE: u32 = 2;
/// `bytes_per_row` must be a multiple of 256; one texel per row.
const ROW: u64 = 256;

/// What the frame being inspected was drawn with.
#[derive(Clone, Debug)]
pub struct InspectFrame {
    pub view: LitView,
    pub clip_from_world: Mat4,
    pub eye: Vec3,
    pub lights: [DirectionalLight; 3],
    pub time: f32,
}

pub(super) struct Inspector {
    passes: Vec<(UniformBuffer<PassUniform>, wgpu::BindGroup)>,
    target: wgpu::Texture,
    depth: wgpu::TextureView,
}

/// A pixel whose words are on their way back from the GPU.
pub struct PendingPixel {
    pub pixel: [u32; 2],
    /// The picture's size and the frame it showed.
    pub size: (u32, u32),
    pub frame: InspectFrame,
    buffer: wgpu::Buffer,
    mapped: Arc<Mutex<Option<Result<(), String>>>>,
}

impl PendingPixel {
    /// The words once the GPU has delivered them (`None` until then).
    /// Natively this polls the device; on the web the browser does.
    pub fn try_take(&self, gpu: &GpuContext) -> Option<Result<[[u32; 4]; INSPECT_MODES], RenderError>> {
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        let state = self.mapped.lock().ok()?.take()?;
        Some(state.map_err(RenderError::Readback).and_then(|()| self.read_mapped()))
    }

    fn read_mapped(&self) -> Result<[[u32; 4]; INSPECT_MODES], RenderError> {
        let words = {
            let data = self.buffer.slice(..).get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
            let word =
                |at: usize| data.get(at..at + 4).map_or(NOTHING, |b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
            std::array::from_fn(|mode| std::array::from_fn(|i| word(mode * ROW as usize + 4 * i)))
        };
        self.buffer.unmap();
        Ok(words)
    }

    /// Waits for the words (the CLI and tests).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(&self, gpu: &GpuContext) -> Result<[[u32; 4]; INSPECT_MODES], RenderError> {
        loop {
            if let Some(words) = self.try_take(gpu) {
                return words;
            }
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        }
    }
}

/// The matrix after `clip_from_world` that moves picture pixel `pixel` (of
/// `size`) onto pixel (0, 0) of the 2 x 2 target, one picture pixel a target pixel.
fn zoom_onto(pixel: [u32; 2], size: (u32, u32)) -> Mat4 {
    let (width, height) = (size.0.max(1) as f32, size.1.max(1) as f32);
    let ndc_x = (pixel[0] as f32 + 0.5) / width * 2.0 - 1.0;
    let ndc_y = 1.0 - (pixel[1] as f32 + 0.5) / height * 2.0;
    let (sx, sy) = (width / SIDE as f32, height / SIDE as f32);
    // Target pixel (0, 0)'s centre is at NDC (-0.5, 0.5) in a 2 x 2 target.
    Mat4::from_cols(
        Vec4::new(sx, 0.0, 0.0, 0.0),
        Vec4::new(0.0, sy, 0.0, 0.0),
        Vec4::new(0.0, 0.0, 1.0, 0.0),
        Vec4::new(-sx * ndc_x - 0.5, -sy * ndc_y + 0.5, 0.0, 1.0),
    )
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
            let texture = |what: &str, format, layers| {
                gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(&label(what)),
                    size: wgpu::Extent3d { width: SIDE, height: SIDE, depth_or_array_layers: layers },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    view_formats: &[],
                })
            };
            let target = texture("inspect::words", INSPECT_FORMAT, INSPECT_MODES as u32);
            let depth = texture("inspect::depth", gpu::DEPTH_FORMAT, 1).create_view(&Default::default());
            Inspector { passes, target, depth }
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
        let space = if view.split_view && pixel[0] < size.0 / 2 {
            texel_core::state::ColourSpace::Book
        } else if view.split_view {
            texel_core::state::ColourSpace::SrgbCorrect
        } else {
            view.colour_space
        };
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
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some(&gpu::label(self.scene, "inspect")),
        });
        let nothing = f64::from(NOTHING);
        for (mode, (_, bind_group)) in inspector.passes.iter().enumerate() {
            let layer = inspector.target.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2),
                base_array_layer: mode as u32,
                array_layer_count: Some(1),
                ..Default::default()
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(&gpu::label(self.scene, "inspect::pass")),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &layer,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r: nothing, g: nothing, b: nothing, a: nothing }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &inspector.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, bind_group, &[]);
            self.draw_items(&mut pass, view, space, &plan);
        }
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(&gpu::label(self.scene, "inspect::readback")),
            size: ROW * INSPECT_MODES as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        for mode in 0..INSPECT_MODES as u32 {
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &inspector.target,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: 0, y: 0, z: mode },
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &buffer,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: u64::from(mode) * ROW,
                        bytes_per_row: Some(ROW as u32),
                        rows_per_image: Some(1),
                    },
                },
                wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 1 },
            );
        }
        gpu.queue.submit([encoder.finish()]);
        let mapped = Arc::new(Mutex::new(None));
        let signal = Arc::clone(&mapped);
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |result| {
            if let Ok(mut slot) = signal.lock() {
                *slot = Some(result.map_err(|e| e.to_string()));
            }
        });
        Some(PendingPixel { pixel, size, frame: frame.clone(), buffer, mapped })
    }

    /// The report of an inspected pixel: `Ok(None)` where no item was drawn
    /// (the sky, the background).
    pub fn report(
        &self,
        pixel: [u32; 2],
        size: (u32, u32),
        words: &[[u32; 4]; INSPECT_MODES],
        frame: &InspectFrame,
    ) -> Result<Option<Report>, RenderError> {
        if words[0][0] == NOTHING {
            return Ok(None);
        }
        let data = PixelData::from_words(words);
        let (item, _) = self.objects.get(data.object as usize).ok_or_else(|| {
            RenderError::Readback(format!("the pass named item {}, which does not exist", data.object))
        })?;
        let slot = self
            .materials
            .get(item.material)
            .ok_or_else(|| RenderError::Readback(format!("item {} has no material", item.name)))?;
        let view = &frame.view;
        let space = if view.split_view {
            if pixel[0] < size.0 / 2 {
                texel_core::state::ColourSpace::Book
            } else {
                texel_core::state::ColourSpace::SrgbCorrect
            }
        } else {
            view.colour_space
        };
        let texture = slot.diffuse.cpu_texture(Variant::new(space, view.mip_levels(slot.name)))?;
        let material = view.material(slot.name);
        let context = texel_core::inspect::Context {
            object: item.name,
            material_name: slot.name,
            texture: &texture,
            sampler: &view.sampler,
            material: &material,
            ambient_light: view.ambient_light,
            lights: &frame.lights,
            eye: frame.eye,
        };
        let _ = space_index;
        texel_core::inspect::report(pixel, data, &context)
            .map(Some)
            .map_err(|e| RenderError::Readback(format!("the CPU reference could not sample: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_zoom_puts_the_pixel_centre_on_the_target_pixel_centre() {
        let zoom = zoom_onto([10, 20], (100, 50));
        let ndc = |px: f32, py: f32| Vec4::new((px + 0.5) / 100.0 * 2.0 - 1.0, 1.0 - (py + 0.5) / 50.0 * 2.0, 0.5, 1.0);
        let centre = zoom * ndc(10.0, 20.0);
        assert!((centre.x + 0.5).abs() < 1e-5 && (centre.y - 0.5).abs() < 1e-5, "{centre}");
        // The next picture pixel to the right is the next target pixel (one pixel = 1 NDC unit in 2 x 2).
        let right = zoom * ndc(11.0, 20.0);
        assert!((right.x - 0.5).abs() < 1e-4, "{right}");
    }
}
