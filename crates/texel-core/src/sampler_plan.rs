//! How a `D3D12_SAMPLER_DESC` runs on WebGPU / WebGL2 / native wgpu: which
//! part a plain wgpu sampler can do, and what the shader must emulate.
//!
//! WebGPU has no BORDER, no MIRROR_ONCE, no border colours, no sampler LOD
//! bias, and refuses `lodMinClamp > lodMaxClamp` or a negative `lodMinClamp`.
//! The plan maps everything else onto a wgpu sampler (no wgpu types here, so
//! the plan is testable everywhere) and fills the uniform the shared WGSL
//! (`texel-render/src/shaders/sampling.wgsl`) reads to do the rest:
//! - MIRROR_ONCE: the shader samples `|u|` with a CLAMP sampler (mirroring
//!   once about 0 and then clamping is exactly that), with the gradients'
//!   sign flipped where `u < 0`.
//! - MipLODBias: the shader passes it as `textureSampleBias`'s bias, or adds
//!   it to `SampleLevel`'s LOD; the sampler's LOD clamps then apply after it,
//!   as D3D12's do.
//! - BORDER: the shader samples by hand, as the CPU reference does
//!   (docs/ARCHITECTURE.md, "Sampler semantics"): the LOD from the uv derivatives, the mip levels, and every tap read
//!   with `textureLoad` and addressed per tap, the border colour taking the
//!   place of out-of-range taps. A native ClampToBorder sampler is used only
//!   when a test asks for it as a cross-check.

use crate::d3d12_sampler::{AddressMode, AnisotropyUse, FilterMode, FilterReduction, SamplerDesc, WebGpuColourSupport};
use crate::words::sampler_text::SamplerText;
use crate::words::template::fill;
use serde::Serialize;

/// The LOD range wgpu samplers get at most: more levels than any texture has
/// (a 2^32 texel side), and a value every backend accepts, unlike `FLT_MAX`.
pub const NATIVE_MAX_LOD: f32 = 32.0;

/// A wgpu address mode (`ClampToBorder` carries one of its three colours).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NativeAddress {
    Repeat,
    MirrorRepeat,
    ClampToEdge,
    ClampToBorder(NativeBorder),
}

/// The border colours wgpu's `ClampToBorder` offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NativeBorder {
    TransparentBlack,
    OpaqueBlack,
    OpaqueWhite,
}

impl NativeBorder {
    /// The native colour equal to `rgba`, if any.
    pub fn matching(rgba: [f32; 4]) -> Option<NativeBorder> {
        match rgba {
            [0.0, 0.0, 0.0, 0.0] => Some(Self::TransparentBlack),
            [0.0, 0.0, 0.0, 1.0] => Some(Self::OpaqueBlack),
            [1.0, 1.0, 1.0, 1.0] => Some(Self::OpaqueWhite),
            _ => None,
        }
    }
}

/// Everything a `wgpu::SamplerDescriptor` needs, as plain data. LOD clamps
/// are stored as bits so the struct can key a sampler cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct NativeSampler {
    pub address: [NativeAddress; 3],
    pub mag: FilterMode,
    pub min: FilterMode,
    pub mip: FilterMode,
    lod_min_bits: u32,
    lod_max_bits: u32,
    pub anisotropy_clamp: u16,
}

impl NativeSampler {
    /// The manual path reads texels with `textureLoad` and never samples, so
    /// every manual plan binds this one sampler. (Software rasterisers such
    /// as lavapipe compile a shader variant per sampler state: fewer states,
    /// fewer variants.)
    pub const UNUSED_BY_MANUAL_PATH: NativeSampler = NativeSampler {
        address: [NativeAddress::ClampToEdge; 3],
        mag: FilterMode::Linear,
        min: FilterMode::Linear,
        mip: FilterMode::Linear,
        lod_min_bits: 0,
        lod_max_bits: NATIVE_MAX_LOD.to_bits(),
        anisotropy_clamp: 1,
    };

