//! Why the DDS reader refused a file, one template a refusal (see
//! `crate::dds::DdsError::message`), with the parts some refusals name (what
//! the file looks like instead, which header field is wrong, why a format
//! cannot be decoded, which surface is cut short). Part of the
//! [`super::catalogue::Catalogue`]: English here, Korean in
//! [`super::dds_error_text_ko`]. `{0}`, `{1}` are filled by
//! [`super::template::fill`]; DXGI format names, FourCCs, face names (+X ...
//! -Z), bit masks and numbers stay as they are.

#[derive(Debug)]
pub struct DdsErrorText {
    pub empty: &'static str,
    /// {0} the file's first bytes (printable ones), {1} one of the `looks_*` or nothing.
    pub not_dds: &'static str,
    pub looks_png: &'static str,
    pub looks_jpeg: &'static str,
    pub looks_ktx: &'static str,
    pub looks_gif: &'static str,
    pub looks_bmp: &'static str,
    pub looks_radiance: &'static str,
    pub looks_magic_case: &'static str,
    /// {0}: the file's length in bytes.
    pub truncated_header: &'static str,
    /// {0}: the file's length in bytes.
    pub missing_dx10_header: &'static str,
    /// {0}: one of the `header_*`.
    pub invalid_header: &'static str,
    /// {0}: the size field.
    pub header_size: &'static str,
    /// {0}: the pixel format's size field.
    pub header_pixel_format_size: &'static str,
    /// {0}: the bits per texel.
    pub header_rgb_bit_count: &'static str,
    /// {0}: the DXGI format's number.
    pub header_dxgi_format: &'static str,
    /// {0}: the resource dimension.
    pub header_resource_dimension: &'static str,
    /// {0}: the alpha mode.
    pub header_alpha_mode: &'static str,
    /// {0}: the array size.
    pub header_volume_array_size: &'static str,
    pub header_ends: &'static str,
    pub header_cube_not_2d: &'static str,
    pub header_cube_and_volume: &'static str,
    pub header_cube_no_faces: &'static str,
    /// {0} the header reader's own words.
    pub header_other: &'static str,
    /// {0} x {1}{2}: the size (" x 16" for a volume's depth).
    pub zero_size: &'static str,
    /// {0} x {1}{2} the size, {3} the largest side allowed.
    pub too_large: &'static str,
    /// {0} the mip levels, {1} the size ("256 x 256"), {2} the most it can have.
    pub too_many_mips: &'static str,
    /// {0} the slices, {1} `layers_array` or `layers_cubes`, {2} the most allowed.
    pub too_many_layers: &'static str,
    /// {0}: the array size.
    pub layers_array: &'static str,
    /// {0} the cubes, {1} the faces of each.
    pub layers_cubes: &'static str,
    /// {0} the bits per texel, {1} the bit masks.
    pub unsupported_legacy_signed: &'static str,
    /// {0} the bits per texel, {1} the bit masks.
    pub unsupported_legacy_masks: &'static str,
    /// {0} the DXGI format, {1} one of the `dxgi_*` or nothing.
    pub unsupported_dxgi: &'static str,
    pub dxgi_integer: &'static str,
    pub dxgi_depth_stencil: &'static str,
    pub dxgi_typeless: &'static str,
    /// {0} the FourCC, {1} one of the `four_cc_*` or nothing.
    pub unsupported_four_cc: &'static str,
    pub four_cc_atc: &'static str,
    pub four_cc_astc: &'static str,
    pub four_cc_etc: &'static str,
    pub four_cc_pvrtc: &'static str,
    /// {0} the format, {1} one of the `surface_*`, {2} the bytes it needs, {3} the bytes left.
    pub truncated: &'static str,
    /// {0}: the mip level.
    pub surface_level: &'static str,
    /// {0} the array slice, {1} the mip level.
    pub surface_layer: &'static str,
    /// {0} the face, {1} its name (+X ... -Z), {2} the mip level.
    pub surface_face: &'static str,
    /// {0} the cube, {1} the face, {2} its name, {3} the mip level.
    pub surface_cube_face: &'static str,
    pub surface_data: &'static str,
    /// {0}: which size (the reader's own words).
    pub size_overflow: &'static str,
    /// {0} the bytes, {1} the limit.
    pub decoded_too_large: &'static str,
    /// {0}: the bytes.
    pub too_large_for_memory: &'static str,
    /// {0} one of the `part_*`, {1} its index, {2} how many the file has.
    pub out_of_range: &'static str,
    pub part_array_layer: &'static str,
    pub part_cube_face: &'static str,
    pub part_mip_level: &'static str,
    pub part_depth_slice: &'static str,
    /// {0} the format, {1} the decoder's own words.
    pub decode: &'static str,
    /// {0}: the writer's own words.
    pub encode: &'static str,
}

