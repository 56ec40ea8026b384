//! The NormalMap demo's sky: a cube map made in code (`texel_core::sky`),
//! written as a DDS cube map and uploaded through the DDS path like a
//! user's file, in UNORM (as the book) and `_SRGB` (sRGB-correct); drawn
//! as the book's sky sphere, and reflected by the lit shader.

use texel_core::dds::{DdsFile, DdsLimits};
use texel_core::mesh::Vertex;
use texel_core::state::ColourSpace;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::lit::{Environment, GpuMesh};
use texel_render::lit_world::LitWorld;

const SCENE: &str = "normal-map";
/// Texels a side of each face: the sky fills a 1080p picture at about
/// 1.5 pixels a texel through a 45° lens, smooth enough for a backdrop.
const CUBE_SIZE: u32 = 256;

/// The sky's own shader (Sky.hlsl), without the shared code.
pub const SHADER: &str = texel_render::wgsl!("ch19/normal_map/scene/sky.wgsl");

/// The complete WGSL of the sky pipeline.
pub fn shader_source() -> String {
    format!("{}\n{SHADER}", texel_render::shaders::LIGHTING)
}

/// What the sky's cube map is on the GPU, by colour space (book first).
pub struct SkyCubes {
    pub environment: Environment,
    /// "R8G8B8A8_UNORM cube 256 x 256, 9 mips" and so on, by colour space.
    pub descriptions: [String; 2],
    pub is_cube: bool,
    /// The cube maps as the code path describes them, by colour space.
    pub facts: [texel_core::lecture::code_path::TextureFacts; 2],
}

/// Writes the sky as DDS cube maps and uploads them as the DDS viewer does.
pub fn cubes(gpu: &GpuContext) -> Result<SkyCubes, RenderError> {
    let mut views = Vec::new();
    let mut descriptions = Vec::new();
    let mut is_cube = true;
    let mut facts = Vec::new();
    for space in ColourSpace::ALL {
        let bytes = texel_core::sky::cube_dds(CUBE_SIZE, space.is_srgb())?;
        let file = DdsFile::parse_owned(bytes, &DdsLimits::default())?;
        let label = gpu::label(SCENE, if space.is_srgb() { "sky_cube::srgb" } else { "sky_cube::unorm" });
        let uploaded = texel_render::dds_upload::upload_dds(gpu, &label, &file)
            .map_err(|e| RenderError::FileNotAccepted(e.to_string()))?;
        is_cube &= uploaded.dimension == wgpu::TextureViewDimension::Cube;
        descriptions.push(format!(
            "{} {:?} {} x {}, {} mips",
            file.format_name(),
            uploaded.dimension,
            file.width(),
            file.height(),
            file.mip_levels()
        ));
        facts.push(texel_core::lecture::code_path::TextureFacts {
            name: "sky_cube".to_owned(),
            dxgi_format: file.format_name().to_owned(),
            wgpu_format: format!("{:?}", uploaded.texture.format()),
            width: file.width(),
            height: file.height(),
            mip_levels: file.mip_levels(),
            heap_index: 0,
            heap_size: 1,
            dimension: texel_core::lecture::code_path::SrvDimension::TextureCube,
            shown_layer: 0,
            view: Default::default(),
        });
        views.push(uploaded.view());
    }
    let sampler = gpu::linear_wrap_sampler(gpu, &gpu::label(SCENE, "sky_sampler::linear_wrap"));
    let [book, srgb]: [wgpu::TextureView; 2] =
        views.try_into().map_err(|_| RenderError::FileNotAccepted("the sky has two cube maps".to_owned()))?;
    let [book_text, srgb_text]: [String; 2] =
        descriptions.try_into().map_err(|_| RenderError::FileNotAccepted("the sky has two cube maps".to_owned()))?;
    let facts: [texel_core::lecture::code_path::TextureFacts; 2] =
        facts.try_into().map_err(|_| RenderError::FileNotAccepted("the sky has two cube maps".to_owned()))?;
    Ok(SkyCubes {
        environment: Environment { cubes: [book, srgb], sampler },
        descriptions: [book_text, srgb_text],
        is_cube,
        facts,
    })
}

/// The sky sphere's pipeline and bind groups.
pub struct Sky {
    pipeline: wgpu::RenderPipeline,
    bind_groups: [wgpu::BindGroup; 2],
    mesh: GpuMesh,
}

const POSITION: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x3];

impl Sky {
    pub fn new(gpu: &GpuContext, world: &LitWorld, environment: &Environment) -> Self {
        let label = |what: &str| gpu::label(SCENE, what);
        let layout =
            gpu::bind_group_layout(gpu, SCENE, "sky_layout", &[gpu::cube_texture_entry(0), gpu::sampler_entry(1)]);
        let bind_groups = environment.cubes.each_ref().map(|cube| {
            gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&label("sky_bind_group")),
                layout: &layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(cube) },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&environment.sampler) },
                ],
            })
        });
        let pipeline_layout = gpu::pipeline_layout(gpu, &label("sky_pipeline_layout"), &[world.pass_layout(), &layout]);
        let module = gpu::shader_module(gpu, &label("sky_shader"), &shader_source());
        let pipeline = gpu::scene_pipeline(
            &gpu.device,
            gpu::ScenePipeline {
                label: &label("sky_pipeline"),
                layout: &pipeline_layout,
                module: &module,
                vertex_entry: "vs_sky",
                fragment_entry: "fs_sky",
                vertex_buffer: wgpu::VertexBufferLayout {
                    array_stride: size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &POSITION,
                },
                // The camera is inside the sphere: no culling.
                primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
                // LESS_EQUAL: the sky's depth is exactly the cleared 1.
                depth_compare: wgpu::CompareFunction::LessEqual,
                depth_write: true,
                color_format: gpu::COLOR_FORMAT,
            },
        );
        let mesh = GpuMesh::new(gpu, &label("sky_sphere"), &texel_core::geometry::create_sphere(0.5, 20, 20));
        Self { pipeline, bind_groups, mesh }
    }

    /// Draws the sky into `pass` in `colour_space` (the caller sets the scissor).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, world: &LitWorld, colour_space: ColourSpace) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, world.pass_bind_group(colour_space), &[]);
        pass.set_bind_group(1, &self.bind_groups[usize::from(colour_space.is_srgb())], &[]);
        self.mesh.draw(pass);
    }
}
