//! Every user-visible string of the lecture track, one catalogue per
//! language: English here, Korean in [`super::catalogue_ko`] (the same
//! struct filled in; [`super::language::Language::catalogue`] picks one).
//! D3D12 and HLSL identifiers stay as they are in every language.

use super::formats::ChannelType;

pub use super::catalogue_ko::KO;

/// A lesson's words: its title, a few sentences, the slide's formula or
/// numbers, and for each "try this" step what to do and what to look for.
#[derive(Clone, Copy, Debug)]
pub struct LessonText {
    pub id: &'static str,
    pub title: &'static str,
    pub explanation: &'static str,
    pub formula: &'static str,
    pub tries: &'static [&'static str],
}

/// What each [`ChannelType`] means, a sentence each (the format table's
/// last column): [`Catalogue::channel_type`] reads them.
#[derive(Debug)]
pub struct ChannelTypeText {
    pub float: &'static str,
    pub unorm: &'static str,
    pub snorm: &'static str,
    pub uint: &'static str,
    pub sint: &'static str,
    pub typeless: &'static str,
    pub unorm_srgb: &'static str,
    pub block_compressed: &'static str,
}

/// The words of the lecture panel, the 1D example and the format table.
#[derive(Debug)]
pub struct Catalogue {
    pub language: &'static str,
    pub lecture: &'static str,
    pub lesson_of: &'static str,
    pub previous: &'static str,
    pub next: &'static str,
    pub open_lesson: &'static str,
    pub try_this: &'static str,
    pub opens_scene: &'static str,
    pub strip_title: &'static str,
    pub strip_size: &'static str,
    pub strip_u: &'static str,
    pub strip_slide: &'static str,
    pub strip_scaled: &'static str,
    pub strip_nearest: &'static str,
    pub strip_centred: &'static str,
    pub strip_linear: &'static str,
    pub strip_centres: &'static str,
    pub strip_source: &'static str,
    pub formats_title: &'static str,
    pub format_name: &'static str,
    pub format_bits: &'static str,
    pub format_channels: &'static str,
    pub format_type: &'static str,
    pub bytes_title: &'static str,
    pub bytes_hint: &'static str,
    pub read_as: &'static str,
    pub r32_note: &'static str,
    pub this_file: &'static str,
    pub texcoord_title: &'static str,
    pub texcoord_vertex: &'static str,
    pub texcoord_depth: &'static str,
    pub texcoord_point: &'static str,
    pub texcoord_perspective: &'static str,
    pub texcoord_axes: &'static str,
    pub texcoord_drag: &'static str,
    pub texcoord_screen_weights: &'static str,
    pub texcoord_weights: &'static str,
    pub texcoord_uv: &'static str,
    pub texcoord_texel: &'static str,
    pub texcoord_texel_is: &'static str,
    pub texcoord_nearest: &'static str,
    pub texcoord_bilinear: &'static str,
    pub texcoord_outside: &'static str,
    pub texcoord_perspective_why: &'static str,
    pub compression_title: &'static str,
    pub compression_normal: &'static str,
    pub compression_stored: &'static str,
    pub compression_decoded: &'static str,
    pub compression_error: &'static str,
    pub compression_typo: &'static str,
    pub layout_title: &'static str,
    pub code_sampler_tab: &'static str,
    pub code_live_values: &'static str,
    pub code_d3d12: &'static str,
    pub code_wgpu: &'static str,
    pub transform_code: &'static str,
    pub sample_files: &'static str,
    pub grid_title: &'static str,
    pub grid_show: &'static str,
    pub grid_rule: &'static str,
    pub waves_seed: &'static str,
    pub waves_disturbances: &'static str,
    /// What each channel type means (see [`Catalogue::channel_type`]).
    pub channel_types: ChannelTypeText,
    /// The "as the book / improved" switches.
    pub book: &'static super::book_text::BookText,
    /// The sampler and code panels' explanations (the anisotropy rule, WebGPU's support, the emulations).
    pub sampler: &'static super::sampler_text::SamplerText,
    /// The code path's step titles and the words beside the code.
    pub code: &'static super::code_text::CodeText,
    /// The texel inspector's report.
    pub inspect: &'static super::inspect_text::InspectText,
    /// The DDS viewer's descriptions.
    pub dds: &'static super::dds_text::DdsText,
    pub lessons: &'static [LessonText],
}

