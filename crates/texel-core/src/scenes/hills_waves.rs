//! The Hills and Waves scene's state (the book's TexWaves demo, chapter 9).

use crate::camera::OrbitCamera;
use crate::scenes::SceneState;
use crate::state::{LitView, book_default_sampler, transforms};
use serde::{Deserialize, Serialize};

/// State of the Hills and Waves scene (the book's TexWaves demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct HillsWavesState {
    #[serde(flatten)]
    pub view: LitView,
    /// Seed of the random disturbances: the same seed and time give the same waves.
    pub seed: u64,
    /// The demo's random disturbance every 0.25 s.
    pub disturbances: bool,
    /// Draw the land grid's uv rule on its vertices (hover one for i, j, (u, v)).
    pub grid_uv: bool,
}

impl Default for HillsWavesState {
    fn default() -> Self {
        use crate::texture_transform::TextureTransform;
        let scrolling_water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        Self {
            view: LitView {
                camera: OrbitCamera::new(1.5 * std::f32::consts::PI, std::f32::consts::FRAC_PI_2 - 0.1, 50.0),
                sampler: book_default_sampler(),
                light_strengths: [0.9, 0.5, 0.2],
                texture_transforms: transforms(
                    &[("land", [5.0, 5.0]), ("water", [5.0, 5.0]), ("box", [2.0, 3.0])],
                    &[
                        ("grass", TextureTransform::default()),
                        ("water", scrolling_water),
                        ("wood_crate", TextureTransform::default()),
                    ],
                ),
            },
            seed: 7,
            disturbances: true,
            grid_uv: false,
        }
    }
}

impl SceneState for HillsWavesState {
    crate::lit_view_facets!();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::apply_assignments;
    #[test]
    fn hills_waves_defaults_follow_the_book_and_the_slides() {
        let state = HillsWavesState::default();
        assert_eq!(state.view.texture_transforms.object("land").scale, [5.0, 5.0]);
        assert_eq!(state.view.texture_transforms.object("box").scale, [2.0, 3.0]);
        assert_eq!(state.view.texture_transforms.material("water").translation_per_second, [0.1, 0.02]);
        assert!(state.view.texture_transforms.is_animated());
        assert_eq!(state.view.camera.radius, 50.0);
        let edited =
            apply_assignments(&state, &["texture_transforms.objects.land.scale=[8,8]".into(), "seed=3".into()])
                .expect("nested names are settable");
        assert_eq!(edited.view.texture_transforms.object("land").scale, [8.0, 8.0]);
        assert_eq!(edited.seed, 3);
    }
}
