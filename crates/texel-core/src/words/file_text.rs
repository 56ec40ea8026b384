//! The words of opening a file (a PNG, JPEG or DDS file picked, dropped or
//! fetched): what the file is, how it went up, where the scene put it, and
//! why it was refused. texel-render hands the facts (`texel_render::opened`,
//! `RenderError::message`) and words them in the UI language's table. Part
//! of the [`super::catalogue::Catalogue`]: English here, Korean in
//! [`super::file_text_ko`]. `{0}`, `{1}` are filled by
//! [`super::template::fill`]; file names, format names (DXGI, "PNG",
//! "RGBA8") and numbers stay as they are.

#[derive(Debug)]
pub struct FileText {
    /// A file and what it is: {0} its name, {1} `dds_file` or `image_file`.
    pub file: &'static str,
    /// {0} the name, {1} what it is, {2} how it went up.
    pub file_uploaded: &'static str,
    /// {0} the DXGI format, {1} x {2} the size, {3} the mip levels.
    pub dds_file: &'static str,
    /// {0} "PNG" or "JPEG", {1} x {2} the size.
    pub image_file: &'static str,
    /// A PNG's or JPEG's mip chain: {0} the levels, {1} "RGBA8" or "RGBA8 sRGB".
    pub image_levels: &'static str,
    /// A PNG or JPEG as a lit material's diffuse map.
    pub image_as_colour_space: &'static str,
    /// {0} the file, {1} the material.
    pub now_material: &'static str,
    /// The filtering scene's ground plane; {0}: the file.
    pub now_ground_plane: &'static str,
    /// The texture-coordinate scene's triangle; {0}: the file.
    pub now_triangle: &'static str,
    /// The address-mode scene's quads; {0}: the file.
    pub now_quads: &'static str,
    /// The normal-map scene's bricks; {0}: the file.
    pub now_bricks_colour: &'static str,
    /// {0}: the file.
    pub now_bricks_normal: &'static str,
    /// {0}: the file, a two-channel normal map.
    pub now_bricks_normal_two_channel: &'static str,
    /// The DDS viewer: {0} the name, {1} the format, {2} x {3} x {4} the size, {5} the mips, {6} the layers.
    pub opened_in_viewer: &'static str,
    /// {0}: the file's name.
    pub not_an_image: &'static str,
    /// {0} the name, {1} the image decoder's own words.
    pub not_decoded: &'static str,
    /// {0}: the name.
    pub no_image: &'static str,
    /// {0} the name, {1} the image encoder's own words.
    pub not_scaled: &'static str,
    /// {0}: the name.
    pub wrong_byte_count: &'static str,
    /// {0}: the name.
    pub not_here: &'static str,
    /// {0} the name, {1} why.
    pub not_opened: &'static str,
    /// {0} the name, {1} why.
    pub not_shown: &'static str,
    /// {0} x {1} the size, {2} the device's largest side.
    pub target_too_large: &'static str,
    /// {0} x {1}{2} the size (" x 16" for a volume), {3} the device's largest side.
    pub upload_too_large: &'static str,
    /// {0} the layers, {1} the device's most.
    pub upload_too_many_layers: &'static str,
    /// {0}: the format.
    pub upload_no_block_layout: &'static str,
    /// {0} x {1} the size, {2} the bytes it needs, {3} the bytes given.
    pub image_wrong_length: &'static str,
    /// {0} x {1}: the size.
    pub image_too_large: &'static str,
}

pub static EN: FileText = FileText {
    file: "{0} ({1})",
    file_uploaded: "{0} ({1}; {2})",
    dds_file: "DDS {0} {1} x {2}, {3} mips",
    image_file: "{0} {1} x {2}",
    image_levels: "{0} levels in {1}",
    image_as_colour_space: "RGBA8, UNORM as the book or _SRGB as the colour space says",
    now_material: "{0} is now the {1} material's diffuse map",
    now_ground_plane: "{0} is now on the ground plane",
    now_triangle: "{0} is now on the triangle",
    now_quads: "{0} is now the quads' texture",
    now_bricks_colour: "{0} is now the bricks' colour map (name a file *_n.png or *normal* to load a normal map)",
    now_bricks_normal: "{0} is now the bricks' normal map",
    now_bricks_normal_two_channel: "{0} is now the bricks' normal map; two-channel (z reconstructed) switched on",
    opened_in_viewer: "opened {0}: {1} {2} x {3} x {4}, {5} mips, {6} layer(s)",
    not_an_image: "{0} is not a PNG, JPEG or DDS file",
    not_decoded: "{0} could not be decoded: {1}",
    no_image: "{0} has no image",
    not_scaled: "{0} could not be scaled: {1}",
    wrong_byte_count: "{0} has the wrong number of bytes",
    not_here: "this scene does not open files (not opening {0}); the DDS viewer does",
    not_opened: "{0} could not be opened: {1}",
    not_shown: "{0} could not be shown: {1}",
    target_too_large: "a {0} x {1} target is outside this device's limit of {2} texels a side",
    upload_too_large: "this {0} x {1}{2} texture is larger than this device allows: at most {3} texels a side",
    upload_too_many_layers: "this texture has {0} layers (array slices times cube faces), more than this device allows ({1})",
    upload_no_block_layout: "{0} cannot be shown: there is no block layout to upload (bi-planar video formats are not supported)",
    image_wrong_length: "an image of {0} x {1} texels needs {2} bytes, got {3}",
    image_too_large: "an image of {0} x {1} texels is too large for this machine's memory",
};
