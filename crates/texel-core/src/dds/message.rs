//! A [`DdsError`] in words: one template a refusal, from the UI language's
//! [`DdsErrorText`], with the refusal's numbers and names filled in. The
//! English table is the `Display` text (what the CLI prints).

use super::error::{DdsError, DxgiWhy, FourCcWhy, HeaderProblem, NotDdsHint, Part, SurfaceName, Unsupported};
use crate::words::dds_error_text::{self, DdsErrorText};
use crate::words::template::fill;

impl DdsError {
    /// The refusal in the words of `text` (the UI language's [`DdsErrorText`]).
    pub fn message(&self, text: &DdsErrorText) -> String {
        match self {
            DdsError::Empty => text.empty.to_owned(),
            DdsError::NotDds { found, hint } => fill(text.not_dds, &[found, &hint.text(text)]),
            DdsError::TruncatedHeader { len } => fill(text.truncated_header, &[len]),
            DdsError::MissingDx10Header { len } => fill(text.missing_dx10_header, &[len]),
            DdsError::InvalidHeader { reason } => fill(text.invalid_header, &[&reason.text(text)]),
            DdsError::ZeroSize { width, height, depth_text, .. } => fill(text.zero_size, &[width, height, depth_text]),
            DdsError::TooLarge { width, height, depth_text, max, .. } => {
                fill(text.too_large, &[width, height, depth_text, max])
            }
            DdsError::TooManyMips { mips, size, max } => fill(text.too_many_mips, &[mips, size, max]),
            DdsError::TooManyLayers { layers, array_size, cube_faces, max } => {
                let what = match cube_faces {
                    Some(faces) => fill(text.layers_cubes, &[array_size, faces]),
                    None => fill(text.layers_array, &[array_size]),
                };
                fill(text.too_many_layers, &[layers, &what, max])
            }
            DdsError::UnsupportedFormat { what } => what.text(text),
            DdsError::Truncated { format, surface, needed, left } => {
                fill(text.truncated, &[format, &surface.text(text), needed, left])
            }
            DdsError::SizeOverflow { what } => fill(text.size_overflow, &[what]),
            DdsError::DecodedTooLarge { bytes, max } => fill(text.decoded_too_large, &[bytes, max]),
            DdsError::TooLargeForMemory { bytes } => fill(text.too_large_for_memory, &[bytes]),
            DdsError::OutOfRange { what, index, count } => fill(text.out_of_range, &[&what.text(text), index, count]),
            DdsError::Decode { format, reason } => fill(text.decode, &[format, reason]),
            DdsError::Encode { reason } => fill(text.encode, &[reason]),
        }
    }
}

impl std::fmt::Display for DdsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(&dds_error_text::EN))
    }
}

impl NotDdsHint {
    /// " (it looks like a PNG image)", or nothing.
    pub fn text(self, text: &DdsErrorText) -> &'static str {
        match self {
            NotDdsHint::Nothing => "",
            NotDdsHint::Png => text.looks_png,
            NotDdsHint::Jpeg => text.looks_jpeg,
            NotDdsHint::Ktx => text.looks_ktx,
            NotDdsHint::Gif => text.looks_gif,
            NotDdsHint::Bmp => text.looks_bmp,
            NotDdsHint::Radiance => text.looks_radiance,
            NotDdsHint::MagicCase => text.looks_magic_case,
        }
    }
}

impl HeaderProblem {
    pub fn text(&self, text: &DdsErrorText) -> String {
        match self {
            HeaderProblem::HeaderSize(size) => fill(text.header_size, &[size]),
            HeaderProblem::PixelFormatSize(size) => fill(text.header_pixel_format_size, &[size]),
            HeaderProblem::RgbBitCount(bits) => fill(text.header_rgb_bit_count, &[bits]),
            HeaderProblem::DxgiFormat(format) => fill(text.header_dxgi_format, &[format]),
            HeaderProblem::ResourceDimension(dimension) => fill(text.header_resource_dimension, &[dimension]),
            HeaderProblem::AlphaMode(mode) => fill(text.header_alpha_mode, &[mode]),
            HeaderProblem::VolumeArraySize(size) => fill(text.header_volume_array_size, &[size]),
            HeaderProblem::Ends => text.header_ends.to_owned(),
            HeaderProblem::CubeNot2d => text.header_cube_not_2d.to_owned(),
            HeaderProblem::CubeAndVolume => text.header_cube_and_volume.to_owned(),
            HeaderProblem::CubeNoFaces => text.header_cube_no_faces.to_owned(),
            HeaderProblem::Other(words) => fill(text.header_other, &[words]),
        }
    }
}

