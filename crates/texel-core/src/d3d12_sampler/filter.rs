//! D3D12 filters: the point/linear stage modes, the reduction families and
//! all 36 `D3D12_FILTER` values with their names, parsing and stage decoding.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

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

#[cfg(test)]
mod tests {
    use super::*;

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
}
