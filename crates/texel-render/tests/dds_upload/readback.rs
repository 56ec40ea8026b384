//! Reading an uploaded DDS back from the GPU and comparing it with the
//! file: texel copies of every surface, and a compute shader's `textureLoad`
//! of a native BC upload (the GPU's own decode).

use texel_core::dds::{DdsFile, DecodedPixels};
use texel_render::GpuContext;
use texel_render::dds_upload::{UploadPath, UploadedDds, to_f16_bytes};
use wgpu::TextureFormat as F;
use wgpu::TextureViewDimension as V;

/// `depth` surfaces of `mip` from array layer or depth slice `z` on, read
/// back with rows of blocks tightly packed, at the block-aligned size. (A
/// volume's level is read in one copy: wgpu 30's GL backend reads only
/// slice 0 when a copy starts at z > 0.)
pub fn read_surface(gpu: &GpuContext, texture: &wgpu::Texture, mip: u32, z: u32, depth: u32) -> Vec<u8> {
    let format = texture.format();
    let (bw, bh) = format.block_dimensions();
    let block_bytes = format.block_copy_size(None).expect("a colour format");
    let size = texture.size().mip_level_size(mip, texture.dimension());
    let (blocks_wide, blocks_high) = (size.width.div_ceil(bw), size.height.div_ceil(bh));
    let row = blocks_wide * block_bytes;
    let padded = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texel_render::dds_upload::test_readback"),
        size: u64::from(padded * blocks_high * depth),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("texel_render::dds_upload::test_readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: mip,
            origin: wgpu::Origin3d { x: 0, y: 0, z },
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(blocks_high),
            },
        },
        wgpu::Extent3d { width: blocks_wide * bw, height: blocks_high * bh, depth_or_array_layers: depth },
    );
    gpu.queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None }).expect("poll");
    receiver.recv().expect("map callback").expect("map");
    let mapped = slice.get_mapped_range().expect("mapped range");
    let mut out = Vec::with_capacity((row * blocks_high * depth) as usize);
    for chunk in mapped.chunks_exact(padded as usize) {
        out.extend_from_slice(&chunk[..row as usize]);
    }
    out
}

/// Every surface of the upload against the file: stored bytes for native
/// paths, `decode` (RGBA8, or RGBA32F as f16) for the CPU path.
pub fn check_texels(gpu: &GpuContext, dds: &DdsFile, up: &UploadedDds, what: &str) {
    // wgpu 30's GL backend cannot copy compressed or cube-map textures to a
    // buffer ("Not implemented yet" in wgpu-hal's gles queue): nothing to read there.
    let gl = gpu.caps.backend == wgpu::Backend::Gl;
    if gl && (matches!(up.path, UploadPath::NativeBc { .. }) || matches!(up.dimension, V::Cube | V::CubeArray)) {
        println!("{what}: wgpu's GL backend cannot read this texture back; texels not compared");
        let errors = gpu.errors.take();
        assert!(errors.is_empty(), "{what}: the GPU reported errors: {errors:?}");
        return;
    }
    let volume = dds.is_volume();
    for element in 0..if volume { 1 } else { dds.array_size() } {
        for face in 0..dds.faces() {
            for mip in 0..dds.mip_levels() {
                let (_, _, depth) = dds.mip_size(mip);
                let slices = if volume { depth } else { 1 };
                let layer = element * dds.faces() + face;
                let where_ = format!("{what}: element {element} face {face} mip {mip}");
                // The whole level: one layer, or every slice of a volume's level.
                let read = read_surface(gpu, &up.texture, mip, if volume { 0 } else { layer }, slices);
                match &up.path {
                    UploadPath::NativeBc { .. } | UploadPath::Native { .. } => {
                        let stored = dds.surface_bytes(element, face, mip).expect("surface");
                        assert!(
                            read == stored,
                            "{where_}: the GPU holds other bytes than the file ({} vs {})",
                            read.len(),
                            stored.len()
                        );
                    }
                    UploadPath::CpuDecoded { .. } => {
                        let slice_len = read.len() / slices as usize;
                        for (slice, read) in read.chunks_exact(slice_len).enumerate() {
                            let decoded = dds.decode(element, face, mip, slice as u32).expect("decode");
                            let expected = match decoded.pixels {
                                DecodedPixels::Rgba8 { pixels, .. } => pixels,
                                DecodedPixels::RgbaF32 { pixels } => to_f16_bytes(&pixels),
                            };
                            assert!(
                                read == expected,
                                "{where_} slice {slice}: the CPU-decoded texels differ from decode()"
                            );
                        }
                    }
                }
            }
        }
    }
    let errors = gpu.errors.take();
    assert!(errors.is_empty(), "{what}: the GPU reported errors: {errors:?}");
}

