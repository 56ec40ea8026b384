//! The book's TexWaves demo (chapter 9): textured hills, animated water
//! whose texture scrolls through its material transform, and a wooden box;
//! with a student's code in the state, the water lit through two normal
//! maps as chapter 19's water exercise asks (`water.rs`).

pub mod water;

use crate::ch09::hills_waves::{BOOK_BOX, HillsWavesState};
use glam::{Mat4, Vec3};
use texel_core::geometry::{create_grid, create_hills, create_subdivided_box};
use texel_core::lecture::code_path::Demo;
use texel_core::mesh::Vertex;
use texel_core::waves::{WaveParams, Waves};
use texel_core::words::book_text::BookText;
use texel_render::caps::{Animated, BookNotes, Hover};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::grid_overlay::{GridMesh, GridOverlay};
use texel_render::lit::{GpuMesh, LitShader};
use texel_render::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject};
use texel_render::scene::{Caps, FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use texel_render::target::RenderTarget;

/// Tiling textures repeat 5x, so 256 texels keep them sharp at the demo's distance.
const TEXTURE_SIZE: u32 = 256;
/// In the app, at most this many solver steps per displayed frame (a few
/// ms of CPU): scrubbing ahead catches up over a few frames.
const MAX_CATCH_UP_STEPS: u64 = 120;
/// A jump further ahead than this many seconds starts from still water this
/// long before the time asked for (the disturbances in between are drawn,
/// so the same seed and time give the same water): damping has taken any
/// older wave below 1e-5 of its height, and reaching an hour costs what
/// reaching two minutes does.
const FAST_FORWARD_SECONDS: f64 = 120.0;
const LINKS: &[(&str, &str)] = &[("land", "grass"), ("water", "water"), ("box", "wood_crate")];
const WATER_MESH: usize = 1;
/// The land: `CreateGrid(160, 160, 50, 50)` lifted by the hills' height.
const LAND_M: u32 = 50;
const LAND_N: u32 = 50;
const SCENE: &str = super::ID;

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    create: |gpu| Ok(Box::new(HillsWavesScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<HillsWavesState>,
    shader_source: texel_render::lit::chapter_9_source,
    demo: Demo::TexWaves,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("srgb-correct", &["colour_space=srgb_correct"]),
        GoldenState::new("book-box", &[BOOK_BOX[0], BOOK_BOX[1], BOOK_BOX[2], BOOK_BOX[3]]),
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
    /// The student's water normals (chapter 19's water exercise), when the state holds some.
    student: texel_render::lit_world::student::StudentSlot,
    /// The land grid's uv rule, drawn when `grid_uv` is on.
    grid: GridOverlay,
    waves: Waves,
    /// Solver steps `waves` has run (its simulated time is this times dt);
    /// rendering a time before it restarts the simulation.
    simulated: u64,
    /// The seed, disturbance switch and constants `waves` was simulated
    /// with; a state with others (a link, the panel, a reset) restarts it.
    simulated_for: (u64, bool, WaveParams),
    vertices: Vec<Vertex>,
    /// The GPU still holds water from before a restart, even if no step has run since.
    upload_pending: bool,
}

/// The box's index among the render items (its world matrix follows the state).
const BOX_OBJECT: usize = 2;

fn materials() -> Result<Vec<WorldMaterial>, RenderError> {
    use texel_core::procedural;
    Ok(vec![
        WorldMaterial::generated("grass", procedural::grass(TEXTURE_SIZE)?),
        WorldMaterial::generated("water", procedural::water(TEXTURE_SIZE)?),
        WorldMaterial::generated("wood_crate", procedural::wood_crate(TEXTURE_SIZE)?),
    ])
}

impl HillsWavesScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let state = HillsWavesState::default();
        let waves = Waves::new(state.waves, state.seed);
        let mut vertices = Vec::new();
        waves.write_vertices(&mut vertices);
        let params = waves.params();
        let mut water = create_grid(waves.width(), waves.depth(), params.rows, params.columns);
        water.vertices.clone_from(&vertices);
        let land = create_hills(160.0, 160.0, LAND_M, LAND_N);
        let meshes = vec![
            GpuMesh::new(gpu, &texel_render::gpu::label(SCENE, "land"), &land),
            GpuMesh::new(gpu, &texel_render::gpu::label(SCENE, "water"), &water),
            GpuMesh::new(gpu, &texel_render::gpu::label(SCENE, "box"), &create_subdivided_box(8.0, 8.0, 8.0, 3)),
        ];
        // Water first, then the land and the box, as the demo pushes its
        // render items (everything is opaque: blending is off).
        let objects = vec![
            WorldObject { name: "water", mesh: WATER_MESH, material: 1, world_from_object: Mat4::IDENTITY },
            WorldObject { name: "land", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY },
            WorldObject {
                name: "box",
                mesh: 2,
                material: 2,
                world_from_object: Mat4::from_translation(Vec3::from(state.box_position)),
            },
        ];
        // Group 3 holds the water's normal maps, read only by the student's water shader.
        let shader = LitShader { layers: Some(water::layers(gpu)?), ..LitShader::chapter_9() };
        let world = LitWorld::with_shader(gpu, SCENE, &shader, meshes, materials()?, objects);
        let grid = GridOverlay::new(
            gpu,
            SCENE,
            &world,
            GridMesh {
                mesh: land,
                size: (LAND_M, LAND_N),
                world_from_object: Mat4::IDENTITY,
                names: ("land", "grass"),
            },
        );
        let simulated_for = (state.seed, state.disturbances, state.waves);
        let student = texel_render::lit_world::student::StudentSlot::new(shader.source, water::prelude());
        Ok(Self { state, world, student, grid, waves, simulated: 0, simulated_for, vertices, upload_pending: false })
    }

    /// Brings the water towards `time`: one solver step per step interval
    /// (dt, or the book's whole frames), or from the start when asked for an earlier time (scrubbing
    /// back), another seed or other constants. `budget` caps the steps run
    /// now (`None`: all of them); a long jump ahead skips to still water
    /// [`FAST_FORWARD_SECONDS`] before `time` first.
    fn simulate_to(&mut self, time: f32, budget: Option<u64>) -> bool {
        let mut params = self.state.waves;
        params.sanitize();
        let wanted = (self.state.seed, self.state.disturbances, params);
        let time = if time.is_finite() { f64::from(time.max(0.0)) } else { 0.0 };
        // The book's rule steps once every whole number of 60 Hz frames (see `Stepping`).
        let dt = params.step_interval();
        let target = ((time + 1e-6) / dt).floor() as u64;
        if target < self.simulated || self.simulated_for != wanted {
            self.restart(wanted);
        }
        let before = self.waves.steps();
        let fast_forward = (FAST_FORWARD_SECONDS / dt) as u64;
        if target - self.simulated > fast_forward {
            let skipped = target - fast_forward - self.simulated;
            self.waves.skip(skipped, self.state.disturbances);
            self.simulated += skipped;
        }
        let steps = (target - self.simulated).min(budget.unwrap_or(u64::MAX));
        for _ in 0..steps {
            self.waves.update(dt as f32, self.state.disturbances);
        }
        self.simulated += steps;
        self.waves.steps() != before
    }

    fn restart(&mut self, (seed, disturbances, params): (u64, bool, WaveParams)) {
        self.simulated_for = (seed, disturbances, params);
        self.waves = Waves::new(WaveParams { rows: 128, columns: 128, spatial_step: 1.0, ..params }, seed);
        self.simulated = 0;
        self.upload_pending = true;
    }
}

