// Address modes: one textured quad per panel, unlit, its texture
// coordinates spanning an adjustable range (the book's figures use [-1, 2]).
// Prepended with shaders/sampling.wgsl.

@group(0) @binding(0) var<uniform> panel: Panel;
@group(1) @binding(0) var diffuse_map: texture_2d<f32>;
@group(1) @binding(1) var diffuse_sampler: sampler;
@group(1) @binding(2) var<uniform> sampling: SamplingParams;

struct Panel {
    // The quad in clip space: x0, y0 (top-left), x1, y1 (bottom-right).
    rect: vec4<f32>,
    // Texture coordinates at the top-left (xy) and bottom-right (zw) corners.
    uv_range: vec4<f32>,
    // x: outline the [0, 1] square (1) or not (0); y: the inspection pass's
    // words (mode); z: the quad's index (the inspector's object).
    options: vec4<u32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Two triangles, clockwise: (0,0) (1,0) (0,1) and (1,0) (1,1) (0,1).
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(0.0, 1.0),
        vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let corner = corners[index];
    var out: VertexOut;
    out.clip_position = vec4<f32>(mix(panel.rect.xy, panel.rect.zw, corner), 0.0, 1.0);
    out.uv = mix(panel.uv_range.xy, panel.uv_range.zw, corner);
    return out;
}

// Half-width of the [0, 1] outline, in pixels.
const OUTLINE_HALF_WIDTH: f32 = 1.0;
const OUTLINE_COLOR: vec3<f32> = vec3<f32>(1.0, 0.85, 0.0);

fn shown(pin: VertexOut, color: vec4<f32>) -> vec4<f32> {
    if panel.options.x == 1u {
        // Distance to the lines u, v = 0 and 1, in pixels, inside the square's span.
        let pixels = fwidth(pin.uv);
        let to_edge = min(abs(pin.uv), abs(pin.uv - 1.0)) / max(pixels, vec2<f32>(1e-6));
        let inside = all(pin.uv >= -pixels) && all(pin.uv <= 1.0 + pixels);
        if inside && min(to_edge.x, to_edge.y) < OUTLINE_HALF_WIDTH {
            return vec4<f32>(OUTLINE_COLOR, 1.0);
        }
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
    let quad = panel.options.z;
    return inspect_words(panel.options.y, vec4<u32>(quad, quad, 0u, 0u), pin.uv, pin.uv, ddx, ddy, color,
                         vec3<f32>(0.0, 0.0, -1.0), vec3<f32>(pin.uv, 0.0), shown(pin, color));
}
