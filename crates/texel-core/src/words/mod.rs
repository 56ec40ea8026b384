//! The words texel-core's own modules say, one table per language: the
//! "as the book / improved" switches (`book_text`), the sampler and its
//! plan (`sampler_text`), the code path's steps (`code_text`), the texel
//! inspector's report (`inspect_text`), the DDS viewer (`dds_text`), the
//! DDS reader's refusals (`dds_error_text`) and opening files (`file_text`),
//! each with its Korean table (`*_ko`); the languages, and the one way a
//! template takes its values. Nothing here names another module of the
//! crate: the sampler model, the DDS reader, the inspector and the lecture
//! all read it.

pub mod book_text;
pub mod book_text_ko;
pub mod code_text;
pub mod code_text_ko;
pub mod dds_error_text;
pub mod dds_error_text_ko;
pub mod dds_text;
pub mod dds_text_ko;
pub mod file_text;
pub mod file_text_ko;
pub mod inspect_text;
pub mod inspect_text_ko;
pub mod language;
pub mod sampler_text;
pub mod sampler_text_ko;
pub mod template;
