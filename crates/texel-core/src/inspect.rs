//! The texel inspector's arithmetic: what the GPU wrote for one pixel of a
//! lit scene (its inspection pass: object, uv, texC, derivatives, the
//! sampled value, the surface and the lit colour), fed into the CPU
//! reference sampler and the book's lighting, as a report a student can
//! follow number by number.

use crate::d3d12_sampler::{FilterMode, Lod, SampleResult, SamplerDesc, Texture2d, sample};
use crate::lighting::{DirectionalLight, Material, shininess_exponent};
use crate::words::inspect_text::InspectText;
use crate::words::template::fill;
use glam::Vec3;
use serde::Serialize;

/// What the inspection pass wrote for one pixel (all floats as the GPU had them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PixelData {
    /// Render item index (in the scene's drawing order) and material index.
    pub object: u32,
    pub material: u32,
    /// The mesh's (u, v) at the pixel.
    pub uv: [f32; 2],
    /// texC = (uv, 0, 1) x gTexTransform x gMatTransform.
    pub tex_c: [f32; 2],
    /// d(texC)/dx and d(texC)/dy (screen pixels).
    pub ddx: [f32; 2],
    pub ddy: [f32; 2],
    /// What the shader's d3d12_sample returned (linear for _SRGB textures, stored values for UNORM).
    pub gpu_sample: [f32; 4],
    /// World-space unit normal and position of the surface.
    pub normal: [f32; 3],
    pub position: [f32; 3],
    /// The lit colour the pixel shader computed, before it went to the target.
    pub lit: [f32; 4],
}

impl PixelData {
    /// From the inspection pass's words: seven groups of four u32, in the
    /// order the shader's `fs_inspect` modes write them (see `default.wgsl`).
    pub fn from_words(words: &[[u32; 4]; INSPECT_MODES]) -> Self {
        let f = |bits: u32| f32::from_bits(bits);
        let [a, b, c, d, e, g, h] = words;
        Self {
            object: a[0],
            material: a[1],
            uv: [f(a[2]), f(a[3])],
            tex_c: [f(b[0]), f(b[1])],
            ddx: [f(b[2]), f(b[3])],
            ddy: [f(c[0]), f(c[1])],
            gpu_sample: d.map(f),
            normal: [f(e[0]), f(e[1]), f(e[2])],
            position: [f(e[3]), f(g[0]), f(g[1])],
            lit: h.map(f),
        }
    }
}

/// How many groups of four words the inspection pass writes (one pass each).
pub const INSPECT_MODES: usize = 7;
/// A word the pass writes where nothing was drawn (the sky, the background).
pub const NOTHING: u32 = u32::MAX;

/// One light's part of the lit colour.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LightTerm {
    pub n_dot_l: f32,
    /// Strength x max(N.L, 0) x albedo.
    pub diffuse: [f32; 3],
    /// Strength x max(N.L, 0) x the book's scaled Blinn-Phong specular.
    pub specular: [f32; 3],
}

/// The book's lighting of one pixel (Default.hlsl with LightingUtil.hlsl).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Lighting {
    /// DiffuseAlbedo x the sample.
    pub albedo: [f32; 4],
    /// gAmbientLight x albedo.
    pub ambient: [f32; 3],
    pub lights: Vec<LightTerm>,
    /// ambient + every light: the pixel before it goes to the back buffer.
    pub lit: [f32; 3],
}

