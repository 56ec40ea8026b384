//! The words of the sampler panel and the code panel that texel-core makes:
//! the anisotropy rule, what WebGPU can express of a filter, what the shader
//! emulates instead and the notes on the plan
//! ([`crate::d3d12_sampler::AnisotropyUse::explanation`],
//! [`crate::d3d12_sampler::WebGpuColourSupport::explanation`],
//! [`crate::sampler_plan::Instead::text`], [`crate::sampler_plan::PlanNote::text`]).
//! Part of the [`super::catalogue::Catalogue`]: English here, Korean in
//! [`super::sampler_text_ko`]. `{0}`, `{1}` are filled by
//! [`super::template::fill`]; D3D12 and WebGPU identifiers stay as they are.

#[derive(Debug)]
pub struct SamplerText {
    /// [`crate::d3d12_sampler::WebGpuColourSupport`]: an ordinary filter.
    pub webgpu_supported: &'static str,
    /// `COMPARISON_` filters: WebGPU compares only depth textures.
    pub webgpu_comparison_depth_only: &'static str,
    /// `MINIMUM_`/`MAXIMUM_` filters: WebGPU has no reduction samplers.
    pub webgpu_no_min_max: &'static str,
    /// [`crate::d3d12_sampler::AnisotropyUse`]: not an anisotropic filter, MaxAnisotropy 1.
    pub anisotropy_off: &'static str,
    /// An `*ANISOTROPIC` filter; {0}: MaxAnisotropy.
    pub anisotropy_active: &'static str,
    /// MaxAnisotropy with another filter; {0}: MaxAnisotropy, {1}: one of the two below.
    pub anisotropy_ignored: &'static str,
    /// ... and min, mag and mip are all linear.
    pub anisotropy_ignored_all_linear: &'static str,
    /// ... and some stage is point.
    pub anisotropy_ignored_not_linear: &'static str,
    /// [`crate::d3d12_sampler::SamplerDescError`]; {0}: MaxAnisotropy.
    pub error_max_anisotropy: &'static str,
    /// {0}: the field (MipLODBias, MinLOD, MaxLOD).
    pub error_not_a_number: &'static str,
    /// {0}: the bias.
    pub error_infinite_bias: &'static str,
    /// [`crate::sampler_plan::Instead`]: a MINIMUM_/MAXIMUM_/COMPARISON_ filter; {0}: why WebGPU cannot.
    pub instead_standard_filter: &'static str,
    /// MIRROR_ONCE on an axis.
    pub instead_mirror_once: &'static str,
    /// BORDER on an axis: the shader's manual path.
    pub instead_manual_border: &'static str,
    /// A MipLODBias.
    pub instead_bias: &'static str,
    /// MinLOD > MaxLOD.
    pub instead_inverted_lod: &'static str,
    /// [`crate::sampler_plan::PlanNote`]: BORDER through wgpu's ClampToBorder; {0}: AddressU or AddressV.
    pub note_native_border: &'static str,
    /// ANISOTROPIC on a device without anisotropic filtering.
    pub note_no_anisotropic_filtering: &'static str,
    /// {0}: a MaxAnisotropy outside 1-16.
    pub note_max_anisotropy_range: &'static str,
}

pub static EN: SamplerText = SamplerText {
    webgpu_supported: "a WebGPU filtering sampler expresses this filter",
    webgpu_comparison_depth_only: "COMPARISON_ filters compare each tap with a reference value (SampleCmp); WebGPU only offers that for depth textures through a comparison sampler, not for colour sampling",
    webgpu_no_min_max: "MINIMUM_/MAXIMUM_ filters return the min/max of the taps (D3D12 tiled-resource reduction); WebGPU has no reduction samplers, so they do not apply to colour sampling there",
    anisotropy_off: "anisotropic filtering is off (the filter is not ANISOTROPIC)",
    anisotropy_active: "ANISOTROPIC takes up to {0} taps along the footprint's long axis; on WebGPU this is anisotropyClamp {0} with min, mag and mip all linear, which WebGPU requires",
    anisotropy_ignored: "MaxAnisotropy {0} has no effect: D3D12 uses it only with ANISOTROPIC filters; {1}",
    anisotropy_ignored_all_linear: "WebGPU would accept a clamp with this all-linear filter, but D3D12 only applies MaxAnisotropy with ANISOTROPIC, so the WebGPU sampler gets anisotropyClamp 1",
    anisotropy_ignored_not_linear: "WebGPU additionally refuses anisotropyClamp > 1 unless min, mag and mip are all linear",
    error_max_anisotropy: "MaxAnisotropy {0} is outside 1-16, the range D3D12 accepts for ANISOTROPIC filters",
    error_not_a_number: "{0} is NaN; D3D12 needs a number (infinities are allowed for MinLOD/MaxLOD)",
    error_infinite_bias: "MipLODBias {0} is not finite",
    instead_standard_filter: "sampled as the standard filter with the same stages: {0}",
    instead_mirror_once: "the shader samples |coordinate| through a CLAMP sampler (mirror once about 0, then clamp), flipping the derivative's sign where the coordinate is negative",
    instead_manual_border: "the shader filters by hand: LOD from the uv derivatives, every tap read with textureLoad, taps outside the texture take the border colour (linear space) and are weighted like texels",
    instead_bias: "WebGPU samplers have no LOD bias: the shader adds it (textureSampleBias, or to SampleLevel's LOD)",
    instead_inverted_lod: "WebGPU refuses lodMinClamp > lodMaxClamp; D3D12 calls MinLOD > MaxLOD invalid, and where it runs its clamp order makes MinLOD win, so both clamps get MinLOD",
    note_native_border: "{0} = BORDER uses the native ClampToBorder (cross-check)",
    note_no_anisotropic_filtering: "this device has no anisotropic filtering: ANISOTROPIC samples trilinearly here",
    note_max_anisotropy_range: "MaxAnisotropy {0} is outside 1-16; D3D12 would refuse it with ANISOTROPIC",
};
