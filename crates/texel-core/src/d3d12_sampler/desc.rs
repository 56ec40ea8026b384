//! The sampler description (`D3D12_SAMPLER_DESC`), the book's static
//! samplers s0-s5, when two descriptions sample alike, the anisotropy rule,
//! validation and the MinLOD/MaxLOD clamp.

use serde::{Deserialize, Serialize};

use super::{AddressMode, ComparisonFunc, Filter, FilterMode, FilterReduction};
use crate::words::sampler_text::SamplerText;
use crate::words::template::fill;

/// The largest `MaxAnisotropy` D3D12 accepts (`D3D12_MAX_MAXANISOTROPY`).
pub const MAX_MAX_ANISOTROPY: u32 = 16;

/// `D3D12_SAMPLER_DESC`. `address_w` is kept for fidelity; 2D sampling
/// ignores it. `comparison_func` is used only by `COMPARISON_` filters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SamplerDesc {
    pub filter: Filter,
    pub address_u: AddressMode,
    pub address_v: AddressMode,
    pub address_w: AddressMode,
    pub mip_lod_bias: f32,
    /// 1-16; only used by the `*ANISOTROPIC` filters.
    pub max_anisotropy: u32,
    /// Linear-space RGBA (never sRGB-decoded), any value.
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    /// `ComparisonFunc`: what `SampleCmp` compares with (COMPARISON_ filters only).
    pub comparison_func: ComparisonFunc,
}

impl Default for SamplerDesc {
    /// `CD3DX12_STATIC_SAMPLER_DESC`'s defaults (wrap, bias 0, MaxAnisotropy 16,
    /// MinLOD 0, MaxLOD `D3D12_FLOAT32_MAX`, ComparisonFunc LESS_EQUAL), except that the filter is
    /// `MIN_MAG_MIP_LINEAR` and the border transparent black, which any float4
    /// border can express.
    fn default() -> Self {
        Self {
            filter: Filter::MinMagMipLinear,
            address_u: AddressMode::Wrap,
            address_v: AddressMode::Wrap,
            address_w: AddressMode::Wrap,
            mip_lod_bias: 0.0,
            max_anisotropy: MAX_MAX_ANISOTROPY,
            border_color: [0.0; 4],
            min_lod: 0.0,
            max_lod: f32::MAX,
            comparison_func: ComparisonFunc::LessEqual,
        }
    }
}

/// The border `CD3DX12_STATIC_SAMPLER_DESC` uses unless told otherwise
/// (`D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE`).
pub const OPAQUE_WHITE: [f32; 4] = [1.0; 4];

/// One of the book's static samplers (`GetStaticSamplers`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StaticSamplerPreset {
    /// The shader register: `s0` ... `s5`.
    pub register: u32,
    /// The book's variable name: `pointWrap` ... `anisotropicClamp`.
    pub name: &'static str,
    pub desc: SamplerDesc,
}

/// The `MaxAnisotropy` of the book's two anisotropic static samplers.
pub const BOOK_ANISOTROPIC_MAX_ANISOTROPY: u32 = 8;

impl StaticSamplerPreset {
    /// s0-s5 as the book builds them with `CD3DX12_STATIC_SAMPLER_DESC`: only
    /// the filter, the three address modes and (for s4/s5) MaxAnisotropy 8 are
    /// given; everything else is the helper's default (MaxAnisotropy 16, opaque
    /// white border, LOD range 0 to FLT_MAX).
    pub fn all() -> [StaticSamplerPreset; 6] {
        let preset = |register: u32, name: &'static str, filter: Filter, address: AddressMode, max_anisotropy: u32| {
            StaticSamplerPreset {
                register,
                name,
                desc: SamplerDesc {
                    filter,
                    address_u: address,
                    address_v: address,
                    address_w: address,
                    max_anisotropy,
                    border_color: OPAQUE_WHITE,
                    ..SamplerDesc::default()
                },
            }
        };
        let aniso = BOOK_ANISOTROPIC_MAX_ANISOTROPY;
        [
            preset(0, "pointWrap", Filter::MinMagMipPoint, AddressMode::Wrap, MAX_MAX_ANISOTROPY),
            preset(1, "pointClamp", Filter::MinMagMipPoint, AddressMode::Clamp, MAX_MAX_ANISOTROPY),
            preset(2, "linearWrap", Filter::MinMagMipLinear, AddressMode::Wrap, MAX_MAX_ANISOTROPY),
            preset(3, "linearClamp", Filter::MinMagMipLinear, AddressMode::Clamp, MAX_MAX_ANISOTROPY),
            preset(4, "anisotropicWrap", Filter::Anisotropic, AddressMode::Wrap, aniso),
            preset(5, "anisotropicClamp", Filter::Anisotropic, AddressMode::Clamp, aniso),
        ]
    }

    /// The preset D3D12 samples exactly as `desc` ([`SamplerDesc::samples_like`]),
    /// so the code panel can name the book's static sampler.
    pub fn matching(desc: &SamplerDesc) -> Option<StaticSamplerPreset> {
        Self::all().into_iter().find(|preset| preset.desc.samples_like(desc))
    }

    /// `s0 pointWrap`.
    pub fn label(&self) -> String {
        format!("s{} {}", self.register, self.name)
    }
}

