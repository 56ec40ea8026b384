// The book's NormalMap demo's Default.hlsl (Luna, chapter 19) in WGSL: the
// vertex carries TangentU, the pixel shader builds the TBN basis by
// Gram-Schmidt, takes the normal from the normal map, and reflects the
// sky's cube map weighted by Fresnel and shininess. Plus the lecture's
// switches (on/off, strength, flip green, two-channel) and views, and the
// T, B, N lines. Prepended with shaders/lighting.wgsl and shaders/sampling.wgsl.
// texel_core::normal_map_scene does the same per texel on the CPU (the
// inspector's readout); keep the two in step.

// Mirrors texel_render::scenes::normal_map::NormalMapParams (size asserted there).
struct NormalMapParams {
    // x: normal mapping on (1) / off (0), y: flip green, z: two-channel, w: view (VIEW_*).
    flags: vec4<u32>,
    // x: strength, y: TBN line length (world units), z: cube-map reflection on (1) / off (0), w: unused.
    values: vec4<f32>,
}

const VIEW_LIT: u32 = 0u;
const VIEW_ALBEDO: u32 = 1u;
const VIEW_NORMAL_MAP: u32 = 2u;
const VIEW_TANGENT_NORMAL: u32 = 3u;
const VIEW_WORLD_NORMAL: u32 = 4u;

@group(0) @binding(0) var<uniform> pass_data: Pass;
@group(0) @binding(1) var<uniform> normal_params: NormalMapParams;
@group(1) @binding(0) var<uniform> object: Object;
@group(1) @binding(1) var<uniform> material: Material;
@group(2) @binding(0) var diffuse_map: texture_2d<f32>;
@group(2) @binding(1) var diffuse_sampler: sampler;
@group(2) @binding(2) var<uniform> sampling: SamplingParams;
// gNormalMap: a UNORM (not sRGB) texture, so the shader reads the stored values.
@group(3) @binding(0) var normal_map: texture_2d<f32>;
// gCubeMap, the sky, read with the book's s2 (linearWrap).
@group(3) @binding(1) var cube_map: texture_cube<f32>;
@group(3) @binding(2) var cube_sampler: sampler;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent_u: vec3<f32>,
    @location(3) uv: vec2<f32>,
}

struct VertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) world_tangent: vec3<f32>,
    @location(3) uv: vec2<f32>,
    @location(4) mesh_uv: vec2<f32>,
}

@vertex
fn vs_main(vin: VertexIn) -> VertexOut {
    var out: VertexOut;
    let world_position = object.world_from_object * vec4<f32>(vin.position, 1.0);
    out.world_position = world_position.xyz;
    // Assumes uniform scaling, as the book does; otherwise use the inverse-transpose.
    out.world_normal = (object.world_from_object * vec4<f32>(vin.normal, 0.0)).xyz;
    // TangentW = mul(TangentU, (float3x3)gWorld): a direction, so w = 0.
    out.world_tangent = (object.world_from_object * vec4<f32>(vin.tangent_u, 0.0)).xyz;
    out.clip_position = pass_data.clip_from_world * world_position;
    // texC = (uv, 0, 1) * gTexTransform * gMatTransform (row vectors in HLSL,
    // so column-vector WGSL applies the matrices in the opposite order).
    let tex = material.mat_transform * object.tex_transform * vec4<f32>(vin.uv, 0.0, 1.0);
    out.uv = tex.xy;
    out.mesh_uv = vin.uv;
    return out;
}

// The stored texel as the sampler returns it; read as two-channel (BC5) it
// is (r, g, 0, 1), as a BC5 texture returns: no blue, no alpha.
fn stored_normal_sample(raw: vec4<f32>) -> vec4<f32> {
    if normal_params.flags.z != 0u {
        return vec4<f32>(raw.rg, 0.0, 1.0);
    }
    return raw;
}

