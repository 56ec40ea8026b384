//! DDS viewer (the lecture's "DDS Overview" and "Loading DDS Files"): open a
//! .dds file, read its header table, and look at any mip level, array layer,
//! cube face (or all six unfolded) and volume slice texel by texel, with
//! channel toggles, exposure for HDR formats and a texel grid.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::gpu;
use crate::scene::{FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use crate::target::RenderTarget;
use crate::unlit;
use bytemuck::{Pod, Zeroable};
use texel_core::dds::{DdsFile, DdsInfo, DdsLimits, EncodeFormat, EncodeOptions, encode_dds};
use texel_core::scenes::AnyState;
use texel_core::scenes::dds_viewer::{DdsViewState, view_image};
use wgpu::util::DeviceExt;

/// The file shown before any is opened: the Crate's texture as the book
/// ships it, BC1 with a full mip chain (made in code, not downloaded).
const SAMPLE_NAME: &str = "wood_crate.dds (generated: BC1 sRGB, 256 x 256, 9 mips)";
const SAMPLE_SIZE: u32 = 256;
const SCENE: &str = "dds-viewer";

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    title: "DDS viewer",
    summary: "Open a DDS file: its header, every mip level, array layer, cube face and volume slice, texel by texel",
    create: |gpu| Ok(Box::new(DdsViewerScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<DdsViewState>,
    shader_source,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("mip-3-zoom-8-grid", &["mip=3", "zoom=8"]),
        GoldenState::new("alpha-only", &["channels=[false,false,false,true]"]),
        GoldenState::new("red-only", &["channels=[true,false,false,false]"]),
    ]),
};

/// The complete WGSL the viewer compiles.
pub fn shader_source() -> String {
    include_str!("shader.wgsl").to_owned()
}

/// What the panel reads and edits: the view state and what the panel shows
/// of the open file.
pub struct DdsViewerFacet {
    pub state: DdsViewState,
    pub name: String,
    pub info: DdsInfo,
    /// What the picture shows, in words.
    pub showing: String,
    /// The last file that could not be opened or shown, and why.
    pub error: Option<String>,
    /// How this device uploads the file when a scene binds it ("BC7_UNORM
    /// uploaded natively", or why it is decoded on the CPU).
    pub upload: String,
    /// The wgpu format that upload lands in.
    pub gpu_format: wgpu::TextureFormat,
}

/// Mirrors `View` in shader.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
struct ViewUniform {
    sizes: [f32; 4],
    placement: [f32; 4],
    channels: [u32; 4],
    options: [u32; 4],
}
const _: () = assert!(size_of::<ViewUniform>() == 64);

/// The path this device takes when a scene binds the file, and the wgpu
/// format it lands in, without uploading it (the viewer itself shows the CPU
/// decode, texel by texel).
fn upload_path(gpu: &GpuContext, file: &DdsFile) -> (String, wgpu::TextureFormat) {
    let path = crate::dds_upload::choose_path(gpu, file, &crate::dds_upload::UploadOptions::default());
    let max = gpu.caps.max_texture_side;
    let text = if file.width() > max || file.height() > max {
        format!("not uploadable here: {} x {} is over this device's {max} texels a side", file.width(), file.height())
    } else {
        path.describe(file.format_name())
    };
    (text, path.format())
}

/// The decoded picture on the GPU and the state it was made from.
struct Shown {
    key: (u32, u32, u32, u32, u32, bool, u64),
    size: [u32; 2],
    bind_group: wgpu::BindGroup,
}

pub struct DdsViewerScene {
    /// The view state and the open file's description.
    facet: DdsViewerFacet,
    file: DdsFile,
    /// Counts opened files, so a new file with the same indices redraws.
    generation: u64,
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    view: wgpu::Buffer,
    shown: Option<Shown>,
}

fn sample_file() -> Result<DdsFile, RenderError> {
    let image = texel_core::procedural::wood_crate(SAMPLE_SIZE)?;
    let options = EncodeOptions { format: EncodeFormat::Bc1, srgb: true, mips: true, ..EncodeOptions::default() };
    let bytes = encode_dds(&[image], &options)?;
    Ok(DdsFile::parse_owned(bytes, &DdsLimits::default())?)
}

impl DdsViewerFacet {
    fn new(gpu: &GpuContext, name: &str, file: &DdsFile, state: DdsViewState) -> Self {
        let showing = state.describe(file);
        let (upload, gpu_format) = upload_path(gpu, file);
        Self { state, name: name.to_owned(), info: file.info(), showing, error: None, upload, gpu_format }
    }
}

