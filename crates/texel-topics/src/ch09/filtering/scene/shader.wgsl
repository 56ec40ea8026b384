// Filtering: a long ground plane receding to the horizon (minification,
// mip selection, anisotropy) and a close-up of a small texture in the corner
// (magnification), both through the sampler panel's D3D12 sampler.
// Prepended with shaders/sampling.wgsl.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(0) var diffuse_map: texture_2d<f32>;
@group(1) @binding(1) var diffuse_sampler: sampler;
@group(1) @binding(2) var<uniform> sampling: SamplingParams;

struct Frame {
    clip_from_world: mat4x4<f32>,
    // x: the plane's half side in world units, y: texture copies across its side.
    plane: vec4<f32>,
    // The close-up quad in clip space: x0, y0 (top-left), x1, y1.
    rect: vec4<f32>,
    // x: LOD heat map on (1) or off (0); y: the inspection pass's words (mode).
    options: vec4<u32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    // 0 the ground plane, 1 the close-up (the inspector's object).
    @location(1) @interpolate(flat) object: u32,
    @location(2) world: vec3<f32>,
}

fn corner(index: u32) -> vec2<f32> {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(0.0, 1.0),
        vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    return corners[index];
}

@vertex
fn vs_plane(@builtin(vertex_index) index: u32) -> VertexOut {
    let c = corner(index);
    let half_side = frame.plane.x;
    // The plane y = 0, x and z in [-half_side, half_side]; v grows towards -z.
    let world = vec3<f32>((c.x * 2.0 - 1.0) * half_side, 0.0, (1.0 - c.y * 2.0) * half_side);
    var out: VertexOut;
    out.clip_position = frame.clip_from_world * vec4<f32>(world, 1.0);
    out.uv = c * frame.plane.y;
    out.object = 0u;
    out.world = world;
    return out;
}

@vertex
fn vs_close_up(@builtin(vertex_index) index: u32) -> VertexOut {
    let c = corner(index);
    var out: VertexOut;
    out.clip_position = vec4<f32>(mix(frame.rect.xy, frame.rect.zw, c), 0.0, 1.0);
    out.uv = c;
    out.object = 1u;
    out.world = vec3<f32>(c, 0.0);
    return out;
}

// The coloured-mip texture's level colours (texel_core::lab::MIP_COLOURS,
// in linear light), so the heat map and that texture agree.
fn level_colour(level: i32) -> vec3<f32> {
    var colours = array<vec3<f32>, 8>(
        vec3<f32>(0.791, 0.021, 0.021), vec3<f32>(0.913, 0.305, 0.013), vec3<f32>(0.871, 0.791, 0.021),
        vec3<f32>(0.045, 0.578, 0.045), vec3<f32>(0.021, 0.644, 0.716), vec3<f32>(0.021, 0.080, 0.791),
        vec3<f32>(0.352, 0.045, 0.716), vec3<f32>(0.352, 0.352, 0.352),
    );
    return colours[clamp(level, 0, 7)];
}

// Magnified pixels (L <= 0) are white; minified ones blend the colours of
// the two levels around L, as MIP_LINEAR would.
fn heat(l: f32) -> vec3<f32> {
    if l <= 0.0 {
        return vec3<f32>(1.0);
    }
    let whole = floor(l);
    return mix(level_colour(i32(whole)), level_colour(i32(whole) + 1), l - whole);
}

fn shown(pin: VertexOut, color: vec4<f32>) -> vec4<f32> {
    if frame.options.x == 1u {
        let l = d3d12_lod(dpdx(pin.uv), dpdy(pin.uv));
        let luminance = dot(color.rgb, vec3<f32>(0.2126, 0.7152, 0.0722));
        return vec4<f32>(heat(l) * (0.35 + 0.65 * luminance), 1.0);
    }
    return vec4<f32>(color.rgb, 1.0);
}

@fragment
fn fs_main(pin: VertexOut) -> @location(0) vec4<f32> {
    return shown(pin, d3d12_sample(pin.uv));
}

// The texel inspector's pass (texel_render::inspect_pass).
@fragment
fn fs_inspect(pin: VertexOut) -> @location(0) vec4<u32> {
    let ddx = dpdx(pin.uv);
    let ddy = dpdy(pin.uv);
    let color = d3d12_sample(pin.uv);
    let normal = select(vec3<f32>(0.0, 0.0, -1.0), vec3<f32>(0.0, 1.0, 0.0), pin.object == 0u);
    return inspect_words(frame.options.y, vec4<u32>(pin.object, pin.object, 0u, 0u), pin.uv, pin.uv, ddx, ddy,
                         color, normal, pin.world, shown(pin, color));
}
