//! What WebGPU can and cannot express of a D3D12 filter when sampling a
//! colour texture. The model reports it, never changes it silently; the
//! sampler plan (`crate::sampler_plan`) quotes these explanations, whose
//! words are the catalogue's [`SamplerText`].

use serde::{Deserialize, Serialize};

use super::{Filter, FilterReduction};
use crate::words::sampler_text::SamplerText;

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
    /// Why (not), in the words of `text` (the UI language's
    /// [`SamplerText`]; the CLI passes the English one).
    pub fn explanation(self, text: &SamplerText) -> &'static str {
        match self {
            Self::Supported => text.webgpu_supported,
            Self::ComparisonIsDepthOnly => text.webgpu_comparison_depth_only,
            Self::NoMinMaxReduction => text.webgpu_no_min_max,
        }
    }
}

impl Filter {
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

#[cfg(test)]
mod tests {
    use super::*;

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
        let en = &crate::words::sampler_text::EN;
        assert!(WebGpuColourSupport::ComparisonIsDepthOnly.explanation(en).contains("depth"));
        let ko = &crate::words::sampler_text_ko::KO;
        assert!(WebGpuColourSupport::ComparisonIsDepthOnly.explanation(ko).contains("깊이 텍스처"));
    }
}
