//! Filtering (the lecture's "Magnification", "Minification" and
//! "Anisotropic Filtering" slides): a long ground plane seen from low down,
//! so the texture is minified more and more towards the horizon, and a
//! close-up of a small 8 x 8 texture magnified in the corner. The coloured-mip
//! texture and the LOD heat map show which mip level each pixel reads.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::registry::SceneEntry;
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache, plan_for};
use crate::scene::{FrameInfo, Scene, SceneOptions, state_from_json, state_to_json};
use crate::target::RenderTarget;
use crate::unlit;
use bytemuck::{Pod, Zeroable};
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lab::{FilteringState, FilteringTexture, checker_chain, coloured_mips, magnification_texture};
use texel_core::mip::{ColorSpace, MipChain};
use wgpu::util::DeviceExt;

/// 256 texels: nine mip levels, enough for the horizon to reach the last ones.
const PLANE_TEXTURE_SIZE: u32 = 256;
/// Half the plane's side in world units: far enough that it meets the far
/// plane's haze of tiny texels well before its edge shows.
const PLANE_HALF_SIDE: f32 = 200.0;
/// The close-up's side as a share of the target's smaller side.
const CLOSE_UP_SHARE: f32 = 0.36;
const CLOSE_UP_MARGIN: f32 = 0.03;

pub const ENTRY: SceneEntry = SceneEntry {
    name: "filtering",
    title: "Filtering",
    summary: "A receding ground plane and a magnified close-up: point, linear and anisotropic filtering, mip levels, LOD bias and clamps",
    create: |gpu| Ok(Box::new(FilteringScene::new(gpu)?)),
    default_state: || state_to_json(&FilteringState::default()),
    shader_source: shader_source,
    golden_states: &[
        ("trilinear", &[]),
        ("point", &["sampler.filter=MIN_MAG_MIP_POINT"]),
        ("bilinear-mip-point", &["sampler.filter=MIN_MAG_LINEAR_MIP_POINT"]),
        ("anisotropic-16", &["sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"]),
        ("coloured-mips", &["texture=coloured_mips"]),
        (
            "coloured-mips-anisotropic",
            &["texture=coloured_mips", "sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"],
        ),
        ("heat-map", &["lod_heat_map=true"]),
        ("bias-2", &["texture=coloured_mips", "sampler.mip_lod_bias=2"]),
        ("max-lod-1", &["texture=coloured_mips", "sampler.max_lod=1"]),
        ("min-lod-3", &["texture=coloured_mips", "sampler.min_lod=3"]),
    ],
    golden_time: 0.0,
};