impl Catalogue {
    /// The words of lesson `id`.
    pub fn lesson(&self, id: &str) -> Option<&'static LessonText> {
        self.lessons.iter().find(|text| text.id == id)
    }

    /// What a channel type means, in a sentence.
    pub fn channel_type(&self, channel_type: ChannelType) -> &'static str {
        let text = &self.channel_types;
        match channel_type {
            ChannelType::Float => text.float,
            ChannelType::Unorm => text.unorm,
            ChannelType::Snorm => text.snorm,
            ChannelType::Uint => text.uint,
            ChannelType::Sint => text.sint,
            ChannelType::Typeless => text.typeless,
            ChannelType::UnormSrgb => text.unorm_srgb,
            ChannelType::BlockCompressed => text.block_compressed,
        }
    }
}

pub static EN: Catalogue = Catalogue {
    language: "English",
    lecture: "Lecture",
    lesson_of: "Lesson",
    previous: "< Previous",
    next: "Next >",
    open_lesson: "Open this lesson again",
    try_this: "Try this",
    opens_scene: "Opens the scene",
    strip_title: "1D magnification example",
    strip_size: "texels N",
    strip_u: "u",
    strip_slide: "The slide's numbers",
    strip_scaled: "u × N (the slide's texel coordinate)",
    strip_nearest: "Nearest (point): the texel floor(u × N)",
    strip_centred: "u × N − 0.5 (Direct3D's texel centres)",
    strip_linear: "Linear: the two texels around it and their weights",
    strip_centres: "Direct3D puts texel i's centre at i + 0.5, so linear filtering blends the texels whose centres lie on either side of u × N: it subtracts 0.5 first. The slide's 32.38 leaves that out; with it, texels 31 and 32 are blended at 31.88, 12 % and 88 %.",
    strip_source: "Computed by the CPU reference sampler (the same numbers as `texel sample --texture strip`).",
    formats_title: "DXGI formats",
    format_name: "Format",
    format_bits: "Bits per texel",
    format_channels: "Channels",
    format_type: "What the channel type means",
    bytes_title: "One stored byte pattern, read every way",
    bytes_hint: "Edit the four bytes (R, G, B, A as stored): each row is what a shader sees through that format.",
    read_as: "Read as",
    r32_note: "All four bytes as one R32 value (a TYPELESS resource viewed as R32_UINT or R32_FLOAT):",
    this_file: "This file's format",
    texcoord_title: "Texture coordinates",
    texcoord_vertex: "Vertex",
    texcoord_depth: "w (distance)",
    texcoord_point: "Probe point",
    texcoord_perspective: "Perspective-correct interpolation (what the GPU does)",
    texcoord_axes: "Draw the u (red) and v (green) axes",
    texcoord_drag: "Drag the white rings (vertices) and the yellow ring (the point) in the picture.",
    texcoord_screen_weights: "Barycentric weights on screen (w0, w1, w2)",
    texcoord_weights: "Weights the interpolation uses",
    texcoord_uv: "Interpolated (u, v)",
    texcoord_texel: "Texel coordinate (u × N, v × N) and the texel",
    texcoord_texel_is: "A texel is one element of the texture: the 64 × 64 texture has 64 texels a side, texel (i, j) covering u from i/64 to (i+1)/64. (u, v) picks a point in the texture; the texel it lands in is floor(u × 64), floor(v × 64).",
    texcoord_nearest: "Nearest (point) sample",
    texcoord_bilinear: "Bilinear sample",
    texcoord_outside: "The point is outside the triangle: its weights are not all positive.",
    texcoord_perspective_why: "The rasterizer interpolates every attribute divided by w and divides back, so (u, v) is linear on the triangle in 3D, not on the screen. Affine interpolation (the switch off) makes the texture bend along the triangle's diagonal when one vertex is farther away, as early PlayStation games did.",
    compression_title: "Compressing a normal into a texel and back",
    compression_normal: "Normal (x, y, z), normalised",
    compression_stored: "Stored bytes f(x) = 255 (0.5 x + 0.5), rounded",
    compression_decoded: "Decoded f^-1(c) = 2 c / 255 - 1, renormalised",
    compression_error: "Angle between the normal and its round trip",
    compression_typo: "The slide writes the inverse with a slip; solving c = 255 (0.5 x + 0.5) for x gives x = 2 c / 255 - 1 (with c in 0..255), or x = 2 c - 1 with c read as UNORM in 0..1, which is what the shader does: normalT = 2.0f * normalMapSample - 1.0f.",
    layout_title: "TangentU in the vertex and the input layout",
    code_sampler_tab: "Sampler",
    code_live_values: "Live values",
    code_d3d12: "D3D12",
    code_wgpu: "wgpu / WGSL (what runs here)",
    transform_code: "C++ and HLSL",
    sample_files: "Sample files:",
    grid_title: "The grid's texture coordinates",
    grid_show: "Show the uv rule on the grid (red: u, green: v)",
    grid_rule: "CreateGrid gives vertex (i, j) of an m x n grid u = j / (n - 1) and v = i / (m - 1): u runs across the columns, v down the rows, 0 to 1 over the whole grid. Hover a vertex for its i, j and (u, v), and for texC after the texture transforms (the tiling is gTexTransform).",
    waves_seed: "Seed of the random waves",
    waves_disturbances: "A random disturbance every 0.25 s (as the demo)",
    channel_types: ChannelTypeText {
        float: "FLOAT: IEEE floating-point numbers, any range (HDR colour, positions).",
        unorm: "UNORM: unsigned integers mapped to 0..1 (x / max): 8-bit 255 reads as 1.0.",
        snorm: "SNORM: signed integers mapped to -1..1 (max(x / 127, -1) for 8 bits): normals.",
        uint: "UINT: unsigned integers, read as integers (no filtering): ids, counts.",
        sint: "SINT: signed integers, read as integers (no filtering).",
        typeless: "TYPELESS: only the bit layout is fixed; each view (SRV, RTV) picks UNORM, UINT, _SRGB, ...",
        unorm_srgb: "_SRGB: UNORM whose RGB are sRGB-encoded; the sampler decodes them to linear (alpha stays linear).",
        block_compressed: "BC: 4 x 4 texel blocks of 64 or 128 bits; the GPU decodes them when sampling.",
    },
    book: &super::book_text::EN,
    sampler: &super::sampler_text::EN,
    code: &super::code_text::EN,
    inspect: &super::inspect_text::EN,
    dds: &super::dds_text::EN,
    lessons: &[
        LessonText {
            id: "textures-and-formats",
            title: "Textures and formats",
            explanation: "A texture is a GPU resource made of texels, stored in a DXGI format that fixes how many bits each channel has and how a shader reads them. Unlike a buffer it can have mip levels and array slices, and the sampler can filter it. The format is a promise about bits: the same four bytes mean different numbers as UNORM, SNORM, UINT or _SRGB.",
            formula: "UNORM x / 255    SNORM max(x / 127, −1)    _SRGB: UNORM then the sRGB curve",
            tries: &[
                "Show red only: a single channel is drawn as grey.",
                "Pick mip level 4: a 16 × 16 level of the 256 × 256 texture.",
            ],
        },
        LessonText {
            id: "texture-coordinates",
            title: "Texture coordinates",
            explanation: "A texture coordinate (u, v) says where in the texture a point of a triangle reads: u runs left to right, v top to bottom, (0, 0) is the top-left corner and (1, 1) the bottom-right, whatever the texture's size. Each vertex carries one; the rasterizer interpolates them across the triangle with the point's barycentric weights, so every pixel gets its own (u, v). Multiplying by the size gives texel coordinates. Drag the point: the panel shows its weights, (u, v) and texel.",
            formula: "texel = (u × width, v × height); (0, 0) top-left, (1, 1) bottom-right",
            tries: &[
                "Switch to affine interpolation: the texture bends along the diagonal, because p1 is three times farther away.",
                "Give p1 u = 2 and p2 v = 2: the texture repeats twice, because WRAP uses only the fraction.",
                "Bring p1 as near as the others (w = 1): perspective and affine now agree.",
            ],
        },
        LessonText {
            id: "creating-and-loading",
            title: "Creating and loading textures (DDS, texconv)",
            explanation: "Direct3D programs usually load textures from DDS files, which store the texels already in a GPU format, with every mip level, array slice or cube face. texconv converts a PNG into one (choosing the format, the mips and sRGB); CreateDDSTextureFromFile12 creates the resource and the upload heap from it. Open your own DDS file here, or look at the generated sample.",
            formula: "texconv -f BC1_UNORM_SRGB -m 0 wood_crate.png   (-m 0: the full mip chain)",
            tries: &[
                "Look at mip 3 up close: every level halves the size until 1 × 1.",
                "Show alpha only: this BC1 file's alpha is 1 everywhere.",
            ],
        },
        LessonText {
            id: "srv-descriptor-heap",
            title: "SRVs and the descriptor heap",
            explanation: "A shader does not see a resource directly but through a view: a shader resource view (SRV) says which format, which mips and what kind of texture to read. Views live in a descriptor heap that is visible to shaders; CreateShaderResourceView writes one into a slot of the heap. The code panel shows the D3D12 C++ for the texture on screen beside the wgpu code that runs.",
            formula: "D3D12_SHADER_RESOURCE_VIEW_DESC { Format, ViewDimension, Texture2D.MipLevels, ... }",
            tries: &[
                "The book's crate samples through s0, pointWrap. Switch to linear filtering: the view stays the same, only the sampler changes.",
            ],
        },
        LessonText {
            id: "binding-to-the-pipeline",
            title: "Binding to the pipeline",
            explanation: "The root signature declares a descriptor table of one SRV at register t0; before drawing an item, SetGraphicsRootDescriptorTable points that table at the item's texture in the heap. In HLSL the texture is `Texture2D gDiffuseMap : register(t0)` and the sampler `SamplerState gsamLinear : register(s0)`. Each render item can point at a different heap slot, so each object gets its own texture.",
            formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize)",
            tries: &["Tile the texture twice: the same texture, a different texture transform per object."],
        },
        LessonText {
            id: "magnification",
            title: "Magnification: nearest and bilinear",
            explanation: "When a texel covers many pixels the texture is magnified, and the sampler must decide what lies between texel centres. Point filtering takes the nearest texel, so texels show as squares; linear filtering blends the nearest 2 × 2 texels by distance, which is smooth but blurry. The close-up in the corner magnifies an 8 × 8 texture; the 1D example below works the slide's numbers.",
            formula: "256 × 0.126484375 = 32.38  ->  nearest: texel 32;  linear: 31.88 -> texels 31, 32 at 0.12, 0.88",
            tries: &[
                "Switch to point filtering: the close-up shows square texels.",
                "Point filtering with the LOD heat map: white pixels are magnified (LOD at most 0), coloured ones read that mip level.",
            ],
        },
        LessonText {
            id: "minification",
            title: "Minification and mipmaps",
            explanation: "Far away, one pixel covers many texels, and reading only one or four of them makes the texture shimmer and alias. Mipmaps are the texture pre-filtered at half, quarter, ... size; the sampler picks the level whose texels are about pixel-sized, from the screen-space derivatives of (u, v). Here every mip level has its own colour, so you see which level each pixel reads.",
            formula: "LOD = log2(max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texels);  MIP_POINT: level round(LOD);  MIP_LINEAR: blend",
            tries: &[
                "Use MIP_POINT: the colours change in hard bands where the level switches.",
                "Show the checkerboard with MaxLOD 0 (level 0 only): the distance shimmers and aliases.",
            ],
        },
        LessonText {
            id: "anisotropic-filtering",
            title: "Anisotropic filtering",
            explanation: "A plane seen at a grazing angle is squeezed in one screen direction far more than in the other. Trilinear filtering picks the mip level for the larger footprint and blurs the other direction; anisotropic filtering takes several samples along the long axis and uses a sharper level. MaxAnisotropy caps how many.",
            formula: "ratio = min(major / minor, MaxAnisotropy);  LOD from the minor axis",
            tries: &[
                "Switch to trilinear: the far checkerboard turns grey.",
                "Show the coloured mips: anisotropic filtering reads sharper (lower) levels far away.",
            ],
        },
        LessonText {
            id: "address-modes",
            title: "Address modes",
            explanation: "Texture coordinates outside [0, 1] are mapped back by the address mode, per axis: WRAP repeats, MIRROR repeats flipped every other time, CLAMP repeats the edge texels, BORDER uses a fixed border colour, and MIRROR_ONCE mirrors once around 0 and then clamps. The quad here runs from −1 to 2, so the texture and its eight neighbours show the mode.",
            formula: "WRAP: frac(u)   MIRROR: reflect every 1   CLAMP: saturate(u)   BORDER: colour outside [0, 1]",
            tries: &[
                "Set AddressU to MIRROR: the F flips at every integer u.",
                "Set both axes to BORDER: the blue border colour fills everything outside [0, 1].",
                "Show all five modes side by side.",
            ],
        },
        LessonText {
            id: "static-samplers",
            title: "Sampler objects and static samplers",
            explanation: "A sampler is its own object (D3D12_SAMPLER_DESC: filter, three address modes, LOD bias and clamps, anisotropy, border colour). The book declares six static samplers s0 to s5 in the root signature (point, linear and anisotropic, each with WRAP and CLAMP), so no sampler heap is needed; static samplers allow only three border colours. Pick presets in the sampler panel.",
            formula: "s0 pointWrap  s1 pointClamp  s2 linearWrap  s3 linearClamp  s4 anisotropicWrap  s5 anisotropicClamp",
            tries: &[
                "The book's crate is s0, pointWrap: single texels up close. Switch to linear filtering (s2's): they blend.",
                "CLAMP with the texture tiled 3 times: the edge texels stretch to the border.",
            ],
        },
        LessonText {
            id: "sampling-in-a-shader",
            title: "Sampling a texture in a shader",
            explanation: "The pixel shader reads the texture with gDiffuseMap.Sample(gsamLinear, pin.TexC): the sampler's settings, the texture and the interpolated coordinate decide the colour, and the GPU computes the derivatives for the LOD from neighbouring pixels. The sample then multiplies the material's DiffuseAlbedo before lighting.",
            formula: "float4 diffuseAlbedo = gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC) * gDiffuseAlbedo;",
            tries: &[
                "Bias the LOD by +3: Sample reads three levels smaller, and the crate blurs.",
                "Move away with MaxLOD 0: without smaller levels the far crate aliases.",
            ],
        },
        LessonText {
            id: "crate-demo",
            title: "The Crate demo",
            explanation: "The book's Crate demo puts it together: a 1 × 1 × 1 box whose vertices carry positions, normals and texture coordinates, one texture in an SRV, the static samplers, and Blinn-Phong lighting with three directional lights. The material's DiffuseAlbedo multiplies the texture sample.",
            formula: "litColor = ambient × albedo + Σ lights (diffuse + specular);  albedo = texture × DiffuseAlbedo",
            tries: &[
                "Dim the key light to 0.1: the texture stays, only the lighting changes.",
                "Move the camera close.",
            ],
        },
        LessonText {
            id: "texture-transforms",
            title: "Texture transformations",
            explanation: "Texture coordinates can be transformed before sampling: the book multiplies (u, v, 0, 1) by gTexTransform (per object: tiling) and gMatTransform (per material: animation such as scrolling water). Scaling by 3 repeats the texture three times with WRAP; translating over time animates it.",
            formula: "texC = mul(mul(float4(vin.TexC, 0, 1), gTexTransform), gMatTransform).xy",
            tries: &["Rotate the texture by 45°.", "Scroll it: translate u by 0.25 per second."],
        },
        LessonText {
            id: "hills-and-waves",
            title: "Textured hills and waves",
            explanation: "The book's TexWaves demo tiles the grass texture 5 × 5 over the hills, so it stays sharp up close, and scrolls the water texture through the water material's transform, so the water seems to flow. The grid's texture coordinates come from the vertex indices: u = j / (n − 1), v = i / (m − 1).",
            formula: "u_ij = j / (n − 1),  v_ij = i / (m − 1);  gMatTransform of water: translate (0.1, 0.02) per second",
            tries: &[
                "Stop the water's scrolling: the waves move, the texture stays put.",
                "Tile the grass only once: one 256-texel texture over 160 units is a blur.",
            ],
        },
        LessonText {
            id: "normal-mapping-motivation",
            title: "Normal mapping: why",
            explanation: "A flat wall lit with its vertex normals looks flat even when its texture shows bricks, because lighting only sees one normal per face. Adding geometry for every brick is expensive. Normal mapping keeps the flat geometry and reads a normal per texel from a texture.",
            formula: "bumpedNormalW = pin.NormalW (without normal mapping)",
            tries: &["Switch normal mapping on: the bricks catch the light."],
        },
        LessonText {
            id: "normal-maps",
            title: "Normal maps",
            explanation: "A normal map stores a unit vector per texel in its RGB channels. A vector's components lie in −1..1, so they are compressed into 0..255 bytes and decompressed in the shader; mostly-flat normals point along +z, which is why normal maps look blue.",
            formula: "f(x) = 255 (0.5 x + 0.5);   f^-1(c) = 2 c / 255 − 1  (the slide's inverse has a typo)",
            tries: &["Back to the lit view.", "Flip green (an OpenGL-convention map): the bricks look lit from below."],
        },
        LessonText {
            id: "texture-space",
            title: "Texture space (tangent space)",
            explanation: "The normals in the map are relative to the texture itself: x along u, y along v, z out of the surface. That space is tangent space; because the map does not know where the surface is, the same map fits any surface its texture is applied to.",
            formula: "T along +u, B along +v, N = the surface normal",
            tries: &["Double the strength: the tangent-space x and y grow, so the bumps look steeper."],
        },
        LessonText {
            id: "vertex-tangent-space",
            title: "Vertex tangent space",
            explanation: "Each vertex carries its normal N and a tangent T (TangentU, along +u) as vertex attributes; the bitangent follows as B = N × T. Interpolated across the triangle they give the tangent frame at every pixel. The coloured lines show T (red), B (green) and N (blue).",
            formula: "T = normalize(T − dot(T, N) N);   B = cross(N, T)",
            tries: &["Lengthen the lines to see the frame on the sphere."],
        },
        LessonText {
            id: "tangent-to-object-space",
            title: "From tangent space to object and world space",
            explanation: "The TBN matrix, with T, B and N as its rows, turns a tangent-space normal into world space: normalW = mul(normalT, TBN). This view shows the result as colour; the lighting uses this normal instead of the vertex normal.",
            formula: "float3x3 TBN = float3x3(T, B, N);   bumpedNormalW = mul(normalT, TBN);",
            tries: &["Back to the lit view.", "Put the key light on the right."],
        },
        LessonText {
            id: "normal-map-shader",
            title: "The normal-mapping shader",
            explanation: "The NormalMap demo's shader samples the normal map, decompresses it with 2c − 1, builds the TBN frame from the interpolated normal and tangent, and lights with the bumped normal; the map's alpha scales the shininess (a gloss mask), and the bumped normal also reflects the sky's cube map, weighted by Fresnel and shininess. This is the book's demo: walk with W/A/S/D and drag to look. The code panel shows the HLSL beside the WGSL that runs.",
            formula: "normalT = 2.0f * normalMapSample - 1.0f;",
            tries: &[
                "Treat the map as two-channel (BC5): z is rebuilt from x and y.",
                "Strength 0: the normal map is ignored and the bricks are flat again.",
            ],
        },
    ],
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lecture::lessons::LESSONS;

    #[test]
    fn every_lesson_has_its_words_in_every_catalogue() {
        for catalogue in [&EN, &KO] {
            assert_eq!(catalogue.lessons.len(), LESSONS.len(), "{}", catalogue.language);
            for lesson in LESSONS {
                let text = catalogue.lesson(lesson.id).unwrap_or_else(|| panic!("{} has no text", lesson.id));
                assert_eq!(text.tries.len(), lesson.tries.len(), "{}: one sentence per try", lesson.id);
                assert!(!text.title.is_empty() && !text.explanation.is_empty() && !text.formula.is_empty());
            }
        }
    }
}
