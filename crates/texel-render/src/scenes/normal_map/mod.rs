//! The Normal-map scene: a focused stand after the book's NormalMap demo
//! (chapter 19): a brick wall, a tiled floor and a stone sphere whose bricks
//! come only from the normal map, lit by the book's three directional
//! lights with the key light able to orbit. The lecture's switches (on/off,
//! strength, flip green, two-channel), its views, and the T, B, N vectors
//! drawn as lines at the wall's and sphere's vertices.
//!
//! The pixel shader is `shader.wgsl` (NormalMap.hlsl); the state and the CPU
//! version of its per-texel maths live in `texel_core::normal_map_scene`.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::lit::{GpuMesh, UniformBuffer, clear_color};
use crate::lit_world::colour_texture;
use crate::registry::SceneEntry;
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache, plan_for};
use crate::scene::{FrameInfo, Scene, SceneOptions, state_from_json, state_to_json};
use crate::target::{COLOR_FORMAT, DEPTH_FORMAT, RenderTarget};
use crate::uniforms::{MaterialUniform, ObjectUniform, PassUniform};
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use std::collections::HashSet;
use texel_core::geometry::{create_grid, create_sphere, create_subdivided_box};
use texel_core::lighting::{Material, three_point_rig};
use texel_core::mesh::MeshData;
use texel_core::mip::ColorSpace;
use texel_core::normal_map::NormalMapError;
use texel_core::normal_map_scene::NormalMapState;
use texel_core::state::LitView;
use wgpu::util::DeviceExt;

const SCENE: &str = "normal-map";
/// The scene's own shader (NormalMap.hlsl); [`crate::shaders::lit`] prepends the shared code.
pub const SHADER: &str = include_str!("shader.wgsl");
/// Colour maps and normal maps alike: the wall shows about 160 texels of
/// each repeat at the goldens' size, and both are made at start-up (in the
/// browser too), where 256 keeps that to a few tens of milliseconds.
const TEXTURE_SIZE: u32 = 256;
/// World units one repeat of the bricks covers on every face of the wall,
/// so bricks keep their shape on the wall's narrow sides and top.
const WALL_UNITS_PER_REPEAT: f32 = 1.5;
const WALL_SIZE: [f32; 3] = [6.0, 3.0, 0.5];
const SPHERE_RADIUS: f32 = 1.0;
/// TBN lines start this far off the surface, so T and B (which lie in it)
/// are not hidden by the depth test of the surface they belong to.
const TBN_LIFT: f32 = 0.01;
const LINKS: &[(&str, &str)] = &[("wall", "bricks0"), ("floor", "tile0"), ("sphere", "stone0")];

/// The material indices of [`NormalMapScene::set_colour_map`] and [`NormalMapScene::set_normal_map`].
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
    default_state: || serde_json::to_value(NormalMapState::default()).unwrap_or_default(),
    shader_source: || crate::shaders::lit(SHADER),
    golden_states: &[
        ("default", &[]),
        ("flat", &["normal_map.enabled=false"]),
        ("close-up", &CLOSE_UP),
        ("close-up-flat", &[CLOSE_UP[0], CLOSE_UP[1], CLOSE_UP[2], CLOSE_UP[3], "normal_map.enabled=false"]),
        ("flip-green", &["normal_map.flip_green=true"]),
        ("strength-2", &["normal_map.strength=2"]),
        ("two-channel", &["normal_map.two_channel=true"]),
        ("light-from-right", &["normal_map.light_orbit=false", "normal_map.light_angle=270"]),
        ("view-albedo", &["normal_map.view=albedo"]),
        ("view-normal-map", &["normal_map.view=normal_map"]),
        ("view-tangent-normal", &["normal_map.view=tangent_normal"]),
        ("view-world-normal", &["normal_map.view=world_normal"]),
        ("tbn", &["normal_map.show_tbn=true"]),
    ],
    golden_time: 0.0,
};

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
    pub fn new(options: &texel_core::normal_map_scene::NormalMapOptions) -> Self {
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

/// One end of a TBN line (`TbnVertexIn` in `shader.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct TbnVertex {
    /// The mesh vertex, world space, lifted off the surface.
    pub base: [f32; 3],
    /// Unit T, B or N, world space.
    pub direction: [f32; 3],
    pub colour: [f32; 3],
    /// 0 at the vertex, 1 at the line's far end (scaled by the length uniform).
    pub far_end: f32,
}
const _: () = assert!(size_of::<TbnVertex>() == 40);

