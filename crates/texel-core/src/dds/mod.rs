//! DDS files: read every file the lecture's tools write, decode any surface,
//! and write our own (docs/ARCHITECTURE.md, "Crates").
//!
//! - [`DdsFile::parse`] validates the header, the format, every [`DdsLimits`]
//!   cap and the data length up front, with checked `u64` arithmetic and
//!   nothing allocated before the sizes are known to fit. Every refusal is a
//!   [`DdsError`] whose message (in any language, [`DdsError::message`]) a
//!   student can act on.
//! - [`DdsFile::info`] is the header table ([`DdsInfo`], serde-serializable).
//! - [`DdsFile::surface_bytes`] gives the stored bytes of a surface for a
//!   native GPU upload; [`DdsFile::bc_format`], [`DdsFile::dxgi_format`] and
//!   [`DdsFile::block_info`] say what they are.
//! - [`DdsFile::decode`] decodes one 2D surface to RGBA8 or RGBA32F (the
//!   channel mapping of every format is in the [`decode`] module docs), and
//!   [`DdsFile::to_texture2d`] gives the CPU reference sampler a mip chain.
//! - [`encode_dds`] / [`write_dds`] write RGBA8, BGRA8, BC1, BC3, BC5 or BC7
//!   files with legacy or DX10 headers, mips, arrays and cube maps.
//!
//! Layout facts the code relies on: surfaces are stored element by element
//! (array layer, then cube face), each with all its mips, level 0 first;
//! volumes store level by level, each level's depth slices in order; every
//! surface is tightly packed rows of blocks (4 x 4 texels for BC).

pub mod decode;
mod error;
mod format;
mod limits;
mod message;
mod read;
pub mod samples;
mod write;

pub use decode::{DecodedImage, DecodedPixels};
pub use error::{DdsError, DxgiWhy, FourCcWhy, HeaderProblem, NotDdsHint, Part, SurfaceName, Unsupported};
pub use format::{BcFormat, BlockInfo, DxgiFormat};
pub use limits::{DdsLimits, max_mip_levels, mip_dimension};
pub use read::{CUBE_FACE_NAMES, DdsFile, DdsInfo, HeaderKind, TextureKind};
pub use write::{EncodeFormat, EncodeOptions, EncodeQuality, encode_dds, write_dds, write_volume_dds};
