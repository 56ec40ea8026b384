//! GPU time of a span of command encoding, from timestamp queries, read a
//! few frames late so the frame loop never waits for the GPU. Each span is
//! bracketed by two empty compute passes that write the timestamps (WebGPU
//! and Vulkan both allow pass timestamps; writes inside an encoder need a
//! native-only feature). Without `TIMESTAMP_QUERY` there is no timer and the
//! overlay says "not available".

use crate::context::GpuContext;
use std::sync::Arc;
use std::sync::atomic::{AtomicU8, Ordering};

/// Spans in flight at once: a frame's readback is read about this many frames later.
const SLOTS: usize = 4;
const FREE: u8 = 0;
const ENCODED: u8 = 1;
const MAPPING: u8 = 2;
const READY: u8 = 3;
const FAILED: u8 = 4;

struct Slot {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    state: Arc<AtomicU8>,
}

/// A started span: pass it back to [`GpuTimer::end`].
#[derive(Debug)]
pub struct Span(usize);

pub struct GpuTimer {
    slots: Vec<Slot>,
    /// Nanoseconds per timestamp tick.
    period: f64,
    /// The latest span's GPU time, in ms.
    latest_ms: Option<f64>,
}

impl GpuTimer {
    /// A timer, where the device has timestamp queries.
    pub fn new(gpu: &GpuContext, label: &str) -> Option<Self> {
        if !gpu.device.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
            return None;
        }
        let slots = (0..SLOTS)
            .map(|i| Slot {
                queries: gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some(&format!("{label}::gpu_timer::queries{i}")),
                    ty: wgpu::QueryType::Timestamp,
                    count: 2,
                }),
                resolve: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(&format!("{label}::gpu_timer::resolve{i}")),
                    size: 2 * wgpu::QUERY_SIZE as u64,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                }),
                readback: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(&format!("{label}::gpu_timer::readback{i}")),
                    size: 2 * wgpu::QUERY_SIZE as u64,
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
                state: Arc::new(AtomicU8::new(FREE)),
            })
            .collect();
        Some(Self { slots, period: f64::from(gpu.queue.get_timestamp_period()), latest_ms: None })
    }

    fn stamp(encoder: &mut wgpu::CommandEncoder, queries: &wgpu::QuerySet, index: u32) {
        encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("texel_render::gpu_timer::stamp"),
            timestamp_writes: Some(wgpu::ComputePassTimestampWrites {
                query_set: queries,
                beginning_of_pass_write_index: Some(index),
                end_of_pass_write_index: None,
            }),
        });
    }

    /// Starts a span (none while every slot waits for its readback).
    pub fn begin(&mut self, encoder: &mut wgpu::CommandEncoder) -> Option<Span> {
        let index = self.slots.iter().position(|slot| slot.state.load(Ordering::Acquire) == FREE)?;
        let slot = &self.slots[index];
        slot.state.store(ENCODED, Ordering::Release);
        Self::stamp(encoder, &slot.queries, 0);
        Some(Span(index))
    }

    /// Ends a span and records its resolve; call [`Self::submitted`] after the submit.
    pub fn end(&mut self, encoder: &mut wgpu::CommandEncoder, span: &Span) {
        let slot = &self.slots[span.0];
        Self::stamp(encoder, &slot.queries, 1);
        encoder.resolve_query_set(&slot.queries, 0..2, &slot.resolve, 0);
        encoder.copy_buffer_to_buffer(&slot.resolve, 0, &slot.readback, 0, 2 * wgpu::QUERY_SIZE as u64);
    }

    /// The span's commands are submitted: start reading its timestamps back.
    pub fn submitted(&mut self, span: Span) {
        let slot = &self.slots[span.0];
        slot.state.store(MAPPING, Ordering::Release);
        let state = slot.state.clone();
        slot.readback.slice(..).map_async(wgpu::MapMode::Read, move |result| {
            state.store(if result.is_ok() { READY } else { FAILED }, Ordering::Release);
        });
    }

    /// Reads whatever spans have come back; returns the latest GPU time in ms.
    pub fn poll(&mut self, gpu: &GpuContext) -> Option<f64> {
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        for slot in &self.slots {
            match slot.state.load(Ordering::Acquire) {
                READY => {
                    let ticks = slot.readback.slice(..).get_mapped_range().ok().map(|data| {
                        let tick = |at: usize| {
                            data.get(at..at + 8)
                                .and_then(|bytes| <[u8; 8]>::try_from(bytes).ok())
                                .map_or(0, u64::from_le_bytes)
                        };
                        (tick(0), tick(8))
                    });
                    slot.readback.unmap();
                    if let Some((start, end)) = ticks.filter(|(start, end)| end >= start && *start > 0) {
                        self.latest_ms = Some((end - start) as f64 * self.period / 1e6);
                    }
                    slot.state.store(FREE, Ordering::Release);
                }
                FAILED => slot.state.store(FREE, Ordering::Release),
                _ => {}
            }
        }
        self.latest_ms
    }

    /// Waits for every span in flight (the bench and tests).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(&mut self, gpu: &GpuContext) -> Option<f64> {
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        self.poll(gpu)
    }
}
