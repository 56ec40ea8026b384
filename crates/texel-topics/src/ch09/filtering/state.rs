//! The Filtering scene's state (magnification, minification, anisotropy).

use serde::{Deserialize, Serialize};
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::{SamplerDesc, StaticSamplerPreset};
use texel_core::scenes::SceneState;
use texel_core::srv_view::SrvView;

/// The levels of the plane's 256 x 256 textures: the view's fields are kept within them.
pub const PLANE_MIP_LEVELS: u32 = 9;

/// Which texture the Filtering scene's ground plane shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FilteringTexture {
    /// A black-and-white checkerboard: aliasing and blur are easiest to see.
    #[default]
    Checker,
    /// Each mip level a different colour (the book's exercise): shows which
    /// level every pixel reads and, with MIP_LINEAR, the blend.
    ColouredMips,
    /// A file the user opened (the checkerboard until one is).
    Opened,
}

/// State of the Filtering scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FilteringState {
    pub sampler: SamplerDesc,
    pub camera: OrbitCamera,
    pub texture: FilteringTexture,
    /// Colour every pixel by the LOD the sampler uses (after bias and clamps).
    pub lod_heat_map: bool,
    /// The magnification close-up of a small texture in the corner.
    pub close_up: bool,
    /// Copies of the texture across the ground plane's side.
    pub tiling: f32,
    /// The plane's shader resource view: which mip levels the shader sees,
    /// and its ResourceMinLODClamp (the book's view: all of them, no clamp).
    pub srv: SrvView,
}

impl Default for FilteringState {
    /// s2 linearWrap (trilinear), the camera low over a long plane so the
    /// texture is minified more and more towards the horizon.
    fn default() -> Self {
        Self {
            sampler: StaticSamplerPreset::all()[2].desc,
            // The site's own sampler lab (no book demo): the smooth zoom, which comes close to the texels.
            camera: OrbitCamera {
                feel: texel_core::camera::Feel::Smooth,
                ..OrbitCamera::new(1.5 * std::f32::consts::PI, 1.45, 6.0)
            },
            texture: FilteringTexture::Checker,
            lod_heat_map: false,
            close_up: true,
            tiling: 100.0,
            srv: SrvView::default(),
        }
    }
}

impl SceneState for FilteringState {
    fn sanitize(&mut self) {
        self.camera.clamp();
        self.srv.sanitize(PLANE_MIP_LEVELS);
    }
    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        Some(&mut self.camera)
    }
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        Some(&mut self.sampler)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_the_lecture() {
        assert_eq!(FilteringState::default().sampler, StaticSamplerPreset::all()[2].desc);
    }
}