/// What the shader sees: `textureLoad` of every texel of level `mip` of a
/// 2D texture, as floats (sRGB formats come back decoded to linear light).
fn load_texels(gpu: &GpuContext, texture: &wgpu::Texture, mip: u32) -> Vec<[f32; 4]> {
    const SHADER: &str = r"
        @group(0) @binding(0) var t: texture_2d<f32>;
        @group(0) @binding(1) var<storage, read_write> out: array<vec4<f32>>;
        @group(0) @binding(2) var<uniform> mip: vec4<u32>;
        @compute @workgroup_size(8, 8)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            let size = textureDimensions(t, mip.x);
            if (id.x < size.x && id.y < size.y) {
                out[id.y * size.x + id.x] = textureLoad(t, vec2<i32>(id.xy), i32(mip.x));
            }
        }";
    let size = texture.size().mip_level_size(mip, texture.dimension());
    let count = u64::from(size.width * size.height);
    let module = gpu.device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("texel_render::dds_upload::test_load"),
        source: wgpu::ShaderSource::Wgsl(SHADER.into()),
    });
    let pipeline = gpu.device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("texel_render::dds_upload::test_load"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let storage = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texel_render::dds_upload::test_load_out"),
        size: count * 16,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texel_render::dds_upload::test_load_readback"),
        size: count * 16,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let uniform = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texel_render::dds_upload::test_load_mip"),
        size: 16,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    gpu.queue.write_buffer(&uniform, 0, &[mip, 0, 0, 0].map(u32::to_le_bytes).concat());
    let view = texture.create_view(&wgpu::TextureViewDescriptor {
        label: Some("texel_render::dds_upload::test_load_view"),
        dimension: Some(wgpu::TextureViewDimension::D2),
        base_array_layer: 0,
        array_layer_count: Some(1),
        ..Default::default()
    });
    let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("texel_render::dds_upload::test_load"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) },
            wgpu::BindGroupEntry { binding: 1, resource: storage.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 2, resource: uniform.as_entire_binding() },
        ],
    });
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_render::dds_upload::test_load") });
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("texel_render::dds_upload::test_load"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(size.width.div_ceil(8), size.height.div_ceil(8), 1);
    }
    encoder.copy_buffer_to_buffer(&storage, 0, &readback, 0, count * 16);
    gpu.queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None }).expect("poll");
    receiver.recv().expect("map callback").expect("map");
    let mapped = slice.get_mapped_range().expect("mapped range");
    mapped
        .chunks_exact(16)
        .map(|t| {
            let f = |i: usize| f32::from_le_bytes([t[i], t[i + 1], t[i + 2], t[i + 3]]);
            [f(0), f(4), f(8), f(12)]
        })
        .collect()
}

/// The GPU's own BC decode of a native upload against `DdsFile::decode`
/// (bcdec), every mip of layer 0: BC7 and BC6H exact (BC7 in 8 bits, so
/// within half a step; BC6H to the f32 of the same half), BC1-5 within
/// 1/255 (DESIGN section 4); sRGB compared after encoding the GPU's linear
/// value back to a byte, with one more step of slack.
pub fn check_gpu_decode(gpu: &GpuContext, dds: &DdsFile, up: &UploadedDds, what: &str) {
    let UploadPath::NativeBc { format } = up.path else {
        return;
    };
    if gpu.device.limits().max_compute_invocations_per_workgroup == 0 {
        println!("{what}: no compute shaders on this device (WebGL2 limits); the GPU's decode is not compared");
        return;
    }
    let software = gpu.caps.device_type == wgpu::DeviceType::Cpu;
    let exact = matches!(format, F::Bc7RgbaUnorm | F::Bc7RgbaUnormSrgb | F::Bc6hRgbUfloat | F::Bc6hRgbFloat);
    let mut worst = 0.0f32;
    for mip in 0..dds.mip_levels() {
        let gpu_texels = load_texels(gpu, &up.texture, mip);
        let decoded = dds.decode(0, 0, mip, 0).expect("decode");
        let cpu: Vec<f32> = match decoded.pixels {
            DecodedPixels::Rgba8 { pixels, .. } => pixels.iter().map(|&b| f32::from(b)).collect(),
            DecodedPixels::RgbaF32 { pixels } => pixels,
        };
        for (i, (g, c)) in gpu_texels.iter().flatten().zip(&cpu).enumerate() {
            let channel = i % 4;
            let diff = if dds.is_float() {
                (g - c).abs() / c.abs().max(1.0)
            } else if format.is_srgb() && channel < 3 {
                f32::from(texel_core::image::srgb::linear_to_byte(*g).abs_diff(*c as u8))
            } else {
                (g * 255.0 - c).abs()
            };
            if diff > worst && std::env::var_os("TEXEL_DDS_DEBUG").is_some() {
                eprintln!("{what}: mip {mip} texel {} channel {channel}: GPU {g} CPU {c}", i / 4);
            }
            worst = worst.max(diff);
        }
    }
    // sRGB adds the GPU's own sRGB decode, which DESIGN section 4 allows
    // 1/255 of slack (lavapipe's and an H100's round differently).
    let limit = match (dds.is_float(), exact) {
        (true, _) => 1e-3,
        (false, true) => 0.5,
        (false, false) => 1.0,
    } + if format.is_srgb() { 1.0 } else { 0.0 }
        // lavapipe (Mesa 22.3.6) interpolates BC1-3 colour with a fast
        // approximation of the thirds: measured 2/255 from the exact value.
        + if software && matches!(format, F::Bc1RgbaUnorm | F::Bc1RgbaUnormSrgb | F::Bc2RgbaUnorm | F::Bc2RgbaUnormSrgb | F::Bc3RgbaUnorm | F::Bc3RgbaUnormSrgb) { 1.0 } else { 0.0 };
    println!("{what}: the GPU's decode differs from bcdec by at most {worst} (limit {limit})");
    let errors = gpu.errors.take();
    assert!(errors.is_empty(), "{what}: the GPU reported errors: {errors:?}");
    assert!(worst <= limit, "{what}: the GPU's decode differs from bcdec by {worst}, more than {limit}");
}
