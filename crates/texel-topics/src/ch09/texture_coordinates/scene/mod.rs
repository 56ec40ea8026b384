//! Texture coordinates (the lecture's "Texture Coordinates" slides): a
//! textured triangle whose vertices carry (u, v); drag the vertices and a
//! point inside to see its barycentric weights, the interpolated (u, v)
//! (perspective-correct as the GPU does it, or affine), and the texel it
//! lands in. The arithmetic is `crate::ch09::texture_coordinates`.

mod inspect;

use crate::ch09::texture_coordinates::{TEXTURE_SIZE, TextureCoordinatesState, texture};
use bytemuck::{Pod, Zeroable};
use texel_core::d3d12_sampler::Texture2d;
use texel_core::lab::address_texture;
use texel_core::lecture::code_path::{CodeFacts, Demo};
use texel_core::mip::{ColorSpace, MipChain};
use texel_render::caps::{Code, Hover, IMAGE_FILES, OpenFiles, Overlay, Pointer};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::opened::Opened;
use texel_render::sampling::{SampledBinding, SamplerCache, plan_for};
use texel_render::scene::{Caps, FrameInfo, GoldenState, Goldens, Label, Scene, SceneEntry};
use texel_render::target::RenderTarget;
use texel_render::unlit;
use wgpu::util::DeviceExt;

const SCENE: &str = super::ID;
/// How near (in pixels) a press must be to a marker to drag it.
const GRAB_RADIUS: f32 = 14.0;

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    create: |gpu| Ok(Box::new(TextureCoordinatesScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<TextureCoordinatesState>,
    shader_source,
    demo: Demo::Crate,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("affine", &["perspective=false"]),
        GoldenState::new(
            "uv-to-2-linear",
            &["vertices.1.uv=[2,0]", "vertices.2.uv=[0,2]", "sampler.filter=MIN_MAG_MIP_LINEAR"],
        ),
    ]),
};

pub fn shader_source() -> String {
    texel_render::shaders::sampled(texel_render::wgsl!("ch09/texture_coordinates/scene/shader.wgsl"))
}

/// Mirrors `Frame` in shader.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
struct FrameUniform {
    positions: [[f32; 4]; 3],
    uvs: [[f32; 4]; 3],
    point: [f32; 4],
    options: [u32; 4],
    zoom: [[f32; 4]; 4],
}
const _: () = assert!(size_of::<FrameUniform>() == 192);

pub struct TextureCoordinatesScene {
    state: TextureCoordinatesState,
    triangle: wgpu::RenderPipeline,
    markers: wgpu::RenderPipeline,
    texture_layout: wgpu::BindGroupLayout,
    frame: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    samplers: SamplerCache,
    texture: SampledBinding,
    /// The same texture on the CPU, for the probe's reference samples.
    cpu_texture: Texture2d,
    /// The handle being dragged (0-2 a vertex, 3 the point).
    dragging: Option<usize>,
    /// A file the user opened is on the triangle (the CPU texture is the built-in one).
    opened: bool,
    module: wgpu::ShaderModule,
    frame_layout: wgpu::BindGroupLayout,
    inspector: Option<inspect::Inspector>,
}

impl TextureCoordinatesScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |what: &str| gpu::label(SCENE, what);
        let chain = MipChain::generate(address_texture(TEXTURE_SIZE)?, ColorSpace::Srgb)?;
        let sampled = texel_render::texture::upload_mip_chain(gpu, &label("texture"), &chain, ColorSpace::Srgb)?;
        let frame_layout = gpu::bind_group_layout(gpu, SCENE, "frame_layout", &[gpu::uniform_entry(0)]);
        let texture_layout =
            gpu::bind_group_layout(gpu, SCENE, "texture_layout", &texel_render::sampling::layout_entries(0));
        let module = gpu::shader_module(gpu, &label("shader"), &shader_source());
        let layouts = [&frame_layout, &texture_layout];
        let triangle = unlit::pipeline(gpu, &label("triangle_pipeline"), &module, &layouts, "vs_main", false);
        let markers = marker_pipeline(gpu, &module, &frame_layout);
        let frame = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("frame")),
            contents: bytemuck::bytes_of(&FrameUniform::default()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let frame_bind_group = gpu::buffers_bind_group(gpu, &label("frame_bind_group"), &frame_layout, &[&frame]);
        let cpu_texture = texture().map_err(|err| RenderError::FileNotAccepted(err.to_string()))?;
        Ok(Self {
            state: TextureCoordinatesState::default(),
            triangle,
            markers,
            texture_layout,
            frame,
            frame_bind_group,
            samplers: SamplerCache::default(),
            texture: SampledBinding::new(gpu, &label("texture"), sampled),
            cpu_texture,
            dragging: None,
            opened: false,
            module,
            frame_layout,
            inspector: None,
        })
    }
}