    pub fn lod_min_clamp(&self) -> f32 {
        f32::from_bits(self.lod_min_bits)
    }
    pub fn lod_max_clamp(&self) -> f32 {
        f32::from_bits(self.lod_max_bits)
    }
}

/// Which way the shader samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SamplePath {
    /// The wgpu sampler filters (with MIRROR_ONCE folded and the bias passed by the shader).
    Hardware,
    /// The shader filters by hand with `textureLoad` (BORDER on some axis).
    Manual,
}

/// What the device offers beyond core WebGPU.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BackendSupport {
    /// wgpu's ADDRESS_MODE_CLAMP_TO_BORDER (native Vulkan / D3D12 / Metal).
    pub clamp_to_border: bool,
    /// Whether `anisotropy_clamp > 1` does anything (WebGL2 without the extension: no).
    pub anisotropic_filtering: bool,
}

/// One thing the web cannot express directly, and what is done instead.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Emulation {
    /// The D3D12 feature, e.g. `AddressU = BORDER` (identifiers and numbers only).
    pub feature: String,
    /// What runs instead (worded by [`Instead::text`]).
    pub instead: Instead,
}

impl Emulation {
    /// "feature: what runs instead", in the words of `text`.
    pub fn text(&self, text: &SamplerText) -> String {
        format!("{}: {}", self.feature, self.instead.text(text))
    }
}

/// What runs instead of a D3D12 feature WebGPU lacks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Instead {
    /// A MINIMUM_/MAXIMUM_/COMPARISON_ filter sampled as the standard one, and why WebGPU cannot do it.
    StandardFilter(WebGpuColourSupport),
    /// MIRROR_ONCE: |coordinate| through a CLAMP sampler.
    MirrorOnceFolded,
    /// BORDER: the shader's manual path.
    ManualBorder,
    /// MipLODBias: passed by the shader.
    ShaderBias,
    /// MinLOD > MaxLOD: both clamps get MinLOD.
    BothClampsMinLod,
}

impl Instead {
    /// In the words of `text` (the UI language's [`SamplerText`]; the CLI passes the English one).
    pub fn text(self, text: &SamplerText) -> String {
        match self {
            Self::StandardFilter(support) => fill(text.instead_standard_filter, &[&support.explanation(text)]),
            Self::MirrorOnceFolded => text.instead_mirror_once.to_owned(),
            Self::ManualBorder => text.instead_manual_border.to_owned(),
            Self::ShaderBias => text.instead_bias.to_owned(),
            Self::BothClampsMinLod => text.instead_inverted_lod.to_owned(),
        }
    }
}

/// A fact worth telling the student that changes nothing in the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlanNote {
    /// BORDER through wgpu's ClampToBorder (a test's cross-check), on `axis` (AddressU or AddressV).
    NativeBorder { axis: &'static str },
    /// MaxAnisotropy with a filter that ignores it (the rule, as [`AnisotropyUse::explanation`] words it).
    AnisotropyIgnored(AnisotropyUse),
    /// ANISOTROPIC on a device without anisotropic filtering: trilinear.
    NoAnisotropicFiltering,
    /// A MaxAnisotropy outside 1-16.
    MaxAnisotropyOutOfRange(u32),
}

impl PlanNote {
    /// In the words of `text`.
    pub fn text(self, text: &SamplerText) -> String {
        match self {
            Self::NativeBorder { axis } => fill(text.note_native_border, &[&axis]),
            Self::AnisotropyIgnored(rule) => rule.explanation(text),
            Self::NoAnisotropicFiltering => text.note_no_anisotropic_filtering.to_owned(),
            Self::MaxAnisotropyOutOfRange(value) => fill(text.note_max_anisotropy_range, &[&value]),
        }
    }
}

/// The plan for one sampler description on one backend. It holds no words:
/// the panels word its emulations and notes in the UI's language
/// ([`Emulation::text`], [`PlanNote::text`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SamplerPlan {
    pub native: NativeSampler,
    pub path: SamplePath,
    pub emulations: Vec<Emulation>,
    /// Facts worth telling the student that change nothing in the picture
    /// (for example a MaxAnisotropy the filter ignores).
    pub notes: Vec<PlanNote>,
    pub uniform: SamplingUniformData,
}

