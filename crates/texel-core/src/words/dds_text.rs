//! The words of the DDS viewer that texel-core and texel-render make: the
//! sample files' descriptions, what the picture shows, how the file reaches
//! the GPU and why, and the header table's words. Part of the
//! [`super::catalogue::Catalogue`]: English here, Korean in
//! [`super::dds_text_ko`]. `{0}`, `{1}` are filled by
//! [`super::template::fill`]. DXGI and wgpu format names, cube face names
//! (+X ... -Z), file names and numbers stay as they are; the JSON of
//! `texel dds info` keeps its own values ("cube", "legacy").

#[derive(Debug)]
pub struct DdsText {
    /// [`crate::dds::samples::SAMPLES`], one field a file (see [`crate::dds::samples::description`]).
    pub sample_cube: &'static str,
    pub sample_array: &'static str,
    pub sample_volume: &'static str,
    pub sample_bricks_bc7: &'static str,
    /// The viewer's own sample: {0} its file name, {1} x {2} its size, {3} its mip levels.
    pub generated_sample: &'static str,
    /// What the picture shows: {0} the mip, {1} its size ("8 x 8" or "8 x 8 x 2").
    pub showing_mip: &'static str,
    /// Appended for a volume; {0}: the slice.
    pub showing_slice: &'static str,
    /// Appended for an array; {0}: the layer.
    pub showing_layer: &'static str,
    /// Appended for a cube map; {0}: the face (+X ... -Z).
    pub showing_face: &'static str,
    /// Appended for a cube map unfolded as a cross.
    pub showing_all_faces: &'static str,
    /// The header table's dimension of a cube map (the JSON says "cube").
    pub dimension_cube: &'static str,
    /// The header table's legacy header (the JSON says "legacy").
    pub header_legacy: &'static str,
    /// {0}: the file's format.
    pub upload_native: &'static str,
    /// {0} the file's format, {1} the format it is decoded to, {2} one of the `reason_*`.
    pub upload_cpu: &'static str,
    /// {0} x {1} the file's size, {2} the device's largest side.
    pub not_uploadable: &'static str,
    pub reason_forced: &'static str,
    pub reason_no_bc: &'static str,
    /// {0} x {1}: level 0's size.
    pub reason_not_block_aligned: &'static str,
    pub reason_no_bc_volumes: &'static str,
    pub reason_no_bgra_on_gl: &'static str,
    pub reason_float32_not_filterable: &'static str,
    /// {0}: the file's format.
    pub reason_no_native_format: &'static str,
}

pub static EN: DdsText = DdsText {
    sample_cube: "cube map, six labelled faces, BC1 sRGB, mips",
    sample_array: "texture array of 4 numbered layers, BC1 sRGB, mips",
    sample_volume: "volume texture, 64 x 64 x 8 numbered slices, RGBA8 sRGB",
    sample_bricks_bc7: "bricks, BC7 sRGB, mips",
    generated_sample: "{0} (generated: BC1 sRGB, {1} x {2}, {3} mips)",
    showing_mip: "mip {0} ({1})",
    showing_slice: ", slice {0}",
    showing_layer: ", layer {0}",
    showing_face: ", face {0}",
    showing_all_faces: ", all faces",
    dimension_cube: "cube",
    header_legacy: "legacy",
    upload_native: "{0} uploaded natively",
    upload_cpu: "{0} decoded on the CPU to {1} {2}",
    not_uploadable: "not uploadable here: {0} x {1} is over this device's {2} texels a side",
    reason_forced: "because the CPU path was asked for",
    reason_no_bc: "because this device has no BC support",
    reason_not_block_aligned: "because level 0 is {0} x {1}, and WebGPU uploads BC data only when both sides are multiples of 4",
    reason_no_bc_volumes: "because this device cannot keep BC data in a 3D texture",
    reason_no_bgra_on_gl: "because OpenGL ES / WebGL2 cannot upload BGRA texels",
    reason_float32_not_filterable: "because this device cannot filter RGBA32F textures (it can filter RGBA16F)",
    reason_no_native_format: "because the GPU has no format that stores {0} as it is",
};