/// What `max_anisotropy` does with the current filter: the anisotropy rule,
/// spelled out so the UI can explain it instead of changing values silently.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum AnisotropyUse {
    /// Not an anisotropic filter and `max_anisotropy` is 1: nothing to explain.
    Off,
    /// An `*ANISOTROPIC` filter: up to `max_anisotropy` taps along the
    /// footprint's major axis. WebGPU accepts `anisotropy_clamp = max_anisotropy`
    /// because these filters are linear in min, mag and mip, which WebGPU requires.
    Active { max_anisotropy: u32 },
    /// `max_anisotropy > 1` with a filter that is not anisotropic: D3D12 ignores
    /// the value, so the WebGPU sampler gets `anisotropy_clamp = 1`.
    /// `all_stages_linear` says whether WebGPU would have accepted a clamp (it
    /// needs min, mag and mip all linear); D3D12 still needs ANISOTROPIC.
    IgnoredByFilter { max_anisotropy: u32, all_stages_linear: bool },
}

impl AnisotropyUse {
    /// The `anisotropy_clamp` a faithful WebGPU sampler gets.
    pub fn webgpu_anisotropy_clamp(self) -> u16 {
        match self {
            // `max_anisotropy` is checked to be 1..=16, so this always fits.
            Self::Active { max_anisotropy } => u16::try_from(max_anisotropy).unwrap_or(1),
            Self::Off | Self::IgnoredByFilter { .. } => 1,
        }
    }

    /// The rule spelled out, in the words of `text` (the UI language's
    /// [`SamplerText`]; the CLI passes the English one).
    pub fn explanation(self, text: &SamplerText) -> String {
        match self {
            Self::Off => text.anisotropy_off.to_owned(),
            Self::Active { max_anisotropy } => fill(text.anisotropy_active, &[&max_anisotropy]),
            Self::IgnoredByFilter { max_anisotropy, all_stages_linear } => {
                let webgpu = if all_stages_linear {
                    text.anisotropy_ignored_all_linear
                } else {
                    text.anisotropy_ignored_not_linear
                };
                fill(text.anisotropy_ignored, &[&max_anisotropy, &webgpu])
            }
        }
    }
}

/// A sampler description D3D12 (or the reference sampler) cannot work with.
/// Its `Display` is the English [`SamplerDescError::describe`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SamplerDescError {
    /// MaxAnisotropy outside 1-16 with an ANISOTROPIC filter.
    MaxAnisotropyOutOfRange(u32),
    /// A NaN in MipLODBias, MinLOD or MaxLOD (the field's D3D12 name).
    NotANumber { field: &'static str },
    /// An infinite MipLODBias.
    InfiniteBias(f32),
}

impl SamplerDescError {
    /// What is wrong, in the words of `text`.
    pub fn describe(&self, text: &SamplerText) -> String {
        match *self {
            Self::MaxAnisotropyOutOfRange(value) => fill(text.error_max_anisotropy, &[&value]),
            Self::NotANumber { field } => fill(text.error_not_a_number, &[&field]),
            Self::InfiniteBias(bias) => fill(text.error_infinite_bias, &[&bias]),
        }
    }
}

impl std::fmt::Display for SamplerDescError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe(&crate::words::sampler_text::EN))
    }
}

