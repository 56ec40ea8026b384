//! The words of the texel inspector's report ([`crate::inspect::Report::rows_in`]):
//! the rows' names and the words between their numbers. Part of the
//! [`super::catalogue::Catalogue`]: English here (what `texel inspect`
//! prints), Korean in [`super::inspect_text_ko`]. `{0}`, `{1}` are filled
//! by [`super::template::fill`]; `row_*` are row names, the others values.
//! HLSL names (texC, gTexTransform, DiffuseAlbedo, N.L), `d(texC)/dx`, LOD
//! and the numbers stay as they are; the JSON report has no words.

#[derive(Debug)]
pub struct InspectText {
    pub row_pixel: &'static str,
    pub row_object: &'static str,
    pub row_mesh_uv: &'static str,
    pub row_tex_c: &'static str,
    /// A derivative: {0} in uv, {1} in texels of level 0.
    pub derivative: &'static str,
    /// {0} the LOD, {1} the anisotropy ratio, {2} `step_one`/`step_many`, {3} biased, {4} clamped, {5} `magnified`/`minified`.
    pub lod: &'static str,
    /// {0}: 1 anisotropic step.
    pub step_one: &'static str,
    /// {0}: the anisotropic steps (not 1).
    pub step_many: &'static str,
    pub magnified: &'static str,
    pub minified: &'static str,
    pub row_filters: &'static str,
    /// {0} the texel filter, {1} the mip filter (`point` or `linear`).
    pub filters: &'static str,
    pub point: &'static str,
    pub linear: &'static str,
    /// {0} the level, {1} x {2} its size.
    pub row_level: &'static str,
    /// {0} the weight; {1} + {2} and {3} + {4}: the integer and fractional parts.
    pub level: &'static str,
    pub row_taps: &'static str,
    /// {0}: how many texels were fetched.
    pub taps: &'static str,
    /// {0} the level, ({1}, {2}) the tap's texel before addressing.
    pub row_tap: &'static str,
    /// {0} the texel read (or `border`), {1} `stored` or nothing, {2} `decoded`/`read_as`, {3} the value, {4} the weight.
    pub tap: &'static str,
    /// A tap outside a BORDER axis.
    pub border: &'static str,
    /// {0}: the stored bytes (ends with what separates it from the next word).
    pub stored: &'static str,
    /// The value of an `_SRGB` texel, decoded to linear.
    pub decoded: &'static str,
    /// The value of a UNORM texel.
    pub read_as: &'static str,
    pub row_cpu_reference: &'static str,
    pub row_gpu_sample: &'static str,
    pub row_unlit: &'static str,
    pub row_albedo: &'static str,
    pub row_ambient: &'static str,
    /// {0}: the light's index.
    pub row_light: &'static str,
    /// {0} N.L, {1} the diffuse part, {2} the specular part.
    pub light: &'static str,
    pub row_lit_cpu: &'static str,
    pub row_lit_gpu: &'static str,
}

pub static EN: InspectText = InspectText {
    row_pixel: "pixel",
    row_object: "object",
    row_mesh_uv: "mesh uv",
    row_tex_c: "texC (after gTexTransform, gMatTransform)",
    derivative: "{0} uv = {1} texels",
    lod: "{0} (anisotropy {1}, {2}) -> biased {3} -> clamped {4}: {5}",
    step_one: "{0} step",
    step_many: "{0} steps",
    magnified: "magnified (mag filter, level 0)",
    minified: "minified",
    row_filters: "filters",
    filters: "texel {0}, mip {1}",
    point: "Point",
    linear: "Linear",
    row_level: "level {0} ({1} x {2})",
    level: "weight {0}; u*W - 0.5 = {1} + {2}, v*H - 0.5 = {3} + {4}",
    row_taps: "taps",
    taps: "{0} texel fetches",
    row_tap: "  level {0} ({1}, {2})",
    tap: "-> {0}: {1}{2} {3} x weight {4}",
    border: "border",
    stored: "stored {0} ",
    decoded: "decoded",
    read_as: "read as",
    row_cpu_reference: "CPU reference",
    row_gpu_sample: "GPU sample",
    row_unlit: "on screen (unlit)",
    row_albedo: "albedo = DiffuseAlbedo x sample",
    row_ambient: "ambient = gAmbientLight x albedo",
    row_light: "light {0}",
    light: "N.L {0}: diffuse {1} + specular {2}",
    row_lit_cpu: "lit (CPU)",
    row_lit_gpu: "lit (GPU)",
};
