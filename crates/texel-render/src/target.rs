//! The offscreen target every scene draws into, and reading it back.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;

pub use crate::gpu::{COLOR_FORMAT, DEPTH_FORMAT};
/// egui samples user textures as gamma-encoded bytes, so it gets a Unorm view.
pub const DISPLAY_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// How egui gets the picture: a second view of the same texture, or (where
/// views cannot change format, WebGL2) a copy made by a small blit pass.
enum Display {
    View(wgpu::TextureView),
    Copy { view: wgpu::TextureView, bind_group: wgpu::BindGroup },
}

/// Colour + depth a scene renders into.
pub struct RenderTarget {
    width: u32,
    height: u32,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    display: Display,
}

/// The pipeline of the display copy, made once per device where needed.
pub struct DisplayBlit {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl DisplayBlit {
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let layout = gpu::bind_group_layout(gpu, "display_blit", "bind_group_layout", &[gpu::texture_entry(0, false)]);
        let pipeline_layout = gpu::pipeline_layout(gpu, &gpu::label("display_blit", "pipeline_layout"), &[&layout]);
        let module = gpu::shader_module(gpu, &gpu::label("display_blit", "shader"), crate::shaders::DISPLAY_BLIT);
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("texel_render::display_blit::pipeline"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(DISPLAY_FORMAT.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        Self { pipeline, layout }
    }
}

impl RenderTarget {
    /// A `width x height` target (each side at least 1: a zero-size canvas
    /// still gets a valid target). `blit` is needed where the device lacks
    /// view formats.
    pub fn new(gpu: &GpuContext, width: u32, height: u32, blit: Option<&DisplayBlit>) -> Result<Self, RenderError> {
        let (width, height) = (width.max(1), height.max(1));
        let max = gpu.caps.max_texture_side;
        if width > max || height > max {
            return Err(RenderError::TargetTooLarge { width, height, max });
        }
        let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
        let use_view = gpu.caps.view_formats || blit.is_none();
        let color = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("texel_render::target::color"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: COLOR_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: if gpu.caps.view_formats { &[DISPLAY_FORMAT] } else { &[] },
        });
        let color_view = color.create_view(&wgpu::TextureViewDescriptor {
            label: Some("texel_render::target::color_view"),
            ..Default::default()
        });
        let depth = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("texel_render::target::depth"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let depth_view = depth.create_view(&wgpu::TextureViewDescriptor::default());
        let display = match blit {
            Some(blit) if !use_view => {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("texel_render::target::display_copy"),
                    size,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: DISPLAY_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                    view_formats: &[],
                });
                let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
                let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("texel_render::display_blit::bind_group"),
                    layout: &blit.layout,
                    entries: &[wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&color_view),
                    }],
                });
                Display::Copy { view, bind_group }
            }
            _ => Display::View(color.create_view(&wgpu::TextureViewDescriptor {
                label: Some("texel_render::target::display_view"),
                format: Some(if gpu.caps.view_formats { DISPLAY_FORMAT } else { COLOR_FORMAT }),
                ..Default::default()
            })),
        };
        Ok(Self { width, height, color, color_view, depth_view, display })
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// The sRGB colour texture itself (readback, screenshots).
    pub fn color_texture(&self) -> &wgpu::Texture {
        &self.color
    }

    /// A pass over the target that clears colour to `clear` and depth to far:
    /// how every scene starts its frame.
    pub fn begin_clear_pass<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        clear: wgpu::Color,
    ) -> wgpu::RenderPass<'e> {
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(label),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.color_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.depth_view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }

    pub fn color_view(&self) -> &wgpu::TextureView {
        &self.color_view
    }

    pub fn depth_view(&self) -> &wgpu::TextureView {
        &self.depth_view
    }

    /// What egui shows: gamma-encoded bytes, read as Unorm.
    pub fn display_view(&self) -> &wgpu::TextureView {
        match &self.display {
            Display::View(view) | Display::Copy { view, .. } => view,
        }
    }

    /// Brings the display copy up to date (a no-op where it is a view).
    pub fn update_display(&self, encoder: &mut wgpu::CommandEncoder, blit: Option<&DisplayBlit>) {
        let (Display::Copy { view, bind_group }, Some(blit)) = (&self.display, blit) else {
            return;
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("texel_render::display_blit::pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&blit.pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// Reads the colour target back as sRGB bytes (native only: the web cannot
/// block on a buffer map).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_back(gpu: &GpuContext, target: &RenderTarget) -> Result<texel_core::RgbaImage, RenderError> {
    let (width, height) = target.size();
    let pixels = read_texture(gpu, &target.color, 4)?;
    Ok(texel_core::RgbaImage::from_pixels(width, height, pixels)?)
}

/// The bytes of mip 0 of a 2D texture, rows tightly packed, top row first.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_texture(gpu: &GpuContext, texture: &wgpu::Texture, bytes_per_pixel: u32) -> Result<Vec<u8>, RenderError> {
    let buffer = readback_buffer(gpu, texture, bytes_per_pixel);
    read_texture_into(gpu, texture, bytes_per_pixel, &buffer)
}

#[cfg(not(target_arch = "wasm32"))]
fn padded_row(width: u32, bytes_per_pixel: u32) -> u32 {
    (width * bytes_per_pixel).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

/// A mappable buffer the size [`read_texture_into`] needs for `texture`.
#[cfg(not(target_arch = "wasm32"))]
pub fn readback_buffer(gpu: &GpuContext, texture: &wgpu::Texture, bytes_per_pixel: u32) -> wgpu::Buffer {
    gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texel_render::target::readback"),
        size: u64::from(padded_row(texture.width(), bytes_per_pixel)) * u64::from(texture.height()),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    })
}

/// [`read_texture`] through a buffer from [`readback_buffer`] (reused by callers that read often).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_texture_into(
    gpu: &GpuContext,
    texture: &wgpu::Texture,
    bytes_per_pixel: u32,
    buffer: &wgpu::Buffer,
) -> Result<Vec<u8>, RenderError> {
    let (width, height) = (texture.width(), texture.height());
    let unpadded = width * bytes_per_pixel;
    let padded = padded_row(width, bytes_per_pixel);
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_render::target::readback") });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
    );
    gpu.queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        // The receiver only goes away if read_texture itself has returned.
        let _ = sender.send(result);
    });
    gpu.device
        .poll(wgpu::PollType::Wait { submission_index: None, timeout: None })
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let mapped = slice.get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
    let mut pixels = Vec::with_capacity((unpadded * height) as usize);
    for row in mapped.chunks_exact(padded as usize) {
        pixels.extend_from_slice(&row[..unpadded as usize]);
    }
    drop(mapped);
    buffer.unmap();
    Ok(pixels)
}