/// Recomputes the lighting of the shader on the CPU, given the sample.
pub fn lighting(
    sample: [f32; 4],
    material: &Material,
    ambient_light: [f32; 4],
    lights: &[DirectionalLight],
    normal: Vec3,
    position: Vec3,
    eye: Vec3,
) -> Lighting {
    let albedo: [f32; 4] = std::array::from_fn(|i| sample[i] * material.diffuse_albedo[i]);
    let a = Vec3::new(albedo[0], albedo[1], albedo[2]);
    let n = normal.normalize_or(Vec3::Y);
    let to_eye = (eye - position).normalize_or(Vec3::Z);
    let m = shininess_exponent(material.roughness);
    let r0 = Vec3::from(material.fresnel_r0);
    let ambient = Vec3::new(ambient_light[0], ambient_light[1], ambient_light[2]) * a;
    let mut total = ambient;
    let terms = lights
        .iter()
        .map(|light| {
            let l = -Vec3::from(light.direction);
            let n_dot_l = l.dot(n).max(0.0);
            let strength = Vec3::from(light.strength) * n_dot_l;
            let half = (to_eye + l).normalize_or(n);
            let roughness_factor = (m + 8.0) * half.dot(n).max(0.0).powf(m) / 8.0;
            let f0 = 1.0 - half.dot(l).clamp(0.0, 1.0);
            let fresnel = r0 + (Vec3::ONE - r0) * f0.powi(5);
            let spec = fresnel * roughness_factor;
            let spec = spec / (spec + Vec3::ONE);
            let (diffuse, specular) = (a * strength, spec * strength);
            total += diffuse + specular;
            LightTerm { n_dot_l, diffuse: diffuse.to_array(), specular: specular.to_array() }
        })
        .collect();
    Lighting { albedo, ambient: ambient.to_array(), lights: terms, lit: total.to_array() }
}

/// Texels around the sample on the finest level it read, addressed as the
/// sampler addresses its taps: what the magnifier draws, with texel
/// boundaries and the taps marked.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Magnifier {
    pub level: u32,
    /// Texel coordinate (before addressing) of the top-left texel shown.
    pub origin: [i64; 2],
    pub side: u32,
    /// Row by row, `side` x `side` linear RGBA values (the border colour where a texel is outside a BORDER axis).
    pub texels: Vec<[f32; 4]>,
    /// The sample position in texels of that level (u*W, v*H).
    pub at: [f32; 2],
    /// Which of the shown texels the sample tapped on that level, by (column, row), with their weights.
    pub taps: Vec<([u32; 2], f32)>,
}

/// Texels a side the magnifier shows.
pub const MAGNIFIER_SIDE: u32 = 8;

fn magnifier(texture: &Texture2d, sampler: &SamplerDesc, tex_c: [f32; 2], result: &SampleResult) -> Option<Magnifier> {
    let level_index = result.report.levels.iter().map(|l| l.level).min()?;
    let level = texture.levels.get(level_index as usize)?;
    let at = [tex_c[0] * level.width as f32, tex_c[1] * level.height as f32];
    let side = MAGNIFIER_SIDE;
    let half = i64::from(side / 2);
    let origin = [at[0].floor() as i64 - half + 1, at[1].floor() as i64 - half + 1];
    let mut texels = Vec::with_capacity((side * side) as usize);
    for row in 0..i64::from(side) {
        for column in 0..i64::from(side) {
            let x = sampler.address_u.resolve(origin[0] + column, level.width);
            let y = sampler.address_v.resolve(origin[1] + row, level.height);
            let value = match (x, y) {
                (Some(x), Some(y)) => level.texels.get((y * level.width + x) as usize).copied(),
                _ => None,
            };
            texels.push(value.unwrap_or(sampler.border_color));
        }
    }
    let taps = result
        .report
        .taps
        .iter()
        .filter(|tap| tap.level == level_index && tap.weight > 0.0)
        .filter_map(|tap| {
            let column = tap.unaddressed[0] - origin[0];
            let row = tap.unaddressed[1] - origin[1];
            ((0..i64::from(side)).contains(&column) && (0..i64::from(side)).contains(&row))
                .then_some(([column as u32, row as u32], tap.weight))
        })
        .collect();
    Some(Magnifier { level: level_index, origin, side, texels, at, taps })
}

/// The inspector's report of one pixel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    pub pixel: [u32; 2],
    pub object: String,
    pub material: String,
    pub data: PixelData,
    /// texC and its derivatives in texels of level 0.
    pub texels_ddx: [f32; 2],
    pub texels_ddy: [f32; 2],
    pub reference: SampleResult,
    /// Largest |GPU - CPU| over the four channels.
    pub difference: f32,
    /// The texture's bytes are `_SRGB` (decoded to linear when sampled) rather than UNORM.
    pub srgb: bool,
    pub magnifier: Option<Magnifier>,
    /// The book's lighting of the sample (lit scenes only).
    pub lighting: Option<Lighting>,
    /// Largest |GPU lit - CPU lit| over rgb (lit scenes only).
    pub lit_difference: Option<f32>,
}