impl std::error::Error for SamplerDescError {}

impl SamplerDesc {
    /// Whether some axis is BORDER, so that BorderColor matters.
    pub fn border_used(&self) -> bool {
        [self.address_u, self.address_v, self.address_w].contains(&AddressMode::Border)
    }

    /// Whether D3D12 samples with `other` exactly as with `self`: every field
    /// compared except those D3D12 ignores here (MaxAnisotropy unless the
    /// filter is anisotropic, BorderColor unless an axis is BORDER,
    /// ComparisonFunc unless the filter is a COMPARISON_ one).
    pub fn samples_like(&self, other: &SamplerDesc) -> bool {
        let same_bits = |a: f32, b: f32| a.to_bits() == b.to_bits() || a == b;
        self.filter == other.filter
            && [self.address_u, self.address_v, self.address_w] == [other.address_u, other.address_v, other.address_w]
            && same_bits(self.mip_lod_bias, other.mip_lod_bias)
            && same_bits(self.min_lod, other.min_lod)
            && same_bits(self.max_lod, other.max_lod)
            && (!self.filter.is_anisotropic() || self.max_anisotropy == other.max_anisotropy)
            && (!self.border_used() || self.border_color.iter().zip(other.border_color).all(|(a, b)| same_bits(*a, b)))
            && (self.filter.reduction() != FilterReduction::Comparison || self.comparison_func == other.comparison_func)
    }

    /// The anisotropy rule for this description. Errors only where the value
    /// matters (an anisotropic filter with MaxAnisotropy outside 1-16).
    pub fn anisotropy_use(&self) -> Result<AnisotropyUse, SamplerDescError> {
        let max_anisotropy = self.max_anisotropy;
        if self.filter.is_anisotropic() {
            if !(1..=MAX_MAX_ANISOTROPY).contains(&max_anisotropy) {
                return Err(SamplerDescError::MaxAnisotropyOutOfRange(max_anisotropy));
            }
            return Ok(AnisotropyUse::Active { max_anisotropy });
        }
        if max_anisotropy > 1 {
            let f = self.filter;
            let all_stages_linear = [f.min(), f.mag(), f.mip()].iter().all(|mode| *mode == FilterMode::Linear);
            return Ok(AnisotropyUse::IgnoredByFilter { max_anisotropy, all_stages_linear });
        }
        Ok(AnisotropyUse::Off)
    }

    /// Checks what D3D12 (and the reference sampler) cannot work with.
    pub fn validate(&self) -> Result<(), SamplerDescError> {
        self.anisotropy_use()?;
        if self.mip_lod_bias.is_nan() {
            return Err(SamplerDescError::NotANumber { field: "MipLODBias" });
        }
        if self.mip_lod_bias.is_infinite() {
            return Err(SamplerDescError::InfiniteBias(self.mip_lod_bias));
        }
        if self.min_lod.is_nan() {
            return Err(SamplerDescError::NotANumber { field: "MinLOD" });
        }
        if self.max_lod.is_nan() {
            return Err(SamplerDescError::NotANumber { field: "MaxLOD" });
        }
        Ok(())
    }
}

