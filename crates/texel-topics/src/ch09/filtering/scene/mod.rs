//! Filtering (the lecture's "Magnification", "Minification" and
//! "Anisotropic Filtering" slides): a long ground plane seen from low down,
//! so the texture is minified more and more towards the horizon, and a
//! close-up of a small 8 x 8 texture magnified in the corner. The coloured-mip
//! texture and the LOD heat map show which mip level each pixel reads.

mod inspect;

use crate::ch09::filtering::{FilteringState, FilteringTexture};
use bytemuck::{Pod, Zeroable};
use texel_core::lab::{checker_chain, coloured_mips, magnification_texture};
use texel_core::lecture::code_path::{CodeFacts, Demo};
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::srv_view::SrvView;
use texel_render::caps::{Code, IMAGE_FILES, OpenFiles};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::gpu;
use texel_render::opened::Opened;
use texel_render::sampling::{SampledBinding, SampledTexture, SamplerCache, plan_for};
use texel_render::scene::{Caps, FlipLimits, FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use texel_render::target::RenderTarget;
use texel_render::unlit;
use wgpu::util::DeviceExt;

/// 256 texels: nine mip levels, enough for the horizon to reach the last ones.
pub(crate) const PLANE_TEXTURE_SIZE: u32 = 256;
/// Half the plane's side in world units: far enough that it meets the far
/// plane's haze of tiny texels well before its edge shows.
const PLANE_HALF_SIDE: f32 = 200.0;
/// The close-up's side as a share of the target's smaller side.
const CLOSE_UP_SHARE: f32 = 0.36;
const CLOSE_UP_MARGIN: f32 = 0.03;
const SCENE: &str = super::ID;
/// States whose pictures depend on how the hardware picks mip levels (the
/// coloured-mip figures exist to show exactly that). lavapipe approximates
/// log2 of the footprint and filters anisotropically its own way; on an
/// NVIDIA H100 filtering-coloured-mips-anisotropic reached mean 0.112 / 99th
/// percentile 0.97 and filtering-bias-2 0.090 / 0.29 against the lavapipe
/// goldens. On a GPU these keep only a loose mean.
const VENDOR_LOD: FlipLimits = FlipLimits { mean: 0.15, p99: 1.0 };

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    create: |gpu| Ok(Box::new(FilteringScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<FilteringState>,
    shader_source,
    demo: Demo::Crate,
    goldens: Goldens::new(&[
        GoldenState::new("trilinear", &[]),
        GoldenState::new("point", &["sampler.filter=MIN_MAG_MIP_POINT"]),
        GoldenState::new("bilinear-mip-point", &["sampler.filter=MIN_MAG_LINEAR_MIP_POINT"]),
        GoldenState::new("anisotropic-16", &["sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"]),
        GoldenState::new("coloured-mips", &["texture=coloured_mips"]).gpu_limits(VENDOR_LOD),
        GoldenState::new(
            "coloured-mips-anisotropic",
            &["texture=coloured_mips", "sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"],
        )
        .gpu_limits(VENDOR_LOD),
        GoldenState::new("heat-map", &["lod_heat_map=true"]),
        GoldenState::new("bias-2", &["texture=coloured_mips", "sampler.mip_lod_bias=2"]).gpu_limits(VENDOR_LOD),
        GoldenState::new("max-lod-1", &["texture=coloured_mips", "sampler.max_lod=1"]).gpu_limits(VENDOR_LOD),
        GoldenState::new("min-lod-3", &["texture=coloured_mips", "sampler.min_lod=3"]).gpu_limits(VENDOR_LOD),
    ]),
};

fn shader_source() -> String {
    texel_render::shaders::sampled(texel_render::wgsl!("ch09/filtering/scene/shader.wgsl"))
}

/// Mirrors `Frame` in shader.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
struct FrameUniform {
    clip_from_world: [[f32; 4]; 4],
    plane: [f32; 4],
    rect: [f32; 4],
    options: [u32; 4],
}
const _: () = assert!(size_of::<FrameUniform>() == 112);

pub struct FilteringScene {
    state: FilteringState,
    /// CPU copies of the textures, for the inspector's reference sampler.
    checker_chain: MipChain,
    coloured_chain: MipChain,
    magnification_chain: MipChain,
    module: wgpu::ShaderModule,
    frame_layout: wgpu::BindGroupLayout,
    inspector: Option<inspect::Inspector>,
    /// What the plane's binding holds (its texture and view); `None` forces a rebind.
    shown_texture: Option<(FilteringTexture, SrvView)>,
    checker: SampledTexture,
    coloured: SampledTexture,
    opened: Option<SampledTexture>,
    plane_pipeline: wgpu::RenderPipeline,
    close_up_pipeline: wgpu::RenderPipeline,
    texture_layout: wgpu::BindGroupLayout,
    frame: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    samplers: SamplerCache,
    plane: SampledBinding,
    close_up: SampledBinding,
}

impl FilteringScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |what: &str| gpu::label(SCENE, what);
        let upload = |what: &str, chain: &MipChain| {
            texel_render::texture::upload_mip_chain(gpu, &label(what), chain, ColorSpace::Srgb)
        };
        let checker_chain = checker_chain(PLANE_TEXTURE_SIZE)?;
        let coloured_chain = coloured_mips(PLANE_TEXTURE_SIZE)?;
        let magnification_chain = MipChain::generate(magnification_texture()?, ColorSpace::Srgb)?;
        let checker = upload("checker", &checker_chain)?;
        let coloured = upload("coloured_mips", &coloured_chain)?;
        let small = upload("magnification", &magnification_chain)?;
        let frame_layout = gpu::bind_group_layout(gpu, SCENE, "frame_layout", &[gpu::uniform_entry(0)]);
        let texture_layout =
            gpu::bind_group_layout(gpu, SCENE, "texture_layout", &texel_render::sampling::layout_entries(0));
        let module = gpu::shader_module(gpu, &label("shader"), &shader_source());
        let layouts = [&frame_layout, &texture_layout];
        let plane_pipeline = unlit::pipeline(gpu, &label("plane_pipeline"), &module, &layouts, "vs_plane", true);
        let close_up_pipeline =
            unlit::pipeline(gpu, &label("close_up_pipeline"), &module, &layouts, "vs_close_up", false);
        let frame = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("frame")),
            contents: bytemuck::bytes_of(&FrameUniform::default()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let frame_bind_group = gpu::buffers_bind_group(gpu, &label("frame_bind_group"), &frame_layout, &[&frame]);
        let plane = SampledBinding::new(gpu, &label("plane_texture"), checker.clone());
        let close_up = SampledBinding::new(gpu, &label("close_up_texture"), small);
        Ok(Self {
            state: FilteringState::default(),
            checker_chain,
            coloured_chain,
            magnification_chain,
            module,
            frame_layout,
            inspector: None,
            shown_texture: Some((FilteringTexture::Checker, SrvView::default())),
            checker,
            coloured,
            opened: None,
            plane_pipeline,
            close_up_pipeline,
            texture_layout,
            frame,
            frame_bind_group,
            samplers: SamplerCache::default(),
            plane,
            close_up,
        })
    }
}

