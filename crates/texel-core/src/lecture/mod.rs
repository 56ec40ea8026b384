//! The lecture "Direct3D Foundations 9: Texturing" as data: the lessons in
//! the slides' order, the 1D magnification example, the DXGI format table,
//! and the catalogue of their words.

pub mod book_text;
pub mod book_text_ko;
pub mod catalogue;
pub mod catalogue_ko;
pub mod code_path;
pub mod formats;
pub mod language;
pub mod lessons;
pub mod magnification;
pub mod transform_code;
