//! The Normal-map scene: a focused stand after the book's NormalMap demo
//! (chapter 19): a brick wall, a tiled floor and a stone sphere whose bricks
//! come only from the normal map, lit by the book's three directional
//! lights with the key light able to orbit. The lecture's switches (on/off,
//! strength, flip green, two-channel), its views, and the T, B, N vectors
//! drawn as lines at the wall's and sphere's vertices.
//!
//! The pixel shader is `shader.wgsl` (NormalMap.hlsl), drawn by the shared
//! [`LitWorld`] with a normal map per material; the state and the CPU
//! version of its per-texel maths live in `texel_core::scenes::normal_map`,
//! the wall and the TBN lines in `texel_core::geometry` and `texel_core::tbn`.

mod inspect;

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;
use crate::lit::{GpuMesh, LitShader, UniformBuffer};
use crate::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject, colour_texture};
use crate::sampling::SampledTexture;
use crate::scene::{FrameInfo, GoldenState, Goldens, IMAGE_FILES, Scene, SceneEntry};
use crate::target::RenderTarget;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use texel_core::geometry::{create_grid, create_sphere, create_wall};
use texel_core::lighting::Material;
use texel_core::mesh::MeshData;
use texel_core::mip::ColorSpace;
use texel_core::normal_map::NormalMapError;
use texel_core::scenes::normal_map::{NormalMapOptions, NormalMapState};
use texel_core::tbn::{TbnVertex, tbn_lines};
use wgpu::util::DeviceExt;

const SCENE: &str = "normal-map";
/// Colour maps and normal maps alike: the wall shows about 160 texels of
/// each repeat at the goldens' size, and both are made at start-up (in the
/// browser too), where 256 keeps that to a few tens of milliseconds.
const TEXTURE_SIZE: u32 = 256;
/// World units one repeat of the bricks covers on every face of the wall,
/// so bricks keep their shape on the wall's narrow sides and top.
const WALL_UNITS_PER_REPEAT: f32 = 1.5;
const WALL_SIZE: [f32; 3] = [6.0, 3.0, 0.5];
const SPHERE_RADIUS: f32 = 1.0;
const LINKS: &[(&str, &str)] = &[("wall", "bricks0"), ("floor", "tile0"), ("sphere", "stone0")];

/// The material indices of the wall's colour and normal maps, the floor's and the sphere's.
pub const MATERIALS: [&str; 3] = ["bricks0", "tile0", "stone0"];

/// The wall's left end up close, where single bricks and their bevels fill
/// the picture (the lecture's "Without / With" comparison).
const CLOSE_UP: [&str; 4] =
    ["camera.radius=2.2", "camera.target=[-1.8,1.6,1.75]", "camera.theta=4.4", "camera.phi=1.45"];

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    title: "Normal mapping",
    summary: "After the book's NormalMap demo: a brick wall, a tiled floor and a sphere, normal mapping on and off, TBN vectors",
    create: |gpu| Ok(Box::new(NormalMapScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<NormalMapState>,
    shader_source,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("flat", &["normal_map.enabled=false"]),
        GoldenState::new("close-up", &CLOSE_UP),
        GoldenState::new(
            "close-up-flat",
            &[CLOSE_UP[0], CLOSE_UP[1], CLOSE_UP[2], CLOSE_UP[3], "normal_map.enabled=false"],
        ),
        GoldenState::new("flip-green", &["normal_map.flip_green=true"]),
        GoldenState::new("strength-2", &["normal_map.strength=2"]),
        GoldenState::new("two-channel", &["normal_map.two_channel=true"]),
        GoldenState::new("light-from-right", &["normal_map.light_orbit=false", "normal_map.light_angle=270"]),
        GoldenState::new("view-albedo", &["normal_map.view=albedo"]),
        GoldenState::new("view-normal-map", &["normal_map.view=normal_map"]),
        GoldenState::new("view-tangent-normal", &["normal_map.view=tangent_normal"]),
        GoldenState::new("view-world-normal", &["normal_map.view=world_normal"]),
        GoldenState::new("tbn", &["normal_map.show_tbn=true"]),
    ]),
};

/// The scene's own shader (NormalMap.hlsl), without the shared code.
pub const SHADER: &str = include_str!("shader.wgsl");

/// The complete WGSL the scene compiles: the shared lighting and sampling code, then [`SHADER`].
pub fn shader_source() -> String {
    crate::shaders::lit(SHADER)
}

/// Mirrors `NormalMapParams` in `shader.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct NormalMapParams {
    /// Normal mapping on, flip green, two-channel, view.
    pub flags: [u32; 4],
    /// Strength, TBN line length, unused, unused.
    pub values: [f32; 4],
}
const _: () = assert!(size_of::<NormalMapParams>() == 32);

impl NormalMapParams {
    pub fn new(options: &NormalMapOptions) -> Self {
        Self {
            flags: [
                u32::from(options.enabled),
                u32::from(options.flip_green),
                u32::from(options.two_channel),
                options.view.shader_index(),
            ],
            values: [options.strength, options.tbn_length, 0.0, 0.0],
        }
    }
}