fn shader_source() -> String {
    crate::shaders::sampled(include_str!("shader.wgsl"))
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
    /// What the plane's binding holds; `None` forces a rebind.
    shown_texture: Option<FilteringTexture>,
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

fn upload(gpu: &GpuContext, label: &str, chain: &MipChain) -> SampledTexture {
    let texture = crate::texture::upload_mip_chain(gpu, label, chain, ColorSpace::Srgb);
    SampledTexture::new(&texture, label)
}

impl FilteringScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |what: &str| format!("texel_render::filtering::{what}");
        let checker = upload(gpu, &label("checker"), &checker_chain(PLANE_TEXTURE_SIZE)?);
        let coloured = upload(gpu, &label("coloured_mips"), &coloured_mips(PLANE_TEXTURE_SIZE)?);
        let small =
            upload(gpu, &label("magnification"), &MipChain::generate(magnification_texture()?, ColorSpace::Srgb)?);
        let frame_layout = unlit::uniform_layout(gpu, &label("frame_layout"));
        let texture_layout = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(&label("texture_layout")),
            entries: &crate::sampling::layout_entries(0),
        });
        let module = crate::shaders::module(&gpu.device, &label("shader"), &shader_source());
        let layouts = [&frame_layout, &texture_layout];
        let plane_pipeline = unlit::pipeline(gpu, &label("plane_pipeline"), &module, &layouts, "vs_plane", true);
        let close_up_pipeline =
            unlit::pipeline(gpu, &label("close_up_pipeline"), &module, &layouts, "vs_close_up", false);
        let frame = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("frame")),
            contents: bytemuck::bytes_of(&FrameUniform::default()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let frame_bind_group = unlit::uniform_bind_group(gpu, &label("frame_bind_group"), &frame_layout, &frame);
        let plane = SampledBinding::new(gpu, &label("plane_texture"), checker.clone());
        let close_up = SampledBinding::new(gpu, &label("close_up_texture"), small);
        Ok(Self {
            state: FilteringState::default(),
            shown_texture: Some(FilteringTexture::Checker),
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

impl Scene for FilteringScene {
    fn state_json(&self) -> serde_json::Value {
        state_to_json(&self.state)
    }

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        let mut state: FilteringState = state_from_json(state)?;
        state.camera.clamp();
        self.state = state;
        Ok(())
    }

    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        Some(&mut self.state.camera)
    }

    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        Some(&mut self.state.sampler)
    }

    fn options_mut(&mut self) -> Option<SceneOptions<'_>> {
        Some(SceneOptions::Filtering(&mut self.state))
    }

    fn accepted_files(&self) -> Option<&'static str> {
        Some(".png,.jpg,.jpeg,.dds")
    }

    /// A PNG, JPEG or DDS file on the ground plane.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<String, RenderError> {
        let file = crate::texture_file::decode(name, bytes)?;
        let description = file.description.clone();
        let (texture, upload) = file.upload_colour(gpu, &format!("texel_render::filtering::opened::{name}"))?;
        self.opened = Some(texture);
        self.state.texture = FilteringTexture::Opened;
        // Shown afresh even if an opened file was already on the plane.
        self.shown_texture = None;
        Ok(format!("{name} ({description}; {upload}) is now on the ground plane"))
    }

    fn reset(&mut self) {
        self.state = FilteringState::default();
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        if self.shown_texture != Some(self.state.texture) {
            let texture = match self.state.texture {
                FilteringTexture::Checker => self.checker.clone(),
                FilteringTexture::ColouredMips => self.coloured.clone(),
                FilteringTexture::Opened => self.opened.clone().unwrap_or_else(|| self.checker.clone()),
            };
            self.plane.set_texture(texture);
            self.shown_texture = Some(self.state.texture);
        }
        let (width, height) = target.size();
        let (w, h) = (width as f32, height as f32);
        let side = w.min(h) * CLOSE_UP_SHARE;
        let margin = w.min(h) * CLOSE_UP_MARGIN;
        let (x0, y0) = (w - margin - side, h - margin - side);
        let to_clip = |px: f32, py: f32| [px / w * 2.0 - 1.0, 1.0 - py / h * 2.0];
        let [cx0, cy0] = to_clip(x0, y0);
        let [cx1, cy1] = to_clip(x0 + side, y0 + side);
        let uniform = FrameUniform {
            clip_from_world: self.state.camera.clip_from_world(target.aspect()).to_cols_array_2d(),
            plane: [PLANE_HALF_SIDE, self.state.tiling.max(0.0), 0.0, 0.0],
            rect: [cx0, cy0, cx1, cy1],
            options: [u32::from(self.state.lod_heat_map), 0, 0, 0],
        };
        gpu.queue.write_buffer(&self.frame, 0, bytemuck::bytes_of(&uniform));
        let plan = plan_for(&gpu.caps, &self.state.sampler);
        self.plane.prepare(gpu, &mut self.samplers, &self.texture_layout, &plan);
        self.close_up.prepare(gpu, &mut self.samplers, &self.texture_layout, &plan);

        let mut pass = target.begin_clear_pass(encoder, "texel_render::filtering::pass", crate::lit::clear_color());
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        if let Some(textures) = self.plane.bind_group(&plan.native) {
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
