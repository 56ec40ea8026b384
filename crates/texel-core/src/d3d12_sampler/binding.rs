//! Where a D3D12 program puts a sampler: one of the book's six static
//! samplers, a seventh static sampler, or a sampler heap; and the values a
//! `D3D12_SAMPLER_DESC` may hold (what the debug layer reports otherwise).
//!
//! The rule (docs/ARCHITECTURE.md, "Sampler semantics"): a static sampler
//! takes any filter, address modes, bias and LOD clamp, but its border is a
//! `D3D12_STATIC_BORDER_COLOR`. So only a BORDER sampler whose colour is
//! none of the static colours needs a sampler heap.

use super::{ComparisonFunc, MAX_MAX_ANISOTROPY, SamplerDesc, StaticSamplerPreset};

/// The shader register after the book's s0-s5, where a seventh static
/// sampler or a heap sampler goes.
pub const FIRST_FREE_SAMPLER_REGISTER: u32 = 6;

/// `D3D12_MIP_LOD_BIAS_MIN` and `D3D12_MIP_LOD_BIAS_MAX`.
pub const MIP_LOD_BIAS_RANGE: (f32, f32) = (-16.0, 15.99);

/// `D3D12_STATIC_BORDER_COLOR`: the five borders a static sampler can have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StaticBorderColor {
    TransparentBlack,
    OpaqueBlack,
    OpaqueWhite,
    /// For integer (`_UINT`) textures: (0, 0, 0, 1) as integers.
    OpaqueBlackUint,
    /// For integer (`_UINT`) textures: (1, 1, 1, 1) as integers.
    OpaqueWhiteUint,
}

impl StaticBorderColor {
    pub const ALL: [StaticBorderColor; 5] =
        [Self::TransparentBlack, Self::OpaqueBlack, Self::OpaqueWhite, Self::OpaqueBlackUint, Self::OpaqueWhiteUint];

    pub fn d3d12_name(self) -> &'static str {
        match self {
            Self::TransparentBlack => "D3D12_STATIC_BORDER_COLOR_TRANSPARENT_BLACK",
            Self::OpaqueBlack => "D3D12_STATIC_BORDER_COLOR_OPAQUE_BLACK",
            Self::OpaqueWhite => "D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE",
            Self::OpaqueBlackUint => "D3D12_STATIC_BORDER_COLOR_OPAQUE_BLACK_UINT",
            Self::OpaqueWhiteUint => "D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE_UINT",
        }
    }

    /// The float border a colour texture gets; `None` for the two `_UINT`
    /// borders, which only integer textures use.
    pub fn float_value(self) -> Option<[f32; 4]> {
        match self {
            Self::TransparentBlack => Some([0.0, 0.0, 0.0, 0.0]),
            Self::OpaqueBlack => Some([0.0, 0.0, 0.0, 1.0]),
            Self::OpaqueWhite => Some([1.0; 4]),
            Self::OpaqueBlackUint | Self::OpaqueWhiteUint => None,
        }
    }

    /// The float static border equal to `rgba`, if there is one.
    pub fn matching(rgba: [f32; 4]) -> Option<StaticBorderColor> {
        Self::ALL.into_iter().find(|border| border.float_value() == Some(rgba))
    }
}

/// Where the sampler goes in a D3D12 program.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SamplerBinding {
    /// One of the book's six static samplers (GetStaticSamplers).
    Book(StaticSamplerPreset),
    /// A seventh static sampler at s6, in the root signature beside the six.
    SeventhStatic {
        /// Its `D3D12_STATIC_BORDER_COLOR`: the sampler's own where BORDER is
        /// used, `CD3DX12_STATIC_SAMPLER_DESC`'s OPAQUE_WHITE where it is not.
        border: StaticBorderColor,
    },
    /// A `D3D12_SAMPLER_DESC` in a shader-visible sampler heap at s6: a
    /// BORDER sampler whose colour no static border colour is.
    Heap,
}

