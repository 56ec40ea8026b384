// Texture coordinates: one textured triangle whose vertices carry (u, v) and
// a clip-space w, interpolated perspective-correct (as the rasterizer does
// every attribute) or affine in screen space; the u and v axes drawn on the
// texture; then the vertex and probe markers over everything.
// Prepended with shaders/sampling.wgsl.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(0) var diffuse_map: texture_2d<f32>;
@group(1) @binding(1) var diffuse_sampler: sampler;
@group(1) @binding(2) var<uniform> sampling: SamplingParams;

struct Frame {
    // Per vertex: xy position in 0..1 (top-left origin), z its w, w unused.
    positions: array<vec4<f32>, 3>,
    // Per vertex: xy its (u, v).
    uvs: array<vec4<f32>, 3>,
    // xy: the probe point in 0..1; z: target width, w: target height.
    point: vec4<f32>,
    // x: perspective-correct (1) or affine (0); y: draw the u and v axes;
    // z: the inspection pass's words (mode).
    options: vec4<u32>,
    // After the clip position: the identity, or the inspection pass's zoom onto one pixel.
    zoom: mat4x4<f32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    // Perspective-correct (the GPU's default for every attribute).
    @location(0) uv: vec2<f32>,
    // uv * w and w, both perspective-correct: their ratio is the affine uv.
    @location(1) uv_w: vec2<f32>,
    @location(2) w: f32,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    let p = frame.positions[index];
    let ndc = vec2<f32>(p.x * 2.0 - 1.0, 1.0 - p.y * 2.0);
    let w = p.z;
    var out: VertexOut;
    out.clip_position = frame.zoom * vec4<f32>(ndc * w, 0.5 * w, w);
    out.uv = frame.uvs[index].xy;
    out.uv_w = frame.uvs[index].xy * w;
    out.w = w;
    return out;
}

const AXIS_HALF_WIDTH: f32 = 1.5;

fn interpolated_uv(pin: VertexOut) -> vec2<f32> {
    if frame.options.x == 0u {
        return pin.uv_w / pin.w;
    }
    return pin.uv;
}

@fragment
fn fs_main(pin: VertexOut) -> @location(0) vec4<f32> {
    let uv = interpolated_uv(pin);
    return shown(uv, d3d12_sample(uv));
}

// The texel inspector's pass (texel_render::inspect_pass).
@fragment
fn fs_inspect(pin: VertexOut) -> @location(0) vec4<u32> {
    let uv = interpolated_uv(pin);
    let ddx = dpdx(uv);
    let ddy = dpdy(uv);
    let color = d3d12_sample(uv);
    return inspect_words(frame.options.z, vec4<u32>(0u), uv, uv, ddx, ddy, color, vec3<f32>(0.0, 0.0, -1.0),
                         vec3<f32>(pin.clip_position.xy, pin.w), shown(uv, color));
}

fn shown(uv: vec2<f32>, color: vec4<f32>) -> vec4<f32> {
    if frame.options.y == 1u {
        // The u axis along v = 0 (red) and the v axis along u = 0 (green), over [0, 1].
        let pixels = max(fwidth(uv), vec2<f32>(1e-6));
        let on_u_axis = abs(uv.y) / pixels.y < AXIS_HALF_WIDTH && uv.x >= 0.0 && uv.x <= 1.0;
        let on_v_axis = abs(uv.x) / pixels.x < AXIS_HALF_WIDTH && uv.y >= 0.0 && uv.y <= 1.0;
        if on_u_axis {
            return vec4<f32>(0.9, 0.05, 0.05, 1.0);
        }
        if on_v_axis {
            return vec4<f32>(0.05, 0.8, 0.05, 1.0);
        }
    }
    return vec4<f32>(color.rgb, 1.0);
}

// The markers: a full-screen triangle that draws rings around the three
// vertices (white) and the probe point (yellow) and discards everything else.
struct MarkerOut {
    @builtin(position) clip_position: vec4<f32>,
}

@vertex
fn vs_markers(@builtin(vertex_index) index: u32) -> MarkerOut {
    var corners = array<vec2<f32>, 3>(vec2<f32>(-1.0, -3.0), vec2<f32>(-1.0, 1.0), vec2<f32>(3.0, 1.0));
    var out: MarkerOut;
    out.clip_position = vec4<f32>(corners[index], 0.0, 1.0);
    return out;
}

const RING_INNER: f32 = 5.0;
const RING_OUTER: f32 = 8.0;

fn ring(pixel: vec2<f32>, at: vec2<f32>) -> bool {
    let d = distance(pixel, at * frame.point.zw);
    return d >= RING_INNER && d <= RING_OUTER;
}

@fragment
fn fs_markers(pin: MarkerOut) -> @location(0) vec4<f32> {
    let pixel = pin.clip_position.xy;
    var vertex = false;
    for (var i = 0; i < 3; i++) {
        vertex = vertex || ring(pixel, frame.positions[i].xy);
    }
    let point = ring(pixel, frame.point.xy);
    if !point && !vertex {
        discard;
    }
    // (Tint wants a return on every path, discard or not.)
    if point {
        return vec4<f32>(1.0, 0.85, 0.0, 1.0);
    }
    return vec4<f32>(1.0, 1.0, 1.0, 1.0);
}
