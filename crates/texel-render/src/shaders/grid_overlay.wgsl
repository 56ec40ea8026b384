// The grid's texture-coordinate rule drawn on the grid: its edges as lines,
// coloured by the vertices' (u, v) = (j / (n - 1), i / (m - 1)): red grows
// with u, green with v. Prepended with shaders/lighting.wgsl (for Pass).

@group(0) @binding(0) var<uniform> pass_data: Pass;

struct GridVertexIn {
    @location(0) position: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

struct GridVertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_grid(vin: GridVertexIn) -> GridVertexOut {
    var out: GridVertexOut;
    out.clip_position = pass_data.clip_from_world * vec4<f32>(vin.position, 1.0);
    out.uv = vin.uv;
    return out;
}

@fragment
fn fs_grid(pin: GridVertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(clamp(pin.uv.x, 0.0, 1.0), clamp(pin.uv.y, 0.0, 1.0), 0.15, 1.0);
}
