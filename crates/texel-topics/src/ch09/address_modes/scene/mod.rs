//! Address modes (the lecture's "Address Modes" slides, the book's figures
//! 9.11-9.14): a quad whose texture coordinates span [-1, 2] by default, so
//! the texture and its eight neighbours show what WRAP, MIRROR, CLAMP,
//! BORDER and MIRROR_ONCE do outside [0, 1]; or all five side by side.

mod inspect;

use crate::ch09::address_modes::{AddressLayout, AddressModesState, FIVE_UP};
use bytemuck::{Pod, Zeroable};
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lab::address_texture;
use texel_core::lecture::code_path::{CodeFacts, Demo};
use texel_core::mip::{ColorSpace, MipChain};
use texel_render::caps::{Code, IMAGE_FILES, OpenFiles, Overlay};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::opened::Opened;
use texel_render::sampling::{SampledBinding, SamplerCache, plan_for};
use texel_render::scene::{Caps, FlipLimits, FrameInfo, GoldenState, Goldens, Label, Scene, SceneEntry};
use texel_render::target::RenderTarget;
use texel_render::unlit;
use wgpu::util::DeviceExt;

/// 64 texels: the letter and frame stay readable with point filtering while
/// single texels are visible on a slide.
const TEXTURE_SIZE: u32 = 64;
/// Share of the target the quads fill (the rest is margin for the labels).
const FILL: f32 = 0.9;
const FIVE_UP_LABEL_GAP: f32 = 0.06;
const SCENE: &str = super::ID;
/// Point-sampled, magnified texture edges: a GPU rasterises texel edges a
/// pixel apart from lavapipe, which the 99th percentile sees (NVIDIA H100:
/// up to 0.40 on address-modes-border, mean <= 0.025).
const POINT_EDGES_GPU_LIMITS: FlipLimits = FlipLimits { mean: 0.035, p99: 0.5 };

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    create: |gpu| Ok(Box::new(AddressModesScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<AddressModesState>,
    shader_source,
    demo: Demo::Crate,
    goldens: Goldens::new(&[
        GoldenState::new("wrap", &[]),
        GoldenState::new("mirror", &["sampler.address_u=mirror", "sampler.address_v=mirror"]),
        GoldenState::new("clamp", &["sampler.address_u=clamp", "sampler.address_v=clamp"]),
        GoldenState::new("border", &["sampler.address_u=border", "sampler.address_v=border"]),
        GoldenState::new("mirror-once", &["sampler.address_u=mirror_once", "sampler.address_v=mirror_once"]),
        GoldenState::new("wrap-u-clamp-v-linear", &["sampler.address_v=clamp", "sampler.filter=MIN_MAG_MIP_LINEAR"]),
        GoldenState::new("five-up", &["layout=five_up"]),
        GoldenState::new(
            "border-custom-linear",
            &[
                "sampler.address_u=border",
                "sampler.address_v=border",
                "sampler.border_color=[1,0.5,0,0.5]",
                "sampler.filter=MIN_MAG_MIP_LINEAR",
            ],
        ),
    ])
    .gpu_limits(POINT_EDGES_GPU_LIMITS),
};

fn shader_source() -> String {
    texel_render::shaders::sampled(texel_render::wgsl!("ch09/address_modes/scene/shader.wgsl"))
}

/// Mirrors `Panel` in shader.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
struct PanelUniform {
    rect: [f32; 4],
    uv_range: [f32; 4],
    options: [u32; 4],
}
const _: () = assert!(size_of::<PanelUniform>() == 48);

struct Panel {
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    texture: SampledBinding,
}

pub struct AddressModesScene {
    state: AddressModesState,
    pipeline: wgpu::RenderPipeline,
    module: wgpu::ShaderModule,
    panel_layout: wgpu::BindGroupLayout,
    /// The letter texture on the CPU, for the inspector's reference sampler
    /// (`None` once a file the user opened is on the quads).
    cpu_chain: Option<MipChain>,
    inspector: Option<inspect::Inspector>,
    texture_layout: wgpu::BindGroupLayout,
    samplers: SamplerCache,
    /// One per quad of the five-up view; the single view uses the first.
    panels: Vec<Panel>,
}

/// The quads' rectangles in pixels: (x, y, side), top-left corners.
fn layout(state: &AddressModesState, width: u32, height: u32) -> Vec<[f32; 3]> {
    let (w, h) = (width as f32, height as f32);
    match state.layout {
        AddressLayout::Single => {
            let side = w.min(h) * FILL;
            vec![[(w - side) / 2.0, (h - side) / 2.0, side]]
        }
        AddressLayout::FiveUp => {
            let count = FIVE_UP.len() as f32;
            let side = (w / count * FILL).min(h * (FILL - FIVE_UP_LABEL_GAP));
            let gap = (w - side * count) / (count + 1.0);
            (0..FIVE_UP.len()).map(|i| [gap + i as f32 * (side + gap), (h - side) / 2.0, side]).collect()
        }
    }
}

impl AddressModesScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |what: &str| gpu::label(SCENE, what);
        let chain = MipChain::generate(address_texture(TEXTURE_SIZE)?, ColorSpace::Srgb)?;
        let texture = texel_render::texture::upload_mip_chain(gpu, &label("texture"), &chain, ColorSpace::Srgb)?;
        let panel_layout = gpu::bind_group_layout(gpu, SCENE, "panel_layout", &[gpu::uniform_entry(0)]);
        let texture_layout =
            gpu::bind_group_layout(gpu, SCENE, "texture_layout", &texel_render::sampling::layout_entries(0));
        let module = gpu::shader_module(gpu, &label("shader"), &shader_source());
        let pipeline =
            unlit::pipeline(gpu, &label("pipeline"), &module, &[&panel_layout, &texture_layout], "vs_main", false);
        let panels = (0..FIVE_UP.len())
            .map(|i| {
                let uniform = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(&label(&format!("panel{i}"))),
                    contents: bytemuck::bytes_of(&PanelUniform::default()),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                });
                let bind_group =
                    gpu::buffers_bind_group(gpu, &label(&format!("panel{i}_bind_group")), &panel_layout, &[&uniform]);
                let texture = SampledBinding::new(gpu, &label(&format!("panel{i}_texture")), texture.clone());
                Panel { uniform, bind_group, texture }
            })
            .collect();
        Ok(Self {
            state: AddressModesState::default(),
            pipeline,
            module,
            panel_layout,
            cpu_chain: Some(chain),
            inspector: None,
            texture_layout,
            samplers: SamplerCache::default(),
            panels,
        })
    }

    /// Each quad's uniform for a picture of `size`: its rectangle in clip
    /// space, the uv range, the outline switch.
    fn panel_uniforms(&self, (width, height): (u32, u32)) -> Vec<PanelUniform> {
        let (w, h) = (width as f32, height as f32);
        let [u0, v0] = self.state.uv_min;
        let [u1, v1] = self.state.uv_max;
        layout(&self.state, width, height)
            .iter()
            .map(|[x, y, side]| {
                let to_clip = |px: f32, py: f32| [px / w * 2.0 - 1.0, 1.0 - py / h * 2.0];
                let [x0, y0] = to_clip(*x, *y);
                let [x1, y1] = to_clip(x + side, y + side);
                PanelUniform {
                    rect: [x0, y0, x1, y1],
                    uv_range: [u0, v0, u1, v1],
                    options: [u32::from(self.state.outline_unit_square), 0, 0, 0],
                }
            })
            .collect()
    }

    /// The sampler each quad uses: the state's, or with both axes set to the
    /// quad's mode in the five-up view.
    fn panel_samplers(&self) -> Vec<SamplerDesc> {
        match self.state.layout {
            AddressLayout::Single => vec![self.state.sampler],
            AddressLayout::FiveUp => FIVE_UP
                .iter()
                .map(|&mode| SamplerDesc { address_u: mode, address_v: mode, ..self.state.sampler })
                .collect(),
        }
    }
}