const TBN_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32];

/// The T, B, N lines of `mesh` placed by `world_from_object`: two vertices
/// per line, three lines per distinct vertex (seams and subdivision repeat
/// vertices; one set of lines each is enough). T is Gram-Schmidt-ed against
/// N and B = N x T, exactly as the pixel shader builds them.
pub fn tbn_lines(mesh: &MeshData, world_from_object: Mat4) -> Vec<TbnVertex> {
    let mut seen = HashSet::new();
    let mut lines = Vec::new();
    for vertex in &mesh.vertices {
        // Quantised: a sphere's seam column repeats its first one only up to
        // rounding (sin 2pi is not exactly 0).
        let quantise = |v: [f32; 3]| v.map(|c| (c * 1e4).round() as i32);
        let key = (quantise(vertex.position), quantise(vertex.normal));
        if !seen.insert(key) {
            continue;
        }
        let n = world_from_object.transform_vector3(Vec3::from(vertex.normal)).normalize_or(Vec3::Y);
        let t = texel_core::tangent::gram_schmidt(world_from_object.transform_vector3(Vec3::from(vertex.tangent)), n);
        let b = texel_core::tangent::bitangent(n, t);
        let base = world_from_object.transform_point3(Vec3::from(vertex.position)) + TBN_LIFT * n;
        for (direction, colour) in [(t, [1.0, 0.0, 0.0]), (b, [0.0, 1.0, 0.0]), (n, [0.0, 0.0, 1.0])] {
            for far_end in [0.0, 1.0] {
                lines.push(TbnVertex { base: base.to_array(), direction: direction.to_array(), colour, far_end });
            }
        }
    }
    lines
}

/// A box whose faces' uvs run over `units_per_repeat` world units per 0..1
/// (instead of 0..1 per face), subdivided twice so the TBN view has
/// vertices inside each face. Tangents stay along +u.
fn wall_mesh(size: [f32; 3], units_per_repeat: f32) -> MeshData {
    let [width, height, depth] = size;
    let mut mesh = create_subdivided_box(width, height, depth, 2);
    for vertex in &mut mesh.vertices {
        let n = Vec3::from(vertex.normal).abs();
        // The face's extent along its u and v directions, from which axis it faces.
        let (along_u, along_v) = if n.z > 0.5 {
            (width, height)
        } else if n.y > 0.5 {
            (width, depth)
        } else {
            (depth, height)
        };
        vertex.uv = [vertex.uv[0] * along_u / units_per_repeat, vertex.uv[1] * along_v / units_per_repeat];
    }
    mesh
}

/// A normal map on the GPU: UNORM (the values are data, not colours) with
/// its mips renormalised per level (`texel_core::normal_map::mip_chain`).
pub fn normal_map_texture(
    gpu: &GpuContext,
    label: &str,
    image: texel_core::RgbaImage,
) -> Result<SampledTexture, RenderError> {
    let chain = texel_core::normal_map::mip_chain(image)?;
    let texture = crate::texture::upload_mip_chain(gpu, label, &chain, ColorSpace::Linear);
    Ok(SampledTexture::new(&texture, label))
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

struct NormalMappedMaterial {
    name: &'static str,
    material: Material,
    diffuse: SampledBinding,
    normal_bind_group: wgpu::BindGroup,
}

struct Item {
    name: &'static str,
    mesh: usize,
    material: usize,
    world_from_object: Mat4,
    object: UniformBuffer<ObjectUniform>,
    material_uniform: UniformBuffer<MaterialUniform>,
    bind_group: wgpu::BindGroup,
}

struct Layouts {
    pass: wgpu::BindGroupLayout,
    object: wgpu::BindGroupLayout,
    texture: wgpu::BindGroupLayout,
    normal_map: wgpu::BindGroupLayout,
}

fn label(what: &str) -> String {
    format!("texel_render::{SCENE}::{what}")
}

fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl Layouts {
    fn new(device: &wgpu::Device) -> Self {
        let layout = |name: &str, entries: &[wgpu::BindGroupLayoutEntry]| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(&label(name)), entries })
        };
        Self {
            // Pass constants and the normal-map switches: both per frame.
            pass: layout("pass_layout", &[uniform_entry(0), uniform_entry(1)]),
            object: layout("object_layout", &[uniform_entry(0), uniform_entry(1)]),
            texture: layout("texture_layout", &crate::sampling::layout_entries(0)),
            // Sampled with group 2's sampler (the book uses one sampler for both maps).
            normal_map: layout(
                "normal_map_layout",
                &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                }],
            ),
        }
    }
}

