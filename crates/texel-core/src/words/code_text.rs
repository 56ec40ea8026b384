//! The words of the code path: its steps' titles and what the code panel
//! says beside the code (where the sampler goes and why, values D3D12
//! refuses). The code and its comments are the same in every language, as
//! the book's are. Part of the [`super::catalogue::Catalogue`]: English
//! here, Korean in [`super::code_text_ko`]; `{0}` is filled by
//! [`super::template::fill`].

#[derive(Debug)]
pub struct CodeText {
    /// The steps' titles ([`super::code_path::CodeStep::title`]).
    pub load: &'static str,
    pub srv: &'static str,
    pub materials: &'static str,
    pub root_signature: &'static str,
    pub back_buffer: &'static str,
    pub draw: &'static str,
    pub shader: &'static str,
    pub texconv: &'static str,
    /// The render-to-texture step's title (the texture and its two views).
    pub render_target: &'static str,
    /// The sampler is one of the six; {0}: `s4 anisotropicWrap`.
    pub binding_book: &'static str,
    /// A seventh static sampler holds it; {0}: its D3D12_STATIC_BORDER_COLOR.
    pub binding_seventh: &'static str,
    /// Only a heap sampler holds it; {0}: the border colour.
    pub binding_heap: &'static str,
    /// AddressW does not count for this texture; {0}: the state's AddressW, {1}: the one the code writes.
    pub binding_w_ignored: &'static str,
    /// A value out of D3D12's range; {0}: one of the `range_` sentences below.
    pub out_of_range: &'static str,
    /// {0}: the bias; {1}: what the code writes.
    pub range_mip_lod_bias: &'static str,
    /// {0}: the value; {1}: what the code writes.
    pub range_max_anisotropy: &'static str,
    /// {0}: MinLOD; {1}: MaxLOD.
    pub range_min_above_max: &'static str,
    /// {0}: the component (0-3); {1}: its value; {2}: what the code writes.
    pub range_border_color: &'static str,
    /// {0}: the field.
    pub range_nan: &'static str,
}

pub static EN: CodeText = CodeText {
    load: "Load the DDS (LoadTextures)",
    srv: "The SRV heap and the SRV (BuildDescriptorHeaps)",
    materials: "The materials' heap indices (BuildMaterials)",
    root_signature: "The root signature and the static samplers (BuildRootSignature)",
    back_buffer: "The back buffer's format",
    draw: "Binding when drawing (Draw, DrawRenderItems)",
    shader: "Sampling in the shader (HLSL)",
    texconv: "Making the DDS (texconv)",
    render_target: "One texture, two views: its RTV and its SRV (render to texture, BuildDescriptorHeaps)",
    binding_book: "{0}: one of the book's six static samplers, declared in the root signature by GetStaticSamplers.",
    binding_seventh: "None of the book's six, but a static sampler can hold it: a seventh static sampler at s6 (border {0}). Static samplers take any filter, address mode, bias and LOD range; only their border colour is limited to the five D3D12_STATIC_BORDER_COLOR values.",
    binding_heap: "A BORDER sampler whose BorderColor ({0}) is none of the static border colours: only a sampler heap holds it (CreateSampler into a shader-visible sampler heap, a sampler table at s6 as one more root parameter, both heaps in SetDescriptorHeaps).",
    binding_w_ignored: "AddressW ({0}) does not count for a 2D texture, which has no w to address: it samples exactly as with {1}, so the code writes {1} and the sampler goes where that one goes.",
    out_of_range: "Out of D3D12's range: {0}.",
    range_mip_lod_bias: "MipLODBias {0} is outside [D3D12_MIP_LOD_BIAS_MIN, D3D12_MIP_LOD_BIAS_MAX] = [-16, 15.99], which the debug layer reports; the code writes {1}",
    range_max_anisotropy: "MaxAnisotropy {0} is outside 1-16 (D3D12_MAX_MAXANISOTROPY) for an ANISOTROPIC filter, which the debug layer reports; the code writes {1}",
    range_min_above_max: "MinLOD {0} > MaxLOD {1} is invalid (the debug layer reports it); where it runs, the clamp order makes MinLOD win, so every sample uses LOD {0}",
    range_border_color: "BorderColor[{0}] = {1} is outside [0, 1], the range D3D12 accepts; the code writes {2}",
    range_nan: "{0} is NaN, which no sampler accepts; the code writes 0",
};
