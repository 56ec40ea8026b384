//! The basic sampler choice every textured scene offers: the filter and
//! address mode of the book's six static samplers (s0-s5).

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BasicFilter {
    /// `D3D12_FILTER_MIN_MAG_MIP_POINT`.
    Point,
    /// `D3D12_FILTER_MIN_MAG_MIP_LINEAR`.
    Linear,
    /// `D3D12_FILTER_ANISOTROPIC` with the book's MaxAnisotropy 8.
    #[default]
    Anisotropic,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BasicAddress {
    /// `D3D12_TEXTURE_ADDRESS_MODE_WRAP`.
    #[default]
    Wrap,
    /// `D3D12_TEXTURE_ADDRESS_MODE_CLAMP`.
    Clamp,
}

/// The `MaxAnisotropy` of the book's anisotropicWrap / anisotropicClamp samplers.
pub const BOOK_MAX_ANISOTROPY: u16 = 8;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default)]
pub struct SamplerChoice {
    pub filter: BasicFilter,
    pub address: BasicAddress,
}

impl SamplerChoice {
    pub const ALL_FILTERS: [BasicFilter; 3] = [BasicFilter::Point, BasicFilter::Linear, BasicFilter::Anisotropic];
    pub const ALL_ADDRESSES: [BasicAddress; 2] = [BasicAddress::Wrap, BasicAddress::Clamp];

    /// The name of the book's static sampler with these settings (`gsamPointWrap`, ...).
    pub fn static_sampler_name(&self) -> &'static str {
        match (self.filter, self.address) {
            (BasicFilter::Point, BasicAddress::Wrap) => "s0 pointWrap",
            (BasicFilter::Point, BasicAddress::Clamp) => "s1 pointClamp",
            (BasicFilter::Linear, BasicAddress::Wrap) => "s2 linearWrap",
            (BasicFilter::Linear, BasicAddress::Clamp) => "s3 linearClamp",
            (BasicFilter::Anisotropic, BasicAddress::Wrap) => "s4 anisotropicWrap",
            (BasicFilter::Anisotropic, BasicAddress::Clamp) => "s5 anisotropicClamp",
        }
    }
}

impl BasicFilter {
    pub fn label(self) -> &'static str {
        match self {
            Self::Point => "Point",
            Self::Linear => "Linear",
            Self::Anisotropic => "Anisotropic x8",
        }
    }
}

impl BasicAddress {
    pub fn label(self) -> &'static str {
        match self {
            Self::Wrap => "Wrap",
            Self::Clamp => "Clamp",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_books_static_sampler_order() {
        let names: Vec<_> = SamplerChoice::ALL_FILTERS
            .iter()
            .flat_map(|&filter| SamplerChoice::ALL_ADDRESSES.map(move |address| SamplerChoice { filter, address }))
            .map(|s| s.static_sampler_name())
            .collect();
        assert_eq!(names[0], "s0 pointWrap");
        assert_eq!(names[5], "s5 anisotropicClamp");
    }

    #[test]
    fn serialises_as_snake_case() {
        let json = serde_json::to_string(&SamplerChoice::default()).expect("serialise");
        assert_eq!(json, r#"{"filter":"anisotropic","address":"wrap"}"#);
    }
}
