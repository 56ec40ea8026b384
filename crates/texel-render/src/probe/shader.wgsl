// The sampler probe: every pixel samples the texture once, at a texture
// coordinate computed from its position (exact, no interpolation), through
// shaders/sampling.wgsl, and writes the linear result to an Rgba32Float
// target. Tests compare it with the CPU reference; `texel sample --gpu`
// reads one pixel of it. Prepended with shaders/sampling.wgsl.

@group(0) @binding(0) var diffuse_map: texture_2d<f32>;
@group(0) @binding(1) var diffuse_sampler: sampler;
@group(0) @binding(2) var<uniform> sampling: SamplingParams;
@group(1) @binding(0) var<uniform> probe: Probe;

struct Probe {
    // uv = origin + pixel_centre * step, pixel_centre = (x + 0.5, y mod rows + 0.5)
    // with rows = mode.y, so every LOD block samples the same coordinates.
    origin: vec2<f32>,
    step: vec2<f32>,
    // SampleGrad's derivatives.
    ddx: vec2<f32>,
    ddy: vec2<f32>,
    // SampleLevel: the LOD of each block of `mode.y` rows.
    lods: vec4<f32>,
    // x: 0 Sample (derivatives from the pixel grid), 1 SampleLevel, 2 SampleGrad;
    // y: rows per LOD block.
    mode: vec4<u32>,
}

// SampleGrad (explicit_lod false) or SampleLevel (explicit_lod true) with the
// manual path's code once: this probe's single entry (software rasterisers
// compile a copy of every inlined call, per sampler state).
fn d3d12_sample_with(uv: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>, explicit_lod: bool, lod: f32) -> vec4<f32> {
    if sampling.modes.z == PATH_MANUAL {
        var footprint = D3d12Footprint(lod, 1.0, vec2<f32>(0.0));
        if !explicit_lod {
            footprint = d3d12_footprint(ddx, ddy);
        }
        return d3d12_manual(uv, footprint);
    }
    if explicit_lod {
        return d3d12_hardware_level(uv, lod);
    }
    return d3d12_hardware_grad(uv, ddx, ddy);
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    // One triangle that covers the whole target.
    let xy = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let rows = max(probe.mode.y, 1u);
    let row = u32(position.y);
    let local = vec2<f32>(position.x, f32(row % rows) + 0.5);
    let uv = probe.origin + local * probe.step;
    // Derivatives are taken here, in uniform control flow, for every mode;
    // one call into sampling.wgsl keeps one copy of its code in the shader.
    var ddx = dpdx(uv);
    var ddy = dpdy(uv);
    if probe.mode.x == 2u {
        ddx = probe.ddx;
        ddy = probe.ddy;
    }
    // Sample as the scenes run it (d3d12_sample, with its code once).
    if probe.mode.x == 0u && !d3d12_needs_own_derivatives() {
        return textureSampleBias(diffuse_map, diffuse_sampler, uv, sampling.lod.x);
    }
    let block = min(row / rows, 3u);
    return d3d12_sample_with(uv, ddx, ddy, probe.mode.x == 1u, probe.lods[block]);
}