impl DdsViewerScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let label = |what: &str| gpu::label(SCENE, what);
        let layout = gpu::bind_group_layout(
            gpu,
            SCENE,
            "layout",
            &[gpu::uniform_entry_sized(0, wgpu::ShaderStages::FRAGMENT, None), gpu::texture_entry(1, false)],
        );
        let module = gpu::shader_module(gpu, &label("shader"), &shader_source());
        let pipeline = unlit::pipeline(gpu, &label("pipeline"), &module, &[&layout], "vs_main", false);
        let view = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&label("view")),
            contents: bytemuck::bytes_of(&ViewUniform::default()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let file = sample_file()?;
        Ok(Self {
            facet: DdsViewerFacet::new(gpu, SAMPLE_NAME, &file, DdsViewState::default()),
            file,
            generation: 0,
            pipeline,
            layout,
            view,
            shown: None,
        })
    }

    /// Decodes and uploads the picture when what it shows changed.
    fn ensure_shown(&mut self, gpu: &GpuContext) -> Result<(), RenderError> {
        self.facet.state.clamp_to(&self.file);
        let s = &self.facet.state;
        let key = (s.mip, s.layer, s.face, s.slice, s.exposure.to_bits(), s.cube_cross, self.generation);
        if self.shown.as_ref().is_some_and(|shown| shown.key == key) {
            return Ok(());
        }
        let image = view_image(&self.file, s)?;
        let max = gpu.caps.max_texture_side;
        if image.width > max || image.height > max {
            return Err(RenderError::TargetTooLarge { width: image.width, height: image.height, max });
        }
        let texture = gpu.device.create_texture_with_data(
            &gpu.queue,
            &wgpu::TextureDescriptor {
                label: Some(&gpu::label(SCENE, "image")),
                size: wgpu::Extent3d { width: image.width, height: image.height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                // Display-ready bytes, decoded to linear in the shader.
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &image.pixels,
        );
        let texture_view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&gpu::label(SCENE, "bind_group")),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: self.view.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::TextureView(&texture_view) },
            ],
        });
        self.shown = Some(Shown { key, size: [image.width, image.height], bind_group });
        Ok(())
    }
}

impl Scene for DdsViewerScene {
    crate::scene_state!(facet.state);

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        self.facet.state.set_json(state)?;
        self.facet.state.clamp_to(&self.file);
        Ok(())
    }

    /// The open file, as the book would load it (the viewer itself shows a CPU decode).
    fn texture_facts(&self) -> Option<texel_core::lecture::code_path::TextureFacts> {
        let info = &self.facet.info;
        Some(texel_core::lecture::code_path::TextureFacts {
            name: self.facet.name.split(' ').next().unwrap_or("texture").to_owned(),
            dxgi_format: info.format.to_string(),
            wgpu_format: format!("{:?}", self.facet.gpu_format),
            width: info.width,
            height: info.height,
            mip_levels: info.mip_levels,
            heap_index: 0,
            heap_size: 1,
        })
    }

    fn options_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        self.facet.showing = self.facet.state.describe(&self.file);
        Some(&mut self.facet)
    }

    fn accepted_files(&self) -> Option<&'static str> {
        Some(".dds")
    }

    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<String, RenderError> {
        match DdsFile::parse_owned(bytes, &DdsLimits::default()) {
            Ok(file) => {
                let info = file.info();
                let summary = format!(
                    "opened {name}: {} {} x {} x {}, {} mips, {} layer(s)",
                    info.format, info.width, info.height, info.depth, info.mip_levels, info.array_size
                );
                let state = DdsViewState {
                    channels: self.facet.state.channels,
                    texel_grid: self.facet.state.texel_grid,
                    ..DdsViewState::default()
                };
                self.facet = DdsViewerFacet::new(gpu, name, &file, state);
                self.file = file;
                self.generation += 1;
                Ok(summary)
            }
            Err(err) => {
                let message = format!("{name} could not be opened: {err}");
                self.facet.error = Some(message.clone());
                Err(RenderError::FileNotAccepted(message))
            }
        }
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        if let Err(err) = self.ensure_shown(gpu) {
            // Shown in the panel; the last good picture stays.
            self.facet.error = Some(format!("{} could not be shown: {err}", self.facet.name));
        }
        let Some(shown) = &self.shown else { return };
        let (width, height) = target.size();
        let [w, h] = shown.size.map(|v| v as f32);
        let zoom = if self.facet.state.zoom > 0.0 {
            self.facet.state.zoom
        } else {
            (width as f32 / w).min(height as f32 / h) * 0.95
        };
        let centre = if self.facet.state.zoom > 0.0 {
            [self.facet.state.centre[0] * w, self.facet.state.centre[1] * h]
        } else {
            [w / 2.0, h / 2.0]
        };
        let uniform = ViewUniform {
            sizes: [w, h, width as f32, height as f32],
            placement: [centre[0], centre[1], zoom.max(1e-3), 0.0],
            channels: self.facet.state.channels.map(u32::from),
            options: [u32::from(self.facet.state.texel_grid), 0, 0, 0],
        };
        gpu.queue.write_buffer(&self.view, 0, bytemuck::bytes_of(&uniform));
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(SCENE, "pass"), unlit::lab_background());
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &shown.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
