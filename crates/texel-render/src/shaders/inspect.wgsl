// The texel inspector's words (see texel_render::inspect_pass). Prepended
// to every lit and sampled scene shader by texel_render::shaders.

// The value written where nothing is drawn is u32::MAX (the pass's clear).
// What the inspection pass writes for a pixel, four words at a time (mode
// = pass_data.output.y): the order texel_core::inspect::PixelData reads.
fn inspect_words(mode: u32, ids: vec4<u32>, mesh_uv: vec2<f32>, tex_c: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>,
                 sample: vec4<f32>, normal: vec3<f32>, position: vec3<f32>, lit: vec4<f32>) -> vec4<u32> {
    switch mode {
        case 0u: { return vec4<u32>(ids.x, ids.y, bitcast<u32>(mesh_uv.x), bitcast<u32>(mesh_uv.y)); }
        case 1u: { return bitcast<vec4<u32>>(vec4<f32>(tex_c, ddx)); }
        case 2u: { return vec4<u32>(bitcast<vec2<u32>>(ddy), 0u, 0u); }
        case 3u: { return bitcast<vec4<u32>>(sample); }
        case 4u: { return bitcast<vec4<u32>>(vec4<f32>(normal, position.x)); }
        case 5u: { return vec4<u32>(bitcast<vec2<u32>>(position.yz), 0u, 0u); }
        default: { return bitcast<vec4<u32>>(lit); }
    }
}