impl SamplerBinding {
    /// The shader register the sampler is declared at.
    pub fn register(self) -> u32 {
        match self {
            Self::Book(preset) => preset.register,
            Self::SeventhStatic { .. } | Self::Heap => FIRST_FREE_SAMPLER_REGISTER,
        }
    }
}

/// A value D3D12's debug layer reports, and what the code writes instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OutOfRange {
    /// MipLODBias outside [-16, 15.99] (or infinite): clamped into it.
    MipLodBias { value: f32, clamped: f32 },
    /// MaxAnisotropy outside 1-16 with an anisotropic filter: clamped into it.
    MaxAnisotropy { value: u32, clamped: u32 },
    /// MinLOD above MaxLOD: kept (the sampler then always reads MinLOD), marked.
    MinAboveMax { min_lod: f32, max_lod: f32 },
    /// A BorderColor component outside [0, 1] (used by a BORDER axis): clamped.
    BorderColor { component: usize, value: f32, clamped: f32 },
    /// A NaN (MipLODBias, MinLOD, MaxLOD or a border component): written as 0.
    NotANumber { field: &'static str },
}

impl OutOfRange {
    /// A C++ comment line (English, as the code's comments are).
    pub fn comment(&self) -> String {
        match *self {
            Self::MipLodBias { value, clamped } => format!(
                "// MipLODBias {value} is outside [D3D12_MIP_LOD_BIAS_MIN, D3D12_MIP_LOD_BIAS_MAX] = [-16, 15.99]: the debug layer reports it; written as {clamped}"
            ),
            Self::MaxAnisotropy { value, clamped } => format!(
                "// MaxAnisotropy {value} is outside 1-16 (D3D12_MAX_MAXANISOTROPY) for an ANISOTROPIC filter: the debug layer reports it; written as {clamped}"
            ),
            Self::MinAboveMax { min_lod, max_lod } => format!(
                "// MinLOD {min_lod} > MaxLOD {max_lod} is invalid: the debug layer reports it; where it runs, the clamp order makes MinLOD win"
            ),
            Self::BorderColor { component, value, clamped } => format!(
                "// BorderColor[{component}] = {value} is outside [0, 1], the range D3D12 accepts: written as {clamped}"
            ),
            Self::NotANumber { field } => format!("// {field} is NaN, which no sampler accepts: written as 0"),
        }
    }
}

impl SamplerDesc {
    /// Where this sampler goes in a D3D12 program (see the module's rule).
    pub fn binding(&self) -> SamplerBinding {
        if let Some(preset) = StaticSamplerPreset::matching(self) {
            return SamplerBinding::Book(preset);
        }
        if !self.border_used() {
            return SamplerBinding::SeventhStatic { border: StaticBorderColor::OpaqueWhite };
        }
        match StaticBorderColor::matching(self.d3d12_accepts().0.border_color) {
            Some(border) => SamplerBinding::SeventhStatic { border },
            None => SamplerBinding::Heap,
        }
    }

    /// The description as a D3D12 program can write it (each field in the
    /// range D3D12 accepts), and what was out of range.
    pub fn d3d12_accepts(&self) -> (SamplerDesc, Vec<OutOfRange>) {
        let mut desc = *self;
        let mut out = Vec::new();
        for (field, value) in
            [("MipLODBias", &mut desc.mip_lod_bias), ("MinLOD", &mut desc.min_lod), ("MaxLOD", &mut desc.max_lod)]
        {
            if value.is_nan() {
                out.push(OutOfRange::NotANumber { field });
                *value = 0.0;
            }
        }
        let (low, high) = MIP_LOD_BIAS_RANGE;
        if !(low..=high).contains(&desc.mip_lod_bias) {
            let clamped = desc.mip_lod_bias.clamp(low, high);
            out.push(OutOfRange::MipLodBias { value: desc.mip_lod_bias, clamped });
            desc.mip_lod_bias = clamped;
        }
        if desc.filter.is_anisotropic() && !(1..=MAX_MAX_ANISOTROPY).contains(&desc.max_anisotropy) {
            let clamped = desc.max_anisotropy.clamp(1, MAX_MAX_ANISOTROPY);
            out.push(OutOfRange::MaxAnisotropy { value: desc.max_anisotropy, clamped });
            desc.max_anisotropy = clamped;
        }
        if desc.min_lod > desc.max_lod {
            out.push(OutOfRange::MinAboveMax { min_lod: desc.min_lod, max_lod: desc.max_lod });
        }
        if desc.border_used() {
            for (component, value) in desc.border_color.iter_mut().enumerate() {
                if value.is_nan() {
                    out.push(OutOfRange::NotANumber { field: "BorderColor" });
                    *value = 0.0;
                } else if !(0.0..=1.0).contains(value) {
                    let clamped = value.clamp(0.0, 1.0);
                    out.push(OutOfRange::BorderColor { component, value: *value, clamped });
                    *value = clamped;
                }
            }
        }
        (desc, out)
    }

