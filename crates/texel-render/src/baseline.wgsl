// The frame benchmark's baseline: one full-screen triangle that samples a
// texture through a plain hardware sampler, into the same target the
// scenes draw into. A scene's GPU time is reported as a ratio to this.

@group(0) @binding(0) var image: texture_2d<f32>;
@group(0) @binding(1) var image_sampler: sampler;

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VertexOut;
    out.position = vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
    // The texture tiled 4 x 4 across the target: minified at 1080p, as a scene's floor is.
    out.uv = vec2<f32>(corner.x, 1.0 - corner.y) * 4.0;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return textureSample(image, image_sampler, in.uv);
}