/// What `sampling.wgsl`'s `SamplingParams` holds, as plain data; the renderer
/// adds the texture's size and level count and uploads it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SamplingUniformData {
    /// Linear RGBA.
    pub border_color: [f32; 4],
    /// `D3D12_TEXTURE_ADDRESS_MODE` values (1-5) of U and V.
    pub address_uv: [u32; 2],
    pub path: SamplePath,
    /// Bit 0 min linear, bit 1 mag linear, bit 2 mip linear, bit 3 anisotropic.
    pub filter_bits: u32,
    pub mip_lod_bias: f32,
    /// `MinLOD`/`MaxLOD` as D3D12 applies them (`max(min(L, MaxLOD), MinLOD)`),
    /// used by the manual path; finite (`FLT_MAX` becomes [`NATIVE_MAX_LOD`]'s
    /// square, still beyond any chain).
    pub min_lod: f32,
    pub max_lod: f32,
    pub max_anisotropy: f32,
}

/// Bits of [`SamplingUniformData::filter_bits`].
pub mod filter_bits {
    pub const MIN_LINEAR: u32 = 1;
    pub const MAG_LINEAR: u32 = 2;
    pub const MIP_LINEAR: u32 = 4;
    pub const ANISOTROPIC: u32 = 8;
}

/// Options a test uses to take the native path where one exists.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanOptions {
    /// Use wgpu's ClampToBorder (when supported and the colour is one of its
    /// three) instead of emulating BORDER: a cross-check, never the app's path.
    pub native_border: bool,
}

fn finite_lod(value: f32) -> f32 {
    // The manual path computes in f32; keep the clamp finite but beyond any chain.
    value.clamp(-NATIVE_MAX_LOD * NATIVE_MAX_LOD, NATIVE_MAX_LOD * NATIVE_MAX_LOD)
}