impl Unsupported {
    pub fn text(&self, text: &DdsErrorText) -> String {
        match self {
            Unsupported::LegacySigned { bits, masks } => fill(text.unsupported_legacy_signed, &[bits, masks]),
            Unsupported::LegacyMasks { bits, masks } => fill(text.unsupported_legacy_masks, &[bits, masks]),
            Unsupported::Dxgi { name, why } => {
                let why = match why {
                    DxgiWhy::Nothing => "",
                    DxgiWhy::Integer => text.dxgi_integer,
                    DxgiWhy::DepthStencil => text.dxgi_depth_stencil,
                    DxgiWhy::Typeless => text.dxgi_typeless,
                };
                fill(text.unsupported_dxgi, &[name, &why])
            }
            Unsupported::FourCc { code, why } => {
                let why = match why {
                    FourCcWhy::Nothing => "",
                    FourCcWhy::Atc => text.four_cc_atc,
                    FourCcWhy::Astc => text.four_cc_astc,
                    FourCcWhy::Etc => text.four_cc_etc,
                    FourCcWhy::Pvrtc => text.four_cc_pvrtc,
                };
                fill(text.unsupported_four_cc, &[code, &why])
            }
        }
    }
}

impl SurfaceName {
    pub fn text(&self, text: &DdsErrorText) -> String {
        match self {
            SurfaceName::Level { level } => fill(text.surface_level, &[level]),
            SurfaceName::Layer { layer, level } => fill(text.surface_layer, &[layer, level]),
            SurfaceName::Face { face, name, level } => fill(text.surface_face, &[face, name, level]),
            SurfaceName::CubeFace { cube, face, name, level } => {
                fill(text.surface_cube_face, &[cube, face, name, level])
            }
            SurfaceName::Data => text.surface_data.to_owned(),
        }
    }
}

impl Part {
    pub fn text(self, text: &DdsErrorText) -> &'static str {
        match self {
            Part::ArrayLayer => text.part_array_layer,
            Part::CubeFace => text.part_cube_face,
            Part::MipLevel => text.part_mip_level,
            Part::DepthSlice => text.part_depth_slice,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::words::dds_error_text_ko::KO;

    #[test]
    fn every_refusal_reads_in_either_language() {
        let short = DdsError::TruncatedHeader { len: 23 };
        assert_eq!(
            short.to_string(),
            "the file is too short to be a DDS file: it has 23 bytes, but the magic 'DDS ' and the header alone take 128"
        );
        assert!(short.message(&KO).contains("23바이트"), "{}", short.message(&KO));
        let png = DdsError::NotDds { found: "PNG".into(), hint: NotDdsHint::Png };
        assert!(png.message(&KO).contains("'PNG'") && png.message(&KO).contains("PNG 이미지"));
        let layers = DdsError::TooManyLayers { layers: 2400, array_size: 400, cube_faces: Some(6), max: 2048 };
        assert_eq!(
            layers.to_string(),
            "this file says it has 2400 texture slices (400 cube(s) of 6 faces), but at most 2048 are allowed"
        );
        let surface = SurfaceName::CubeFace { cube: 1, face: 0, name: "+X", level: 2 };
        assert_eq!(surface.text(&dds_error_text::EN), "cube 1 face 0 (+X), level 2");
        let unsupported = Unsupported::Dxgi { name: "R32_UINT".into(), why: DxgiWhy::Integer };
        assert_eq!(
            unsupported.text(&dds_error_text::EN),
            "this file's format, R32_UINT, is not one Texel Lab can decode (integer formats hold numbers, not colours)"
        );
        assert!(unsupported.text(&KO).contains("R32_UINT") && unsupported.text(&KO).contains("정수 포맷"));
        let range = DdsError::OutOfRange { what: Part::MipLevel, index: 3, count: 3 };
        assert_eq!(range.to_string(), "there is no mip level 3: this file has 3");
        assert!(range.message(&KO).starts_with("밉 수준 3"), "{}", range.message(&KO));
    }
}