/// The lit pipeline (NormalMap.hlsl) and the TBN lines' pipeline, from one module.
fn pipelines(gpu: &GpuContext, layouts: &Layouts) -> (wgpu::RenderPipeline, wgpu::RenderPipeline) {
    let device = &gpu.device;
    let source = crate::shaders::lit(SHADER);
    let module = crate::shaders::module(device, &label("shader"), &source);
    let depth = |compare| wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(true),
        depth_compare: Some(compare),
        stencil: wgpu::StencilState::default(),
        bias: wgpu::DepthBiasState::default(),
    };
    let targets = [Some(wgpu::ColorTargetState {
        format: COLOR_FORMAT,
        blend: Some(wgpu::BlendState::ALPHA_BLENDING),
        write_mask: wgpu::ColorWrites::ALL,
    })];
    let lit_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(&label("pipeline_layout")),
        bind_group_layouts: &[
            Some(&layouts.pass),
            Some(&layouts.object),
            Some(&layouts.texture),
            Some(&layouts.normal_map),
        ],
        immediate_size: 0,
    });
    // The book's NormalMap pipeline is the lit mesh pipeline with a fourth group (the normal map).
    let lit = crate::lit::mesh_pipeline(device, &label("pipeline"), &module, &lit_layout);
    let tbn_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(&label("tbn_pipeline_layout")),
        bind_group_layouts: &[Some(&layouts.pass)],
        immediate_size: 0,
    });
    let tbn = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&label("tbn_pipeline")),
        layout: Some(&tbn_layout),
        vertex: wgpu::VertexState {
            module: &module,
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
        depth_stencil: Some(depth(wgpu::CompareFunction::LessEqual)),
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_tbn"),
            compilation_options: Default::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    });
    (lit, tbn)
}

pub struct NormalMapScene {
    state: NormalMapState,
    layouts: Layouts,
    pipeline: wgpu::RenderPipeline,
    tbn_pipeline: wgpu::RenderPipeline,
    pass: UniformBuffer<PassUniform>,
    params: UniformBuffer<NormalMapParams>,
    pass_bind_group: wgpu::BindGroup,
    meshes: Vec<GpuMesh>,
    materials: Vec<NormalMappedMaterial>,
    items: Vec<Item>,
    samplers: SamplerCache,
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
        let device = &gpu.device;
        let state = NormalMapState::default();
        let layouts = Layouts::new(device);
        let (pipeline, tbn_pipeline) = pipelines(gpu, &layouts);