impl Scene for AddressModesScene {
    texel_render::scene_state!(state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).inspect().code().files().overlay().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        let uniforms = self.panel_uniforms(target.size());
        let samplers = self.panel_samplers();
        for ((panel, uniform), desc) in self.panels.iter_mut().zip(&uniforms).zip(&samplers) {
            gpu.queue.write_buffer(&panel.uniform, 0, bytemuck::bytes_of(uniform));
            panel.texture.prepare(gpu, &mut self.samplers, &self.texture_layout, &plan_for(&gpu.caps, desc));
        }
        let plans: Vec<_> = samplers.iter().map(|desc| plan_for(&gpu.caps, desc).native).collect();
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(SCENE, "pass"), unlit::lab_background());
        pass.set_pipeline(&self.pipeline);
        for (panel, native) in self.panels.iter().zip(&plans) {
            let Some(textures) = panel.texture.bind_group(native) else {
                continue;
            };
            pass.set_bind_group(0, &panel.bind_group, &[]);
            pass.set_bind_group(1, textures, &[]);
            pass.draw(0..6, 0..1);
        }
    }
}

impl Code for AddressModesScene {
    fn code_facts(&self) -> Option<CodeFacts> {
        (self.panels.first().map(|panel| panel.texture.texture().facts(0, 1))).map(CodeFacts::crate_demo)
    }
}

impl OpenFiles for AddressModesScene {
    fn accepted_files(&self) -> &'static str {
        IMAGE_FILES
    }

    /// A PNG, JPEG or DDS file replaces the letter texture on every quad.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<Opened, RenderError> {
        let (texture, what) = texel_render::texture_file::open_colour(gpu, SCENE, name, bytes)?;
        for panel in &mut self.panels {
            panel.texture.set_texture(texture.clone());
        }
        self.cpu_chain = None;
        Ok(what.placed(|text| text.now_quads))
    }
}

impl Overlay for AddressModesScene {
    fn labels(&self, width: u32, height: u32) -> Vec<Label> {
        if self.state.layout != AddressLayout::FiveUp {
            return Vec::new();
        }
        layout(&self.state, width, height)
            .iter()
            .zip(FIVE_UP)
            .map(|([x, y, side], mode)| Label {
                at: [(x + side / 2.0) / width as f32, (y + side) / height as f32 + FIVE_UP_LABEL_GAP / 2.0],
                text: mode.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_").to_owned(),
            })
            .collect()
    }
}

texel_render::inspectable!(AddressModesScene);
