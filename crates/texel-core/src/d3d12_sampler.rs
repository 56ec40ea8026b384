//! The full D3D12 sampler (`D3D12_SAMPLER_DESC`) and a CPU reference sampler
//! for 2D textures with mip chains.
//!
//! The model mirrors D3D12 field for field so the code panel and the CLI can
//! speak D3D12; what WebGPU can and cannot express is reported, never silently
//! changed. The reference sampler follows the D3D11.3 functional spec §7.18 as
//! summarised in DESIGN.md §4 and is the ground truth for the GPU tests and the
//! texel inspector: besides the colour it reports the LOD, the mip levels and
//! every tap it used.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::image::{RgbaImage, srgb};
use crate::mip::{ColorSpace, MipChain};

// ---------------------------------------------------------------------------
// Filters
// ---------------------------------------------------------------------------

/// Point or linear: what one of the min, mag or mip stages of a filter does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FilterMode {
    Point,
    Linear,
}

/// The reduction family a D3D12 filter belongs to (bits 7-8 of `D3D12_FILTER`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FilterReduction {
    /// Weighted average of the taps: ordinary colour sampling.
    Standard,
    /// `COMPARISON_*`: each tap is compared with a reference value (`SampleCmp`).
    Comparison,
    /// `MINIMUM_*`: component-wise minimum of the taps with non-zero weight.
    Minimum,
    /// `MAXIMUM_*`: component-wise maximum of the taps with non-zero weight.
    Maximum,
}

impl FilterReduction {
    pub const ALL: [FilterReduction; 4] = [Self::Standard, Self::Comparison, Self::Minimum, Self::Maximum];

    /// The `D3D12_FILTER_REDUCTION_TYPE` bits as they sit inside a `D3D12_FILTER` value.
    fn filter_bits(self) -> u32 {
        match self {
            Self::Standard => 0x000,
            Self::Comparison => 0x080,
            Self::Minimum => 0x100,
            Self::Maximum => 0x180,
        }
    }
}

/// Whether a filter can be used to sample a colour texture on WebGPU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WebGpuColourSupport {
    /// An ordinary filtering sampler expresses it.
    Supported,
    /// WebGPU has comparison samplers, but only for depth textures (`textureSampleCompare`).
    ComparisonIsDepthOnly,
    /// WebGPU has no min/max reduction samplers at all.
    NoMinMaxReduction,
}

impl WebGpuColourSupport {
    pub fn explanation(self) -> &'static str {
        match self {
            Self::Supported => "a WebGPU filtering sampler expresses this filter",
            Self::ComparisonIsDepthOnly => {
                "COMPARISON_ filters compare each tap with a reference value (SampleCmp); WebGPU \
                 only offers that for depth textures through a comparison sampler, not for colour sampling"
            }
            Self::NoMinMaxReduction => {
                "MINIMUM_/MAXIMUM_ filters return the min/max of the taps (D3D12 tiled-resource \
                 reduction); WebGPU has no reduction samplers, so they do not apply to colour sampling there"
            }
        }
    }
}

/// Declares the `Filter` enum from one table, so the variant, its
/// `D3D12_FILTER` value and its name can never drift apart.
macro_rules! d3d12_filters {
    ($( $variant:ident = $value:literal, $suffix:literal; )*) => {
        /// Every `D3D12_FILTER`: the eight point/linear combinations of min, mag
        /// and mip, `ANISOTROPIC`, and the same nine in the `COMPARISON_`,
        /// `MINIMUM_` and `MAXIMUM_` families. Serialises as the name without
        /// the `D3D12_FILTER_` prefix (`"MIN_MAG_MIP_LINEAR"`).
        /// Deserialises from the name with or without the prefix, in any case.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
        #[serde(rename_all = "SCREAMING_SNAKE_CASE")]
        pub enum Filter {
            $( #[doc = concat!("`D3D12_FILTER_", $suffix, "` (", stringify!($value), ").")] $variant, )*
        }

        impl Filter {
            /// All 36 filters in `D3D12_FILTER` order within each family.
            pub const ALL: [Filter; 36] = [$( Filter::$variant, )*];

            /// The numeric `D3D12_FILTER` value.
            pub fn d3d12_value(self) -> u32 {
                match self { $( Filter::$variant => $value, )* }
            }

            /// The full D3D12 name, e.g. `D3D12_FILTER_MIN_MAG_MIP_LINEAR`.
            pub fn d3d12_name(self) -> &'static str {
                match self { $( Filter::$variant => concat!("D3D12_FILTER_", $suffix), )* }
            }

            /// The name without the `D3D12_FILTER_` prefix, e.g. `MIN_MAG_MIP_LINEAR`.
            pub fn short_name(self) -> &'static str {
                match self { $( Filter::$variant => $suffix, )* }
            }
        }
    };
}

d3d12_filters! {
    MinMagMipPoint = 0x00, "MIN_MAG_MIP_POINT";
    MinMagPointMipLinear = 0x01, "MIN_MAG_POINT_MIP_LINEAR";
    MinPointMagLinearMipPoint = 0x04, "MIN_POINT_MAG_LINEAR_MIP_POINT";
    MinPointMagMipLinear = 0x05, "MIN_POINT_MAG_MIP_LINEAR";
    MinLinearMagMipPoint = 0x10, "MIN_LINEAR_MAG_MIP_POINT";
    MinLinearMagPointMipLinear = 0x11, "MIN_LINEAR_MAG_POINT_MIP_LINEAR";
    MinMagLinearMipPoint = 0x14, "MIN_MAG_LINEAR_MIP_POINT";
    MinMagMipLinear = 0x15, "MIN_MAG_MIP_LINEAR";
    Anisotropic = 0x55, "ANISOTROPIC";
    ComparisonMinMagMipPoint = 0x80, "COMPARISON_MIN_MAG_MIP_POINT";
    ComparisonMinMagPointMipLinear = 0x81, "COMPARISON_MIN_MAG_POINT_MIP_LINEAR";
    ComparisonMinPointMagLinearMipPoint = 0x84, "COMPARISON_MIN_POINT_MAG_LINEAR_MIP_POINT";
    ComparisonMinPointMagMipLinear = 0x85, "COMPARISON_MIN_POINT_MAG_MIP_LINEAR";
    ComparisonMinLinearMagMipPoint = 0x90, "COMPARISON_MIN_LINEAR_MAG_MIP_POINT";
    ComparisonMinLinearMagPointMipLinear = 0x91, "COMPARISON_MIN_LINEAR_MAG_POINT_MIP_LINEAR";
    ComparisonMinMagLinearMipPoint = 0x94, "COMPARISON_MIN_MAG_LINEAR_MIP_POINT";
    ComparisonMinMagMipLinear = 0x95, "COMPARISON_MIN_MAG_MIP_LINEAR";
    ComparisonAnisotropic = 0xd5, "COMPARISON_ANISOTROPIC";
    MinimumMinMagMipPoint = 0x100, "MINIMUM_MIN_MAG_MIP_POINT";
    MinimumMinMagPointMipLinear = 0x101, "MINIMUM_MIN_MAG_POINT_MIP_LINEAR";
    MinimumMinPointMagLinearMipPoint = 0x104, "MINIMUM_MIN_POINT_MAG_LINEAR_MIP_POINT";
    MinimumMinPointMagMipLinear = 0x105, "MINIMUM_MIN_POINT_MAG_MIP_LINEAR";
    MinimumMinLinearMagMipPoint = 0x110, "MINIMUM_MIN_LINEAR_MAG_MIP_POINT";
    MinimumMinLinearMagPointMipLinear = 0x111, "MINIMUM_MIN_LINEAR_MAG_POINT_MIP_LINEAR";
    MinimumMinMagLinearMipPoint = 0x114, "MINIMUM_MIN_MAG_LINEAR_MIP_POINT";
    MinimumMinMagMipLinear = 0x115, "MINIMUM_MIN_MAG_MIP_LINEAR";
    MinimumAnisotropic = 0x155, "MINIMUM_ANISOTROPIC";
    MaximumMinMagMipPoint = 0x180, "MAXIMUM_MIN_MAG_MIP_POINT";
    MaximumMinMagPointMipLinear = 0x181, "MAXIMUM_MIN_MAG_POINT_MIP_LINEAR";
    MaximumMinPointMagLinearMipPoint = 0x184, "MAXIMUM_MIN_POINT_MAG_LINEAR_MIP_POINT";
    MaximumMinPointMagMipLinear = 0x185, "MAXIMUM_MIN_POINT_MAG_MIP_LINEAR";
    MaximumMinLinearMagMipPoint = 0x190, "MAXIMUM_MIN_LINEAR_MAG_MIP_POINT";
    MaximumMinLinearMagPointMipLinear = 0x191, "MAXIMUM_MIN_LINEAR_MAG_POINT_MIP_LINEAR";
    MaximumMinMagLinearMipPoint = 0x194, "MAXIMUM_MIN_MAG_LINEAR_MIP_POINT";
    MaximumMinMagMipLinear = 0x195, "MAXIMUM_MIN_MAG_MIP_LINEAR";
    MaximumAnisotropic = 0x1d5, "MAXIMUM_ANISOTROPIC";
}

