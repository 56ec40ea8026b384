// D3D12 sampling on every backend (docs/ARCHITECTURE.md, "Sampler semantics"). A scene shader that
// includes this declares, in its texture group:
//   diffuse_map: texture_2d<f32>, diffuse_sampler: sampler,
//   sampling: SamplingParams (a uniform)
// and calls d3d12_sample (HLSL Sample), d3d12_sample_level (SampleLevel) or
// d3d12_sample_grad (SampleGrad). The Rust side (texel_core::sampler_plan)
// decides what the wgpu sampler does and what is done here:
// - hardware path: the sampler filters; MIRROR_ONCE is |u| through a CLAMP
//   sampler; MipLODBias is passed as the shader bias (WebGPU samplers have none).
// - manual path (BORDER on U or V): the reference sampler by hand: the LOD
//   from the derivatives, the mip levels, and each tap addressed and read
//   with textureLoad; out-of-range taps take the border colour.

struct SamplingParams {
    // Linear RGBA, never sRGB-decoded (D3D12's rule).
    border_color: vec4<f32>,
    // x: AddressU, y: AddressV (D3D12_TEXTURE_ADDRESS_MODE, 1-5),
    // z: path (0 hardware, 1 manual), w: filter bits (see FILTER_*).
    modes: vec4<u32>,
    // x: MipLODBias, y: MinLOD, z: MaxLOD, w: MaxAnisotropy (1: isotropic).
    lod: vec4<f32>,
    // xy: level 0 size in texels, z: mip level count.
    texture_size: vec4<f32>,
}

const ADDRESS_WRAP: u32 = 1u;
const ADDRESS_MIRROR: u32 = 2u;
const ADDRESS_CLAMP: u32 = 3u;
const ADDRESS_BORDER: u32 = 4u;
const ADDRESS_MIRROR_ONCE: u32 = 5u;
const PATH_MANUAL: u32 = 1u;
const FILTER_MIN_LINEAR: u32 = 1u;
const FILTER_MAG_LINEAR: u32 = 2u;
const FILTER_MIP_LINEAR: u32 = 4u;
const FILTER_ANISOTROPIC: u32 = 8u;
// Texel coordinates are kept within +-2^23 so they stay exact in f32 and i32.
const MAX_TEXEL_COORDINATE: f32 = 8388608.0;
// f32 rounding of major^2 / |det| (a few ulps at ratio 1, where it matters).
const ANISOTROPY_RATIO_SLACK: f32 = 1e-4;

// One tap's texel along an axis of `size` texels, or -1 for the border colour.
fn d3d12_address(t: i32, size: i32, mode: u32) -> i32 {
    switch mode {
        case ADDRESS_WRAP: {
            return ((t % size) + size) % size;
        }
        case ADDRESS_MIRROR: {
            let period = 2 * size;
            let m = ((t % period) + period) % period;
            return select(period - 1 - m, m, m < size);
        }
        case ADDRESS_CLAMP: {
            return clamp(t, 0, size - 1);
        }
        case ADDRESS_MIRROR_ONCE: {
            return clamp(select(t, -1 - t, t < 0), 0, size - 1);
        }
        default: {
            return select(-1, t, t >= 0 && t < size);
        }
    }
}

fn d3d12_fetch(level: i32, size: vec2<i32>, t: vec2<i32>) -> vec4<f32> {
    let x = d3d12_address(t.x, size.x, sampling.modes.x);
    let y = d3d12_address(t.y, size.y, sampling.modes.y);
    if x < 0 || y < 0 {
        return sampling.border_color;
    }
    return textureLoad(diffuse_map, vec2<i32>(x, y), level);
}

