//! The lecture "Direct3D Foundations 9: Texturing" as data: the 1D
//! magnification example, the DXGI format table, the code path, and the
//! catalogue of their words, with the words texel-core makes for the
//! sampler, code, inspector and DDS panels. The lessons live with their
//! topics (texel-topics).

pub mod book_text;
pub mod book_text_ko;
pub mod catalogue;
pub mod catalogue_ko;
pub mod code_path;
pub mod code_text;
pub mod code_text_ko;
pub mod dds_text;
pub mod dds_text_ko;
pub mod formats;
pub mod inspect_text;
pub mod inspect_text_ko;
pub mod language;
pub mod magnification;
pub mod sampler_text;
pub mod sampler_text_ko;
pub mod template;
pub mod transform_code;
