// The book's LightingUtil.hlsl (Luna, chapter 8), in WGSL, plus the
// constant buffers every lit scene shares. Prepended to each lit scene's
// shader.wgsl by `texel_render::shaders`.
//
// Each struct mirrors one in `texel_render::uniforms` (sizes asserted there).

struct Light {
    strength: vec3<f32>,
    falloff_start: f32,
    direction: vec3<f32>,
    falloff_end: f32,
    position: vec3<f32>,
    spot_power: f32,
}

struct Pass {
    clip_from_world: mat4x4<f32>,
    eye_position: vec3<f32>,
    time: f32,
    ambient_light: vec4<f32>,
    lights: array<Light, 3>,
    // x: 1 as the book (UNORM back buffer), 0 sRGB-correct; yzw unused.
    output: vec4<f32>,
}

// The sRGB decoding curve (IEC 61966-2-1), per channel.
fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let v = saturate(c);
    let low = v / 12.92;
    let high = pow((v + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, v <= vec3<f32>(0.04045));
}

// What a pixel shader returns to the scene target. The target is always an
// _SRGB format, which encodes what is written. sRGB-correct: the shader
// lit in linear light, so the encoding is what it needs. As the book: the
// book's back buffer is R8G8B8A8_UNORM and shows the shader's value as the
// stored byte, so write the value whose encoding is that byte.
fn to_target(pass_data: Pass, colour: vec4<f32>) -> vec4<f32> {
    if pass_data.output.x > 0.5 {
        return vec4<f32>(srgb_to_linear(colour.rgb), colour.a);
    }
    return colour;
}

struct Object {
    world_from_object: mat4x4<f32>,
    tex_transform: mat4x4<f32>,
    // x: the render item's index, y: its material's.
    ids: vec4<u32>,
}


struct Material {
    diffuse_albedo: vec4<f32>,
    fresnel_r0: vec3<f32>,
    roughness: f32,
    mat_transform: mat4x4<f32>,
}

// Schlick's approximation of the Fresnel reflectance.
fn schlick_fresnel(r0: vec3<f32>, normal: vec3<f32>, light_vec: vec3<f32>) -> vec3<f32> {
    let cos_incident_angle = saturate(dot(normal, light_vec));
    let f0 = 1.0 - cos_incident_angle;
    return r0 + (1.0 - r0) * (f0 * f0 * f0 * f0 * f0);
}

fn blinn_phong(light_strength: vec3<f32>, light_vec: vec3<f32>, normal: vec3<f32>, to_eye: vec3<f32>,
               diffuse_albedo: vec4<f32>, fresnel_r0: vec3<f32>, shininess: f32) -> vec3<f32> {
    let m = shininess * 256.0;
    let half_vec = normalize(to_eye + light_vec);
    let roughness_factor = (m + 8.0) * pow(max(dot(half_vec, normal), 0.0), m) / 8.0;
    let fresnel_factor = schlick_fresnel(fresnel_r0, half_vec, light_vec);
    var spec_albedo = fresnel_factor * roughness_factor;
    // The book scales specular down to keep it in [0, 1] for LDR rendering.
    spec_albedo = spec_albedo / (spec_albedo + 1.0);
    return (diffuse_albedo.rgb + spec_albedo) * light_strength;
}

fn compute_directional_light(light: Light, normal: vec3<f32>, to_eye: vec3<f32>,
                             diffuse_albedo: vec4<f32>, fresnel_r0: vec3<f32>, shininess: f32) -> vec3<f32> {
    let light_vec = -light.direction;
    let n_dot_l = max(dot(light_vec, normal), 0.0);
    let light_strength = light.strength * n_dot_l;
    return blinn_phong(light_strength, light_vec, normal, to_eye, diffuse_albedo, fresnel_r0, shininess);
}

// ComputeLighting with NUM_DIR_LIGHTS = 3 and no point or spot lights.
fn compute_lighting(pass_data: Pass, normal: vec3<f32>, to_eye: vec3<f32>,
                    diffuse_albedo: vec4<f32>, fresnel_r0: vec3<f32>, shininess: f32) -> vec3<f32> {
    var result = vec3<f32>(0.0);
    for (var i = 0u; i < 3u; i = i + 1u) {
        result = result + compute_directional_light(pass_data.lights[i], normal, to_eye, diffuse_albedo, fresnel_r0, shininess);
    }
    return result;
}
