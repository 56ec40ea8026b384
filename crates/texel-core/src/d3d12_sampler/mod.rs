//! The full D3D12 sampler (`D3D12_SAMPLER_DESC`) and a CPU reference sampler
//! for 2D textures with mip chains.
//!
//! The model mirrors D3D12 field for field so the code panel and the CLI can
//! speak D3D12; what WebGPU can and cannot express is reported, never silently
//! changed. The reference sampler follows the D3D11.3 functional spec §7.18 as
//! summarised in docs/ARCHITECTURE.md (sampler semantics) and is the ground
//! truth for the GPU tests and the texel inspector: besides the colour it
//! reports the LOD, the mip levels and every tap it used.
//!
//! The pieces, each in its own file and all re-exported here:
//! - `filter`: `FilterMode`, `FilterReduction` and the 36 `D3D12_FILTER`s.
//! - `address`: `D3D12_TEXTURE_ADDRESS_MODE` and per-tap addressing.
//! - `comparison`: `D3D12_COMPARISON_FUNC` for the `COMPARISON_` filters.
//! - `desc`: `SamplerDesc`, the static samplers s0-s5, when two descriptions
//!   sample alike, the anisotropy rule, validation and `clamp_lod`.
//! - `binding`: where a D3D12 program puts the sampler (the book's six, a
//!   seventh static sampler, or a sampler heap) and the values D3D12 accepts.
//! - `webgpu`: which filters WebGPU can express for colour sampling, and why not.
//! - `texture`: the CPU texture model (`Level`, `Texture2d`) and RGBA8 decoding.
//! - `reference`: the reference sampler (`sample`) and its report.

mod address;
mod binding;
mod comparison;
mod desc;
mod filter;
mod reference;
#[cfg(test)]
mod test_support;
mod texture;
mod webgpu;

pub use address::AddressMode;
pub use binding::{FIRST_FREE_SAMPLER_REGISTER, MIP_LOD_BIAS_RANGE, OutOfRange, SamplerBinding, StaticBorderColor};
pub use comparison::ComparisonFunc;
pub use desc::{
    AnisotropyUse, BOOK_ANISOTROPIC_MAX_ANISOTROPY, MAX_MAX_ANISOTROPY, OPAQUE_WHITE, SamplerDesc, SamplerDescError,
    StaticSamplerPreset, clamp_lod,
};
pub use filter::{Filter, FilterMode, FilterReduction, ParseNameError};
pub use reference::{LevelWeight, Lod, SampleError, SampleReport, SampleResult, Tap, axis_taps, sample};
pub use texture::{Level, Texture2d, TextureError};
pub use webgpu::WebGpuColourSupport;
