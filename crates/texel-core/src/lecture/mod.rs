//! The lecture "Direct3D Foundations 9: Texturing" as data: the 1D
//! magnification example, the DXGI format table, the D3D12 code path and
//! the texture-transform code, and the catalogue of the lecture panel's
//! words (the words texel-core makes for the sampler, code, inspector and
//! DDS panels are `crate::words`, below every module that says them). The
//! lessons live with their topics (texel-topics).

pub mod catalogue;
pub mod code_path;
pub mod formats;
pub mod magnification;
pub mod tbn;
pub mod transform_code;
