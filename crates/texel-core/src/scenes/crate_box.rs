//! The Crate scene's state (the book's Crate demo, chapter 9).

use crate::camera::OrbitCamera;
use crate::lighting::Material;
use crate::scenes::SceneState;
use crate::state::{LitView, book_default_sampler, transforms};
use serde::{Deserialize, Serialize};

/// State of the Crate scene (the book's Crate demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CrateState {
    /// A texture scale above 1 makes WRAP and CLAMP visibly different.
    #[serde(flatten)]
    pub view: LitView,
    pub material: Material,
}

impl Default for CrateState {
    fn default() -> Self {
        Self {
            view: LitView {
                camera: OrbitCamera::default(),
                sampler: book_default_sampler(),
                light_strengths: [0.6, 0.3, 0.15],
                texture_transforms: transforms(
                    &[("box", [1.0, 1.0])],
                    &[("wood_crate", crate::texture_transform::TextureTransform::default())],
                ),
            },
            material: Material::default(),
        }
    }
}

impl SceneState for CrateState {
    crate::lit_view_facets!();
    fn material_mut(&mut self) -> Option<&mut Material> {
        Some(&mut self.material)
    }
}