impl FilteringScene {
    /// The plane's texture as the state says, seen through the state's view.
    fn follow_texture(&mut self) {
        let wanted = (self.state.texture, self.state.srv);
        if self.shown_texture == Some(wanted) {
            return;
        }
        let texture = match self.state.texture {
            FilteringTexture::Checker => &self.checker,
            FilteringTexture::ColouredMips => &self.coloured,
            FilteringTexture::Opened => self.opened.as_ref().unwrap_or(&self.checker),
        };
        let texture = if self.state.srv.is_whole() { texture.clone() } else { texture.with_view(&self.state.srv) };
        self.plane.set_texture(texture);
        self.shown_texture = Some(wanted);
    }

    /// The plane's sampling plan (the sampler as seen through the plane's
    /// view, its ResourceMinLODClamp a MinLOD) and the close-up's (the state's sampler).
    fn plans(
        &self,
        gpu: &GpuContext,
    ) -> (texel_core::sampler_plan::SamplerPlan, texel_core::sampler_plan::SamplerPlan) {
        let seen = self.state.srv.sampler_seen(&self.state.sampler);
        (plan_for(&gpu.caps, &seen), plan_for(&gpu.caps, &self.state.sampler))
    }

    /// The frame uniform for a picture of `size`: the camera, the plane, the
    /// close-up's corner rectangle, the heat map switch.
    fn frame_uniform(&self, (width, height): (u32, u32)) -> FrameUniform {
        let (w, h) = (width as f32, height as f32);
        let side = w.min(h) * CLOSE_UP_SHARE;
        let margin = w.min(h) * CLOSE_UP_MARGIN;
        let (x0, y0) = (w - margin - side, h - margin - side);
        let to_clip = |px: f32, py: f32| [px / w * 2.0 - 1.0, 1.0 - py / h * 2.0];
        let [cx0, cy0] = to_clip(x0, y0);
        let [cx1, cy1] = to_clip(x0 + side, y0 + side);
        FrameUniform {
            clip_from_world: self.state.camera.clip_from_world(w / h.max(1.0)).to_cols_array_2d(),
            plane: [PLANE_HALF_SIDE, self.state.tiling.max(0.0), 0.0, 0.0],
            rect: [cx0, cy0, cx1, cy1],
            options: [u32::from(self.state.lod_heat_map), 0, 0, 0],
        }
    }
}

