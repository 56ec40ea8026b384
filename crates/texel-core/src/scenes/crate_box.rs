//! The Crate scene's state (the book's Crate demo, chapter 9).

use crate::camera::OrbitCamera;
use crate::d3d12_sampler::StaticSamplerPreset;
use crate::lighting::Material;
use crate::scenes::SceneState;
use crate::state::{LitView, materials, transforms};
use serde::{Deserialize, Serialize};

/// State of the Crate scene (the book's Crate demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CrateState {
    #[serde(flatten)]
    pub view: LitView,
}

impl Default for CrateState {
    fn default() -> Self {
        Self {
            view: LitView {
                camera: OrbitCamera::default(),
                // The shader's `gsamLinear` is register s0, which the book's
                // GetStaticSamplers fills with pointWrap: the crate is point-filtered.
                sampler: StaticSamplerPreset::all()[0].desc,
                light_strengths: [0.6, 0.3, 0.15],
                materials: materials(&[("wood_crate", Material::default())]),
                texture_transforms: transforms(
                    &[("box", [1.0, 1.0])],
                    &[("wood_crate", crate::texture_transform::TextureTransform::default())],
                ),
                ..LitView::default()
            },
        }
    }
}

impl SceneState for CrateState {
    crate::lit_view_facets!();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::Filter;

    #[test]
    fn the_books_crate_is_point_filtered_in_unorm() {
        let state = CrateState::default();
        assert_eq!(state.view.sampler.filter, Filter::MinMagMipPoint, "s0 is pointWrap");
        assert_eq!(state.view.colour_space, crate::state::ColourSpace::Book);
        assert_eq!(state.view.material("wood_crate"), Material::default());
    }
}