/// `clamp(lod, MinLOD, MaxLOD)` as `max(min(lod, MaxLOD), MinLOD)`: MaxLOD is
/// applied first and MinLOD last, so when MinLOD > MaxLOD the result is always
/// MinLOD. This follows D3D's precedence for minimum-LOD clamps (a min clamp
/// that exceeds the sampler's MaxLOD wins, as the Vulkan-Docs issue #1836
/// discussion of D3D's behaviour notes). D3D12 does not reject such a sampler;
/// WebGPU does (`lodMinClamp <= lodMaxClamp`), so the web path must emulate it.
/// Unlike `f32::clamp`, this never panics when the bounds are inverted.
pub fn clamp_lod(lod: f32, min_lod: f32, max_lod: f32) -> f32 {
    lod.min(max_lod).max(min_lod)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::test_support::{assert_color, coloured_mips, desc};
    use crate::d3d12_sampler::{Lod, SampleError, sample};

    #[test]
    fn anisotropy_rule_is_explained_not_applied_silently() {
        let mut sampler = desc(Filter::Anisotropic, AddressMode::Wrap);
        sampler.max_anisotropy = 8;
        assert_eq!(sampler.anisotropy_use(), Ok(AnisotropyUse::Active { max_anisotropy: 8 }));
        assert_eq!(sampler.anisotropy_use().unwrap().webgpu_anisotropy_clamp(), 8);
        sampler.max_anisotropy = 0;
        assert_eq!(sampler.anisotropy_use(), Err(SamplerDescError::MaxAnisotropyOutOfRange(0)));
        sampler.max_anisotropy = 17;
        assert_eq!(sampler.anisotropy_use(), Err(SamplerDescError::MaxAnisotropyOutOfRange(17)));
        assert_eq!(
            SamplerDescError::MaxAnisotropyOutOfRange(17).to_string(),
            "MaxAnisotropy 17 is outside 1-16, the range D3D12 accepts for ANISOTROPIC filters"
        );
        assert!(
            SamplerDescError::MaxAnisotropyOutOfRange(17)
                .describe(&crate::words::sampler_text_ko::KO)
                .starts_with("MaxAnisotropy 17: ")
        );
        assert!(matches!(
            sample(&coloured_mips(4), &sampler, [0.5, 0.5], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Sampler(SamplerDescError::MaxAnisotropyOutOfRange(17)))
        ));

        let linear = SamplerDesc { max_anisotropy: 4, ..desc(Filter::MinMagMipLinear, AddressMode::Wrap) };
        let ignored = linear.anisotropy_use().unwrap();
        assert_eq!(ignored, AnisotropyUse::IgnoredByFilter { max_anisotropy: 4, all_stages_linear: true });
        assert_eq!(ignored.webgpu_anisotropy_clamp(), 1);
        let point = SamplerDesc { max_anisotropy: 4, ..desc(Filter::MinMagLinearMipPoint, AddressMode::Wrap) };
        let refused = point.anisotropy_use().unwrap();
        assert_eq!(refused, AnisotropyUse::IgnoredByFilter { max_anisotropy: 4, all_stages_linear: false });
        let (en, ko) = (&crate::words::sampler_text::EN, &crate::words::sampler_text_ko::KO);
        assert!(refused.explanation(en).contains("all linear"));
        assert!(refused.explanation(ko).starts_with("MaxAnisotropy 4: "), "{}", refused.explanation(ko));
        assert_eq!(
            ignored.explanation(en),
            "MaxAnisotropy 4 has no effect: D3D12 uses it only with ANISOTROPIC filters; WebGPU would accept a \
             clamp with this all-linear filter, but D3D12 only applies MaxAnisotropy with ANISOTROPIC, so the \
             WebGPU sampler gets anisotropyClamp 1"
        );
        assert_eq!(
            AnisotropyUse::Active { max_anisotropy: 8 }.explanation(ko).matches("anisotropyClamp 8").count()
                + AnisotropyUse::Active { max_anisotropy: 8 }.explanation(ko).matches("최대 8개").count(),
            2
        );
        let off = SamplerDesc { max_anisotropy: 1, ..point };
        assert_eq!(off.anisotropy_use(), Ok(AnisotropyUse::Off));
        // A non-anisotropic filter does not care about an out-of-range value.
        let ignored_zero = SamplerDesc { max_anisotropy: 0, ..point };
        assert_eq!(ignored_zero.anisotropy_use(), Ok(AnisotropyUse::Off));
    }

    #[test]
    fn the_six_static_samplers() {
        let presets = StaticSamplerPreset::all();
        let summary: Vec<_> = presets
            .iter()
            .map(|p| (p.register, p.name, p.desc.filter, p.desc.address_u, p.desc.max_anisotropy))
            .collect();
        assert_eq!(
            summary,
            [
                (0, "pointWrap", Filter::MinMagMipPoint, AddressMode::Wrap, 16),
                (1, "pointClamp", Filter::MinMagMipPoint, AddressMode::Clamp, 16),
                (2, "linearWrap", Filter::MinMagMipLinear, AddressMode::Wrap, 16),
                (3, "linearClamp", Filter::MinMagMipLinear, AddressMode::Clamp, 16),
                (4, "anisotropicWrap", Filter::Anisotropic, AddressMode::Wrap, 8),
                (5, "anisotropicClamp", Filter::Anisotropic, AddressMode::Clamp, 8),
            ]
        );
        for preset in presets {
            assert_eq!(preset.desc.address_v, preset.desc.address_u);
            assert_eq!(preset.desc.address_w, preset.desc.address_u);
            assert_eq!(StaticSamplerPreset::matching(&preset.desc), Some(preset));
            assert_eq!((preset.desc.min_lod, preset.desc.max_lod, preset.desc.mip_lod_bias), (0.0, f32::MAX, 0.0));
            assert!(preset.desc.validate().is_ok());
        }
        assert_eq!(presets[4].label(), "s4 anisotropicWrap");
        // The default's transparent black border is unused (no axis is BORDER): it samples as s2.
        assert_eq!(StaticSamplerPreset::matching(&SamplerDesc::default()).map(|p| p.register), Some(2));
    }

    #[test]
    fn presets_match_whatever_d3d12_ignores() {
        let [_, _, linear_wrap, _, anisotropic_wrap, _] = StaticSamplerPreset::all();
        // The book's s4 with ANISOTROPIC unticked keeps MaxAnisotropy 8: D3D12 samples it as s2.
        let unticked = SamplerDesc { filter: Filter::MinMagMipLinear, ..anisotropic_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&unticked).map(|p| p.register), Some(2));
        // BorderColor without a BORDER axis, ComparisonFunc without a COMPARISON_ filter: ignored.
        let other_border = SamplerDesc { border_color: [0.2, 0.4, 0.6, 1.0], ..linear_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&other_border).map(|p| p.register), Some(2));
        let other_func = SamplerDesc { comparison_func: ComparisonFunc::Always, ..linear_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&other_func).map(|p| p.register), Some(2));
        // What D3D12 does use still counts.
        let fewer_taps = SamplerDesc { max_anisotropy: 4, ..anisotropic_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&fewer_taps), None);
        let biased = SamplerDesc { mip_lod_bias: 1.0, ..linear_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&biased), None);
        let bordered = SamplerDesc { address_w: AddressMode::Border, ..linear_wrap.desc };
        assert_eq!(StaticSamplerPreset::matching(&bordered), None);
        assert!(bordered.border_used() && !linear_wrap.desc.border_used());
    }

    #[test]
    fn sampler_desc_defaults_and_serde() {
        let default = SamplerDesc::default();
        assert_eq!(default.filter, Filter::MinMagMipLinear);
        assert_eq!(default.address_u, AddressMode::Wrap);
        assert_eq!(default.max_anisotropy, 16);
        assert_eq!(default.border_color, [0.0; 4]);
        assert_eq!((default.min_lod, default.max_lod), (0.0, f32::MAX));
        let from_empty: SamplerDesc = serde_json::from_str("{}").unwrap();
        assert_eq!(from_empty, default);
        let partial: SamplerDesc =
            serde_json::from_str(r#"{"filter":"ANISOTROPIC","address_u":"mirror_once","max_anisotropy":4}"#).unwrap();
        assert_eq!(
            (partial.filter, partial.address_u, partial.address_v),
            (Filter::Anisotropic, AddressMode::MirrorOnce, AddressMode::Wrap)
        );
        let round_trip: SamplerDesc = serde_json::from_str(&serde_json::to_string(&partial).unwrap()).unwrap();
        assert_eq!(round_trip, partial);
    }

    #[test]
    fn min_lod_wins_when_it_exceeds_max_lod() {
        assert_eq!(clamp_lod(0.0, 3.0, 1.0), 3.0);
        assert_eq!(clamp_lod(2.0, 3.0, 1.0), 3.0);
        assert_eq!(clamp_lod(10.0, 3.0, 1.0), 3.0);
        assert_eq!(clamp_lod(2.0, 1.0, 3.0), 2.0);
        assert_eq!(clamp_lod(f32::NEG_INFINITY, 0.0, f32::MAX), 0.0);
        assert_eq!(clamp_lod(f32::INFINITY, 0.0, f32::MAX), f32::MAX);
        let texture = coloured_mips(16);
        let mut sampler = desc(Filter::MinMagMipPoint, AddressMode::Wrap);
        sampler.min_lod = 3.0;
        sampler.max_lod = 1.0;
        let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_eq!(result.report.clamped_lod, 3.0);
        assert_color(result.color, [3.0, 0.0, 0.0, 1.0]);
    }
}