        let pass = UniformBuffer::new(
            gpu,
            &label("pass"),
            PassUniform::new(Mat4::IDENTITY, Vec3::ZERO, 0.0, &three_point_rig([0.0; 3])),
        );
        let params = UniformBuffer::new(gpu, &label("normal_map_params"), NormalMapParams::new(&state.normal_map));
        let pass_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&label("pass_bind_group")),
            layout: &layouts.pass,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: pass.buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: params.buffer.as_entire_binding() },
            ],
        });

        let bricks_normal = procedural_normal_map("bricks", procedural::bricks_normal_map(TEXTURE_SIZE))?;
        let tile_normal = procedural_normal_map("tile", procedural::tile_normal_map(TEXTURE_SIZE))?;
        let normal_images = vec![bricks_normal.clone(), tile_normal.clone(), bricks_normal.clone()];
        let bricks_normal = normal_map_texture(gpu, &label("bricks_nmap"), bricks_normal)?;
        let tile_normal = normal_map_texture(gpu, &label("tile_nmap"), tile_normal)?;
        // The book's NormalMap demo's bricks0 and tile0; the sphere is the
        // TexColumns stone0 with the bricks' normal map: its bricks are only
        // in the normal map, so switching it off leaves plain stone.
        let made = [
            (
                MATERIALS[0],
                Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.1; 3], roughness: 0.3 },
                colour_texture(gpu, &label("bricks"), procedural::bricks(TEXTURE_SIZE)?)?,
                &bricks_normal,
            ),
            (
                MATERIALS[1],
                Material { diffuse_albedo: [0.9, 0.9, 0.9, 1.0], fresnel_r0: [0.2; 3], roughness: 0.1 },
                colour_texture(gpu, &label("tile"), procedural::tile(TEXTURE_SIZE)?)?,
                &tile_normal,
            ),
            (
                MATERIALS[2],
                Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.05; 3], roughness: 0.3 },
                colour_texture(gpu, &label("stone"), procedural::stone(TEXTURE_SIZE)?)?,
                &bricks_normal,
            ),
        ];
        let materials: Vec<NormalMappedMaterial> = made
            .into_iter()
            .map(|(name, material, colour, normal)| NormalMappedMaterial {
                name,
                material,
                diffuse: SampledBinding::new(gpu, &label(name), colour),
                normal_bind_group: normal_bind_group(gpu, &layouts, name, normal),
            })
            .collect();

        let wall = wall_mesh(WALL_SIZE, WALL_UNITS_PER_REPEAT);
        let sphere = create_sphere(SPHERE_RADIUS, 20, 20);
        // 20 x 20 (the book's 20 x 30 made square so the 8 x 8 tiling keeps tiles square).
        let floor = create_grid(20.0, 20.0, 40, 40);
        // The wall stands on the floor behind the sphere; its front face (-z) looks at the camera.
        let wall_at = Mat4::from_translation(Vec3::new(0.0, 0.5 * WALL_SIZE[1], 2.0));
        let sphere_at = Mat4::from_translation(Vec3::new(1.6, SPHERE_RADIUS, 0.0));
        let mut tbn = tbn_lines(&wall, wall_at);
        tbn.extend(tbn_lines(&sphere, sphere_at));
        let tbn_vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("tbn_vertices")),
            contents: bytemuck::cast_slice(&tbn),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let meshes = vec![
            GpuMesh::new(gpu, &label("wall"), &wall),
            GpuMesh::new(gpu, &label("floor"), &floor),
            GpuMesh::new(gpu, &label("sphere"), &sphere),
        ];
        let items = [("wall", 0, 0, wall_at), ("floor", 1, 1, Mat4::IDENTITY), ("sphere", 2, 2, sphere_at)]
            .into_iter()
            .map(|(name, mesh, material, world_from_object)| {
                Item::new(gpu, &layouts, name, mesh, material, world_from_object, &made_material(&materials, material))
            })
            .collect();
        Ok(Self {
            state,
            layouts,
            pipeline,
            tbn_pipeline,
            pass,
            params,
            pass_bind_group,
            meshes,
            materials,
            items,
            samplers: SamplerCache::default(),
            tbn_vertices,
            tbn_vertex_count: tbn.len() as u32,
            cpu_meshes: vec![wall, floor, sphere],
            normal_images,
        })
    }

    /// Replaces a material's colour map (index into [`MATERIALS`]), e.g. a loaded file.
    pub fn set_colour_map(&mut self, material: usize, texture: SampledTexture) {
        if let Some(m) = self.materials.get_mut(material) {
            m.diffuse.set_texture(texture);
        }
    }

    /// Replaces a material's normal map (index into [`MATERIALS`]); upload it
    /// with [`normal_map_texture`] so it is UNORM with renormalised mips.
    pub fn set_normal_map(&mut self, gpu: &GpuContext, material: usize, texture: &SampledTexture) {
        if let Some(m) = self.materials.get_mut(material) {
            m.normal_bind_group = normal_bind_group(gpu, &self.layouts, m.name, texture);
        }
    }
}

fn made_material(materials: &[NormalMappedMaterial], index: usize) -> Material {
    materials.get(index).map(|m| m.material).unwrap_or_default()
}

fn normal_bind_group(gpu: &GpuContext, layouts: &Layouts, name: &str, texture: &SampledTexture) -> wgpu::BindGroup {
    gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(&label(&format!("{name}::normal_map_bind_group"))),
        layout: &layouts.normal_map,
        entries: &[wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&texture.view) }],
    })
}

