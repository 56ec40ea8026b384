//! `D3D12_COMPARISON_FUNC`: what a `COMPARISON_` filter's `SampleCmp`
//! compares each tap with. D3D12 ignores it for every other filter.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// `D3D12_COMPARISON_FUNC` (the eight functions every D3D12 header has).
/// Serialises as the name without `D3D12_COMPARISON_FUNC_` (`"LESS_EQUAL"`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "SCREAMING_SNAKE_CASE")]
pub enum ComparisonFunc {
    Never,
    Less,
    Equal,
    /// `CD3DX12_STATIC_SAMPLER_DESC`'s default.
    #[default]
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always,
}

const PREFIX: &str = "D3D12_COMPARISON_FUNC_";

impl ComparisonFunc {
    pub const ALL: [ComparisonFunc; 8] = [
        Self::Never,
        Self::Less,
        Self::Equal,
        Self::LessEqual,
        Self::Greater,
        Self::NotEqual,
        Self::GreaterEqual,
        Self::Always,
    ];

    /// The name without the prefix: `LESS_EQUAL`.
    pub fn short_name(self) -> &'static str {
        match self {
            Self::Never => "NEVER",
            Self::Less => "LESS",
            Self::Equal => "EQUAL",
            Self::LessEqual => "LESS_EQUAL",
            Self::Greater => "GREATER",
            Self::NotEqual => "NOT_EQUAL",
            Self::GreaterEqual => "GREATER_EQUAL",
            Self::Always => "ALWAYS",
        }
    }

    /// `D3D12_COMPARISON_FUNC_LESS_EQUAL`.
    pub fn d3d12_name(self) -> String {
        format!("{PREFIX}{}", self.short_name())
    }

    /// What `SampleCmp` returns for one tap: 1 where `reference <op> texel`
    /// holds (D3D compares the reference with the stored value), else 0.
    pub fn passes(self, reference: f32, texel: f32) -> bool {
        match self {
            Self::Never => false,
            Self::Less => reference < texel,
            Self::Equal => reference == texel,
            Self::LessEqual => reference <= texel,
            Self::Greater => reference > texel,
            Self::NotEqual => reference != texel,
            Self::GreaterEqual => reference >= texel,
            Self::Always => true,
        }
    }
}

impl fmt::Display for ComparisonFunc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.d3d12_name())
    }
}

impl FromStr for ComparisonFunc {
    type Err = String;

    /// With or without the prefix, in any case.
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        let upper = name.trim().to_ascii_uppercase();
        let short = upper.strip_prefix(PREFIX).unwrap_or(&upper);
        Self::ALL.into_iter().find(|f| f.short_name() == short).ok_or_else(|| {
            format!("`{name}` is not a D3D12_COMPARISON_FUNC (NEVER, LESS, EQUAL, LESS_EQUAL, GREATER, NOT_EQUAL, GREATER_EQUAL, ALWAYS)")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_compare_as_d3d_does() {
        for func in ComparisonFunc::ALL {
            assert_eq!(func.d3d12_name().parse::<ComparisonFunc>(), Ok(func));
            assert_eq!(func.short_name().to_lowercase().parse::<ComparisonFunc>(), Ok(func));
            assert_eq!(serde_json::to_string(&func).unwrap(), format!("\"{}\"", func.short_name()));
        }
        assert_eq!(ComparisonFunc::default(), ComparisonFunc::LessEqual);
        assert!(ComparisonFunc::LessEqual.passes(0.5, 0.5));
        assert!(!ComparisonFunc::Less.passes(0.5, 0.5));
        assert!(ComparisonFunc::Greater.passes(0.6, 0.5));
        assert!("LEQUAL".parse::<ComparisonFunc>().is_err());
    }
}