/// What the report needs besides the pixel: the names, the texture as the
/// GPU has it (levels in the values the shader reads), the sampler, and in
/// a lit scene the material and the frame's lights.
pub struct Context<'a> {
    pub object: &'a str,
    pub material_name: &'a str,
    pub texture: &'a Texture2d,
    /// Its bytes are `_SRGB` (the levels hold them decoded), else UNORM.
    pub srgb: bool,
    pub sampler: &'a SamplerDesc,
    pub lighting: Option<LightingInput<'a>>,
}

/// A lit scene's material, ambient light, lights and eye.
pub struct LightingInput<'a> {
    pub material: &'a Material,
    pub ambient_light: [f32; 4],
    pub lights: &'a [DirectionalLight],
    pub eye: Vec3,
}

pub fn report(
    pixel: [u32; 2],
    data: PixelData,
    context: &Context<'_>,
) -> Result<Report, crate::d3d12_sampler::SampleError> {
    let lod = Lod::Gradients { ddx: data.ddx, ddy: data.ddy };
    let reference = sample(context.texture, context.sampler, data.tex_c, lod, 0.0)?;
    let difference = (0..4).map(|i| (reference.color[i] - data.gpu_sample[i]).abs()).fold(0.0, f32::max);
    let lighting = context.lighting.as_ref().map(|input| {
        lighting(
            data.gpu_sample,
            input.material,
            input.ambient_light,
            input.lights,
            Vec3::from(data.normal),
            Vec3::from(data.position),
            input.eye,
        )
    });
    let lit_difference =
        lighting.as_ref().map(|lit| (0..3).map(|i| (lit.lit[i] - data.lit[i]).abs()).fold(0.0, f32::max));
    let base = context.texture.levels.first().map_or((1.0, 1.0), |l| (l.width as f32, l.height as f32));
    Ok(Report {
        pixel,
        object: context.object.to_owned(),
        material: context.material_name.to_owned(),
        texels_ddx: [data.ddx[0] * base.0, data.ddx[1] * base.1],
        texels_ddy: [data.ddy[0] * base.0, data.ddy[1] * base.1],
        data,
        srgb: context.srgb,
        magnifier: magnifier(context.texture, context.sampler, data.tex_c, &reference),
        reference,
        difference,
        lighting,
        lit_difference,
    })
}

fn v2(v: [f32; 2]) -> String {
    format!("({:.5}, {:.5})", v[0], v[1])
}

fn v3(v: [f32; 3]) -> String {
    format!("({:.4}, {:.4}, {:.4})", v[0], v[1], v[2])
}

fn v4(v: [f32; 4]) -> String {
    format!("({:.4}, {:.4}, {:.4}, {:.4})", v[0], v[1], v[2], v[3])
}

impl Report {
    /// The bytes a tap's value was decoded from (the levels hold exact decodings of bytes).
    pub fn stored_bytes(&self, value: [f32; 4]) -> [u8; 4] {
        let unorm = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
        std::array::from_fn(|i| {
            if self.srgb && i < 3 { crate::image::srgb::linear_to_byte(value[i]) } else { unorm(value[i]) }
        })
    }

    /// The report as (name, value) rows, in the order the lecture follows,
    /// in English: what `texel inspect` prints ([`Report::rows_in`] with
    /// the English [`InspectText`]).
    pub fn rows(&self) -> Vec<(String, String)> {
        self.rows_in(&crate::words::inspect_text::EN)
    }