// normalT = 2 c - 1, then the lecture's switches in texel_core's order:
// flip green, two-channel z, strength on x and y, renormalise.
fn decode_tangent_normal(stored: vec4<f32>) -> vec3<f32> {
    var n = 2.0 * stored.rgb - 1.0;
    if normal_params.flags.y != 0u {
        // An OpenGL-convention map stores +y up the image; ours (DirectX) is +v, down.
        n.y = -n.y;
    }
    if normal_params.flags.z != 0u {
        // Clamped so filtering or rounding past the unit circle gives z = 0, not NaN.
        n.z = sqrt(max(1.0 - n.x * n.x - n.y * n.y, 0.0));
    }
    let scaled = vec3<f32>(n.xy * normal_params.values.x, n.z);
    let length_squared = dot(scaled, scaled);
    if length_squared < 1e-12 {
        return vec3<f32>(0.0, 0.0, 1.0);
    }
    return scaled * inverseSqrt(length_squared);
}

// NormalSampleToWorldSpace, given the decoded tangent-space normal.
fn normal_sample_to_world_space(normal_t: vec3<f32>, unit_normal_w: vec3<f32>, tangent_w: vec3<f32>) -> vec3<f32> {
    let n = unit_normal_w;
    // Gram-Schmidt: interpolation left T0 no longer perpendicular to N.
    let t = normalize(tangent_w - dot(tangent_w, n) * n);
    let b = cross(n, t);
    // HLSL's float3x3(T, B, N) has the ROWS T, B, N, and mul(normalT, TBN)
    // is the row vector times it: x T + y B + z N. WGSL's mat3x3(t, b, n)
    // takes its arguments as COLUMNS, and `matrix * vector` is
    // x col0 + y col1 + z col2: the same sum. (`normal_t * tbn` would be
    // the transpose, world to tangent, the classic bug.)
    let tbn = mat3x3<f32>(t, b, n);
    return tbn * normal_t;
}

// The normal map through the same wgpu sampler as the diffuse map (the
// book's gsamAnisotropicWrap for both): MipLODBias as a gradient scale and
// MIRROR_ONCE folded, as d3d12_sample does on the hardware path. On the
// manual path (BORDER) the bound sampler is a plain trilinear CLAMP one, so
// the normal map clamps there: a border "normal" would mean nothing.
fn sample_normal_map(uv: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>) -> vec4<f32> {
    let sign = d3d12_mirror_once_sign(uv);
    let scale = exp2(sampling.lod.x);
    return textureSampleGrad(normal_map, diffuse_sampler, uv * sign, ddx * sign * scale, ddy * sign * scale);
}

// The render target is sRGB: writing x stores srgb_encode(x). A view that
// shows data (a normal as colour) writes the sRGB decoding of the value so
// that the stored byte is the value itself, the way normal maps are drawn,
// in either colour space.
fn as_stored_colour(c: vec3<f32>) -> vec3<f32> {
    return srgb_to_linear(c);
}

struct NormalShaded {
    sample: vec4<f32>,
    diffuse_albedo: vec4<f32>,
    stored: vec4<f32>,
    normal_t: vec3<f32>,
    bumped_normal: vec3<f32>,
    // The lit view's colour, before it goes to the target.
    lit: vec4<f32>,
}