// Point: t = floor(u N). Linear: s = u N - 0.5, taps floor(s) and floor(s) + 1.
fn d3d12_filter_level(level: i32, uv: vec2<f32>, linear: bool) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(diffuse_map, level));
    let limit = vec2<f32>(MAX_TEXEL_COORDINATE);
    let scaled = clamp(uv * vec2<f32>(size), -limit, limit);
    if !linear {
        return d3d12_fetch(level, size, vec2<i32>(floor(scaled)));
    }
    let s = scaled - 0.5;
    let t0 = vec2<i32>(floor(s));
    let w = s - floor(s);
    let top = mix(d3d12_fetch(level, size, t0), d3d12_fetch(level, size, t0 + vec2<i32>(1, 0)), w.x);
    let bottom = mix(d3d12_fetch(level, size, t0 + vec2<i32>(0, 1)), d3d12_fetch(level, size, t0 + vec2<i32>(1, 1)), w.x);
    return mix(top, bottom, w.y);
}

// What the LOD computation found: the LOD before bias and clamps, the
// anisotropy ratio and the major axis in uv (zero when isotropic).
struct D3d12Footprint {
    lod: f32,
    ratio: f32,
    axis: vec2<f32>,
}

// LOD = log2(max(|dX|, |dY|)) in level-0 texels; anisotropic: ratio =
// min(major^2 / |det|, MaxAnisotropy), LOD = log2(major / ratio).
fn d3d12_footprint(ddx: vec2<f32>, ddy: vec2<f32>) -> D3d12Footprint {
    let size = sampling.texture_size.xy;
    let dx = ddx * size;
    let dy = ddy * size;
    let len_x = length(dx);
    let len_y = length(dy);
    let major = max(len_x, len_y);
    var ratio = 1.0;
    var axis = vec2<f32>(0.0);
    if (sampling.modes.w & FILTER_ANISOTROPIC) != 0u && major > 0.0 {
        let cap = sampling.lod.w;
        let det = abs(dx.x * dy.y - dx.y * dy.x);
        ratio = select(min(major * major / det, cap), cap, det == 0.0);
        ratio = max(ratio, 1.0);
        if ratio > 1.0 {
            axis = select(ddy, ddx, len_x >= len_y);
        }
    }
    // log2(0) is -inf: any value this low magnifies, as -inf does.
    return D3d12Footprint(log2(max(major / ratio, 1e-30)), ratio, axis);
}

// L = max(min(LOD + MipLODBias, MaxLOD), MinLOD): MinLOD wins when above MaxLOD.
fn d3d12_clamp_lod(lod: f32) -> f32 {
    return max(min(lod + sampling.lod.x, sampling.lod.z), sampling.lod.y);
}

fn d3d12_manual(uv: vec2<f32>, footprint: D3d12Footprint) -> vec4<f32> {
    let l = d3d12_clamp_lod(footprint.lod);
    let bits = sampling.modes.w;
    let magnified = l <= 0.0;
    let linear = select((bits & FILTER_MIN_LINEAR) != 0u, (bits & FILTER_MAG_LINEAR) != 0u, magnified);
    let last = i32(sampling.texture_size.z) - 1;
    // Mip point: floor(L + 0.5); mip linear: floor(L) and floor(L) + 1 by frac(L).
    var first = 0;
    var level_count = 1;
    var blend = 0.0;
    if !magnified {
        if (bits & FILTER_MIP_LINEAR) != 0u {
            let whole = floor(l);
            first = min(i32(whole), last);
            blend = l - whole;
            if first < last && blend > 0.0 {
                level_count = 2;
            }
        } else {
            first = min(i32(floor(l + 0.5)), last);
        }
    }
    // ceil(ratio) taps; the slack keeps an isotropic footprint whose f32
    // ratio comes out as 1.0000001 at one tap, as the reference's f64 does.
    let steps = max(i32(ceil(footprint.ratio - ANISOTROPY_RATIO_SLACK)), 1);
    var sum = vec4<f32>(0.0);
    // One loop over steps x levels, so the filtering code exists once
    // (software rasterisers compile a shader copy per sampler state).
    for (var i = 0; i < steps * level_count; i++) {
        let step = i / level_count;
        let k = i % level_count;
        let offset = (f32(step) + 0.5) / f32(steps) - 0.5;
        var weight = 1.0;
        if level_count == 2 {
            weight = select(1.0 - blend, blend, k == 1);
        }
        sum += weight * d3d12_filter_level(first + k, uv + offset * footprint.axis, linear);
    }
    return sum / f32(steps);
}

