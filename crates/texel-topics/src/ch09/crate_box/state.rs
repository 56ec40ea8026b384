//! The Crate scene's state (the book's Crate demo, chapter 9).

use serde::{Deserialize, Serialize};
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::StaticSamplerPreset;
use texel_core::lighting::Material;
use texel_core::scenes::SceneState;
use texel_core::state::{LitView, materials, transforms};

/// The box's texture's size, wood or coloured chain: 512 texels a side
/// (enough that point sampling shows single texels up close, small enough to
/// generate in a few milliseconds in the browser).
pub const TEXTURE_SIZE: u32 = 512;

/// State of the Crate scene (the book's Crate demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CrateState {
    #[serde(flatten)]
    pub view: LitView,
    /// The pixel shader's texture lookup as a student writes it, in WGSL
    /// (the multitexturing exercises 9.3 and 9.4: `exercise_colour`, which
    /// reads `flare_map` and `flare_alpha_map`); empty: the book's one texture.
    pub shader: String,
    /// The box's texture is the coloured chain: each mip level its own
    /// colour (exercise 9.2); off: the book's wood.
    pub coloured_mips: bool,
    /// The coloured chain's colour of each level, level 0 first: the
    /// student's chain, made by hand in the panel.
    pub mip_colours: Vec<[u8; 3]>,
    /// Render to texture: the box's texture is a picture of the book's
    /// Crate drawn into a texture first (one texture, an RTV and an SRV);
    /// it wins over the coloured chain.
    pub render_to_texture: bool,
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
                    &[("wood_crate", texel_core::texture_transform::TextureTransform::default())],
                ),
                ..LitView::default()
            },
            shader: String::new(),
            coloured_mips: false,
            mip_colours: texel_core::lab::MIP_COLOURS[..7].to_vec(),
            render_to_texture: false,
        }
    }
}

impl SceneState for CrateState {
    texel_core::lit_view_facets!();
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::d3d12_sampler::Filter;

    #[test]
    fn the_books_crate_is_point_filtered_in_unorm() {
        let state = CrateState::default();
        assert_eq!(state.view.sampler.filter, Filter::MinMagMipPoint, "s0 is pointWrap");
        assert_eq!(state.view.colour_space, texel_core::state::ColourSpace::Book);
        assert_eq!(state.view.material("wood_crate"), Material::default());
    }
}