impl<'de> Deserialize<'de> for Filter {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        Filter::from_d3d12_name(&name).map_err(serde::de::Error::custom)
    }
}

/// `D3D12_FILTER_` prefix, optional when parsing.
const FILTER_PREFIX: &str = "D3D12_FILTER_";
/// The `D3D12_FILTER` bit that marks anisotropic filters.
const ANISOTROPIC_BIT: u32 = 0x40;

fn mode_from_bit(bit: u32) -> FilterMode {
    if bit & 1 == 1 { FilterMode::Linear } else { FilterMode::Point }
}

impl Filter {
    /// The filter with these stages and reduction (never anisotropic; see [`Filter::anisotropic`]).
    pub fn from_modes(min: FilterMode, mag: FilterMode, mip: FilterMode, reduction: FilterReduction) -> Filter {
        let bit = |mode: FilterMode| u32::from(mode == FilterMode::Linear);
        let value = reduction.filter_bits() | (bit(min) << 4) | (bit(mag) << 2) | bit(mip);
        // Every min/mag/mip/reduction combination is in the table (a test checks it).
        Self::from_d3d12_value(value).unwrap_or(Filter::MinMagMipLinear)
    }

    /// `ANISOTROPIC` in the given reduction family.
    pub fn anisotropic(reduction: FilterReduction) -> Filter {
        match reduction {
            FilterReduction::Standard => Filter::Anisotropic,
            FilterReduction::Comparison => Filter::ComparisonAnisotropic,
            FilterReduction::Minimum => Filter::MinimumAnisotropic,
            FilterReduction::Maximum => Filter::MaximumAnisotropic,
        }
    }

    /// The filter with this numeric `D3D12_FILTER` value, if there is one.
    pub fn from_d3d12_value(value: u32) -> Option<Filter> {
        Self::ALL.into_iter().find(|filter| filter.d3d12_value() == value)
    }

    /// Parses a D3D12 filter name, with or without the `D3D12_FILTER_` prefix, in any case.
    pub fn from_d3d12_name(name: &str) -> Result<Filter, ParseNameError> {
        let upper = name.trim().to_ascii_uppercase();
        let short = upper.strip_prefix(FILTER_PREFIX).unwrap_or(&upper);
        Self::ALL
            .into_iter()
            .find(|filter| filter.short_name() == short)
            .ok_or_else(|| ParseNameError::UnknownFilter(name.to_owned()))
    }

    pub fn min(self) -> FilterMode {
        mode_from_bit(self.d3d12_value() >> 4)
    }

    pub fn mag(self) -> FilterMode {
        mode_from_bit(self.d3d12_value() >> 2)
    }

    pub fn mip(self) -> FilterMode {
        mode_from_bit(self.d3d12_value())
    }

    /// True for the `*ANISOTROPIC` filters (whose min, mag and mip stages are all linear).
    pub fn is_anisotropic(self) -> bool {
        self.d3d12_value() & ANISOTROPIC_BIT != 0
    }

    pub fn reduction(self) -> FilterReduction {
        match (self.d3d12_value() >> 7) & 0b11 {
            0 => FilterReduction::Standard,
            1 => FilterReduction::Comparison,
            2 => FilterReduction::Minimum,
            _ => FilterReduction::Maximum,
        }
    }

    /// Whether (and why not) this filter can sample a colour texture on WebGPU.
    pub fn webgpu_colour_support(self) -> WebGpuColourSupport {
        match self.reduction() {
            FilterReduction::Standard => WebGpuColourSupport::Supported,
            FilterReduction::Comparison => WebGpuColourSupport::ComparisonIsDepthOnly,
            FilterReduction::Minimum | FilterReduction::Maximum => WebGpuColourSupport::NoMinMaxReduction,
        }
    }

    /// False for the `COMPARISON_`, `MINIMUM_` and `MAXIMUM_` families.
    pub fn applies_to_colour_sampling_on_webgpu(self) -> bool {
        self.webgpu_colour_support() == WebGpuColourSupport::Supported
    }
}

impl fmt::Display for Filter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.d3d12_name())
    }
}

impl FromStr for Filter {
    type Err = ParseNameError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::from_d3d12_name(name)
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ParseNameError {
    #[error("`{0}` is not a D3D12_FILTER name (e.g. D3D12_FILTER_MIN_MAG_MIP_LINEAR or MIN_MAG_MIP_LINEAR)")]
    UnknownFilter(String),
    #[error("`{0}` is not a texture address mode (wrap, mirror, clamp, border or mirror_once)")]
    UnknownAddressMode(String),
}

// ---------------------------------------------------------------------------
// Address modes
// ---------------------------------------------------------------------------

/// `D3D12_TEXTURE_ADDRESS_MODE`: what happens to a tap outside `[0, N-1]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddressMode {
    /// Tile: `t mod N`.
    #[default]
    Wrap,
    /// Tile with every other copy flipped: reflect with period `2N`.
    Mirror,
    /// Repeat the edge texel: clamp to `[0, N-1]`.
    Clamp,
    /// Out-of-range taps take the sampler's border colour.
    Border,
    /// Mirror once around 0, then clamp.
    MirrorOnce,
}

const ADDRESS_PREFIX: &str = "D3D12_TEXTURE_ADDRESS_MODE_";

impl AddressMode {
    pub const ALL: [AddressMode; 5] = [Self::Wrap, Self::Mirror, Self::Clamp, Self::Border, Self::MirrorOnce];

    pub fn d3d12_name(self) -> &'static str {
        match self {
            Self::Wrap => "D3D12_TEXTURE_ADDRESS_MODE_WRAP",
            Self::Mirror => "D3D12_TEXTURE_ADDRESS_MODE_MIRROR",
            Self::Clamp => "D3D12_TEXTURE_ADDRESS_MODE_CLAMP",
            Self::Border => "D3D12_TEXTURE_ADDRESS_MODE_BORDER",
            Self::MirrorOnce => "D3D12_TEXTURE_ADDRESS_MODE_MIRROR_ONCE",
        }
    }

    /// The numeric `D3D12_TEXTURE_ADDRESS_MODE` value (1-5).
    pub fn d3d12_value(self) -> u32 {
        match self {
            Self::Wrap => 1,
            Self::Mirror => 2,
            Self::Clamp => 3,
            Self::Border => 4,
            Self::MirrorOnce => 5,
        }
    }

    /// The CLI / serde spelling: `wrap`, `mirror`, `clamp`, `border`, `mirror_once`.
    pub fn cli_name(self) -> &'static str {
        match self {
            Self::Wrap => "wrap",
            Self::Mirror => "mirror",
            Self::Clamp => "clamp",
            Self::Border => "border",
            Self::MirrorOnce => "mirror_once",
        }
    }

    /// Parses `wrap` ... `mirror_once` or the D3D12 name, in any case.
    pub fn from_name(name: &str) -> Result<AddressMode, ParseNameError> {
        let upper = name.trim().to_ascii_uppercase();
        let short = upper.strip_prefix(ADDRESS_PREFIX).unwrap_or(&upper);
        Self::ALL
            .into_iter()
            .find(|mode| mode.cli_name().eq_ignore_ascii_case(short))
            .ok_or_else(|| ParseNameError::UnknownAddressMode(name.to_owned()))
    }

    /// Maps the integer texel coordinate of one tap into `[0, size-1]`, or
    /// `None` where the tap takes the border colour (BORDER outside the
    /// texture, or a zero-sized axis). Works on the whole `i64` range.
    pub fn resolve(self, texel: i64, size: u32) -> Option<u32> {
        if size == 0 {
            return None;
        }
        let n = i64::from(size);
        let last = n - 1;
        // Reflecting about the edge at coordinate 0 maps texel -1 to 0, -2 to 1, ...
        // (`-1 - t` cannot overflow for any i64).
        let reflect_about_zero = |t: i64| if t < 0 { -1 - t } else { t };
        let resolved = match self {
            Self::Wrap => texel.rem_euclid(n),
            Self::Mirror => {
                let period = 2 * n;
                let m = texel.rem_euclid(period);
                if m < n { m } else { period - 1 - m }
            }
            Self::Clamp => texel.clamp(0, last),
            Self::Border => {
                if !(0..n).contains(&texel) {
                    return None;
                }
                texel
            }
            Self::MirrorOnce => reflect_about_zero(texel).clamp(0, last),
        };
        u32::try_from(resolved).ok()
    }
}