impl Scene for FilteringScene {
    texel_render::scene_state!(state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).inspect().code().files().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        self.follow_texture();
        let uniform = self.frame_uniform(target.size());
        gpu.queue.write_buffer(&self.frame, 0, bytemuck::bytes_of(&uniform));
        let (plane_plan, plan) = self.plans(gpu);
        self.plane.prepare(gpu, &mut self.samplers, &self.texture_layout, &plane_plan);
        self.close_up.prepare(gpu, &mut self.samplers, &self.texture_layout, &plan);

        let mut pass = target.begin_clear_pass(encoder, &gpu::label(SCENE, "pass"), texel_render::lit::clear_color());
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        if let Some(textures) = self.plane.bind_group(&plane_plan.native) {
            pass.set_pipeline(&self.plane_pipeline);
            pass.set_bind_group(1, textures, &[]);
            pass.draw(0..6, 0..1);
        }
        if self.state.close_up
            && let Some(textures) = self.close_up.bind_group(&plan.native)
        {
            pass.set_pipeline(&self.close_up_pipeline);
            pass.set_bind_group(1, textures, &[]);
            pass.draw(0..6, 0..1);
        }
    }
}

impl Code for FilteringScene {
    fn follow_state(&mut self, _gpu: &GpuContext) {
        self.follow_texture();
    }

    /// The ground plane's texture (the close-up's is the second SRV).
    fn code_facts(&self) -> Option<CodeFacts> {
        Some(CodeFacts::crate_demo(self.plane.texture().facts(0, 2)))
    }
}

impl OpenFiles for FilteringScene {
    fn accepted_files(&self) -> &'static str {
        IMAGE_FILES
    }

    /// A PNG, JPEG or DDS file on the ground plane.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<Opened, RenderError> {
        let (texture, what) = texel_render::texture_file::open_colour(gpu, SCENE, name, bytes)?;
        self.opened = Some(texture);
        self.state.texture = FilteringTexture::Opened;
        // Shown afresh even if an opened file was already on the plane.
        self.shown_texture = None;
        Ok(what.placed(|text| text.now_ground_plane))
    }
}

texel_render::inspectable!(FilteringScene);