/// The markers' pipeline: `vs_markers` / `fs_markers`, frame group only.
fn marker_pipeline(
    gpu: &GpuContext,
    module: &wgpu::ShaderModule,
    frame: &wgpu::BindGroupLayout,
) -> wgpu::RenderPipeline {
    unlit::pipeline_with(
        gpu,
        &gpu::label(SCENE, "marker_pipeline"),
        module,
        &[frame],
        ["vs_markers", "fs_markers"],
        false,
    )
}

impl TextureCoordinatesScene {
    fn frame_uniform(&self, (width, height): (u32, u32)) -> FrameUniform {
        let s = &self.state;
        FrameUniform {
            positions: s.vertices.map(|v| [v.position[0], v.position[1], v.depth.max(1e-3), 0.0]),
            uvs: s.vertices.map(|v| [v.uv[0], v.uv[1], 0.0, 0.0]),
            point: [s.point[0], s.point[1], width as f32, height as f32],
            options: [u32::from(s.perspective), u32::from(s.show_axes), 0, 0],
            zoom: glam::Mat4::IDENTITY.to_cols_array_2d(),
        }
    }
}

fn fmt3(v: [f32; 3]) -> String {
    format!("({:.3}, {:.3}, {:.3})", v[0], v[1], v[2])
}

impl Scene for TextureCoordinatesScene {
    texel_render::scene_state!(state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).inspect().code().files().hover().pointer().overlay().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        let (width, height) = target.size();
        let s = &self.state;
        let uniform = self.frame_uniform((width, height));
        gpu.queue.write_buffer(&self.frame, 0, bytemuck::bytes_of(&uniform));
        let plan = plan_for(&gpu.caps, &s.sampler);
        self.texture.prepare(gpu, &mut self.samplers, &self.texture_layout, &plan);
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(SCENE, "pass"), unlit::lab_background());
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        if let Some(textures) = self.texture.bind_group(&plan.native) {
            pass.set_pipeline(&self.triangle);
            pass.set_bind_group(1, textures, &[]);
            pass.draw(0..3, 0..1);
        }
        pass.set_pipeline(&self.markers);
        pass.draw(0..3, 0..1);
    }
}

impl Code for TextureCoordinatesScene {
    fn code_facts(&self) -> Option<CodeFacts> {
        Some(CodeFacts::crate_demo(self.texture.texture().facts(0, 1)))
    }
}

impl OpenFiles for TextureCoordinatesScene {
    fn accepted_files(&self) -> &'static str {
        IMAGE_FILES
    }

    /// A PNG, JPEG or DDS file on the triangle (the probe's CPU samples keep the built-in texture).
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<Opened, RenderError> {
        let (texture, what) = texel_render::texture_file::open_colour(gpu, SCENE, name, bytes)?;
        self.texture.set_texture(texture);
        self.opened = true;
        Ok(what.placed(|text| text.now_triangle))
    }
}

impl Hover for TextureCoordinatesScene {
    fn hover(&self, at: [f32; 2], aspect: f32, _time: f32) -> Vec<(String, String)> {
        let mut probe = self.state.clone();
        probe.point = at;
        let Some(p) = probe.probe(aspect, 1.0, &self.cpu_texture) else { return Vec::new() };
        if !p.inside {
            return Vec::new();
        }
        vec![
            ("barycentric (screen)".to_owned(), fmt3(p.screen_weights)),
            ("weights used".to_owned(), fmt3(p.weights)),
            ("(u, v)".to_owned(), format!("({:.4}, {:.4})", p.uv[0], p.uv[1])),
            (
                "texel".to_owned(),
                format!(
                    "({:.2}, {:.2}) -> ({}, {})",
                    p.texel_coordinate[0], p.texel_coordinate[1], p.texel[0], p.texel[1]
                ),
            ),
        ]
    }
}

impl Pointer for TextureCoordinatesScene {
    fn drag(&mut self, from: [f32; 2], to: [f32; 2], size: [f32; 2], start: bool) -> bool {
        if start {
            self.dragging = self.state.handle_at(from, size[0], size[1], GRAB_RADIUS);
        }
        match self.dragging {
            Some(handle) => {
                self.state.move_handle(handle, to);
                true
            }
            None => false,
        }
    }
}

impl Overlay for TextureCoordinatesScene {
    fn labels(&self, width: u32, height: u32) -> Vec<Label> {
        let _ = (width, height);
        self.state
            .vertices
            .iter()
            .enumerate()
            .map(|(i, v)| Label {
                at: [v.position[0], (v.position[1] + 0.04).min(0.98)],
                text: format!("p{i} uv ({:.2}, {:.2}) w {:.1}", v.uv[0], v.uv[1], v.depth),
            })
            .collect()
    }
}

texel_render::inspectable!(TextureCoordinatesScene);
