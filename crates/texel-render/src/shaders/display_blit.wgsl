// Copies the sRGB scene target into a Unorm texture holding the same
// encoded bytes, for devices that cannot view sRGB as Unorm (WebGL2).
// egui samples user textures as gamma-encoded values.

@group(0) @binding(0) var scene_color: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    // One triangle that covers the screen.
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}

fn srgb_from_linear(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    // textureLoad decodes sRGB to linear; encode it back for the Unorm target.
    let linear = textureLoad(scene_color, vec2<i32>(position.xy), 0);
    return vec4<f32>(srgb_from_linear(saturate(linear.rgb)), linear.a);
}
