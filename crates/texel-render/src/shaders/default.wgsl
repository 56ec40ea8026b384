// The book's Default.hlsl of chapter 9 (Crate, TexWaves, TexColumns), in WGSL:
// one lit, textured object with its texture and material transforms.
// Prepended with shaders/lighting.wgsl and shaders/sampling.wgsl.

@group(0) @binding(0) var<uniform> pass_data: Pass;
@group(1) @binding(0) var<uniform> object: Object;
@group(1) @binding(1) var<uniform> material: Material;
@group(2) @binding(0) var diffuse_map: texture_2d<f32>;
@group(2) @binding(1) var diffuse_sampler: sampler;
@group(2) @binding(2) var<uniform> sampling: SamplingParams;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) uv: vec2<f32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) mesh_uv: vec2<f32>,
}

@vertex
fn vs_main(vin: VertexIn) -> VertexOut {
    var out: VertexOut;
    let world_position = object.world_from_object * vec4<f32>(vin.position, 1.0);
    out.world_position = world_position.xyz;
    // Assumes uniform scaling, as the book does; otherwise use the inverse-transpose.
    out.world_normal = (object.world_from_object * vec4<f32>(vin.normal, 0.0)).xyz;
    out.clip_position = pass_data.clip_from_world * world_position;
    // texC = (uv, 0, 1) * gTexTransform * gMatTransform (row vectors in HLSL,
    // so column-vector WGSL applies the matrices in the opposite order).
    let tex = material.mat_transform * object.tex_transform * vec4<f32>(vin.uv, 0.0, 1.0);
    out.uv = tex.xy;
    out.mesh_uv = vin.uv;
    return out;
}

struct Shaded {
    sample: vec4<f32>,
    normal: vec3<f32>,
    lit: vec4<f32>,
}

fn shade(pin: VertexOut) -> Shaded {
    let sample = d3d12_sample(pin.uv);
    let diffuse_albedo = sample * material.diffuse_albedo;
    let normal = normalize(pin.world_normal);
    let to_eye = normalize(pass_data.eye_position - pin.world_position);
    let ambient = pass_data.ambient_light * diffuse_albedo;
    let shininess = 1.0 - material.roughness;
    let direct = compute_lighting(pass_data, normal, to_eye, diffuse_albedo, material.fresnel_r0, shininess);
    // The book takes alpha from the diffuse albedo.
    return Shaded(sample, normal, vec4<f32>(ambient.rgb + direct, diffuse_albedo.a));
}

@fragment
fn fs_main(pin: VertexOut) -> @location(0) vec4<f32> {
    return to_target(pass_data, shade(pin).lit);
}

// The texel inspector's pass: the same shading, written as words.
@fragment
fn fs_inspect(pin: VertexOut) -> @location(0) vec4<u32> {
    let ddx = dpdx(pin.uv);
    let ddy = dpdy(pin.uv);
    let shaded = shade(pin);
    let mode = u32(pass_data.output.y);
    return inspect_words(mode, object.ids, pin.mesh_uv, pin.uv, ddx, ddy, shaded.sample, shaded.normal,
                         pin.world_position, shaded.lit);
}
