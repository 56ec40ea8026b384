// DDS viewer: one decoded surface (or the unfolded cube cross), drawn texel
// by texel with textureLoad (point sampling, no filtering), with a texel
// grid, channel toggles and a checkerboard behind alpha.

@group(0) @binding(0) var<uniform> view: View;
@group(0) @binding(1) var image: texture_2d<f32>;

struct View {
    // xy: the image in texels; zw: the target in pixels.
    sizes: vec4<f32>,
    // xy: the texel at the target's centre; z: pixels per texel; w: unused.
    placement: vec4<f32>,
    // R, G, B, A shown (1) or not (0).
    channels: vec4<u32>,
    // x: texel grid on (1).
    options: vec4<u32>,
}

// Grid lines appear once a texel is this many pixels wide.
const GRID_MIN_PIXELS: f32 = 6.0;
const BACKGROUND: vec3<f32> = vec3<f32>(0.02, 0.02, 0.025);

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

// The bytes are display-encoded (sRGB formats as stored, HDR already
// exposed and encoded); the target encodes linear to sRGB, so decode first.
fn to_linear(c: vec3<f32>) -> vec3<f32> {
    return select(pow((c + 0.055) / 1.055, vec3<f32>(2.4)), c / 12.92, c <= vec3<f32>(0.04045));
}

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let zoom = view.placement.z;
    let texel = view.placement.xy + (position.xy - 0.5 * view.sizes.zw) / zoom;
    if any(texel < vec2<f32>(0.0)) || any(texel >= view.sizes.xy) {
        return vec4<f32>(BACKGROUND, 1.0);
    }
    let stored = textureLoad(image, vec2<i32>(floor(texel)), 0);
    let on = vec4<f32>(view.channels);
    let colour_count = on.r + on.g + on.b;
    var rgb = stored.rgb * on.rgb;
    if colour_count == 0.0 && on.a > 0.0 {
        // Alpha alone: as grey.
        rgb = vec3<f32>(stored.a);
    } else if colour_count == 1.0 {
        // One channel alone: as grey, easier to read than a dark tint.
        rgb = vec3<f32>(dot(stored.rgb, on.rgb));
    }
    var colour = to_linear(rgb);
    if on.a > 0.0 && colour_count > 0.0 {
        // Alpha over a checkerboard of 8-pixel cells.
        let cell = vec2<u32>(position.xy / 8.0);
        let board = select(vec3<f32>(0.18), vec3<f32>(0.32), (cell.x + cell.y) % 2u == 0u);
        colour = mix(board, colour, stored.a);
    }
    if view.options.x == 1u && zoom >= GRID_MIN_PIXELS {
        let inside = fract(texel) * zoom;
        if min(inside.x, inside.y) < 1.0 {
            colour = mix(colour, vec3<f32>(0.5), 0.6);
        }
    }
    return vec4<f32>(colour, 1.0);
}