    /// The report as (name, value) rows, in the order the lecture follows,
    /// in the words of `text` (the UI language's [`InspectText`]). Only the
    /// words change with the language: the object and material names, the
    /// HLSL names and the numbers stay, and the JSON report has no words.
    pub fn rows_in(&self, text: &InspectText) -> Vec<(String, String)> {
        let r = &self.reference.report;
        let d = &self.data;
        let filter = |mode: FilterMode| match mode {
            FilterMode::Point => text.point,
            FilterMode::Linear => text.linear,
        };
        let steps =
            fill(if r.anisotropic_steps == 1 { text.step_one } else { text.step_many }, &[&r.anisotropic_steps]);
        let mut rows = vec![
            (text.row_pixel.to_owned(), format!("({}, {})", self.pixel[0], self.pixel[1])),
            (text.row_object.to_owned(), format!("{} ({})", self.object, self.material)),
            (text.row_mesh_uv.to_owned(), v2(d.uv)),
            (text.row_tex_c.to_owned(), v2(d.tex_c)),
            ("d(texC)/dx".to_owned(), fill(text.derivative, &[&v2(d.ddx), &v2(self.texels_ddx)])),
            ("d(texC)/dy".to_owned(), fill(text.derivative, &[&v2(d.ddy), &v2(self.texels_ddy)])),
            (
                "LOD".to_owned(),
                fill(
                    text.lod,
                    &[
                        &format!("{:.3}", r.computed_lod),
                        &format!("{:.2}", r.anisotropy_ratio),
                        &steps,
                        &format!("{:.3}", r.biased_lod),
                        &format!("{:.3}", r.clamped_lod),
                        &if r.magnified { text.magnified } else { text.minified },
                    ],
                ),
            ),
            (text.row_filters.to_owned(), fill(text.filters, &[&filter(r.texel_filter), &filter(r.mip_filter)])),
        ];
        for level in &r.levels {
            let [u, v] = d.tex_c;
            let (s, t) = (u * level.width as f32 - 0.5, v * level.height as f32 - 0.5);
            rows.push((
                fill(text.row_level, &[&level.level, &level.width, &level.height]),
                fill(
                    text.level,
                    &[
                        &format!("{:.3}", level.weight),
                        &s.floor(),
                        &format!("{:.3}", s - s.floor()),
                        &t.floor(),
                        &format!("{:.3}", t - t.floor()),
                    ],
                ),
            ));
        }
        rows.push((text.row_taps.to_owned(), fill(text.taps, &[&r.taps.len()])));
        for tap in r.taps.iter().filter(|tap| tap.weight > 0.0).take(16) {
            let texel = tap.texel.map_or(text.border.to_owned(), |[x, y]| format!("({x}, {y})"));
            let stored = tap
                .texel
                .map_or(String::new(), |_| fill(text.stored, &[&format!("{:?}", self.stored_bytes(tap.value))]));
            rows.push((
                fill(text.row_tap, &[&tap.level, &tap.unaddressed[0], &tap.unaddressed[1]]),
                fill(
                    text.tap,
                    &[
                        &texel,
                        &stored,
                        &if self.srgb { text.decoded } else { text.read_as },
                        &v4(tap.value),
                        &format!("{:.4}", tap.weight),
                    ],
                ),
            ));
        }
        rows.extend([
            (text.row_cpu_reference.to_owned(), v4(self.reference.color)),
            (text.row_gpu_sample.to_owned(), v4(d.gpu_sample)),
            ("|GPU - CPU|".to_owned(), format!("{:.5} ({:.2}/255)", self.difference, self.difference * 255.0)),
        ]);
        let Some(lighting) = &self.lighting else {
            rows.push((text.row_unlit.to_owned(), v3([d.lit[0], d.lit[1], d.lit[2]])));
            return rows;
        };
        rows.extend([
            (text.row_albedo.to_owned(), v4(lighting.albedo)),
            (text.row_ambient.to_owned(), v3(lighting.ambient)),
        ]);
        for (i, light) in lighting.lights.iter().enumerate() {
            rows.push((
                fill(text.row_light, &[&i]),
                fill(text.light, &[&format!("{:.3}", light.n_dot_l), &v3(light.diffuse), &v3(light.specular)]),
            ));
        }
        rows.extend([
            (text.row_lit_cpu.to_owned(), v3(lighting.lit)),
            (text.row_lit_gpu.to_owned(), v3([d.lit[0], d.lit[1], d.lit[2]])),
        ]);
        rows
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::three_point_rig;

    #[test]
    fn words_round_trip_the_floats() {
        let bits = |v: f32| v.to_bits();
        let words = [
            [3, 1, bits(0.25), bits(0.75)],
            [bits(1.5), bits(-2.0), bits(0.001), bits(0.0)],
            [bits(0.0), bits(0.002), 0, 0],
            [bits(0.5), bits(0.25), bits(0.125), bits(1.0)],
            [bits(0.0), bits(1.0), bits(0.0), bits(4.0)],
            [bits(5.0), bits(6.0), 0, 0],
            [bits(0.3), bits(0.2), bits(0.1), bits(1.0)],
        ];
        let data = PixelData::from_words(&words);
        assert_eq!((data.object, data.material, data.uv, data.tex_c), (3, 1, [0.25, 0.75], [1.5, -2.0]));
        assert_eq!((data.position, data.gpu_sample[2]), ([4.0, 5.0, 6.0], 0.125));
    }

    #[test]
    fn rows_are_worded_in_the_words_given() {
        use crate::words::inspect_text::EN;
        use crate::words::inspect_text_ko::KO;
        let bytes: Vec<u8> = (0..16u8).flat_map(|i| [i * 16, 255 - i * 16, 128, 255]).collect();
        let texture = Texture2d::from_srgb_rgba8(4, 4, &bytes).expect("texture");
        let sampler = crate::d3d12_sampler::StaticSamplerPreset::all()[2].desc;
        let data = PixelData { tex_c: [0.3, 0.6], ddx: [0.1, 0.0], ddy: [0.0, 0.1], ..PixelData::default() };
        let context = Context {
            object: "quad",
            material_name: "tiles",
            texture: &texture,
            srgb: true,
            sampler: &sampler,
            lighting: None,
        };
        let report = report([12, 34], data, &context).expect("a report");
        let en = report.rows();
        assert_eq!(en, report.rows_in(&EN), "rows() is the English");
        let ko = report.rows_in(&KO);
        assert_eq!(en.len(), ko.len());
        let value = |rows: &[(String, String)], name: &str| {
            rows.iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.clone())
                .unwrap_or_else(|| panic!("no {name}: {rows:?}"))
        };
        assert_eq!(value(&en, "object"), "quad (tiles)");
        assert_eq!(value(&ko, "물체"), "quad (tiles)", "object and material names are identifiers");
        assert_eq!(value(&en, "d(texC)/dx"), "(0.10000, 0.00000) uv = (0.40000, 0.00000) texels");
        assert_eq!(value(&ko, "d(texC)/dx"), "(0.10000, 0.00000) uv = (0.40000, 0.00000) 텍셀");
        assert_eq!(value(&en, "filters"), "texel Linear, mip Linear");
        assert_eq!(value(&ko, "필터"), "텍셀 선형, 밉 선형");
        let lod = value(&en, "LOD");
        assert!(
            lod.contains(" step") && lod.contains(") -> biased ") && lod.ends_with(": magnified (mag filter, level 0)")
        );
        assert!(value(&ko, "LOD").ends_with(": 확대 (확대 필터, 밉 수준 0)"));
        assert!(
            en.iter()
                .any(|(n, v)| n.starts_with("  level 0 (") && v.contains(": stored [") && v.contains("] decoded ("))
        );
        assert!(
            ko.iter().any(|(n, v)| n.starts_with("  밉 수준 0 (")
                && v.contains(": 저장값 [")
                && v.contains("], 디코딩 값 ("))
        );
        assert_eq!(value(&en, "CPU reference"), value(&ko, "CPU 기준값"));
        assert_eq!(value(&en, "|GPU - CPU|"), value(&ko, "|GPU - CPU|"));
        assert_eq!(en.last().map(|(n, _)| n.as_str()), Some("on screen (unlit)"));
    }

    #[test]
    fn ambient_only_is_the_ambient_times_the_albedo() {
        let material = Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.0; 3], roughness: 1.0 };
        let lit = lighting(
            [0.5; 4],
            &material,
            [0.6, 0.6, 0.6, 1.0],
            &three_point_rig([0.0; 3]),
            Vec3::Y,
            Vec3::ZERO,
            Vec3::Y * 5.0,
        );
        assert!((lit.lit[0] - 0.3).abs() < 1e-6, "{lit:?}");
        assert_eq!(lit.lights.len(), 3);
    }
}
