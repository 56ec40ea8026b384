//! The one small trait every scene implements.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::target::RenderTarget;
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lighting::Material;
use texel_core::state::LitView;

/// A scene's texture transforms, with which material each object uses.
pub struct TransformsFacet<'a> {
    pub transforms: &'a mut texel_core::state::TextureTransforms,
    /// (object, material) name pairs, one per distinct object name.
    pub links: &'static [(&'static str, &'static str)],
}

/// A scene's own options, for its panel in the app (one variant per scene
/// that has options beyond the shared facets).
pub enum SceneOptions<'a> {
    AddressModes(&'a mut texel_core::lab::AddressModesState),
    DdsViewer(crate::scenes::dds_viewer::DdsViewerFacet<'a>),
    Filtering(&'a mut texel_core::lab::FilteringState),
    NormalMap(&'a mut texel_core::normal_map_scene::NormalMapOptions),
}

/// A text the app draws over the picture (the five-up view's mode names).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Centre of the text, in 0..1 of the target's width and height.
    pub at: [f32; 2],
    pub text: String,
}

/// What changes from frame to frame outside the scene's own state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameInfo {
    /// Seconds since the scene started (animations read this, so a given
    /// time always gives the same picture).
    pub time: f32,
    /// An interactive frame (the app) must come quickly: a simulation that
    /// is far behind `time` catches up over several frames instead of
    /// freezing the UI. Off (CLI, tests), every frame is exactly `time`.
    pub interactive: bool,
}

/// A scene: made from the device, updated from its state and the time,
/// rendered into any target. It never sees a window, so the same code draws
/// to the app's viewport, the CLI's image and the tests' goldens.
///
/// The state facets (`camera_mut`, ...) let the app's panels edit what a
/// scene has without knowing which scene it is.
pub trait Scene {
    /// The whole state as JSON (what `texel state` prints and links carry).
    fn state_json(&self) -> serde_json::Value;
    /// Replaces the whole state; invalid JSON is refused and the old state kept.
    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError>;

    /// The camera, sampler, lights and texture transforms of a lit scene;
    /// the facets below read it unless a scene overrides them.
    fn lit_view_mut(&mut self) -> Option<&mut LitView> {
        None
    }
    /// (object, material) name pairs for the texture-transform panel.
    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        &[]
    }

    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        self.lit_view_mut().map(|view| &mut view.camera)
    }
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        self.lit_view_mut().map(|view| &mut view.sampler)
    }
    fn material_mut(&mut self) -> Option<&mut Material> {
        None
    }
    /// Grey strengths of the three directional lights.
    fn light_strengths_mut(&mut self) -> Option<&mut [f32; 3]> {
        self.lit_view_mut().map(|view| &mut view.light_strengths)
    }
    /// The objects' gTexTransform and the materials' gMatTransform.
    fn texture_transforms_mut(&mut self) -> Option<TransformsFacet<'_>> {
        let links = self.transform_links();
        self.lit_view_mut().map(|view| TransformsFacet { transforms: &mut view.texture_transforms, links })
    }
    /// The scene's own options (see [`SceneOptions`]).
    fn options_mut(&mut self) -> Option<SceneOptions<'_>> {
        None
    }
    /// Which files [`Scene::open_file`] takes, as a file dialog's `accept`
    /// list (".dds" or ".png,.jpg,.jpeg,.dds"); `None` when it takes none.
    fn accepted_files(&self) -> Option<&'static str> {
        None
    }
    /// Opens a file the user picked or dropped (`name` for messages and to
    /// tell the format). Returns what was done, in words; on an error the
    /// scene keeps what it had.
    fn open_file(&mut self, _gpu: &GpuContext, name: &str, _bytes: Vec<u8>) -> Result<String, RenderError> {
        Err(RenderError::FileNotAccepted(format!(
            "this scene does not open files (not opening {name}); the DDS viewer does"
        )))
    }
    /// Rows (name, value) about what is under the cursor at `at` (0..1 across
    /// the target, top-left origin), for the texel inspector.
    fn inspect(&self, _at: [f32; 2], _aspect: f32, _time: f32) -> Vec<(String, String)> {
        Vec::new()
    }
    /// Texts to draw over a picture of `width` x `height` pixels.
    fn labels(&self, _width: u32, _height: u32) -> Vec<Label> {
        Vec::new()
    }
    /// Whether the picture changes with time (the app then redraws every frame).
    fn is_animated(&self) -> bool {
        false
    }
    /// Back to the scene's default state (the book's values).
    fn reset(&mut self);

    /// Records the draw of one frame into `target`.
    fn render(&mut self, gpu: &GpuContext, encoder: &mut wgpu::CommandEncoder, target: &RenderTarget, frame: FrameInfo);
}

/// A scene's state as JSON (what [`Scene::state_json`] returns).
pub fn state_to_json<T: serde::Serialize>(state: &T) -> serde_json::Value {
    serde_json::to_value(state).unwrap_or_default()
}

/// A scene's state from JSON naming some or all of its fields (the rest
/// keep the scene's defaults), for [`Scene::set_state_json`].
pub fn state_from_json<T>(value: serde_json::Value) -> Result<T, RenderError>
where
    T: Default + serde::Serialize + for<'de> serde::Deserialize<'de>,
{
    Ok(texel_core::state::from_partial_json(value)?)
}

/// Renders one frame of `scene` and reads it back (CLI and tests).
#[cfg(not(target_arch = "wasm32"))]
pub fn render_to_image(
    gpu: &GpuContext,
    scene: &mut dyn Scene,
    width: u32,
    height: u32,
    frame: FrameInfo,
) -> Result<texel_core::RgbaImage, RenderError> {
    let target = RenderTarget::new(gpu, width, height, None)?;
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_render::render_to_image") });
    scene.render(gpu, &mut encoder, &target, frame);
    gpu.queue.submit([encoder.finish()]);
    crate::target::read_back(gpu, &target)
}
