//! The book's TexWaves demo (chapter 9): textured hills, animated water
//! whose texture scrolls through its material transform, and a wooden box.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::grid_overlay::GridOverlay;
use crate::lit::GpuMesh;
use crate::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject, colour_texture};
use crate::scene::{FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use crate::target::RenderTarget;
use glam::{Mat4, Vec3};
use texel_core::geometry::{create_grid, create_hills, create_subdivided_box};
use texel_core::lighting::Material;
use texel_core::mesh::Vertex;
use texel_core::scenes::hills_waves::HillsWavesState;
use texel_core::waves::{WaveParams, Waves};

/// Tiling textures repeat 5x, so 256 texels keep them sharp at the demo's distance.
const TEXTURE_SIZE: u32 = 256;
/// The simulation advances in frames of this length, whatever the display
/// rate, so a given time always gives the same water.
const SIMULATION_FRAME: f32 = 1.0 / 60.0;
/// Latest time the water is simulated to. Reaching time t means simulating
/// from 0 (about 35 ms of CPU per simulated second here), so this bounds the
/// work a single frame can ask for; later frames keep the last water while
/// the texture still scrolls.
pub const MAX_SIMULATED_SECONDS: f32 = 600.0;
/// In the app, at most this many simulation frames per displayed frame
/// (about 4 ms of CPU): scrubbing far ahead catches up over a few frames.
const MAX_CATCH_UP_FRAMES: u32 = 120;
const LINKS: &[(&str, &str)] = &[("land", "grass"), ("water", "water"), ("box", "wood_crate")];
const WATER_MESH: usize = 1;
/// The land: `CreateGrid(160, 160, 50, 50)` lifted by the hills' height.
const LAND_M: u32 = 50;
const LAND_N: u32 = 50;
const SCENE: &str = "hills-waves";

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    title: "Hills and Waves",
    summary: "The book's TexWaves demo: grass tiled 5x on the hills, water scrolling through its material transform",
    create: |gpu| Ok(Box::new(HillsWavesScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<HillsWavesState>,
    shader_source: crate::lit::chapter_9_source,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("grid-uv", &["grid_uv=true"]),
        GoldenState::new(
            "tiled-8-clamp",
            &["texture_transforms.objects.land.scale=[8,8]", "sampler.address_u=clamp", "sampler.address_v=clamp"],
        ),
        GoldenState::new(
            "rotated-water",
            &[
                "texture_transforms.materials.water.rotation_degrees=45",
                "texture_transforms.materials.water.pivot=center",
            ],
        ),
    ])
    .at_time(2.5),
};

pub struct HillsWavesScene {
    state: HillsWavesState,
    world: LitWorld,
    /// The land grid's uv rule, drawn when `grid_uv` is on.
    grid: GridOverlay,
    waves: Waves,
    /// Simulated time of `waves`; rendering a time before it restarts the simulation.
    simulated: f32,
    /// The seed and disturbance switch `waves` was simulated with; a state
    /// with others (a link, the panel, a reset) restarts the simulation.
    simulated_for: (u64, bool),
    vertices: Vec<Vertex>,
    /// The GPU still holds water from before a restart, even if no step has run since.
    upload_pending: bool,
}

fn materials(gpu: &GpuContext) -> Result<Vec<WorldMaterial>, RenderError> {
    let label = |name: &str| crate::gpu::label(SCENE, name);
    Ok(vec![
        WorldMaterial::new(
            "grass",
            Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.01; 3], roughness: 0.125 },
            colour_texture(gpu, &label("grass"), texel_core::procedural::grass(TEXTURE_SIZE)?)?,
        ),
        WorldMaterial::new(
            "water",
            Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.2; 3], roughness: 0.0 },
            colour_texture(gpu, &label("water"), texel_core::procedural::water(TEXTURE_SIZE)?)?,
        ),
        WorldMaterial::new(
            "wood_crate",
            Material::default(),
            colour_texture(gpu, &label("wood_crate"), texel_core::procedural::wood_crate(TEXTURE_SIZE)?)?,
        ),
    ])
}