/// Plans `desc` for a backend. MINIMUM_/MAXIMUM_/COMPARISON_ filters are
/// planned as their standard filter, with an emulation entry saying so (the
/// sampler panel does not offer them for colour sampling).
pub fn plan(desc: &SamplerDesc, support: BackendSupport, options: PlanOptions) -> SamplerPlan {
    let mut emulations = Vec::new();
    let mut notes = Vec::new();
    let filter = desc.filter;
    if filter.reduction() != FilterReduction::Standard {
        emulations.push(Emulation {
            feature: format!("Filter = {}", filter.d3d12_name()),
            instead: Instead::StandardFilter(filter.webgpu_colour_support()),
        });
    }

    let border_natively =
        options.native_border && support.clamp_to_border && NativeBorder::matching(desc.border_color).is_some();
    let uses_border = [desc.address_u, desc.address_v].contains(&AddressMode::Border);
    let path = if uses_border && !border_natively { SamplePath::Manual } else { SamplePath::Hardware };

    let native_address = |mode: AddressMode| match mode {
        AddressMode::Wrap => NativeAddress::Repeat,
        AddressMode::Mirror => NativeAddress::MirrorRepeat,
        AddressMode::Clamp | AddressMode::MirrorOnce => NativeAddress::ClampToEdge,
        AddressMode::Border => match (border_natively, NativeBorder::matching(desc.border_color)) {
            (true, Some(border)) => NativeAddress::ClampToBorder(border),
            _ => NativeAddress::ClampToEdge,
        },
    };
    for (axis, mode) in [("AddressU", desc.address_u), ("AddressV", desc.address_v)] {
        match mode {
            AddressMode::MirrorOnce => emulations
                .push(Emulation { feature: format!("{axis} = MIRROR_ONCE"), instead: Instead::MirrorOnceFolded }),
            AddressMode::Border if path == SamplePath::Manual => emulations.push(Emulation {
                feature: format!("{axis} = BORDER, BorderColor {:?}", desc.border_color),
                instead: Instead::ManualBorder,
            }),
            AddressMode::Border => notes.push(PlanNote::NativeBorder { axis }),
            _ => {}
        }
    }
    if desc.mip_lod_bias != 0.0 {
        emulations
            .push(Emulation { feature: format!("MipLODBias = {}", desc.mip_lod_bias), instead: Instead::ShaderBias });
    }

    // D3D12: L = max(min(L, MaxLOD), MinLOD). A negative MinLOD acts like 0
    // (any L <= 0 magnifies level 0), and MinLOD > MaxLOD pins L to MinLOD.
    let lod_min = desc.min_lod.max(0.0).min(NATIVE_MAX_LOD);
    let lod_max = if desc.min_lod > desc.max_lod {
        emulations.push(Emulation {
            feature: format!("MinLOD {} > MaxLOD {}", desc.min_lod, desc.max_lod),
            instead: Instead::BothClampsMinLod,
        });
        lod_min
    } else {
        desc.max_lod.clamp(lod_min, NATIVE_MAX_LOD)
    };

    let anisotropy = desc.anisotropy_use().unwrap_or(AnisotropyUse::Off);
    let mut anisotropy_clamp = anisotropy.webgpu_anisotropy_clamp();
    match anisotropy {
        AnisotropyUse::IgnoredByFilter { .. } if !filter.is_anisotropic() && desc.max_anisotropy > 1 => {
            if desc.max_anisotropy != crate::d3d12_sampler::MAX_MAX_ANISOTROPY {
                notes.push(PlanNote::AnisotropyIgnored(anisotropy));
            }
        }
        AnisotropyUse::Active { .. } if !support.anisotropic_filtering => {
            anisotropy_clamp = 1;
            notes.push(PlanNote::NoAnisotropicFiltering);
        }
        _ => {}
    }
    if desc.max_anisotropy > crate::d3d12_sampler::MAX_MAX_ANISOTROPY || desc.max_anisotropy == 0 {
        notes.push(PlanNote::MaxAnisotropyOutOfRange(desc.max_anisotropy));
    }

    let native = if path == SamplePath::Manual {
        NativeSampler::UNUSED_BY_MANUAL_PATH
    } else {
        NativeSampler {
            address: [native_address(desc.address_u), native_address(desc.address_v), native_address(desc.address_w)],
            mag: filter.mag(),
            min: filter.min(),
            mip: filter.mip(),
            lod_min_bits: lod_min.to_bits(),
            lod_max_bits: lod_max.to_bits(),
            anisotropy_clamp,
        }
    };

    let bit = |mode: FilterMode, value: u32| if mode == FilterMode::Linear { value } else { 0 };
    let anisotropic_bit = if filter.is_anisotropic() && anisotropy_clamp > 1 { filter_bits::ANISOTROPIC } else { 0 };
    let uniform = SamplingUniformData {
        border_color: desc.border_color,
        address_uv: [desc.address_u.d3d12_value(), desc.address_v.d3d12_value()],
        path,
        filter_bits: bit(filter.min(), filter_bits::MIN_LINEAR)
            | bit(filter.mag(), filter_bits::MAG_LINEAR)
            | bit(filter.mip(), filter_bits::MIP_LINEAR)
            | anisotropic_bit,
        mip_lod_bias: if desc.mip_lod_bias.is_finite() { desc.mip_lod_bias } else { 0.0 },
        min_lod: finite_lod(desc.min_lod),
        max_lod: finite_lod(desc.max_lod),
        max_anisotropy: f32::from(anisotropy_clamp),
    };
    SamplerPlan { native, path, emulations, notes, uniform }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::{Filter, StaticSamplerPreset};

    const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
    const NATIVE: BackendSupport = BackendSupport { clamp_to_border: true, anisotropic_filtering: true };

    #[test]
    fn the_six_static_samplers_need_no_emulation() {
        for preset in StaticSamplerPreset::all() {
            let plan = plan(&preset.desc, WEB, PlanOptions::default());
            assert_eq!(plan.path, SamplePath::Hardware, "{}", preset.label());
            assert!(plan.emulations.is_empty(), "{}: {:?}", preset.label(), plan.emulations);
            assert!(plan.notes.is_empty(), "{}: {:?}", preset.label(), plan.notes);
        }
        let s4 = plan(&StaticSamplerPreset::all()[4].desc, WEB, PlanOptions::default());
        assert_eq!(s4.native.anisotropy_clamp, 8);
        assert_eq!(s4.native.lod_max_clamp(), NATIVE_MAX_LOD);
    }

    #[test]
    fn border_is_emulated_unless_a_test_asks_for_the_native_cross_check() {
        let desc = SamplerDesc { address_u: AddressMode::Border, border_color: [1.0; 4], ..SamplerDesc::default() };
        let web = plan(&desc, WEB, PlanOptions { native_border: true });
        assert_eq!(web.path, SamplePath::Manual, "no ClampToBorder on the web");
        let app = plan(&desc, NATIVE, PlanOptions::default());
        assert_eq!(app.path, SamplePath::Manual, "the app always emulates");
        let check = plan(&desc, NATIVE, PlanOptions { native_border: true });
        assert_eq!(check.path, SamplePath::Hardware);
        assert_eq!(check.native.address[0], NativeAddress::ClampToBorder(NativeBorder::OpaqueWhite));
        let custom = SamplerDesc { border_color: [0.2, 0.4, 0.6, 1.0], ..desc };
        assert_eq!(plan(&custom, NATIVE, PlanOptions { native_border: true }).path, SamplePath::Manual);
    }

    #[test]
    fn mirror_once_folds_onto_clamp() {
        let desc = SamplerDesc { address_v: AddressMode::MirrorOnce, ..SamplerDesc::default() };
        let plan = plan(&desc, WEB, PlanOptions::default());
        assert_eq!(plan.path, SamplePath::Hardware);
        assert_eq!(plan.native.address[1], NativeAddress::ClampToEdge);
        assert_eq!(plan.uniform.address_uv, [1, 5]);
        assert_eq!(plan.emulations.len(), 1);
    }

    #[test]
    fn lod_clamps_stay_valid_for_webgpu() {
        let inverted = SamplerDesc { min_lod: 3.0, max_lod: 1.0, ..SamplerDesc::default() };
        let p = plan(&inverted, WEB, PlanOptions::default());
        assert_eq!((p.native.lod_min_clamp(), p.native.lod_max_clamp()), (3.0, 3.0));
        let negative = SamplerDesc { min_lod: -2.0, max_lod: -1.0, ..SamplerDesc::default() };
        let p = plan(&negative, WEB, PlanOptions::default());
        assert_eq!((p.native.lod_min_clamp(), p.native.lod_max_clamp()), (0.0, 0.0));
        assert_eq!(p.uniform.min_lod, -2.0);
    }

    #[test]
    fn anisotropy_only_with_anisotropic_filters() {
        let linear16 = SamplerDesc { filter: Filter::MinMagMipLinear, max_anisotropy: 4, ..SamplerDesc::default() };
        let p = plan(&linear16, WEB, PlanOptions::default());
        assert_eq!(p.native.anisotropy_clamp, 1);
        assert_eq!(p.notes.len(), 1, "the ignored MaxAnisotropy is explained: {:?}", p.notes);
        for filter in Filter::ALL {
            let desc = SamplerDesc { filter, max_anisotropy: 16, ..SamplerDesc::default() };
            let p = plan(&desc, WEB, PlanOptions::default());
            if p.native.anisotropy_clamp > 1 {
                assert!([p.native.min, p.native.mag, p.native.mip].iter().all(|m| *m == FilterMode::Linear));
            }
        }
        let no_aniso = BackendSupport { anisotropic_filtering: false, ..WEB };
        let aniso = SamplerDesc { filter: Filter::Anisotropic, max_anisotropy: 8, ..SamplerDesc::default() };
        assert_eq!(plan(&aniso, no_aniso, PlanOptions::default()).native.anisotropy_clamp, 1);
    }

    #[test]
    fn emulations_and_notes_are_worded_in_the_words_given() {
        use crate::words::sampler_text::EN;
        use crate::words::sampler_text_ko::KO;
        let desc = SamplerDesc {
            filter: Filter::MinimumMinMagMipLinear,
            address_u: AddressMode::MirrorOnce,
            address_v: AddressMode::Border,
            mip_lod_bias: 1.5,
            min_lod: 3.0,
            max_lod: 1.0,
            ..SamplerDesc::default()
        };
        let p = plan(&desc, WEB, PlanOptions::default());
        let en: Vec<String> = p.emulations.iter().map(|e| e.text(&EN)).collect();
        assert_eq!(
            en[0],
            "Filter = D3D12_FILTER_MINIMUM_MIN_MAG_MIP_LINEAR: sampled as the standard filter with the same stages: \
             MINIMUM_/MAXIMUM_ filters return the min/max of the taps (D3D12 tiled-resource reduction); WebGPU has \
             no reduction samplers, so they do not apply to colour sampling there"
        );
        assert!(en[1].starts_with("AddressU = MIRROR_ONCE: the shader samples |coordinate| through a CLAMP sampler"));
        assert!(en[2].starts_with("AddressV = BORDER, BorderColor [0.0, 0.0, 0.0, 0.0]: the shader filters by hand"));
        assert!(en[3].starts_with("MipLODBias = 1.5: WebGPU samplers have no LOD bias"));
        assert!(en[4].starts_with("MinLOD 3 > MaxLOD 1: WebGPU refuses lodMinClamp > lodMaxClamp"));
        for emulation in &p.emulations {
            let ko = emulation.text(&KO);
            assert!(ko.starts_with(&format!("{}: ", emulation.feature)), "the identifiers stay: {ko}");
            assert!(ko.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c)), "{ko}");
        }
        let ignored = SamplerDesc { max_anisotropy: 4, ..SamplerDesc::default() };
        let notes = plan(&ignored, WEB, PlanOptions::default()).notes;
        assert!(notes[0].text(&EN).starts_with("MaxAnisotropy 4 has no effect"));
        assert!(notes[0].text(&KO).contains("아무 효과가 없습니다"));
        let none = BackendSupport { anisotropic_filtering: false, ..WEB };
        let aniso = SamplerDesc { filter: Filter::Anisotropic, max_anisotropy: 0, ..SamplerDesc::default() };
        let notes: Vec<String> = plan(&aniso, none, PlanOptions::default()).notes.iter().map(|n| n.text(&EN)).collect();
        assert_eq!(notes, ["MaxAnisotropy 0 is outside 1-16; D3D12 would refuse it with ANISOTROPIC"]);
        let aniso = SamplerDesc { max_anisotropy: 8, ..aniso };
        let notes = plan(&aniso, none, PlanOptions::default()).notes;
        assert_eq!(notes, [PlanNote::NoAnisotropicFiltering]);
        let border = SamplerDesc { address_u: AddressMode::Border, border_color: [1.0; 4], ..SamplerDesc::default() };
        let check = plan(&border, NATIVE, PlanOptions { native_border: true });
        assert_eq!(check.notes[0].text(&EN), "AddressU = BORDER uses the native ClampToBorder (cross-check)");
        assert!(check.notes[0].text(&KO).starts_with("AddressU = BORDER: "));
    }

    #[test]
    fn bias_is_left_to_the_shader() {
        let desc = SamplerDesc { mip_lod_bias: 1.5, ..SamplerDesc::default() };
        let p = plan(&desc, WEB, PlanOptions::default());
        assert_eq!(p.uniform.mip_lod_bias, 1.5);
        assert_eq!(p.path, SamplePath::Hardware);
        assert!(p.emulations.iter().any(|e| e.feature.starts_with("MipLODBias")));
    }
}