/// `TbnVertexIn` in `shader.wgsl`.
const TBN_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32];
const _: () = assert!(size_of::<TbnVertex>() == 40);

/// A normal map on the GPU: UNORM (the values are data, not colours) with
/// its mips renormalised per level (`texel_core::normal_map::mip_chain`).
pub fn normal_map_texture(
    gpu: &GpuContext,
    label: &str,
    image: texel_core::RgbaImage,
) -> Result<SampledTexture, RenderError> {
    let chain = texel_core::normal_map::mip_chain(image)?;
    crate::texture::upload_mip_chain(gpu, label, &chain, ColorSpace::Linear)
}

/// A procedural normal map, or a flat one if making it failed: the scene
/// then still draws (without bumps) and says why in the log.
fn procedural_normal_map(
    name: &str,
    made: Result<texel_core::RgbaImage, NormalMapError>,
) -> Result<texel_core::RgbaImage, RenderError> {
    match made {
        Ok(image) => Ok(image),
        Err(NormalMapError::Image(err)) => Err(err.into()),
        Err(err) => {
            log::error!("the {name} normal map could not be made ({err}); drawing it flat");
            let flat = texel_core::normal_map::encode_texel(Vec3::Z, 1.0);
            Ok(texel_core::RgbaImage::from_pixels(1, 1, flat.to_vec())?)
        }
    }
}

fn label(what: &str) -> String {
    gpu::label(SCENE, what)
}

/// The TBN lines' pipeline: the scene module's `vs_tbn` / `fs_tbn` over [`TbnVertex`].
fn tbn_pipeline(gpu: &GpuContext, world: &LitWorld) -> wgpu::RenderPipeline {
    let layout = gpu::pipeline_layout(gpu, &label("tbn_pipeline_layout"), &[world.pass_layout()]);
    gpu.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&label("tbn_pipeline")),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: world.module(),
            entry_point: Some("vs_tbn"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<TbnVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &TBN_ATTRIBUTES,
            })],
        },
        primitive: wgpu::PrimitiveState { topology: wgpu::PrimitiveTopology::LineList, ..Default::default() },
        // LessEqual: a line's first vertex may sit exactly at a depth already written.
        depth_stencil: Some(gpu::depth_state(wgpu::CompareFunction::LessEqual, true)),
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: world.module(),
            entry_point: Some("fs_tbn"),
            compilation_options: Default::default(),
            targets: &gpu::color_target(Some(wgpu::BlendState::ALPHA_BLENDING)),
        }),
        multiview_mask: None,
        cache: None,
    })
}

pub struct NormalMapScene {
    state: NormalMapState,
    world: LitWorld,
    params: UniformBuffer<NormalMapParams>,
    tbn_pipeline: wgpu::RenderPipeline,
    tbn_vertices: wgpu::Buffer,
    tbn_vertex_count: u32,
    /// CPU copies for the texel readout under the cursor: the meshes (by
    /// item mesh index) and each material's level-0 normal map.
    cpu_meshes: Vec<MeshData>,
    normal_images: Vec<texel_core::RgbaImage>,
}

