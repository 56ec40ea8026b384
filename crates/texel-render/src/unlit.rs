//! What the unlit sampler-lab scenes share: a pipeline for a scene shader
//! that draws without vertex buffers, and the background.

use crate::context::GpuContext;
use crate::gpu;

/// A pipeline of `module`'s `vertex_entry` / `fs_main` into the scene target.
pub fn pipeline(
    gpu: &GpuContext,
    label: &str,
    module: &wgpu::ShaderModule,
    layouts: &[&wgpu::BindGroupLayout],
    vertex_entry: &str,
    depth_test: bool,
) -> wgpu::RenderPipeline {
    pipeline_with(gpu, label, module, layouts, [vertex_entry, "fs_main"], depth_test)
}

/// The texel inspector's pipeline: `vertex_entry` / `fs_inspect` into the
/// inspection pass's `Rgba32Uint` target (`crate::inspect_pass`).
pub fn inspect_pipeline(
    gpu: &GpuContext,
    label: &str,
    module: &wgpu::ShaderModule,
    layouts: &[&wgpu::BindGroupLayout],
    vertex_entry: &str,
    depth_test: bool,
) -> wgpu::RenderPipeline {
    pipeline_into(gpu, label, module, layouts, [vertex_entry, "fs_inspect"], depth_test, gpu::INSPECT_FORMAT)
}

/// A pipeline of `module`'s `[vertex, fragment]` entry points into the scene target.
pub fn pipeline_with(
    gpu: &GpuContext,
    label: &str,
    module: &wgpu::ShaderModule,
    layouts: &[&wgpu::BindGroupLayout],
    entries: [&str; 2],
    depth_test: bool,
) -> wgpu::RenderPipeline {
    pipeline_into(gpu, label, module, layouts, entries, depth_test, gpu::COLOR_FORMAT)
}

fn pipeline_into(
    gpu: &GpuContext,
    label: &str,
    module: &wgpu::ShaderModule,
    layouts: &[&wgpu::BindGroupLayout],
    [vertex_entry, fragment_entry]: [&str; 2],
    depth_test: bool,
    color_format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let layout = gpu::pipeline_layout(gpu, &format!("{label}::layout"), layouts);
    let compare = if depth_test { wgpu::CompareFunction::Less } else { wgpu::CompareFunction::Always };
    gpu.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(vertex_entry),
            compilation_options: Default::default(),
            buffers: &[],
        },
        // No culling: the quads and the plane are seen from their front only anyway.
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(gpu::depth_state(compare, depth_test)),
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(fragment_entry),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: color_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// Background of the sampler-lab scenes: a neutral dark grey, so neither the
/// texture nor a white or black border colour blends into it.
pub fn lab_background() -> wgpu::Color {
    wgpu::Color { r: 0.02, g: 0.02, b: 0.025, a: 1.0 }
}