// MIRROR_ONCE on the hardware path: |coordinate| through a CLAMP sampler.
fn d3d12_mirror_once_sign(uv: vec2<f32>) -> vec2<f32> {
    let fold = vec2<bool>(sampling.modes.x == ADDRESS_MIRROR_ONCE, sampling.modes.y == ADDRESS_MIRROR_ONCE);
    return select(vec2<f32>(1.0), select(vec2<f32>(1.0), vec2<f32>(-1.0), uv < vec2<f32>(0.0)), fold);
}

// The hardware path of SampleGrad: MIRROR_ONCE folded; a bias b scales the
// footprint by 2^b, since log2(2^b |d|) = LOD + b.
fn d3d12_hardware_grad(uv: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>) -> vec4<f32> {
    let sign = d3d12_mirror_once_sign(uv);
    let scale = exp2(sampling.lod.x);
    return textureSampleGrad(diffuse_map, diffuse_sampler, uv * sign, ddx * sign * scale, ddy * sign * scale);
}

// The hardware path of SampleLevel: MIRROR_ONCE folded, the bias added.
fn d3d12_hardware_level(uv: vec2<f32>, lod: f32) -> vec4<f32> {
    let sign = d3d12_mirror_once_sign(uv);
    return textureSampleLevel(diffuse_map, diffuse_sampler, uv * sign, lod + sampling.lod.x);
}

// HLSL SampleGrad(s, uv, ddx, ddy).
fn d3d12_sample_grad(uv: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>) -> vec4<f32> {
    if sampling.modes.z == PATH_MANUAL {
        return d3d12_manual(uv, d3d12_footprint(ddx, ddy));
    }
    return d3d12_hardware_grad(uv, ddx, ddy);
}

// Whether Sample needs the shader's own derivatives (BORDER's manual path,
// MIRROR_ONCE's fold); otherwise the hardware takes them (textureSampleBias).
// Callers keep textureSampleBias at their top level after this check:
// lavapipe (Mesa 22.3) aborted ("stack smashing detected") compiling the lit
// shaders when textureSampleBias sat inside the if, behind a helper function.
fn d3d12_needs_own_derivatives() -> bool {
    return sampling.modes.z == PATH_MANUAL || any(d3d12_mirror_once_sign(vec2<f32>(-1.0)) < vec2<f32>(0.0));
}

// HLSL Sample(s, uv): derivatives from the neighbouring pixels.
fn d3d12_sample(uv: vec2<f32>) -> vec4<f32> {
    let ddx = dpdx(uv);
    let ddy = dpdy(uv);
    if d3d12_needs_own_derivatives() {
        return d3d12_sample_grad(uv, ddx, ddy);
    }
    return textureSampleBias(diffuse_map, diffuse_sampler, uv, sampling.lod.x);
}

// HLSL SampleLevel(s, uv, lod).
fn d3d12_sample_level(uv: vec2<f32>, lod: f32) -> vec4<f32> {
    if sampling.modes.z == PATH_MANUAL {
        return d3d12_manual(uv, D3d12Footprint(lod, 1.0, vec2<f32>(0.0)));
    }
    return d3d12_hardware_level(uv, lod);
}

// The LOD the sample uses (after bias and clamps), for the LOD heat map.
fn d3d12_lod(ddx: vec2<f32>, ddy: vec2<f32>) -> f32 {
    return d3d12_clamp_lod(d3d12_footprint(ddx, ddy).lod);
}