pub static EN: DdsErrorText = DdsErrorText {
    empty: "the file is empty",
    not_dds: "not a DDS file: it starts with '{0}' instead of 'DDS '{1}",
    looks_png: " (it looks like a PNG image)",
    looks_jpeg: " (it looks like a JPEG image)",
    looks_ktx: " (it looks like a KTX texture)",
    looks_gif: " (it looks like a GIF image)",
    looks_bmp: " (it looks like a BMP image)",
    looks_radiance: " (it looks like a Radiance HDR image)",
    looks_magic_case: " (the magic must be exactly 'DDS ' with a capital DDS and a space)",
    truncated_header: "the file is too short to be a DDS file: it has {0} bytes, but the magic 'DDS ' and the header alone take 128",
    missing_dx10_header: "the header says a DX10 header follows (FourCC 'DX10'), but the file ends after {0} bytes; a DDS file with a DX10 header has at least 148",
    invalid_header: "the DDS header is invalid: {0}",
    header_size: "its size field says {0} bytes, but a DDS header is always 124",
    header_pixel_format_size: "its pixel-format size field says {0} bytes, but it must be 32",
    header_rgb_bit_count: "the legacy pixel format says {0} bits per texel; only 8, 16, 24 and 32 exist",
    header_dxgi_format: "the DX10 header names DXGI format {0}, which does not exist",
    header_resource_dimension: "the DX10 header's resource dimension is {0}; a texture must be 2 (1D), 3 (2D) or 4 (3D)",
    header_alpha_mode: "the DX10 header's alpha mode is {0}; only 0 to 4 exist",
    header_volume_array_size: "a volume (3D) texture must have array size 1, this one says {0}",
    header_ends: "the file ends inside its header",
    header_cube_not_2d: "the DX10 header says cube map, but only a 2D texture can be one",
    header_cube_and_volume: "the header says both cube map and volume",
    header_cube_no_faces: "the header says cube map, but names none of its six faces",
    header_other: "{0}",
    zero_size: "this file says it is {0} x {1}{2}: every side must be at least 1 texel",
    too_large: "this file says it is {0} x {1}{2}, but the largest side allowed is {3} texels",
    too_many_mips: "this file says it has {0} mip levels, but a {1} texture can have at most {2}",
    too_many_layers: "this file says it has {0} texture slices ({1}), but at most {2} are allowed",
    layers_array: "{0} array slices",
    layers_cubes: "{0} cube(s) of {1} faces",
    unsupported_legacy_signed: "this legacy {0}-bit format is signed (bump map) or YUV with masks {1}, which Texel Lab cannot decode",
    unsupported_legacy_masks: "this legacy {0}-bit pixel format has bit masks {1} that describe no usable channel",
    unsupported_dxgi: "this file's format, {0}, is not one Texel Lab can decode{1}",
    dxgi_integer: " (integer formats hold numbers, not colours)",
    dxgi_depth_stencil: " (a depth-stencil format)",
    dxgi_typeless: " (a typeless format: the file does not say how to read its bits)",
    unsupported_four_cc: "the legacy FourCC '{0}' names a format Texel Lab cannot decode{1}",
    four_cc_atc: " (ATC, a Qualcomm mobile format)",
    four_cc_astc: " (ASTC in a legacy FourCC, which no D3D tool writes; DX10 ASTC files are read)",
    four_cc_etc: " (ETC, a mobile format)",
    four_cc_pvrtc: " (PVRTC, a PowerVR mobile format)",
    truncated: "{0} data is truncated: {1} needs {2} bytes, the file has {3} left",
    surface_level: "level {0}",
    surface_layer: "layer {0}, level {1}",
    surface_face: "face {0} ({1}), level {2}",
    surface_cube_face: "cube {0} face {1} ({2}), level {3}",
    surface_data: "the data",
    size_overflow: "the sizes in this header do not fit in 64-bit arithmetic: {0}",
    decoded_too_large: "decoding every surface of this file would take {0} bytes, more than the limit of {1}",
    too_large_for_memory: "this needs {0} bytes in one piece, more than this machine can address",
    out_of_range: "there is no {0} {1}: this file has {2}",
    part_array_layer: "array slice",
    part_cube_face: "cube face",
    part_mip_level: "mip level",
    part_depth_slice: "depth slice",
    decode: "could not decode {0}: {1}",
    encode: "cannot write this DDS file: {0}",
};