impl HillsWavesScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let state = HillsWavesState::default();
        let waves = Waves::new(WaveParams::default(), state.seed);
        let mut vertices = Vec::new();
        waves.write_vertices(&mut vertices);
        let params = waves.params();
        let mut water = create_grid(waves.width(), waves.depth(), params.rows, params.columns);
        water.vertices.clone_from(&vertices);
        let land = create_hills(160.0, 160.0, LAND_M, LAND_N);
        let meshes = vec![
            GpuMesh::new(gpu, &crate::gpu::label(SCENE, "land"), &land),
            GpuMesh::new(gpu, &crate::gpu::label(SCENE, "water"), &water),
            GpuMesh::new(gpu, &crate::gpu::label(SCENE, "box"), &create_subdivided_box(8.0, 8.0, 8.0, 3)),
        ];
        // Land first, water last, as the demo draws them.
        let objects = vec![
            WorldObject { name: "land", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY },
            WorldObject {
                name: "box",
                mesh: 2,
                material: 2,
                world_from_object: Mat4::from_translation(Vec3::new(3.0, 5.0, -9.0)),
            },
            WorldObject { name: "water", mesh: WATER_MESH, material: 1, world_from_object: Mat4::IDENTITY },
        ];
        let world = LitWorld::new(gpu, SCENE, meshes, materials(gpu)?, objects);
        let grid = GridOverlay::new(gpu, SCENE, &world, land, (LAND_M, LAND_N), Mat4::IDENTITY, ("land", "grass"));
        let simulated_for = (state.seed, state.disturbances);
        Ok(Self { state, world, grid, waves, simulated: 0.0, simulated_for, vertices, upload_pending: false })
    }

    /// Brings the water towards `time`: forwards in fixed frames, or from the
    /// start when asked for an earlier time (scrubbing back) or a new seed.
    /// `budget` caps the simulation frames run now (`None`: all of them).
    fn simulate_to(&mut self, time: f32, budget: Option<u32>) -> bool {
        let time = if time.is_finite() { time.clamp(0.0, MAX_SIMULATED_SECONDS) } else { 0.0 };
        if time + 1e-6 < self.simulated || self.simulated_for != (self.state.seed, self.state.disturbances) {
            self.restart();
        }
        let before = self.waves.steps();
        let mut frames = 0;
        while self.simulated + SIMULATION_FRAME <= time + 1e-6 && budget.is_none_or(|b| frames < b) {
            self.waves.update(SIMULATION_FRAME, self.state.disturbances);
            self.simulated += SIMULATION_FRAME;
            frames += 1;
        }
        self.waves.steps() != before
    }

    fn restart(&mut self) {
        self.simulated_for = (self.state.seed, self.state.disturbances);
        self.waves = Waves::new(*self.waves.params(), self.state.seed);
        self.simulated = 0.0;
        self.upload_pending = true;
    }

    /// CPU cost of the water alone (the benchmark measures it).
    pub fn waves_mut(&mut self) -> &mut Waves {
        &mut self.waves
    }
}

impl Scene for HillsWavesScene {
    crate::scene_state!(state);

    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        LINKS
    }

    fn is_animated(&self) -> bool {
        true
    }

    fn options_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut self.state)
    }

    fn inspect(&self, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
        if !self.state.grid_uv {
            return Vec::new();
        }
        self.grid.inspect(&self.state.view, at, aspect, time)
    }
    fn lit_world(&self) -> Option<&LitWorld> {
        Some(&self.world)
    }

    fn lit_world_mut(&mut self) -> Option<&mut LitWorld> {
        Some(&mut self.world)
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        let budget = frame.interactive.then_some(MAX_CATCH_UP_FRAMES);
        // Upload only when the water changed: at time 0 (paused after a reset)
        // the same 128 x 128 vertices would otherwise be re-sent every frame.
        if self.simulate_to(frame.time, budget) || self.upload_pending {
            self.upload_pending = false;
            // Same buffer every step: the grid's size never changes.
            self.waves.write_vertices(&mut self.vertices);
            gpu.queue.write_buffer(&self.world.mesh(WATER_MESH).vertices, 0, bytemuck::cast_slice(&self.vertices));
        }
        let mut pass = self.world.render(gpu, encoder, target, &WorldFrame::new(&self.state.view, frame.time));
        if self.state.grid_uv {
            self.grid.draw(&mut pass, &self.world);
        }
    }
}