    /// Whether `SampleCmp` with [`SamplerDesc::comparison_func`] runs (a COMPARISON_ filter).
    pub fn compares(&self) -> Option<ComparisonFunc> {
        (self.filter.reduction() == super::FilterReduction::Comparison).then_some(self.comparison_func)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::{AddressMode, Filter};

    #[test]
    fn only_a_border_colour_no_static_sampler_has_needs_a_heap() {
        let presets = StaticSamplerPreset::all();
        assert_eq!(presets[4].desc.binding(), SamplerBinding::Book(presets[4]));
        let trilinear_point_mag = SamplerDesc { filter: Filter::MinLinearMagMipPoint, ..presets[2].desc };
        assert_eq!(
            trilinear_point_mag.binding(),
            SamplerBinding::SeventhStatic { border: StaticBorderColor::OpaqueWhite }
        );
        let black_border = SamplerDesc {
            address_u: AddressMode::Border,
            border_color: [0.0, 0.0, 0.0, 1.0],
            ..SamplerDesc::default()
        };
        assert_eq!(black_border.binding(), SamplerBinding::SeventhStatic { border: StaticBorderColor::OpaqueBlack });
        assert_eq!(black_border.binding().register(), 6);
        let blue_border = SamplerDesc { border_color: [0.25, 0.5, 0.75, 1.0], ..black_border };
        assert_eq!(blue_border.binding(), SamplerBinding::Heap);
        // An unused border colour never needs a heap.
        let unused = SamplerDesc { address_u: AddressMode::Clamp, ..blue_border };
        assert!(matches!(unused.binding(), SamplerBinding::SeventhStatic { .. }));
        assert_eq!(StaticBorderColor::ALL.len(), 5);
        assert_eq!(StaticBorderColor::OpaqueWhiteUint.float_value(), None);
    }

    #[test]
    fn out_of_range_values_are_clamped_or_marked() {
        let desc = SamplerDesc {
            filter: Filter::Anisotropic,
            mip_lod_bias: 20.0,
            max_anisotropy: 0,
            min_lod: 3.0,
            max_lod: 1.0,
            address_v: AddressMode::Border,
            border_color: [1.5, -0.25, 0.5, f32::NAN],
            ..SamplerDesc::default()
        };
        let (accepted, out) = desc.d3d12_accepts();
        assert_eq!(accepted.mip_lod_bias, 15.99);
        assert_eq!(accepted.max_anisotropy, 1);
        assert_eq!((accepted.min_lod, accepted.max_lod), (3.0, 1.0));
        assert_eq!(accepted.border_color, [1.0, 0.0, 0.5, 0.0]);
        assert_eq!(out.len(), 6, "{out:?}");
        assert!(out[0].comment().contains("D3D12_MIP_LOD_BIAS_MIN"));
        assert!(SamplerDesc::default().d3d12_accepts().1.is_empty());
        let infinite = SamplerDesc { mip_lod_bias: f32::NEG_INFINITY, ..SamplerDesc::default() };
        assert_eq!(infinite.d3d12_accepts().0.mip_lod_bias, -16.0);
    }
}
