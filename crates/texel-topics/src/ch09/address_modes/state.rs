//! The Address modes scene's state (the book's figures 9.11-9.14).

use serde::{Deserialize, Serialize};
use texel_core::d3d12_sampler::{AddressMode, Filter, SamplerDesc, StaticSamplerPreset};
use texel_core::scenes::SceneState;

/// The five address modes side by side, in the lecture's order.
pub const FIVE_UP: [AddressMode; 5] =
    [AddressMode::Wrap, AddressMode::Mirror, AddressMode::Clamp, AddressMode::Border, AddressMode::MirrorOnce];

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddressLayout {
    /// One quad with the sampler's own AddressU / AddressV.
    #[default]
    Single,
    /// WRAP / MIRROR / CLAMP / BORDER / MIRROR_ONCE on both axes, side by side.
    FiveUp,
}

/// State of the Address modes scene (the book's figures 9.11-9.14).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AddressModesState {
    pub sampler: SamplerDesc,
    /// Texture coordinates at the quad's top-left and bottom-right corners.
    pub uv_min: [f32; 2],
    pub uv_max: [f32; 2],
    pub layout: AddressLayout,
    /// Outline the [0, 1] square, where the texture itself lies.
    pub outline_unit_square: bool,
}

impl Default for AddressModesState {
    /// The book's figures: uv from -1 to 2 on both axes (nine copies), point
    /// filtering so every texel is crisp, a blue border colour as in figure 9.12.
    fn default() -> Self {
        Self {
            sampler: SamplerDesc {
                filter: Filter::MinMagMipPoint,
                border_color: [0.0, 0.0, 1.0, 1.0],
                ..StaticSamplerPreset::all()[0].desc
            },
            uv_min: [-1.0, -1.0],
            uv_max: [2.0, 2.0],
            layout: AddressLayout::Single,
            outline_unit_square: true,
        }
    }
}

impl SceneState for AddressModesState {
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        Some(&mut self.sampler)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_the_books_figures() {
        let state = AddressModesState::default();
        assert_eq!((state.uv_min, state.uv_max), ([-1.0, -1.0], [2.0, 2.0]));
    }
}
