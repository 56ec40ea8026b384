//! The texel inspector's pass, shared by every inspectable scene: the
//! scene draws its items again through a projection that puts the chosen
//! pixel of the picture on pixel (0, 0) of a 2 x 2 target at the same scale
//! (so `dpdx` / `dpdy` are the picture's), with its `fs_inspect` writing the
//! pixel's words into `Rgba32Uint`, one pass per group of four words
//! (`texel_core::inspect::PixelData`). One texel of each is copied into a
//! buffer read back with `map_async` (WebGPU, WebGL2 and native alike), so
//! the frame loop never waits for it.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu::{self, INSPECT_FORMAT};
use glam::{Mat4, Vec3, Vec4};
use std::sync::{Arc, Mutex};
use texel_core::inspect::{INSPECT_MODES, NOTHING};
use texel_core::lighting::DirectionalLight;
use texel_core::state::LitView;

/// What the frame being inspected was drawn with.
#[derive(Clone, Debug)]
pub struct InspectFrame {
    pub view: LitView,
    pub clip_from_world: Mat4,
    pub eye: Vec3,
    pub lights: [DirectionalLight; 3],
    pub time: f32,
}

const SIDE: u32 = 2;
/// `bytes_per_row` must be a multiple of 256; one texel per row.
const ROW: u64 = 256;

/// The matrix after a clip-space position that moves picture pixel `pixel`
/// (of `size`) onto pixel (0, 0) of the 2 x 2 target, one picture pixel a target pixel.
pub fn zoom_onto(pixel: [u32; 2], size: (u32, u32)) -> Mat4 {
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

/// The 2 x 2 target (one layer per group of words) and its depth.
pub struct InspectTarget {
    label: String,
    words: wgpu::Texture,
    depth: wgpu::TextureView,
}

impl InspectTarget {
    pub fn new(gpu: &GpuContext, owner: &str) -> Self {
        let label = gpu::label(owner, "inspect");
        let texture = |what: &str, format, layers| {
            gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(&format!("{label}::{what}")),
                size: wgpu::Extent3d { width: SIDE, height: SIDE, depth_or_array_layers: layers },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            })
        };
        let words = texture("words", INSPECT_FORMAT, INSPECT_MODES as u32);
        let depth = texture("depth", gpu::DEPTH_FORMAT, 1).create_view(&Default::default());
        Self { label, words, depth }
    }

    /// One pass per group of words (`draw(pass, mode)` sets its pipeline
    /// and bind groups and draws), then the copies and the readback.
    pub fn run(
        &self,
        gpu: &GpuContext,
        pixel: [u32; 2],
        size: (u32, u32),
        mut draw: impl FnMut(&mut wgpu::RenderPass<'_>, usize),
    ) -> PendingPixel {
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(&self.label) });
        let nothing = f64::from(NOTHING);
        for mode in 0..INSPECT_MODES {
            let layer = self.words.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2),
                base_array_layer: mode as u32,
                array_layer_count: Some(1),
                ..Default::default()
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(&format!("{}::pass", self.label)),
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
                    view: &self.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            draw(&mut pass, mode);
        }
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(&format!("{}::readback", self.label)),
            size: ROW * INSPECT_MODES as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        for mode in 0..INSPECT_MODES as u32 {
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.words,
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
        PendingPixel { pixel, size, frame: None, buffer, mapped }
    }
}

/// A pixel whose words are on their way back from the GPU.
pub struct PendingPixel {
    pub pixel: [u32; 2],
    /// The picture's size, and for a lit world the frame it showed.
    pub size: (u32, u32),
    pub frame: Option<InspectFrame>,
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

/// One copy of a scene's uniform per group of words (each pass writes its
/// own mode), with its bind group in `layout`.
pub fn mode_uniforms<T: bytemuck::Pod>(
    gpu: &GpuContext,
    owner: &str,
    what: &str,
    layout: &wgpu::BindGroupLayout,
    initial: &T,
) -> Vec<(wgpu::Buffer, wgpu::BindGroup)> {
    use wgpu::util::DeviceExt;
    (0..INSPECT_MODES)
        .map(|mode| {
            let label = gpu::label(owner, &format!("inspect::{what}_{mode}"));
            let buffer = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(&label),
                contents: bytemuck::bytes_of(initial),
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            });
            let bind_group = gpu::buffers_bind_group(gpu, &format!("{label}_bind_group"), layout, &[&buffer]);
            (buffer, bind_group)
        })
        .collect()
}

/// The words as a pixel's data, `None` where nothing was drawn.
pub fn pixel_data(words: &[[u32; 4]; INSPECT_MODES]) -> Option<texel_core::inspect::PixelData> {
    (words[0][0] != NOTHING).then(|| texel_core::inspect::PixelData::from_words(words))
}

/// The report of a pixel with `context`, the reference's refusal said as a readback error.
pub fn report(
    pending: &PendingPixel,
    data: texel_core::inspect::PixelData,
    context: &texel_core::inspect::Context<'_>,
) -> Result<Option<texel_core::inspect::Report>, RenderError> {
    texel_core::inspect::report(pending.pixel, data, context)
        .map(Some)
        .map_err(|e| RenderError::Readback(format!("the CPU reference could not sample: {e}")))
}

/// Why a pixel showing a file the user opened has no CPU reference here.
pub fn opened_file_has_no_cpu_copy() -> RenderError {
    RenderError::Readback(
        "the inspector's CPU reference reads the scene's own textures; for an opened file use `texel sample`"
            .to_owned(),
    )
}