impl Item {
    fn new(
        gpu: &GpuContext,
        layouts: &Layouts,
        name: &'static str,
        mesh: usize,
        material: usize,
        world_from_object: Mat4,
        material_value: &Material,
    ) -> Self {
        let object = UniformBuffer::new(
            gpu,
            &label(&format!("{name}::object")),
            ObjectUniform {
                world_from_object: world_from_object.to_cols_array_2d(),
                tex_transform: Mat4::IDENTITY.to_cols_array_2d(),
            },
        );
        let material_uniform = UniformBuffer::new(
            gpu,
            &label(&format!("{name}::material")),
            MaterialUniform::new(material_value, Mat4::IDENTITY),
        );
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&label(&format!("{name}::object_bind_group"))),
            layout: &layouts.object,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: object.buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: material_uniform.buffer.as_entire_binding() },
            ],
        });
        Self { name, mesh, material, world_from_object, object, material_uniform, bind_group }
    }
}

impl Scene for NormalMapScene {
    fn state_json(&self) -> serde_json::Value {
        state_to_json(&self.state)
    }

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        let mut state: NormalMapState = state_from_json(state)?;
        state.view.camera.clamp();
        state.normal_map.sanitize();
        self.state = state;
        Ok(())
    }

    fn lit_view_mut(&mut self) -> Option<&mut LitView> {
        Some(&mut self.state.view)
    }

    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        LINKS
    }

    fn options_mut(&mut self) -> Option<SceneOptions<'_>> {
        Some(SceneOptions::NormalMap(&mut self.state.normal_map))
    }

    fn is_animated(&self) -> bool {
        self.state.normal_map.light_orbit || self.state.view.texture_transforms.is_animated()
    }
    fn accepted_files(&self) -> Option<&'static str> {
        Some(".png,.jpg,.jpeg,.dds")
    }

    /// A PNG, JPEG or DDS file for the brick wall: a normal map when its name
    /// says so (`*_n.png`, `*normal*`, `*_nrm*`), otherwise its colour map.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<String, RenderError> {
        let file = crate::texture_file::decode(name, bytes)?;
        let description = file.description.clone();
        let label = format!("texel_render::normal_map::opened::{name}");
        if crate::texture_file::looks_like_normal_map(name) {
            let two_channel_file = file.two_channel;
            let base = file
                .levels
                .into_iter()
                .next()
                .ok_or_else(|| RenderError::FileNotAccepted(format!("{name} has no image")))?;
            let two_channel = two_channel_file;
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

    /// The normal-map texel under the cursor (level 0, nearest texel): as
    /// stored, decoded to tangent space, and turned into the world normal the
    /// lighting uses, with the interpolated vertex normal and tangent.
    fn inspect(&self, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
        let view = &self.state.view;
        let Some((origin, direction)) = texel_core::pick::ray_through(view.camera.clip_from_world(aspect), at.into())
        else {
            return Vec::new();
        };
        let meshes: Vec<(&MeshData, Mat4)> = self
            .items
            .iter()
            .filter_map(|item| self.cpu_meshes.get(item.mesh).map(|mesh| (mesh, item.world_from_object)))
            .collect();
        let Some(hit) = texel_core::pick::pick(&meshes, origin, direction) else {
            return Vec::new();
        };
        let Some(item) = self.items.get(hit.object) else {
            return Vec::new();
        };
        let Some(image) = self.normal_images.get(item.material) else {
            return Vec::new();
        };
        let material_name = self.materials.get(item.material).map_or("?", |m| m.name);
        // texC = (uv, 0, 1) * gTexTransform * gMatTransform, as the vertex shader.
        let tex = view.texture_transforms.object(item.name).matrix_at(time);
        let mat = view.texture_transforms.material(material_name).matrix_at(time);
        let uv = (mat * tex).transform_point3(hit.uv.extend(0.0)).truncate();
        // WRAP addressing and the nearest texel of level 0.
        let texel = |coordinate: f32, size: u32| {
            ((coordinate.rem_euclid(1.0) * size as f32) as u32).min(size.saturating_sub(1))
        };
        let (x, y) = (texel(uv.x, image.width), texel(uv.y, image.height));
        let stored = image.get(x, y);
        let readout =
            texel_core::normal_map_scene::texel_readout(stored, &self.state.normal_map, hit.tangent, hit.normal);
        let v = |v: Vec3| format!("({:+.3}, {:+.3}, {:+.3})", v.x, v.y, v.z);
        vec![
            ("object".to_owned(), format!("{} ({material_name})", item.name)),
            (
                "uv".to_owned(),
                format!("({:.4}, {:.4}) -> texel ({x}, {y}) of {} x {}", uv.x, uv.y, image.width, image.height),
            ),
            ("stored rgba".to_owned(), format!("{:?}", readout.stored)),
            ("n_tangent = 2c - 1".to_owned(), v(readout.tangent_space)),
            ("vertex normal N".to_owned(), v(hit.normal)),
            ("vertex tangent T".to_owned(), v(hit.tangent)),
            ("world normal".to_owned(), v(readout.world)),
            ("gloss (alpha)".to_owned(), format!("{:.3}", readout.gloss)),
        ]
    }

    fn reset(&mut self) {
        self.state = NormalMapState::default();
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
        let options = &options;
        let view = &self.state.view;
        let camera = &view.camera;
        let mut lights = three_point_rig(view.light_strengths);
        lights[0].direction = options.key_light_direction(frame.time).to_array();
        self.pass
            .set(gpu, PassUniform::new(camera.clip_from_world(target.aspect()), camera.eye(), frame.time, &lights));
        self.params.set(gpu, NormalMapParams::new(options));
        for item in &mut self.items {
            let tex = view.texture_transforms.object(item.name).matrix_at(frame.time);
            let material = &self.materials[item.material];
            let mat = view.texture_transforms.material(material.name).matrix_at(frame.time);
            item.object.set(
                gpu,
                ObjectUniform {
                    world_from_object: item.world_from_object.to_cols_array_2d(),
                    tex_transform: tex.to_cols_array_2d(),
                },
            );
            item.material_uniform.set(gpu, MaterialUniform::new(&material.material, mat));
        }
        let plan = plan_for(&gpu.caps, &view.sampler);
        for material in &mut self.materials {
            material.diffuse.prepare(gpu, &mut self.samplers, &self.layouts.texture, &plan);
        }

        let mut pass = target.begin_clear_pass(encoder, &label("pass"), clear_color());
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.pass_bind_group, &[]);
        for item in &self.items {
            let material = &self.materials[item.material];
            let Some(textures) = material.diffuse.bind_group(&plan.native) else {
                continue;
            };
            pass.set_bind_group(1, &item.bind_group, &[]);
            pass.set_bind_group(2, textures, &[]);
            pass.set_bind_group(3, &material.normal_bind_group, &[]);
            self.meshes[item.mesh].draw(&mut pass);
        }
        if options.show_tbn && self.tbn_vertex_count > 0 {
            pass.set_pipeline(&self.tbn_pipeline);
            pass.set_bind_group(0, &self.pass_bind_group, &[]);
            pass.set_vertex_buffer(0, self.tbn_vertices.slice(..));
            pass.draw(0..self.tbn_vertex_count, 0..1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tbn_lines_are_orthonormal_and_one_set_per_vertex() {
        let sphere = create_sphere(1.0, 8, 6);
        let lines = tbn_lines(&sphere, Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)));
        // The seam repeats one column of vertices (same position and normal): drawn once.
        let distinct = sphere.vertices.len() - (6 - 1);
        assert_eq!(lines.len(), distinct * 6);
        for frame in lines.chunks_exact(6) {
            let [t, b, n] = [frame[0].direction, frame[2].direction, frame[4].direction].map(Vec3::from);
            assert!((t.length() - 1.0).abs() < 1e-5 && (n.length() - 1.0).abs() < 1e-5);
            assert!(t.dot(n).abs() < 1e-5 && b.dot(n).abs() < 1e-5 && t.dot(b).abs() < 1e-5);
            assert_eq!((frame[0].far_end, frame[1].far_end), (0.0, 1.0));
        }
    }

    #[test]
    fn wall_bricks_keep_their_size_on_every_face() {
        let wall = wall_mesh([6.0, 3.0, 0.5], 1.5);
        let max_uv = |axis: Vec3| {
            wall.vertices
                .iter()
                .filter(|v| Vec3::from(v.normal).dot(axis) > 0.5)
                .fold([0.0f32; 2], |m, v| [m[0].max(v.uv[0]), m[1].max(v.uv[1])])
        };
        assert_eq!(max_uv(Vec3::NEG_Z), [4.0, 2.0]);
        assert_eq!(max_uv(Vec3::Y), [4.0, 0.5 / 1.5]);
        assert_eq!(max_uv(Vec3::X), [0.5 / 1.5, 2.0]);
    }
}