impl Scene for HillsWavesScene {
    texel_render::scene_state!(state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).lit().files().book().hover().animated().student().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        let budget = frame.interactive.then_some(MAX_CATCH_UP_STEPS);
        self.world.set_world_from_object(BOX_OBJECT, Mat4::from_translation(Vec3::from(self.state.box_position)));
        // Upload only when the water changed: at time 0 (paused after a reset)
        // the same 128 x 128 vertices would otherwise be re-sent every frame.
        if self.simulate_to(frame.time, budget) || self.upload_pending {
            self.upload_pending = false;
            // Same buffer every step: the grid's size never changes.
            self.waves.write_vertices(&mut self.vertices);
            gpu.queue.write_buffer(&self.world.mesh(WATER_MESH).vertices, 0, bytemuck::cast_slice(&self.vertices));
        }
        self.student.follow(gpu, &mut self.world, &self.state.shader);
        let mut pass = self.world.render(gpu, encoder, target, &WorldFrame::new(&self.state.view, frame.time));
        if self.state.grid_uv {
            self.grid.draw(&mut pass, &self.world);
        }
    }
}

texel_render::lit_scene!(HillsWavesScene, LINKS, ENTRY.demo);

impl BookNotes for HillsWavesScene {
    fn book_notes(&self, text: &'static BookText) -> Vec<&'static str> {
        vec![text.follows_slide, text.box_note]
    }
}

impl Hover for HillsWavesScene {
    fn hover(&self, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
        if !self.state.grid_uv {
            return Vec::new();
        }
        self.grid.inspect(&self.state.view, at, aspect, time)
    }
}

impl Animated for HillsWavesScene {
    fn is_animated(&self) -> bool {
        true
    }
}

texel_render::lit_files!(HillsWavesScene);

impl texel_render::caps::StudentCode for HillsWavesScene {
    fn student_code(&self) -> Option<(&str, Result<&str, &texel_render::student_shader::ShaderError>)> {
        self.student.status()
    }
}
