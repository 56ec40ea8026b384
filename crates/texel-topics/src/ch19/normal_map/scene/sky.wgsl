// The book's Sky.hlsl in WGSL: a sphere centred on the eye, its local
// position the cube map lookup vector, drawn at depth 1 (z = w) after the
// opaque items with LESS_EQUAL and no culling. Prepended with
// shaders/lighting.wgsl (Pass, to_target).

@group(0) @binding(0) var<uniform> pass_data: Pass;
@group(1) @binding(0) var sky_cube: texture_cube<f32>;
// The book samples gCubeMap with s2, linearWrap.
@group(1) @binding(1) var sky_sampler: sampler;

// The sky item's world matrix: XMMatrixScaling(5000, 5000, 5000).
const SKY_SCALE: f32 = 5000.0;

struct SkyOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) local: vec3<f32>,
}

@vertex
fn vs_sky(@location(0) position: vec3<f32>) -> SkyOut {
    var out: SkyOut;
    out.local = position;
    // Always centred on the camera.
    let world = position * SKY_SCALE + pass_data.eye_position;
    // z = w: the sky is always on the far plane.
    out.clip_position = (pass_data.clip_from_world * vec4<f32>(world, 1.0)).xyww;
    return out;
}

@fragment
fn fs_sky(pin: SkyOut) -> @location(0) vec4<f32> {
    return to_target(pass_data, textureSample(sky_cube, sky_sampler, pin.local));
}
