//! Every user-visible string of the lecture track, one catalogue per
//! language: English here, Korean in [`ko`] (the same
//! struct filled in; [`crate::words::language::Language::catalogue`] picks one).
//! D3D12 and HLSL identifiers stay as they are in every language.

use crate::lecture::formats::ChannelType;

mod ko;
pub use ko::KO;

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
    /// The slide's definitions of magnification and minification, the other way round.
    pub strip_definitions: &'static str,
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
    /// The texture-coordinates lesson's vertex: its title and what runs here.
    pub texc_layout_title: &'static str,
    pub texc_layout_here: &'static str,
    /// The tangent-to-world lesson's worked example (`lecture::tbn`).
    pub tbn_title: &'static str,
    pub tbn_yaw: &'static str,
    pub tbn_stored: &'static str,
    pub tbn_normal_w: &'static str,
    pub tbn_tangent_w: &'static str,
    pub tbn_t: &'static str,
    pub tbn_b: &'static str,
    pub tbn_normal_t: &'static str,
    pub tbn_bumped: &'static str,
    pub tbn_back: &'static str,
    pub tbn_note: &'static str,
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
    pub book: &'static crate::words::book_text::BookText,
    /// The sampler and code panels' explanations (the anisotropy rule, WebGPU's support, the emulations).
    pub sampler: &'static crate::words::sampler_text::SamplerText,
    /// The code path's step titles and the words beside the code.
    pub code: &'static crate::words::code_text::CodeText,
    /// The texel inspector's report.
    pub inspect: &'static crate::words::inspect_text::InspectText,
    /// The DDS viewer's descriptions.
    pub dds: &'static crate::words::dds_text::DdsText,
    /// Why the DDS reader refused a file.
    pub dds_errors: &'static crate::words::dds_error_text::DdsErrorText,
    /// Opening a file: what it is, where it went, why it was refused.
    pub files: &'static crate::words::file_text::FileText,
}

impl crate::words::language::Language {
    /// The lecture track's words in this language.
    pub fn catalogue(self) -> &'static Catalogue {
        match self {
            Self::En => &EN,
            Self::Ko => &KO,
        }
    }
}

impl Catalogue {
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
    strip_definitions: "The slide defines the two the other way round (\"used when the texture image is larger than the surface\"). Magnification is when the surface shows fewer texels than it has pixels: one texel covers several pixels, and the LOD is at most 0. Minification is the opposite: one pixel covers several texels, LOD above 0.",
    strip_centres: "The slide's 32.38 is the right coordinate in texel space, and point filtering uses it as it is: texel 32. Direct3D puts texel i's centre at i + 0.5, so only linear filtering subtracts 0.5 first, to blend the two texels whose centres lie on either side: 31.88 gives texels 31 and 32 at 12 % and 88 %.",
    strip_source: "Computed by the CPU reference sampler (the same numbers as `texel sample --texture strip`).",
    formats_title: "DXGI formats",
    format_name: "Format",
    format_bits: "Bits per texel",
    format_channels: "Channels",
    format_type: "What the channel type means",
    bytes_title: "One stored byte pattern, read every way",
    bytes_hint: "Edit the four bytes (R, G, B, A as stored): each row is what a shader sees through that format.",
    read_as: "Read as",
    r32_note: "All four bytes as one 32-bit value. An SRV or RTV cannot read them so: it stays in the resource's format family (an R8G8B8A8_TYPELESS resource takes UNORM, UNORM_SRGB, SNORM, UINT and SINT views). A UAV can: the typed-UAV rules let an R8G8B8A8_TYPELESS resource have an R32_UINT, R32_SINT or R32_FLOAT UAV. CopyResource cannot: it copies only between formats of one group, so R8G8B8A8 bytes do not copy into an R32 texture.",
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
    texcoord_perspective_why: "The rasterizer interpolates every attribute divided by w, and 1/w itself, and at each pixel divides the first by the second, so (u, v) is linear on the triangle in 3D, not on the screen. Affine interpolation (the switch off) is linear on the screen: when one vertex is farther away the texture's spacing is wrong, and it kinks where two triangles meet, as in early PlayStation games.",
    compression_title: "Compressing a normal into a texel and back",
    compression_normal: "Normal (x, y, z), normalised",
    compression_stored: "Stored bytes f(x) = 255 (0.5 x + 0.5), rounded",
    compression_decoded: "Decoded f^-1(c) = 2 c / 255 - 1, renormalised",
    compression_error: "Angle between the normal and its round trip",
    compression_typo: "The slide writes the inverse with a slip; solving c = 255 (0.5 x + 0.5) for x gives x = 2 c / 255 - 1 (with c in 0..255), or x = 2 c - 1 with c read as UNORM in 0..1, which is what the shader does: normalT = 2.0f * normalMapSample - 1.0f.",
    layout_title: "TangentU in the vertex and the input layout",
    texc_layout_title: "TexC in the vertex and the input layout",
    texc_layout_here: "What runs here: this site's vertex also carries a tangent (for normal mapping), so its uv sits at byte 36 of 44. The book's chapter 9 vertex has no tangent, so TexC sits at byte 24 of 32.",
    tbn_title: "From tangent space to world space, and back",
    tbn_yaw: "The wall's turn about y (its gWorld), in degrees",
    tbn_stored: "A texel of the normal map (r, g, b)",
    tbn_normal_w: "VS: NormalW = mul(NormalL, (float3x3)gWorld), normalised",
    tbn_tangent_w: "VS: TangentW = mul(TangentU, (float3x3)gWorld)",
    tbn_t: "PS: T = normalize(TangentW - dot(TangentW, N) N)",
    tbn_b: "PS: B = cross(N, T)",
    tbn_normal_t: "PS: normalT = 2 c / 255 - 1",
    tbn_bumped: "PS: bumpedNormalW = mul(normalT, TBN)",
    tbn_back: "Back: mul(TBN, bumpedNormalW), the transpose",
    tbn_note: "The wall faces -z with TangentU along +x. TBN's rows are unit length and perpendicular to each other, so its inverse is its transpose: the dot products with T, B and N undo it, and the last row equals normalT.",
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
        typeless: "TYPELESS: the format family (its channels and bits) is fixed; each SRV or RTV picks a type within it: R8G8B8A8_TYPELESS as UNORM, UNORM_SRGB, SNORM, UINT or SINT (a UAV may also read it as R32_UINT, R32_SINT or R32_FLOAT).",
        unorm_srgb: "_SRGB: UNORM whose RGB are sRGB-encoded; the sampler decodes them to linear (alpha stays linear).",
        block_compressed: "BC: 4 x 4 texel blocks of 64 or 128 bits; the GPU decodes them when sampling.",
    },
    book: &crate::words::book_text::EN,
    sampler: &crate::words::sampler_text::EN,
    code: &crate::words::code_text::EN,
    inspect: &crate::words::inspect_text::EN,
    dds: &crate::words::dds_text::EN,
    dds_errors: &crate::words::dds_error_text::EN,
    files: &crate::words::file_text::EN,
};
