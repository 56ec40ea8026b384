//! The book's TexColumns demo (chapter 9, the Shapes app of "Binding
//! Textures to the Pipeline"): a tiled floor, a stone box, brick columns
//! and stone spheres.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::lit::GpuMesh;
use crate::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject, colour_texture};
use crate::registry::SceneEntry;
use crate::scene::{FrameInfo, Scene, state_from_json, state_to_json};
use crate::target::RenderTarget;
use glam::{Mat4, Vec3};
use texel_core::geometry::{create_cylinder, create_grid, create_sphere, create_subdivided_box};
use texel_core::lighting::Material;
use texel_core::state::{LitView, ShapesState};

const TEXTURE_SIZE: u32 = 256;
const LINKS: &[(&str, &str)] = &[("grid", "tile0"), ("box", "stone0"), ("cylinders", "bricks0"), ("spheres", "stone0")];

pub const ENTRY: SceneEntry = SceneEntry {
    name: "shapes",
    title: "Shapes",
    summary: "The book's TexColumns demo: tiled floor, stone box, brick columns and stone spheres",
    create: |gpu| Ok(Box::new(ShapesScene::new(gpu)?)),
    default_state: || serde_json::to_value(ShapesState::default()).unwrap_or_default(),
    shader_source: || crate::shaders::lit(crate::shaders::DEFAULT),
    golden_states: &[
        ("default", &[]),
        ("floor-x2-point", &["texture_transforms.objects.grid.scale=[2,2]", "sampler.filter=MIN_MAG_MIP_POINT"]),
    ],
    golden_time: 0.0,
};

pub struct ShapesScene {
    state: ShapesState,
    world: LitWorld,
}

impl ShapesScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |name: &str| format!("texel_render::shapes::{name}");
        let materials = vec![
            WorldMaterial {
                name: "bricks0",
                material: Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.02; 3], roughness: 0.1 },
                texture: colour_texture(gpu, &label("bricks"), texel_core::procedural::bricks(TEXTURE_SIZE)?)?,
            },
            WorldMaterial {
                name: "stone0",
                material: Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.05; 3], roughness: 0.3 },
                texture: colour_texture(gpu, &label("stone"), texel_core::procedural::stone(TEXTURE_SIZE)?)?,
            },
            WorldMaterial {
                name: "tile0",
                material: Material { diffuse_albedo: [0.9, 0.9, 0.9, 1.0], fresnel_r0: [0.02; 3], roughness: 0.3 },
                texture: colour_texture(gpu, &label("tile"), texel_core::procedural::tile(TEXTURE_SIZE)?)?,
            },
        ];
        let meshes = vec![
            GpuMesh::new(gpu, &label("box"), &create_subdivided_box(1.0, 1.0, 1.0, 3)),
            GpuMesh::new(gpu, &label("grid"), &create_grid(20.0, 30.0, 60, 40)),
            GpuMesh::new(gpu, &label("sphere"), &create_sphere(0.5, 20, 20)),
            GpuMesh::new(gpu, &label("cylinder"), &create_cylinder(0.5, 0.3, 3.0, 20, 20)),
        ];
        let mut objects = vec![
            WorldObject {
                name: "box",
                mesh: 0,
                material: 1,
                // Scaled 2x and standing on the floor (DESIGN.md section 5: "box scale 2 at y 1").
                world_from_object: Mat4::from_translation(Vec3::new(0.0, 1.0, 0.0))
                    * Mat4::from_scale(Vec3::splat(2.0)),
            },
            WorldObject { name: "grid", mesh: 1, material: 2, world_from_object: Mat4::IDENTITY },
        ];
        for i in 0..5 {
            let z = -10.0 + i as f32 * 5.0;
            for x in [-5.0, 5.0] {
                objects.push(WorldObject {
                    name: "cylinders",
                    mesh: 3,
                    material: 0,
                    world_from_object: Mat4::from_translation(Vec3::new(x, 1.5, z)),
                });
                objects.push(WorldObject {
                    name: "spheres",
                    mesh: 2,
                    material: 1,
                    world_from_object: Mat4::from_translation(Vec3::new(x, 3.5, z)),
                });
            }
        }
        Ok(Self { state: ShapesState::default(), world: LitWorld::new(gpu, "shapes", meshes, materials, objects) })
    }
}

impl Scene for ShapesScene {
    fn state_json(&self) -> serde_json::Value {
        state_to_json(&self.state)
    }

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        let mut state: ShapesState = state_from_json(state)?;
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
        self.state = ShapesState::default();
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        self.world.render(gpu, encoder, target, &WorldFrame::new(&self.state.view, frame.time));
    }
}
