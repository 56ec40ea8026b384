//! The Hills and Waves scene's state (the book's TexWaves demo, chapter 9).

use serde::{Deserialize, Serialize};
use texel_core::camera::OrbitCamera;
use texel_core::lighting::Material;
use texel_core::scenes::SceneState;
use texel_core::state::{LitView, book_default_sampler, materials, transforms};
use texel_core::waves::WaveParams;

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
    /// The wave solver's constants and the disturbances (`Waves(128, 128, 1, 0.03, 4, 0.2)`).
    pub waves: WaveParams,
    /// The box's world translation: the slide's (3, 5, -9); the book's code has (3, 2, -9).
    pub box_position: [f32; 3],
    /// The water's tangent-space normal as a student computes it from two
    /// normal maps, in WGSL (chapter 19's water exercise:
    /// `exercise_water_normal`); empty: the book's water, without normal maps.
    pub shader: String,
}

/// The book's box in TexWaves (the slide moves it to y 5 and tiles its
/// texture 2 x 3): `XMMatrixTranslation(3, 2, -9)`, identity texture
/// transform, the `wirefence` material (R0 0.1, roughness 0.25).
pub const BOOK_BOX: [&str; 4] = [
    "box_position=[3,2,-9]",
    "texture_transforms.objects.box.scale=[1,1]",
    "materials.wood_crate.fresnel_r0=[0.1,0.1,0.1]",
    "materials.wood_crate.roughness=0.25",
];

impl Default for HillsWavesState {
    fn default() -> Self {
        use texel_core::texture_transform::TextureTransform;
        let scrolling_water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        Self {
            view: LitView {
                // TexWaves' right-drag: 0.2 units a pixel.
                camera: OrbitCamera {
                    book_zoom: 0.2,
                    ..OrbitCamera::new(1.5 * std::f32::consts::PI, std::f32::consts::FRAC_PI_2 - 0.1, 50.0)
                },
                sampler: book_default_sampler(),
                light_strengths: [0.9, 0.5, 0.2],
                materials: materials(&[
                    ("grass", Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.01; 3], roughness: 0.125 }),
                    ("water", Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.2; 3], roughness: 0.0 }),
                    ("wood_crate", Material::default()),
                ]),
                texture_transforms: transforms(
                    &[("land", [5.0, 5.0]), ("water", [5.0, 5.0]), ("box", [2.0, 3.0])],
                    &[
                        ("grass", TextureTransform::default()),
                        ("water", scrolling_water),
                        ("wood_crate", TextureTransform::default()),
                    ],
                ),
                ..LitView::default()
            },
            seed: 7,
            disturbances: true,
            grid_uv: false,
            waves: WaveParams::default(),
            box_position: [3.0, 5.0, -9.0],
            shader: String::new(),
        }
    }
}

impl SceneState for HillsWavesState {
    texel_core::lit_view_facets!();
    fn sanitize(&mut self) {
        self.view.sanitize();
        self.waves.sanitize();
        if !self.box_position.iter().all(|c| c.is_finite()) {
            self.box_position = Self::default().box_position;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::state::apply_assignments;
    #[test]
    fn hills_waves_defaults_follow_the_book_and_the_slides() {
        let state = HillsWavesState::default();
        assert_eq!(state.view.texture_transforms.object("land").scale, [5.0, 5.0]);
        assert_eq!(state.view.texture_transforms.object("box").scale, [2.0, 3.0]);
        assert_eq!(state.view.texture_transforms.material("water").translation_per_second, [0.1, 0.02]);
        assert!(state.view.texture_transforms.is_animated());
        assert_eq!(state.view.camera.radius, 50.0);
        let edited = apply_assignments(&state, &["texture_transforms.objects.land.scale=[8,8]", "seed=3"])
            .expect("nested names are settable");
        assert_eq!(edited.view.texture_transforms.object("land").scale, [8.0, 8.0]);
        assert_eq!(edited.seed, 3);
        let book = apply_assignments(&state, &BOOK_BOX).expect("the preset applies");
        assert_eq!(book.box_position, [3.0, 2.0, -9.0]);
        assert_eq!(book.view.material("wood_crate").roughness, 0.25);
    }
}