impl NormalMapScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        use texel_core::procedural;
        let state = NormalMapState::default();
        let params = UniformBuffer::new(gpu, &label("normal_map_params"), NormalMapParams::new(&state.normal_map));
        let bricks_normal = procedural_normal_map("bricks", procedural::bricks_normal_map(TEXTURE_SIZE))?;
        let tile_normal = procedural_normal_map("tile", procedural::tile_normal_map(TEXTURE_SIZE))?;
        let normal_images = vec![bricks_normal.clone(), tile_normal.clone(), bricks_normal.clone()];
        let bricks_normal = normal_map_texture(gpu, &label("bricks_nmap"), bricks_normal)?;
        let tile_normal = normal_map_texture(gpu, &label("tile_nmap"), tile_normal)?;
        // The book's NormalMap demo's bricks0 and tile0; the sphere is the
        // TexColumns stone0 with the bricks' normal map: its bricks are only
        // in the normal map, so switching it off leaves plain stone.
        let material = |name, material, colour, normal: &SampledTexture| WorldMaterial {
            normal_map: Some(normal.clone()),
            ..WorldMaterial::new(name, material, colour)
        };
        let materials = vec![
            material(
                MATERIALS[0],
                Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.1; 3], roughness: 0.3 },
                colour_texture(gpu, &label("bricks"), procedural::bricks(TEXTURE_SIZE)?)?,
                &bricks_normal,
            ),
            material(
                MATERIALS[1],
                Material { diffuse_albedo: [0.9, 0.9, 0.9, 1.0], fresnel_r0: [0.2; 3], roughness: 0.1 },
                colour_texture(gpu, &label("tile"), procedural::tile(TEXTURE_SIZE)?)?,
                &tile_normal,
            ),
            material(
                MATERIALS[2],
                Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.05; 3], roughness: 0.3 },
                colour_texture(gpu, &label("stone"), procedural::stone(TEXTURE_SIZE)?)?,
                &bricks_normal,
            ),
        ];

        let wall = create_wall(WALL_SIZE, WALL_UNITS_PER_REPEAT);
        let sphere = create_sphere(SPHERE_RADIUS, 20, 20);
        // 20 x 20 (the book's 20 x 30 made square so the 8 x 8 tiling keeps tiles square).
        let floor = create_grid(20.0, 20.0, 40, 40);
        // The wall stands on the floor behind the sphere; its front face (-z) looks at the camera.
        let wall_at = Mat4::from_translation(Vec3::new(0.0, 0.5 * WALL_SIZE[1], 2.0));
        let sphere_at = Mat4::from_translation(Vec3::new(1.6, SPHERE_RADIUS, 0.0));
        let mut tbn = tbn_lines(&wall, wall_at);
        tbn.extend(tbn_lines(&sphere, sphere_at));
        let tbn_vertices = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("tbn_vertices")),
            contents: bytemuck::cast_slice(&tbn),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let meshes = vec![
            GpuMesh::new(gpu, &label("wall"), &wall),
            GpuMesh::new(gpu, &label("floor"), &floor),
            GpuMesh::new(gpu, &label("sphere"), &sphere),
        ];
        let objects = [("wall", 0, 0, wall_at), ("floor", 1, 1, Mat4::IDENTITY), ("sphere", 2, 2, sphere_at)]
            .into_iter()
            .map(|(name, mesh, material, world_from_object)| WorldObject { name, mesh, material, world_from_object })
            .collect();
        let shader = LitShader { source: shader_source(), pass_extra: Some(params.buffer.clone()), normal_maps: true };
        let world = LitWorld::with_shader(gpu, SCENE, &shader, meshes, materials, objects);
        Ok(Self {
            state,
            tbn_pipeline: tbn_pipeline(gpu, &world),
            world,
            params,
            tbn_vertices,
            tbn_vertex_count: tbn.len() as u32,
            cpu_meshes: vec![wall, floor, sphere],
            normal_images,
        })
    }

    /// Replaces a material's colour map (index into [`MATERIALS`]), e.g. a loaded file.
    pub fn set_colour_map(&mut self, material: usize, texture: SampledTexture) {
        self.world.set_texture(material, texture);
    }

    /// Replaces a material's normal map (index into [`MATERIALS`]); upload it
    /// with [`normal_map_texture`] so it is UNORM with renormalised mips.
    pub fn set_normal_map(&mut self, gpu: &GpuContext, material: usize, texture: &SampledTexture) {
        self.world.set_normal_map(gpu, material, texture);
    }
}

impl Scene for NormalMapScene {
    crate::scene_state!(state);

    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        LINKS
    }

    fn lit_world(&self) -> Option<&LitWorld> {
        Some(&self.world)
    }

    fn options_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut self.state.normal_map)
    }

    fn is_animated(&self) -> bool {
        self.state.normal_map.light_orbit || self.state.view.texture_transforms.is_animated()
    }

    fn accepted_files(&self) -> Option<&'static str> {
        Some(IMAGE_FILES)
    }

    /// A PNG, JPEG or DDS file for the brick wall: a normal map when its name
    /// says so (`*_n.png`, `*normal*`, `*_nrm*`), otherwise its colour map.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<String, RenderError> {
        let file = crate::texture_file::decode(name, bytes)?;
        let description = file.description.clone();
        let label = label(&format!("opened::{name}"));
        if crate::texture_file::looks_like_normal_map(name) {
            let two_channel = file.two_channel;
            let base = file
                .levels
                .into_iter()
                .next()
                .ok_or_else(|| RenderError::FileNotAccepted(format!("{name} has no image")))?;
            let texture = normal_map_texture(gpu, &label, base.clone())?;
            self.set_normal_map(gpu, 0, &texture);
            if let Some(image) = self.normal_images.get_mut(0) {
                *image = base;
            }
            self.state.normal_map.two_channel = two_channel;
            let note = if two_channel { "; two-channel (z reconstructed) switched on" } else { "" };
            Ok(format!("{name} ({description}) is now the wall's normal map{note}"))
        } else {
            let (texture, upload) = file.upload_colour(gpu, &label)?;
            self.set_colour_map(0, texture);
            Ok(format!(
                "{name} ({description}; {upload}) is now the wall's colour map (name a file *_n.png or *normal* to load a normal map)"
            ))
        }
    }

    fn inspect(&self, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
        inspect::texel_under(self, at, aspect, time)
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        // The app edits the options directly; draw with sane values without
        // rewriting what the panel shows.
        let mut options = self.state.normal_map.clone();
        options.sanitize();
        self.params.set(gpu, NormalMapParams::new(&options));
        let mut world_frame = WorldFrame::new(&self.state.view, frame.time);
        world_frame.lights[0].direction = options.key_light_direction(frame.time).to_array();
        let mut pass = self.world.render(gpu, encoder, target, &world_frame);
        if options.show_tbn && self.tbn_vertex_count > 0 {
            pass.set_pipeline(&self.tbn_pipeline);
            pass.set_bind_group(0, self.world.pass_bind_group(), &[]);
            pass.set_vertex_buffer(0, self.tbn_vertices.slice(..));
            pass.draw(0..self.tbn_vertex_count, 0..1);
        }
    }
}
