//! The book's Crate demo (chapter 9): a lit unit box with a wood texture.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::lit::GpuMesh;
use crate::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject, colour_texture};
use crate::registry::SceneEntry;
use crate::scene::{FrameInfo, Scene, state_from_json, state_to_json};
use crate::target::RenderTarget;
use glam::Mat4;
use texel_core::lighting::Material;
use texel_core::mesh::create_box;
use texel_core::state::{CrateState, LitView};

/// 512 texels a side: enough that point sampling shows single texels up
/// close, small enough to generate in a few milliseconds in the browser.
const CRATE_TEXTURE_SIZE: u32 = 512;
const LINKS: &[(&str, &str)] = &[("box", "wood_crate")];

/// The front face up close, the texture magnified ~10x: point shows square
/// texels, linear blends them (the lecture's magnification slide).
const MAGNIFIED: [&str; 4] = [
    "texture_transforms.objects.box.scale=[0.08,0.08]",
    "camera.radius=1.2",
    "camera.phi=1.5708",
    "camera.theta=4.7124",
];

pub const ENTRY: SceneEntry = SceneEntry {
    name: "crate",
    title: "Crate",
    summary: "The book's Crate demo: a lit 1x1x1 box with a wood texture and its mip chain",
    create: |gpu| Ok(Box::new(CrateScene::new(gpu)?)),
    default_state: || serde_json::to_value(CrateState::default()).unwrap_or_default(),
    shader_source: || crate::shaders::lit(crate::shaders::DEFAULT),
    golden_states: &[
        ("default", &[]),
        (
            "point-magnified",
            &["sampler.filter=MIN_MAG_MIP_POINT", MAGNIFIED[0], MAGNIFIED[1], MAGNIFIED[2], MAGNIFIED[3]],
        ),
        (
            "linear-magnified",
            &["sampler.filter=MIN_MAG_MIP_LINEAR", MAGNIFIED[0], MAGNIFIED[1], MAGNIFIED[2], MAGNIFIED[3]],
        ),
        (
            "tiled-clamp",
            &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=clamp", "sampler.address_v=clamp"],
        ),
        ("tiled-wrap-linear", &["texture_transforms.objects.box.scale=[3,3]", "sampler.filter=MIN_MAG_MIP_LINEAR"]),
    ],
    golden_time: 0.0,
};

pub struct CrateScene {
    state: CrateState,
    world: LitWorld,
}

impl CrateScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let state = CrateState::default();
        let texture = colour_texture(
            gpu,
            "texel_render::crate::wood_crate",
            texel_core::procedural::wood_crate(CRATE_TEXTURE_SIZE)?,
        )?;
        let world = LitWorld::new(
            gpu,
            "crate",
            vec![GpuMesh::new(gpu, "texel_render::crate::box", &create_box(1.0, 1.0, 1.0))],
            vec![WorldMaterial { name: "wood_crate", material: state.material, texture }],
            vec![WorldObject { name: "box", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY }],
        );
        Ok(Self { state, world })
    }
}

impl Scene for CrateScene {
    fn state_json(&self) -> serde_json::Value {
        state_to_json(&self.state)
    }

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        let mut state: CrateState = state_from_json(state)?;
        state.view.camera.clamp();
        self.state = state;
        Ok(())
    }

    fn lit_view_mut(&mut self) -> Option<&mut LitView> {
        Some(&mut self.state.view)
    }

    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        LINKS
    }

    fn material_mut(&mut self) -> Option<&mut Material> {
        Some(&mut self.state.material)
    }

    fn is_animated(&self) -> bool {
        self.state.view.texture_transforms.is_animated()
    }
    fn accepted_files(&self) -> Option<&'static str> {
        Some(".png,.jpg,.jpeg,.dds")
    }

    /// A PNG, JPEG or DDS file becomes the first material's diffuse map.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<String, RenderError> {
        self.world.open_colour_file(gpu, 0, name, bytes)
    }

    fn reset(&mut self) {
        self.state = CrateState::default();
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        *self.world.material_mut(0) = self.state.material;
        self.world.render(gpu, encoder, target, &WorldFrame::new(&self.state.view, frame.time));
    }
}