impl fmt::Display for AddressMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.cli_name())
    }
}

impl FromStr for AddressMode {
    type Err = ParseNameError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::from_name(name)
    }
}

// ---------------------------------------------------------------------------
// The sampler description
// ---------------------------------------------------------------------------

/// The largest `MaxAnisotropy` D3D12 accepts (`D3D12_MAX_MAXANISOTROPY`).
pub const MAX_MAX_ANISOTROPY: u32 = 16;

/// `D3D12_SAMPLER_DESC` without `ComparisonFunc` (colour sampling only).
/// `address_w` is kept for fidelity; 2D sampling ignores it.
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
}

impl Default for SamplerDesc {
    /// `CD3DX12_STATIC_SAMPLER_DESC`'s defaults (wrap, bias 0, MaxAnisotropy 16,
    /// MinLOD 0, MaxLOD `D3D12_FLOAT32_MAX`), except that the filter is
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

    /// The preset this description is exactly equal to, so the code panel can
    /// show `CD3DX12_STATIC_SAMPLER_DESC` instead of a filled-in struct.
    pub fn matching(desc: &SamplerDesc) -> Option<StaticSamplerPreset> {
        Self::all().into_iter().find(|preset| preset.desc == *desc)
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

    pub fn explanation(self) -> String {
        match self {
            Self::Off => "anisotropic filtering is off (the filter is not ANISOTROPIC)".to_owned(),
            Self::Active { max_anisotropy } => format!(
                "ANISOTROPIC takes up to {max_anisotropy} taps along the footprint's long axis; on WebGPU this is \
                 anisotropyClamp {max_anisotropy} with min, mag and mip all linear, which WebGPU requires"
            ),
            Self::IgnoredByFilter { max_anisotropy, all_stages_linear } => {
                let webgpu = if all_stages_linear {
                    "WebGPU would accept a clamp with this all-linear filter, but D3D12 only applies \
                     MaxAnisotropy with ANISOTROPIC, so the WebGPU sampler gets anisotropyClamp 1"
                } else {
                    "WebGPU additionally refuses anisotropyClamp > 1 unless min, mag and mip are all linear"
                };
                format!(
                    "MaxAnisotropy {max_anisotropy} has no effect: D3D12 uses it only with ANISOTROPIC filters; {webgpu}"
                )
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SamplerDescError {
    #[error("MaxAnisotropy {0} is outside 1-16, the range D3D12 accepts for ANISOTROPIC filters")]
    MaxAnisotropyOutOfRange(u32),
    #[error("{field} is NaN; D3D12 needs a number (infinities are allowed for MinLOD/MaxLOD)")]
    NotANumber { field: &'static str },
    #[error("MipLODBias {0} is not finite")]
    InfiniteBias(f32),
}

impl SamplerDesc {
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

// ---------------------------------------------------------------------------
// Textures for the reference sampler
// ---------------------------------------------------------------------------

/// One mip level: linear-light RGBA, row-major, top row first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Level {
    pub width: u32,
    pub height: u32,
    pub texels: Vec<[f32; 4]>,
}

/// A 2D texture with its mip chain, level 0 first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Texture2d {
    pub levels: Vec<Level>,
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextureError {
    #[error("the texture has no mip levels")]
    NoLevels,
    #[error("mip level {level} is {width} x {height}: a level needs at least one texel")]
    EmptyLevel { level: usize, width: u32, height: u32 },
    #[error("mip level {level} is {width} x {height} and needs {expected} texels, got {actual}")]
    WrongLength { level: usize, width: u32, height: u32, expected: usize, actual: usize },
    #[error("a {width} x {height} level is too large for this machine's memory")]
    TooLarge { width: u32, height: u32 },
}

/// `width * height`, or `None` where the level could not even be allocated
/// (its byte size must fit `isize`; `usize` is 32 bits on wasm32).
fn texel_count(width: u32, height: u32) -> Option<usize> {
    let count = usize::try_from(width).ok()?.checked_mul(usize::try_from(height).ok()?)?;
    let bytes = count.checked_mul(size_of::<[f32; 4]>())?;
    isize::try_from(bytes).ok()?;
    Some(count)
}

impl Level {
    pub fn new(width: u32, height: u32, texels: Vec<[f32; 4]>) -> Result<Level, TextureError> {
        let level = Level { width, height, texels };
        level.check(0)?;
        Ok(level)
    }

    /// A level filled with one colour.
    pub fn solid(width: u32, height: u32, rgba: [f32; 4]) -> Result<Level, TextureError> {
        let count = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        Level::new(width, height, vec![rgba; count])
    }

    /// Decodes `*_UNORM_SRGB` RGBA8 bytes to linear light (alpha is never sRGB-encoded).
    pub fn from_srgb_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Level, TextureError> {
        let expected = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        let actual = bytes.len() / 4;
        if bytes.len() % 4 != 0 || actual != expected {
            return Err(TextureError::WrongLength { level: 0, width, height, expected, actual });
        }
        Level::new(width, height, bytes.chunks_exact(4).map(|px| decode_rgba8(px, ColorSpace::Srgb)).collect())
    }

    /// An RGBA8 image, decoded as its colour space says (`Srgb` decodes RGB,
    /// `Linear` divides by 255).
    pub fn from_rgba8(image: &RgbaImage, space: ColorSpace) -> Result<Level, TextureError> {
        let texels = image.pixels.chunks_exact(4).map(|px| decode_rgba8(px, space)).collect();
        Level::new(image.width, image.height, texels)
    }

    fn check(&self, level: usize) -> Result<(), TextureError> {
        let (width, height) = (self.width, self.height);
        if width == 0 || height == 0 {
            return Err(TextureError::EmptyLevel { level, width, height });
        }
        let expected = texel_count(width, height).ok_or(TextureError::TooLarge { width, height })?;
        if self.texels.len() != expected {
            return Err(TextureError::WrongLength { level, width, height, expected, actual: self.texels.len() });
        }
        Ok(())
    }

    /// The texel at (x, y); `None` outside the level (callers address first).
    fn texel(&self, x: u32, y: u32) -> Option<[f32; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let index = usize::try_from(y)
            .ok()?
            .checked_mul(usize::try_from(self.width).ok()?)?
            .checked_add(usize::try_from(x).ok()?)?;
        self.texels.get(index).copied()
    }
}

fn decode_rgba8(px: &[u8], space: ColorSpace) -> [f32; 4] {
    std::array::from_fn(|channel| {
        let byte = px.get(channel).copied().unwrap_or(0);
        match (space, channel) {
            (ColorSpace::Srgb, 0..=2) => srgb::byte_to_linear(byte),
            _ => f32::from(byte) / 255.0,
        }
    })
}

impl Texture2d {
    pub fn new(levels: Vec<Level>) -> Result<Texture2d, TextureError> {
        let texture = Texture2d { levels };
        texture.validate()?;
        Ok(texture)
    }

    /// A single-level texture from `*_UNORM_SRGB` RGBA8 bytes.
    pub fn from_srgb_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Texture2d, TextureError> {
        Texture2d::new(vec![Level::from_srgb_rgba8(width, height, bytes)?])
    }

    /// Every level of a generated (or loaded) RGBA8 mip chain.
    pub fn from_mip_chain(chain: &MipChain, space: ColorSpace) -> Result<Texture2d, TextureError> {
        let levels = chain.levels.iter().map(|image| Level::from_rgba8(image, space)).collect::<Result<_, _>>()?;
        Texture2d::new(levels)
    }

    /// At least one level, each non-empty with exactly width x height texels.
    /// The fields are public, so [`sample`] checks this again.
    pub fn validate(&self) -> Result<(), TextureError> {
        if self.levels.is_empty() {
            return Err(TextureError::NoLevels);
        }
        self.levels.iter().enumerate().try_for_each(|(index, level)| level.check(index))
    }
}

// ---------------------------------------------------------------------------
// The reference sampler
// ---------------------------------------------------------------------------

/// Where the LOD comes from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Lod {
    /// `SampleLevel`: the LOD is given; no derivatives, so no anisotropy (an
    /// ANISOTROPIC filter behaves as trilinear). Bias and clamps still apply.
    Explicit(f32),
    /// `Sample` / `SampleGrad`: derivatives of (u, v) along screen x and y.
    Gradients { ddx: [f32; 2], ddy: [f32; 2] },
}

/// One texel fetch of the sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tap {
    pub level: u32,
    /// Which of the anisotropic steps along the major axis (0 when isotropic).
    pub step: u32,
    /// The texel coordinate before addressing (may be outside the level).
    pub unaddressed: [i64; 2],
    /// The texel after addressing, `None` where the border colour was used.
    pub texel: Option<[u32; 2]>,
    /// This tap's share of the result: filter weight x mip weight / steps.
    pub weight: f32,
    /// The linear RGBA the tap read (the border colour where `texel` is `None`).
    pub value: [f32; 4],
}

/// A mip level used by the sample and its blend weight.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LevelWeight {
    pub level: u32,
    pub width: u32,
    pub height: u32,
    pub weight: f32,
}

/// What the sampler did, for the texel inspector and `texel sample --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleReport {
    /// LOD before bias and clamps (`-inf` for zero derivatives; JSON writes it as null).
    pub computed_lod: f32,
    /// Footprint anisotropy used (1 when isotropic).
    pub anisotropy_ratio: f32,
    /// Number of taps along the major axis (`ceil(anisotropy_ratio)`).
    pub anisotropic_steps: u32,
    /// `computed_lod + MipLODBias + shader bias`.
    pub biased_lod: f32,
    /// `L` after MinLOD/MaxLOD, the value the filter decisions use.
    pub clamped_lod: f32,
    /// `L <= 0`: the mag filter was used on level 0.
    pub magnified: bool,
    /// The min or mag filter, whichever applied.
    pub texel_filter: FilterMode,
    pub mip_filter: FilterMode,
    pub levels: Vec<LevelWeight>,
    pub taps: Vec<Tap>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleResult {
    /// Linear RGBA.
    pub color: [f32; 4],
    pub report: SampleReport,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    #[error(transparent)]
    Texture(#[from] TextureError),
    #[error(transparent)]
    Sampler(#[from] SamplerDescError),
    #[error("texture coordinate ({0}, {1}) is not finite")]
    NonFiniteCoordinate(f32, f32),
    #[error("derivatives ddx {ddx:?}, ddy {ddy:?} are not all finite")]
    NonFiniteGradients { ddx: [f32; 2], ddy: [f32; 2] },
    #[error("explicit LOD is NaN")]
    NanLod,
    #[error("shader LOD bias {0} is not finite")]
    NonFiniteShaderBias(f32),
    #[error("{0} compares taps with a reference value (SampleCmp on a depth texture); it is not a colour filter")]
    ComparisonFilter(Filter),
}

/// The LOD before bias and clamps, and the anisotropy it implies.
struct Footprint {
    lod: f32,
    ratio: f32,
    /// The major axis in uv units (zero when isotropic).
    major_axis_uv: [f64; 2],
}

/// LOD from derivatives in texels of level 0.
///
/// Isotropic: `LOD = log2(max(|dX|, |dY|))`, `|dX| = length(du/dx * W, dv/dx * H)`.
///
/// Anisotropic (DESIGN.md §4): `major = max(|dX|, |dY|)`, `ratio = min(major² / |det|,
/// MaxAnisotropy)` with `det = dX.x * dY.y - dX.y * dY.x` (the footprint's area, so
/// `|det| / major` is its extent across the major axis), at least 1, and
/// `LOD = log2(major / ratio)`: the minor axis while the ratio is not capped, and a
/// coarser level once it is, so the taps still cover the footprint. A degenerate
/// footprint (`det = 0`, `major > 0`) takes the full `MaxAnisotropy`.
fn footprint(base: &Level, ddx: [f32; 2], ddy: [f32; 2], max_anisotropy: Option<u32>) -> Footprint {
    let (width, height) = (f64::from(base.width), f64::from(base.height));
    let dx = [f64::from(ddx[0]) * width, f64::from(ddx[1]) * height];
    let dy = [f64::from(ddy[0]) * width, f64::from(ddy[1]) * height];
    let (len_x, len_y) = (dx[0].hypot(dx[1]), dy[0].hypot(dy[1]));
    let major = len_x.max(len_y);
    let Some(max_anisotropy) = max_anisotropy else {
        return Footprint { lod: major.log2() as f32, ratio: 1.0, major_axis_uv: [0.0; 2] };
    };
    let cap = f64::from(max_anisotropy);
    let det = (dx[0] * dy[1] - dx[1] * dy[0]).abs();
    let ratio = if major == 0.0 {
        1.0
    } else if det == 0.0 {
        cap
    } else {
        (major * major / det).min(cap)
    }
    .max(1.0);
    let axis = if len_x >= len_y { ddx } else { ddy };
    Footprint {
        lod: (major / ratio).log2() as f32,
        ratio: ratio as f32,
        major_axis_uv: if ratio > 1.0 { [f64::from(axis[0]), f64::from(axis[1])] } else { [0.0; 2] },
    }
}

/// Mip levels and weights for the clamped LOD `l` (`l > 0`, minification).
/// Point: `floor(l + 0.5)`; linear: `floor(l)` and `floor(l) + 1` blended by
/// `frac(l)`; both clamped to the chain.
fn mip_levels(l: f32, mip_filter: FilterMode, level_count: usize) -> Vec<(usize, f32)> {
    let last = level_count.saturating_sub(1);
    // `as usize` saturates (and maps negatives to 0), so huge LODs land on the last level.
    let clamp_to_chain = |level: f32| (level as usize).min(last);
    match mip_filter {
        FilterMode::Point => vec![(clamp_to_chain((l + 0.5).floor()), 1.0)],
        FilterMode::Linear => {
            let floor = l.floor();
            let fraction = l - floor;
            let (lower, upper) = (clamp_to_chain(floor), clamp_to_chain(floor + 1.0));
            if lower == upper || fraction == 0.0 {
                vec![(lower, 1.0)]
            } else {
                vec![(lower, 1.0 - fraction), (upper, fraction)]
            }
        }
    }
}

/// Texel coordinates and weights along one axis of a level of `size` texels.
/// Point: `t = floor(u * N)`. Linear: `s = u * N - 0.5`, taps `floor(s)` and
/// `floor(s) + 1` with weights `1 - frac(s)` and `frac(s)`.
pub fn axis_taps(coordinate: f64, size: u32, filter: FilterMode) -> [(i64, f64); 2] {
    let scaled = coordinate * f64::from(size);
    match filter {
        // `as i64` saturates, so coordinates like 1e30 stay well defined.
        FilterMode::Point => [(scaled.floor() as i64, 1.0), (0, 0.0)],
        FilterMode::Linear => {
            let s = scaled - 0.5;
            let floor = s.floor();
            let t0 = floor as i64;
            let weight = s - floor;
            [(t0, 1.0 - weight), (t0.saturating_add(1), weight)]
        }
    }
}

/// Samples `texture` as D3D12 would with `desc` (D3D11.3 spec §7.18, DESIGN.md §4).
///
/// Anisotropic filters take `ceil(ratio)` trilinear steps spaced evenly along
/// the footprint's major axis (at `((i + 0.5) / n - 0.5)` of it) and average
/// them. The exact footprint of real hardware is vendor-specific, so tests
/// compare anisotropic results with a tolerance. `MINIMUM_`/`MAXIMUM_` filters
/// return the component-wise min/max of the taps with non-zero weight;
/// `COMPARISON_` filters are an error (they need a reference value and depth).
///
/// Never panics: NaN coordinates, NaN LODs and malformed textures are errors;
/// infinite explicit LODs and huge coordinates are sampled normally.
pub fn sample(
    texture: &Texture2d,
    desc: &SamplerDesc,
    uv: [f32; 2],
    lod: Lod,
    shader_bias: f32,
) -> Result<SampleResult, SampleError> {
    texture.validate()?;
    desc.validate()?;
    if desc.filter.reduction() == FilterReduction::Comparison {
        return Err(SampleError::ComparisonFilter(desc.filter));
    }
    if !uv[0].is_finite() || !uv[1].is_finite() {
        return Err(SampleError::NonFiniteCoordinate(uv[0], uv[1]));
    }
    if !shader_bias.is_finite() {
        return Err(SampleError::NonFiniteShaderBias(shader_bias));
    }
    let base = texture.levels.first().ok_or(TextureError::NoLevels)?;
    let anisotropy = match desc.anisotropy_use()? {
        AnisotropyUse::Active { max_anisotropy } => Some(max_anisotropy),
        AnisotropyUse::Off | AnisotropyUse::IgnoredByFilter { .. } => None,
    };

    let footprint = match lod {
        Lod::Explicit(value) => {
            if value.is_nan() {
                return Err(SampleError::NanLod);
            }
            Footprint { lod: value, ratio: 1.0, major_axis_uv: [0.0; 2] }
        }
        Lod::Gradients { ddx, ddy } => {
            if !ddx.iter().chain(&ddy).all(|d| d.is_finite()) {
                return Err(SampleError::NonFiniteGradients { ddx, ddy });
            }
            footprint(base, ddx, ddy, anisotropy)
        }
    };

    // Both biases are finite, so the sum is NaN-free even for an infinite LOD.
    let biased_lod = footprint.lod + desc.mip_lod_bias + shader_bias;
    let clamped_lod = clamp_lod(biased_lod, desc.min_lod, desc.max_lod);
    let magnified = clamped_lod <= 0.0;
    // ANISOTROPIC's stages all decode as linear, which is what each step uses.
    let texel_filter = if magnified { desc.filter.mag() } else { desc.filter.min() };
    let mip_filter = desc.filter.mip();
    let levels = if magnified { vec![(0, 1.0)] } else { mip_levels(clamped_lod, mip_filter, texture.levels.len()) };

    // ceil(ratio) is in 1..=16 because the ratio is capped by MaxAnisotropy.
    let steps = (footprint.ratio.ceil() as u32).max(1);
    let mut taps = Vec::new();
    for step in 0..steps {
        let offset = (f64::from(step) + 0.5) / f64::from(steps) - 0.5;
        let u = f64::from(uv[0]) + offset * footprint.major_axis_uv[0];
        let v = f64::from(uv[1]) + offset * footprint.major_axis_uv[1];
        for &(level_index, level_weight) in &levels {
            let level = texture.levels.get(level_index).ok_or(TextureError::NoLevels)?;
            let level_number = u32::try_from(level_index).unwrap_or(u32::MAX);
            let xs = axis_taps(u, level.width, texel_filter);
            let ys = axis_taps(v, level.height, texel_filter);
            let tap_count = if texel_filter == FilterMode::Point { 1 } else { 2 };
            for &(y, weight_y) in &ys[..tap_count] {
                for &(x, weight_x) in &xs[..tap_count] {
                    let texel = desc
                        .address_u
                        .resolve(x, level.width)
                        .zip(desc.address_v.resolve(y, level.height))
                        .map(|(tx, ty)| [tx, ty]);
                    let value = match texel {
                        Some([tx, ty]) => level.texel(tx, ty).unwrap_or(desc.border_color),
                        None => desc.border_color,
                    };
                    let weight = weight_x * weight_y * f64::from(level_weight) / f64::from(steps);
                    taps.push(Tap {
                        level: level_number,
                        step,
                        unaddressed: [x, y],
                        texel,
                        weight: weight as f32,
                        value,
                    });
                }
            }
        }
    }

    let color = combine(&taps, desc.filter.reduction());
    let report = SampleReport {
        computed_lod: footprint.lod,
        anisotropy_ratio: footprint.ratio,
        anisotropic_steps: steps,
        biased_lod,
        clamped_lod,
        magnified,
        texel_filter,
        mip_filter,
        levels: levels
            .iter()
            .filter_map(|&(index, weight)| {
                let level = texture.levels.get(index)?;
                Some(LevelWeight {
                    level: u32::try_from(index).ok()?,
                    width: level.width,
                    height: level.height,
                    weight,
                })
            })
            .collect(),
        taps,
    };
    Ok(SampleResult { color, report })
}

/// Weighted sum (accumulated in f64), or the min/max of the taps that carry weight.
fn combine(taps: &[Tap], reduction: FilterReduction) -> [f32; 4] {
    match reduction {
        FilterReduction::Minimum | FilterReduction::Maximum => {
            let pick = if reduction == FilterReduction::Minimum { f32::min } else { f32::max };
            let mut weighted = taps.iter().filter(|tap| tap.weight > 0.0).map(|tap| tap.value);
            let first = weighted.next().unwrap_or([0.0; 4]);
            weighted.fold(first, |acc, value| std::array::from_fn(|c| pick(acc[c], value[c])))
        }
        FilterReduction::Standard | FilterReduction::Comparison => {
            let mut sum = [0.0f64; 4];
            for tap in taps {
                for (total, channel) in sum.iter_mut().zip(tap.value) {
                    *total += f64::from(tap.weight) * f64::from(channel);
                }
            }
            sum.map(|channel| channel as f32)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
    const BORDER: [f32; 4] = [0.25, 0.5, 0.75, 1.0];

    fn close(a: f32, b: f32, tolerance: f32) -> bool {
        (a - b).abs() <= tolerance
    }

    fn assert_color(actual: [f32; 4], expected: [f32; 4]) {
        for c in 0..4 {
            assert!(close(actual[c], expected[c], 1e-5), "channel {c}: {actual:?} vs {expected:?}");
        }
    }

    /// A 1-row texture whose texel x holds (x, 0, 0, 1), so values name texels.
    fn ramp(width: u32) -> Texture2d {
        let texels = (0..width).map(|x| [x as f32, 0.0, 0.0, 1.0]).collect();
        Texture2d::new(vec![Level::new(width, 1, texels).unwrap()]).unwrap()
    }

    /// A `size` x `size` chain down to 1x1, level i filled with (i, 0, 0, 1).
    fn coloured_mips(size: u32) -> Texture2d {
        let mut levels = Vec::new();
        let mut extent = size;
        let mut index = 0.0;
        loop {
            levels.push(Level::solid(extent, extent, [index, 0.0, 0.0, 1.0]).unwrap());
            if extent == 1 {
                break;
            }
            extent /= 2;
            index += 1.0;
        }
        Texture2d::new(levels).unwrap()
    }

    fn desc(filter: Filter, address: AddressMode) -> SamplerDesc {
        SamplerDesc { filter, address_u: address, address_v: address, border_color: BORDER, ..SamplerDesc::default() }
    }

    // --- address modes ---

    #[test]
    fn wrap_is_modulo_n_at_and_beyond_the_edges() {
        let wrap = |t| AddressMode::Wrap.resolve(t, 4);
        assert_eq!([wrap(0), wrap(3), wrap(4), wrap(5)], [Some(0), Some(3), Some(0), Some(1)]);
        assert_eq!([wrap(-1), wrap(-4), wrap(-5)], [Some(3), Some(0), Some(3)]);
        assert_eq!(AddressMode::Wrap.resolve(1_000_000, 256), Some(64));
        assert_eq!(AddressMode::Wrap.resolve(-1_000_000, 256), Some(192));
        assert!(AddressMode::Wrap.resolve(i64::MIN, 7).is_some());
        assert!(AddressMode::Wrap.resolve(i64::MAX, 7).is_some());
    }

    #[test]
    fn mirror_reflects_with_period_two_n() {
        let mirror = |t| AddressMode::Mirror.resolve(t, 4);
        let row: Vec<_> = (-9..=9).map(|t| mirror(t).unwrap()).collect();
        // t = -9..=9: ... 3 2 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
        assert_eq!(row, [0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1]);
        assert_eq!(AddressMode::Mirror.resolve(1_000_000, 256), Some(64));
        // Mirror is symmetric about the edge between texel -1 and texel 0.
        assert_eq!(AddressMode::Mirror.resolve(-1_000_000, 256), AddressMode::Mirror.resolve(999_999, 256));
        assert_eq!(AddressMode::Mirror.resolve(-1_000_000, 256), Some(63));
        assert!(AddressMode::Mirror.resolve(i64::MIN, 5).is_some());
        assert!(AddressMode::Mirror.resolve(i64::MAX, 5).is_some());
    }

    #[test]
    fn clamp_holds_the_edge_texel() {
        let clamp = |t| AddressMode::Clamp.resolve(t, 4);
        assert_eq!(
            [clamp(-1_000_000), clamp(-1), clamp(0), clamp(3), clamp(4), clamp(1_000_000)],
            [Some(0), Some(0), Some(0), Some(3), Some(3), Some(3)]
        );
        assert_eq!(AddressMode::Clamp.resolve(i64::MIN, 4), Some(0));
    }

    #[test]
    fn border_is_none_exactly_outside_the_texture() {
        let border = |t| AddressMode::Border.resolve(t, 4);
        assert_eq!([border(-1), border(0), border(3), border(4)], [None, Some(0), Some(3), None]);
        assert_eq!(border(1_000_000), None);
        assert_eq!(border(-1_000_000), None);
    }

    #[test]
    fn mirror_once_mirrors_around_zero_then_clamps() {
        let once = |t| AddressMode::MirrorOnce.resolve(t, 4);
        assert_eq!(
            [once(-1), once(-2), once(-4), once(-5), once(-1_000_000)],
            [Some(0), Some(1), Some(3), Some(3), Some(3)]
        );
        assert_eq!([once(0), once(3), once(4), once(1_000_000)], [Some(0), Some(3), Some(3), Some(3)]);
        // Unlike MIRROR it does not come back: texel -9 stays on the edge.
        assert_eq!(AddressMode::Mirror.resolve(-9, 4), Some(0));
        assert_eq!(once(-9), Some(3));
        assert_eq!(AddressMode::MirrorOnce.resolve(i64::MIN, 4), Some(3));
    }

    #[test]
    fn zero_sized_axis_resolves_to_the_border() {
        for mode in AddressMode::ALL {
            assert_eq!(mode.resolve(0, 0), None, "{mode}");
        }
    }

    #[test]
    fn address_mode_names_parse_and_serialise() {
        for mode in AddressMode::ALL {
            assert_eq!(AddressMode::from_name(mode.cli_name()), Ok(mode));
            assert_eq!(AddressMode::from_name(mode.d3d12_name()), Ok(mode));
            assert_eq!(AddressMode::from_name(&mode.cli_name().to_uppercase()), Ok(mode));
            assert_eq!(serde_json::to_string(&mode).unwrap(), format!("\"{}\"", mode.cli_name()));
        }
        assert_eq!(AddressMode::from_name("D3D12_TEXTURE_ADDRESS_MODE_MIRROR_ONCE"), Ok(AddressMode::MirrorOnce));
        assert!(matches!(AddressMode::from_name("repeat"), Err(ParseNameError::UnknownAddressMode(_))));
        assert_eq!(AddressMode::MirrorOnce.d3d12_value(), 5);
    }

    // --- texel coordinates and filtering ---

    #[test]
    fn bilinear_weights_match_the_lecture_example() {
        // 256 texels, u = 0.126484375: s = 256 u - 0.5 = 31.88, t0 = 31, weight 0.88.
        let [(t0, w0), (t1, w1)] = axis_taps(0.126_484_375, 256, FilterMode::Linear);
        assert_eq!((t0, t1), (31, 32));
        assert!((w1 - 0.88).abs() < 1e-6, "{w1}");
        assert!((w0 - 0.12).abs() < 1e-6, "{w0}");

        let result = sample(
            &ramp(256),
            &desc(Filter::MinMagMipLinear, AddressMode::Clamp),
            [0.126_484_375, 0.5],
            Lod::Explicit(0.0),
            0.0,
        )
        .unwrap();
        // The ramp stores the texel index, so the red channel is 31 * 0.12 + 32 * 0.88.
        assert!(close(result.color[0], 31.88, 1e-4), "{:?}", result.color);
        let report = &result.report;
        assert!(report.magnified);
        assert_eq!(report.texel_filter, FilterMode::Linear);
        let x_weights: Vec<_> =
            report.taps.iter().filter(|tap| tap.unaddressed[1] == 0).map(|t| (t.unaddressed[0], t.weight)).collect();
        assert_eq!(x_weights.len(), 2);
        assert_eq!(x_weights[0].0, 31);
        // v = 0.5 on a 1-texel row is s = 0: row 0 carries all the weight.
        assert!(close(x_weights[0].1, 0.12, 1e-5), "{x_weights:?}");
        assert!(close(x_weights[1].1, 0.88, 1e-5), "{x_weights:?}");
    }

    #[test]
    fn point_uses_floor_of_u_times_n() {
        assert_eq!(axis_taps(0.0, 4, FilterMode::Point)[0].0, 0);
        assert_eq!(axis_taps(0.25, 4, FilterMode::Point)[0].0, 1); // exact integer: the next texel
        assert_eq!(axis_taps(0.2499, 4, FilterMode::Point)[0].0, 0);
        assert_eq!(axis_taps(-0.01, 4, FilterMode::Point)[0].0, -1);
        assert_eq!(axis_taps(1e6, 256, FilterMode::Point)[0].0, 256_000_000);
        assert_eq!(axis_taps(1e30, 256, FilterMode::Point)[0].0, i64::MAX);
        let result =
            sample(&ramp(4), &desc(Filter::MinMagMipPoint, AddressMode::Wrap), [1.3, 0.5], Lod::Explicit(0.0), 0.0)
                .unwrap();
        assert_eq!(result.color, [1.0, 0.0, 0.0, 1.0]); // floor(5.2) = 5 -> wraps to texel 1
        assert_eq!(result.report.taps.len(), 1);
        assert_eq!(result.report.taps[0].texel, Some([1, 0]));
    }

    #[test]
    fn border_taps_return_the_border_colour_and_are_filtered() {
        let texture = Texture2d::new(vec![Level::solid(4, 4, RED).unwrap()]).unwrap();
        let point = desc(Filter::MinMagMipPoint, AddressMode::Border);
        let outside = sample(&texture, &point, [-0.5, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_eq!(outside.color, BORDER);
        assert_eq!(outside.report.taps[0].texel, None);
        let inside = sample(&texture, &point, [0.5, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_eq!(inside.color, RED);

        // Bilinear exactly on the left edge (u = 0): s = -0.5, half border, half texel.
        let linear = desc(Filter::MinMagMipLinear, AddressMode::Border);
        let edge = sample(&texture, &linear, [0.0, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_color(edge.color, std::array::from_fn(|c| 0.5 * BORDER[c] + 0.5 * RED[c]));
        // The same tap under CLAMP never sees the border.
        let clamped =
            sample(&texture, &desc(Filter::MinMagMipLinear, AddressMode::Clamp), [0.0, 0.5], Lod::Explicit(0.0), 0.0)
                .unwrap();
        assert_color(clamped.color, RED);
    }

    #[test]
    fn mirror_once_sample_mirrors_negative_u() {
        let texture = ramp(8);
        let sampler = desc(Filter::MinMagMipLinear, AddressMode::MirrorOnce);
        let negative = sample(&texture, &sampler, [-0.3, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        let positive = sample(&texture, &sampler, [0.3, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_color(negative.color, positive.color);
        let far = sample(&texture, &sampler, [-5.0, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
        assert_color(far.color, [7.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn weights_sum_to_one_and_reproduce_a_solid_colour() {
        let texture = Texture2d::new(vec![
            Level::solid(8, 8, RED).unwrap(),
            Level::solid(4, 4, RED).unwrap(),
            Level::solid(2, 2, RED).unwrap(),
        ])
        .unwrap();
        let mut sampler = desc(Filter::Anisotropic, AddressMode::Wrap);
        sampler.max_anisotropy = 16;
        let grads = Lod::Gradients { ddx: [0.9, 0.05], ddy: [0.02, 0.15] };
        let result = sample(&texture, &sampler, [0.37, 0.61], grads, 0.0).unwrap();
        let total: f32 = result.report.taps.iter().map(|tap| tap.weight).sum();
        assert!(close(total, 1.0, 1e-5), "{total}");
        assert_color(result.color, RED);
        assert!(result.report.anisotropic_steps > 1);
    }

    // --- LOD ---

    #[test]
    fn isotropic_lod_is_log2_of_the_longer_derivative_in_texels() {
        let texture = coloured_mips(256);
        let sampler = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
        let grads = Lod::Gradients { ddx: [4.0 / 256.0, 0.0], ddy: [0.0, 1.0 / 256.0] };
        let result = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
        assert!(close(result.report.computed_lod, 2.0, 1e-6));
        assert_color(result.color, [2.0, 0.0, 0.0, 1.0]);
        // |dX| is the length of (du/dx W, dv/dx H): (3, 4) texels -> 5.
        let diagonal = Lod::Gradients { ddx: [3.0 / 256.0, 4.0 / 256.0], ddy: [0.0, 0.0] };
        let result = sample(&texture, &sampler, [0.5, 0.5], diagonal, 0.0).unwrap();
        assert!(close(result.report.computed_lod, 5.0f32.log2(), 1e-6));
        // Zero derivatives: LOD -inf, clamped up to MinLOD 0 and magnified.
        let zero = Lod::Gradients { ddx: [0.0; 2], ddy: [0.0; 2] };
        let result = sample(&texture, &sampler, [0.5, 0.5], zero, 0.0).unwrap();
        assert_eq!(result.report.computed_lod, f32::NEG_INFINITY);
        assert_eq!(result.report.clamped_lod, 0.0);
        assert!(result.report.magnified);
    }

    #[test]
    fn biases_add_before_the_clamps() {
        let texture = coloured_mips(16);
        let mut sampler = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
        sampler.mip_lod_bias = 1.0;
        sampler.max_lod = 2.0;
        let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.0), -0.25).unwrap();
        assert!(close(result.report.biased_lod, 1.75, 1e-6));
        assert!(close(result.report.clamped_lod, 1.75, 1e-6));
        let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.0), 0.5).unwrap();
        assert!(close(result.report.biased_lod, 2.5, 1e-6));
        assert_eq!(result.report.clamped_lod, 2.0);
        // A negative bias can push an explicit LOD below MinLOD: clamped to MinLOD.
        sampler.min_lod = 0.5;
        let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(0.0), -3.0).unwrap();
        assert_eq!(result.report.clamped_lod, 0.5);
        assert!(!result.report.magnified);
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

    #[test]
    fn magnification_uses_the_mag_filter_at_and_below_zero() {
        let texture = coloured_mips(16);
        let sampler = SamplerDesc { min_lod: -4.0, ..desc(Filter::MinPointMagLinearMipPoint, AddressMode::Wrap) };
        for (lod, magnified, filter) in
            [(-1.0, true, FilterMode::Linear), (0.0, true, FilterMode::Linear), (0.25, false, FilterMode::Point)]
        {
            let result = sample(&texture, &sampler, [0.3, 0.3], Lod::Explicit(lod), 0.0).unwrap();
            assert_eq!(result.report.magnified, magnified, "lod {lod}");
            assert_eq!(result.report.texel_filter, filter, "lod {lod}");
            assert_eq!(result.report.levels[0].level, 0, "lod {lod}");
        }
    }

    #[test]
    fn mip_point_rounds_and_mip_linear_blends() {
        let texture = coloured_mips(16); // levels 0..=4
        let point = desc(Filter::MinMagMipPoint, AddressMode::Wrap);
        let linear = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
        let levels = |sampler: &SamplerDesc, lod: f32| {
            let result = sample(&texture, sampler, [0.5, 0.5], Lod::Explicit(lod), 0.0).unwrap();
            (result.report.levels.iter().map(|l| (l.level, l.weight)).collect::<Vec<_>>(), result.color[0])
        };
        assert_eq!(levels(&point, 1.4).0, [(1, 1.0)]);
        assert_eq!(levels(&point, 1.5).0, [(2, 1.0)]);
        assert_eq!(levels(&point, 1.6).0, [(2, 1.0)]);
        assert_eq!(levels(&point, 10.0).0, [(4, 1.0)]);
        assert_eq!(levels(&point, f32::INFINITY).0, [(4, 1.0)]);
        let (blend, red) = levels(&linear, 1.25);
        assert_eq!(blend, [(1, 0.75), (2, 0.25)]);
        assert!(close(red, 1.25, 1e-6));
        assert_eq!(levels(&linear, 2.0).0, [(2, 1.0)]);
        assert_eq!(levels(&linear, 3.5).0, [(3, 0.5), (4, 0.5)]);
        assert_eq!(levels(&linear, 4.5).0, [(4, 1.0)]); // past the chain: the last level only
    }

    #[test]
    fn anisotropic_ratio_is_capped_by_max_anisotropy() {
        let texture = coloured_mips(256);
        // 16 texels along x, 1 along y: ratio 16.
        let grads = Lod::Gradients { ddx: [16.0 / 256.0, 0.0], ddy: [0.0, 1.0 / 256.0] };
        let mut sampler = desc(Filter::Anisotropic, AddressMode::Wrap);
        sampler.max_anisotropy = 8;
        let capped = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
        assert_eq!(capped.report.anisotropy_ratio, 8.0);
        assert_eq!(capped.report.anisotropic_steps, 8);
        assert!(close(capped.report.computed_lod, 1.0, 1e-6)); // log2(16 / 8)
        sampler.max_anisotropy = 16;
        let full = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
        assert_eq!(full.report.anisotropy_ratio, 16.0);
        assert!(close(full.report.computed_lod, 0.0, 1e-6)); // the minor axis: 1 texel
        // The same footprint without ANISOTROPIC is isotropic: LOD from the major axis.
        let trilinear =
            sample(&texture, &desc(Filter::MinMagMipLinear, AddressMode::Wrap), [0.5, 0.5], grads, 0.0).unwrap();
        assert_eq!(trilinear.report.anisotropy_ratio, 1.0);
        assert!(close(trilinear.report.computed_lod, 4.0, 1e-6));
        // SampleLevel ignores derivatives, so ANISOTROPIC degrades to trilinear.
        let explicit = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.5), 0.0).unwrap();
        assert_eq!(explicit.report.anisotropic_steps, 1);
        assert_eq!(explicit.report.levels.len(), 2);
    }

    // --- the sampler model ---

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
        assert!(refused.explanation().contains("all linear"));
        let off = SamplerDesc { max_anisotropy: 1, ..point };
        assert_eq!(off.anisotropy_use(), Ok(AnisotropyUse::Off));
        // A non-anisotropic filter does not care about an out-of-range value.
        let ignored_zero = SamplerDesc { max_anisotropy: 0, ..point };
        assert_eq!(ignored_zero.anisotropy_use(), Ok(AnisotropyUse::Off));
    }

    #[test]
    fn filter_names_round_trip_for_every_filter() {
        for filter in Filter::ALL {
            assert_eq!(Filter::from_d3d12_name(filter.d3d12_name()), Ok(filter));
            assert_eq!(Filter::from_d3d12_name(filter.short_name()), Ok(filter));
            assert_eq!(Filter::from_d3d12_name(&filter.d3d12_name().to_lowercase()), Ok(filter));
            assert_eq!(format!("  {}  ", filter.short_name().to_lowercase()).parse::<Filter>(), Ok(filter));
            assert_eq!(filter.d3d12_name(), format!("D3D12_FILTER_{}", filter.short_name()));
            assert_eq!(serde_json::to_string(&filter).unwrap(), format!("\"{}\"", filter.short_name()));
            assert_eq!(Filter::from_d3d12_value(filter.d3d12_value()), Some(filter));
            // The name spells out the decoded stages.
            let rebuilt = if filter.is_anisotropic() {
                Filter::anisotropic(filter.reduction())
            } else {
                Filter::from_modes(filter.min(), filter.mag(), filter.mip(), filter.reduction())
            };
            assert_eq!(rebuilt, filter);
        }
        assert!(matches!(Filter::from_d3d12_name("TRILINEAR"), Err(ParseNameError::UnknownFilter(_))));
        assert!(Filter::from_d3d12_name("D3D12_FILTER_").is_err());
    }

    #[test]
    fn filter_values_and_stages_match_d3d12() {
        assert_eq!(Filter::MinMagMipLinear.d3d12_value(), 0x15);
        assert_eq!(Filter::Anisotropic.d3d12_value(), 0x55);
        assert_eq!(Filter::ComparisonAnisotropic.d3d12_value(), 0xd5);
        assert_eq!(Filter::MaximumAnisotropic.d3d12_value(), 0x1d5);
        let f = Filter::MinLinearMagPointMipLinear;
        assert_eq!((f.min(), f.mag(), f.mip()), (FilterMode::Linear, FilterMode::Point, FilterMode::Linear));
        assert_eq!(Filter::Anisotropic.mip(), FilterMode::Linear);
        let standard = Filter::ALL.iter().filter(|f| f.reduction() == FilterReduction::Standard).count();
        assert_eq!(standard, 9);
        for reduction in FilterReduction::ALL {
            let members = Filter::ALL.iter().filter(|f| f.reduction() == reduction).count();
            assert_eq!(members, 9, "{reduction:?}");
        }
    }

    #[test]
    fn only_standard_filters_apply_to_colour_sampling_on_webgpu() {
        for filter in Filter::ALL {
            let expected = filter.reduction() == FilterReduction::Standard;
            assert_eq!(filter.applies_to_colour_sampling_on_webgpu(), expected, "{filter}");
        }
        assert_eq!(
            Filter::ComparisonMinMagMipLinear.webgpu_colour_support(),
            WebGpuColourSupport::ComparisonIsDepthOnly
        );
        assert_eq!(Filter::MinimumAnisotropic.webgpu_colour_support(), WebGpuColourSupport::NoMinMaxReduction);
        assert!(WebGpuColourSupport::ComparisonIsDepthOnly.explanation().contains("depth"));
    }

    #[test]
    fn min_max_reductions_pick_among_weighted_taps_and_comparison_is_refused() {
        let texture = ramp(2); // texels 0 and 1
        let at_middle =
            |filter| sample(&texture, &desc(filter, AddressMode::Clamp), [0.5, 0.5], Lod::Explicit(0.0), 0.0);
        assert_color(at_middle(Filter::MinMagMipLinear).unwrap().color, [0.5, 0.0, 0.0, 1.0]);
        assert_color(at_middle(Filter::MinimumMinMagMipLinear).unwrap().color, [0.0, 0.0, 0.0, 1.0]);
        assert_color(at_middle(Filter::MaximumMinMagMipLinear).unwrap().color, [1.0, 0.0, 0.0, 1.0]);
        assert!(matches!(at_middle(Filter::ComparisonMinMagMipPoint), Err(SampleError::ComparisonFilter(_))));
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
        assert_eq!(StaticSamplerPreset::matching(&SamplerDesc::default()), None);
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

    // --- robustness ---

    #[test]
    fn bad_inputs_are_errors_not_panics() {
        let texture = coloured_mips(4);
        let sampler = SamplerDesc::default();
        let at = |uv, lod, bias| sample(&texture, &sampler, uv, lod, bias);
        assert!(matches!(at([f32::NAN, 0.0], Lod::Explicit(0.0), 0.0), Err(SampleError::NonFiniteCoordinate(..))));
        assert!(matches!(at([0.0, f32::INFINITY], Lod::Explicit(0.0), 0.0), Err(SampleError::NonFiniteCoordinate(..))));
        assert!(matches!(at([0.0, 0.0], Lod::Explicit(f32::NAN), 0.0), Err(SampleError::NanLod)));
        assert!(matches!(at([0.0, 0.0], Lod::Explicit(0.0), f32::NAN), Err(SampleError::NonFiniteShaderBias(_))));
        let infinite_grads = Lod::Gradients { ddx: [f32::INFINITY, 0.0], ddy: [0.0; 2] };
        assert!(matches!(at([0.0, 0.0], infinite_grads, 0.0), Err(SampleError::NonFiniteGradients { .. })));
        // Huge but finite inputs sample normally.
        assert!(at([1e30, -1e30], Lod::Explicit(f32::INFINITY), 0.0).is_ok());
        assert!(at([1e6, -1e6], Lod::Gradients { ddx: [f32::MAX, f32::MAX], ddy: [f32::MIN, 0.0] }, 0.0).is_ok());
        assert!(at([0.5, 0.5], Lod::Explicit(f32::NEG_INFINITY), 0.0).is_ok());
        let huge_aniso = SamplerDesc { filter: Filter::Anisotropic, ..SamplerDesc::default() };
        let result =
            sample(&texture, &huge_aniso, [0.5, 0.5], Lod::Gradients { ddx: [f32::MAX, 0.0], ddy: [0.0, 0.0] }, 0.0)
                .unwrap();
        assert_eq!(result.report.anisotropic_steps, 16);

        let nan_bias = SamplerDesc { mip_lod_bias: f32::NAN, ..SamplerDesc::default() };
        assert!(matches!(
            sample(&texture, &nan_bias, [0.0, 0.0], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Sampler(SamplerDescError::NotANumber { .. }))
        ));
    }

    #[test]
    fn malformed_textures_are_errors() {
        let sampler = SamplerDesc::default();
        let empty = Texture2d { levels: vec![] };
        assert_eq!(
            sample(&empty, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::NoLevels))
        );
        let zero = Texture2d { levels: vec![Level { width: 0, height: 4, texels: vec![] }] };
        assert!(matches!(
            sample(&zero, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::EmptyLevel { level: 0, .. }))
        ));
        let short = Texture2d { levels: vec![Level { width: 2, height: 2, texels: vec![RED; 3] }] };
        assert!(matches!(
            sample(&short, &sampler, [0.0; 2], Lod::Explicit(0.0), 0.0),
            Err(SampleError::Texture(TextureError::WrongLength { expected: 4, actual: 3, .. }))
        ));
        assert!(matches!(Level::solid(u32::MAX, u32::MAX, RED), Err(TextureError::TooLarge { .. })));
        assert!(Texture2d::from_srgb_rgba8(2, 2, &[0; 15]).is_err());
    }

    #[test]
    fn srgb_bytes_decode_to_linear_with_linear_alpha() {
        let texture = Texture2d::from_srgb_rgba8(1, 1, &[255, 128, 0, 128]).unwrap();
        let texel = texture.levels[0].texels[0];
        assert_eq!(texel[0], 1.0);
        assert!(close(texel[1], srgb::byte_to_linear(128), 1e-7));
        assert!(close(texel[1], 0.2158, 1e-3)); // sRGB 128 is about 22 % linear light
        assert_eq!(texel[2], 0.0);
        assert!(close(texel[3], 128.0 / 255.0, 1e-7));

        let image = RgbaImage::from_pixels(2, 2, vec![255; 16]).unwrap();
        let chain = MipChain::generate(image, ColorSpace::Srgb).unwrap();
        let texture = Texture2d::from_mip_chain(&chain, ColorSpace::Srgb).unwrap();
        assert_eq!(texture.levels.len(), 2);
        assert_eq!((texture.levels[1].width, texture.levels[1].height), (1, 1));
    }

    #[test]
    fn report_serialises_for_the_cli() {
        let result = sample(&coloured_mips(8), &SamplerDesc::default(), [0.1, 0.2], Lod::Explicit(1.5), 0.0).unwrap();
        let json = serde_json::to_value(&result).unwrap();
        assert_eq!(json["report"]["levels"].as_array().map(Vec::len), Some(2));
        assert_eq!(json["report"]["taps"].as_array().map(Vec::len), Some(8));
        assert!(json["color"].is_array());
    }
}
