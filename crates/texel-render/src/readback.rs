//! Reading a rendered picture back without blocking the frame loop: the
//! app's screenshot button (the web cannot wait for the GPU) and, through
//! [`PendingImage::wait`], anything native that can.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::scene::{FrameInfo, Scene};
use crate::target::RenderTarget;
use std::sync::{Arc, Mutex};

/// Bytes a row takes in the copy (rows are padded to 256 bytes).
fn padded_row(width: u32) -> u32 {
    (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

/// A picture on its way back from the GPU.
pub struct PendingImage {
    width: u32,
    height: u32,
    buffer: wgpu::Buffer,
    mapped: Arc<Mutex<Option<Result<(), String>>>>,
}

impl PendingImage {
    /// Renders `scene` into a fresh `width x height` target (what `texel
    /// render` makes for the same state, size and time) and starts reading it back.
    pub fn render(
        gpu: &GpuContext,
        scene: &mut dyn Scene,
        (width, height): (u32, u32),
        frame: FrameInfo,
    ) -> Result<Self, RenderError> {
        let target = RenderTarget::new(gpu, width, height, None)?;
        let (width, height) = target.size();
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_render::readback::encoder") });
        scene.render(gpu, &mut encoder, &target, frame);
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("texel_render::readback::buffer"),
            size: u64::from(padded_row(width)) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            target.color_texture().as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row(width)),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        gpu.queue.submit([encoder.finish()]);
        let mapped = Arc::new(Mutex::new(None));
        let signal = mapped.clone();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |result| {
            if let Ok(mut slot) = signal.lock() {
                *slot = Some(result.map_err(|e| e.to_string()));
            }
        });
        Ok(Self { width, height, buffer, mapped })
    }

    /// The picture once the GPU has delivered it (`None` until then).
    /// Natively this polls the device; on the web the browser does.
    pub fn try_take(&self, gpu: &GpuContext) -> Option<Result<texel_core::RgbaImage, RenderError>> {
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        let state = self.mapped.lock().ok()?.take()?;
        Some(state.map_err(RenderError::Readback).and_then(|()| self.read_mapped()))
    }

    fn read_mapped(&self) -> Result<texel_core::RgbaImage, RenderError> {
        let unpadded = (self.width * 4) as usize;
        let mut pixels = Vec::with_capacity(unpadded * self.height as usize);
        {
            let data = self.buffer.slice(..).get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
            for row in data.chunks_exact(padded_row(self.width) as usize) {
                pixels.extend_from_slice(&row[..unpadded]);
            }
        }
        self.buffer.unmap();
        Ok(texel_core::RgbaImage::from_pixels(self.width, self.height, pixels)?)
    }

    /// Waits for the picture (the CLI and tests).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(&self, gpu: &GpuContext) -> Result<texel_core::RgbaImage, RenderError> {
        loop {
            if let Some(image) = self.try_take(gpu) {
                return image;
            }
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        }
    }
}