fn shade(pin: VertexOut) -> NormalShaded {
    let uv = pin.uv;
    // Derivatives before any branch: both samples need them in uniform control flow.
    let ddx = dpdx(uv);
    let ddy = dpdy(uv);
    let sample = d3d12_sample(uv);
    let diffuse_albedo = sample * material.diffuse_albedo;
    let stored = stored_normal_sample(sample_normal_map(uv, ddx, ddy));

    // Interpolation leaves the normal shorter than 1.
    let unit_normal = normalize(pin.world_normal);
    let normal_t = decode_tangent_normal(stored);
    var bumped_normal = normal_sample_to_world_space(normal_t, unit_normal, pin.world_tangent);
    if normal_params.flags.x == 0u {
        // The book's "Uncomment to turn off normal mapping": bumpedNormalW = pin.NormalW.
        bumped_normal = unit_normal;
    }
    let to_eye = normalize(pass_data.eye_position - pin.world_position);
    // The reflection vector and its cube-map sample, before any branch
    // (implicit derivatives need uniform control flow).
    let reflected = reflect(-to_eye, bumped_normal);
    let reflection_colour = textureSample(cube_map, cube_sampler, reflected);

    let ambient = pass_data.ambient_light * diffuse_albedo;
    // The book: shininess = (1 - roughness) * normalMapSample.a (the gloss
    // mask). Kept above zero: blinn_phong's pow(x, 0) is NaN at x = 0, and
    // a loaded map may have alpha 0.
    let shininess = max((1.0 - material.roughness) * stored.a, 1.0 / 256.0);
    let direct = compute_lighting(pass_data, bumped_normal, to_eye, diffuse_albedo, material.fresnel_r0, shininess);
    var lit = ambient.rgb + direct;
    if normal_params.values.z > 0.5 {
        // The book: litColor.rgb += shininess * fresnelFactor * reflectionColor.rgb.
        let fresnel_factor = schlick_fresnel(material.fresnel_r0, bumped_normal, reflected);
        lit = lit + shininess * fresnel_factor * reflection_colour.rgb;
    }
    return NormalShaded(sample, diffuse_albedo, stored, normal_t, bumped_normal, vec4<f32>(lit, diffuse_albedo.a));
}

@fragment
fn fs_main(pin: VertexOut) -> @location(0) vec4<f32> {
    let shaded = shade(pin);
    switch normal_params.flags.w {
        case VIEW_ALBEDO: {
            return to_target(pass_data, vec4<f32>(shaded.diffuse_albedo.rgb, 1.0));
        }
        case VIEW_NORMAL_MAP: {
            return vec4<f32>(as_stored_colour(shaded.stored.rgb), 1.0);
        }
        case VIEW_TANGENT_NORMAL: {
            return vec4<f32>(as_stored_colour(shaded.normal_t * 0.5 + 0.5), 1.0);
        }
        case VIEW_WORLD_NORMAL: {
            return vec4<f32>(as_stored_colour(shaded.bumped_normal * 0.5 + 0.5), 1.0);
        }
        default: {}
    }
    return to_target(pass_data, shaded.lit);
}

// The texel inspector's pass (texel_render::inspect_pass): the diffuse
// map's sample, the bumped normal and the lit colour.
@fragment
fn fs_inspect(pin: VertexOut) -> @location(0) vec4<u32> {
    let ddx = dpdx(pin.uv);
    let ddy = dpdy(pin.uv);
    let shaded = shade(pin);
    return inspect_words(u32(pass_data.output.y), object.ids, pin.mesh_uv, pin.uv, ddx, ddy, shaded.sample,
                         shaded.bumped_normal, pin.world_position, shaded.lit);
}

// The T (red), B (green), N (blue) lines: each vertex of a line is a point
// of a mesh (world space, lifted off the surface on the CPU), a unit
// direction and whether it is the line's far end, so the length is a
// uniform and changing it rebuilds nothing.
struct TbnVertexIn {
    @location(0) base: vec3<f32>,
    @location(1) direction: vec3<f32>,
    @location(2) colour: vec3<f32>,
    @location(3) far_end: f32,
}

struct TbnVertexOut {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) colour: vec3<f32>,
}

@vertex
fn vs_tbn(vin: TbnVertexIn) -> TbnVertexOut {
    var out: TbnVertexOut;
    let world = vin.base + vin.direction * (vin.far_end * normal_params.values.y);
    out.clip_position = pass_data.clip_from_world * vec4<f32>(world, 1.0);
    out.colour = vin.colour;
    return out;
}

@fragment
fn fs_tbn(pin: TbnVertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(pin.colour, 1.0);
}
