//! DDS viewer (the lecture's "DDS Overview" and "Loading DDS Files"): open a
//! .dds file, read its header table, and look at any mip level, array layer,
//! cube face (or all six unfolded) and volume slice texel by texel, with
//! channel toggles, exposure for HDR formats and a texel grid.

use crate::ch09::dds_viewer::{DdsViewState, view_image};
use bytemuck::{Pod, Zeroable};
use texel_core::dds::{
    CUBE_FACE_NAMES, DdsFile, DdsInfo, DdsLimits, EncodeFormat, EncodeOptions, encode_dds, mip_dimension,
};
use texel_core::lecture::code_path::{CodeFacts, Demo};
use texel_core::words::dds_text::{self, DdsText};
use texel_core::words::template::fill;
use texel_render::caps::{Code, FitState, OpenFiles, Options};
use texel_render::context::GpuContext;
use texel_render::dds_upload::UploadPath;
use texel_render::error::{FileError, RenderError};
use texel_render::gpu;
use texel_render::opened::{FileFacts, Now, Opened, OpenedFile};
use texel_render::scene::{Caps, FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use texel_render::target::RenderTarget;
use texel_render::unlit;
use wgpu::util::DeviceExt;

/// The file shown before any is opened: the Crate's texture as the book
/// ships it, BC1 with a full mip chain (made in code, not downloaded).
const SAMPLE_FILE: &str = "wood_crate.dds";
const SAMPLE_SIZE: u32 = 256;
const SCENE: &str = super::ID;

pub const ENTRY: SceneEntry = SceneEntry {
    name: SCENE,
    create: |gpu| Ok(Box::new(DdsViewerScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<DdsViewState>,
    shader_source,
    demo: Demo::Crate,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("mip-3-zoom-8-grid", &["mip=3", "zoom=8"]),
        GoldenState::new("alpha-only", &["channels=[false,false,false,true]"]),
        GoldenState::new("red-only", &["channels=[true,false,false,false]"]),
    ]),
};

/// The complete WGSL the viewer compiles.
pub fn shader_source() -> String {
    texel_render::wgsl!("ch09/dds_viewer/scene/shader.wgsl").to_owned()
}

/// What the panel reads and edits: the view state and what the panel shows
/// of the open file. Its strings are English (as the CLI words them); the
/// scene hands the panel [`DdsViewerOptions`], whose facts the panel words
/// in the UI's language.
pub struct DdsViewerFacet {
    pub state: DdsViewState,
    pub name: String,
    pub info: DdsInfo,
    /// What the picture shows, in English ([`DdsViewerFacet::showing_in`]
    /// words it in any language).
    pub showing: String,
    /// The last file that could not be opened or shown, and why, in
    /// English ([`DdsViewerOptions::trouble`] words it in any language).
    pub error: Option<String>,
    /// How this device uploads the file when a scene binds it ("BC7_UNORM
    /// uploaded natively", or why it is decoded on the CPU), in English
    /// ([`UploadNote::text`] words it in any language).
    pub upload: String,
    /// The wgpu format that upload lands in.
    pub gpu_format: wgpu::TextureFormat,
}

impl DdsViewerFacet {
    /// What the picture shows ("mip 3 (32 x 32), face +X"), in the words of
    /// `text` (the UI language's [`DdsText`]).
    pub fn showing_in(&self, text: &DdsText) -> String {
        let (info, state) = (&self.info, &self.state);
        let [w, h, d] = [info.width, info.height, info.depth].map(|side| mip_dimension(side, state.mip));
        let size = if info.is_volume { format!("{w} x {h} x {d}") } else { format!("{w} x {h}") };
        let mut shown = fill(text.showing_mip, &[&state.mip, &size]);
        if info.is_volume {
            shown.push_str(&fill(text.showing_slice, &[&state.slice]));
        }
        if info.array_size > 1 {
            shown.push_str(&fill(text.showing_layer, &[&state.layer]));
        }
        if info.is_cube {
            if state.cube_cross {
                shown.push_str(text.showing_all_faces);
            } else {
                let face = CUBE_FACE_NAMES.get(state.face as usize).unwrap_or(&"?");
                shown.push_str(&fill(text.showing_face, &[face]));
            }
        }
        shown
    }
}

/// How the open file reaches the GPU when a scene binds it, as data, so the
/// panel can word it in the UI's language ([`UploadNote::text`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UploadNote {
    /// The path [`texel_render::dds_upload::choose_path`] takes for a file of `source_format`.
    Path { source_format: String, path: UploadPath },
    /// Larger than this device's largest texture side.
    TooLarge { width: u32, height: u32, max: u32 },
}

impl UploadNote {
    /// One line for the header table, in the words of `text`: "BC7_UNORM
    /// uploaded natively", or what the CPU decodes it to and why.
    pub fn text(&self, text: &DdsText) -> String {
        match self {
            UploadNote::Path { source_format, path } => path.describe_in(source_format, text),
            UploadNote::TooLarge { width, height, max } => fill(text.not_uploadable, &[width, height, max]),
        }
    }
}

/// What the scene's `options_mut` hands the DDS viewer's panel: the facet,
/// and the facts the panel words in the UI's language (a panel test may
/// hand it a bare [`DdsViewerFacet`] instead, whose English strings it
/// then shows as they are).
pub struct DdsViewerOptions {
    pub facet: DdsViewerFacet,
    /// How this device uploads the open file.
    pub upload: UploadNote,
    /// The open file is the viewer's generated sample, not one the user opened.
    pub generated: bool,
    /// Why the last file could not be opened or shown, as the facts the
    /// panel words in the UI's language (`RenderError::message`).
    pub trouble: Option<RenderError>,
}

impl DdsViewerOptions {
    /// The open file's name, in the words of `text` for the generated sample.
    pub fn name_in(&self, text: &DdsText) -> String {
        if !self.generated {
            return self.facet.name.clone();
        }
        let info = &self.facet.info;
        fill(text.generated_sample, &[&SAMPLE_FILE, &info.width, &info.height, &info.mip_levels])
    }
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
fn upload_path(gpu: &GpuContext, file: &DdsFile) -> (UploadNote, wgpu::TextureFormat) {
    let path = texel_render::dds_upload::choose_path(gpu, file, &texel_render::dds_upload::UploadOptions::default());
    let max = gpu.caps.max_texture_side;
    let format = path.format();
    let note = if file.width() > max || file.height() > max {
        UploadNote::TooLarge { width: file.width(), height: file.height(), max }
    } else {
        UploadNote::Path { source_format: file.format_name().to_owned(), path }
    };
    (note, format)
}

/// The decoded picture on the GPU and the state it was made from.
struct Shown {
    key: (u32, u32, u32, u32, u32, bool, u64),
    size: [u32; 2],
    bind_group: wgpu::BindGroup,
}

pub struct DdsViewerScene {
    /// The view state and the open file's description, as the panel gets them.
    options: DdsViewerOptions,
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

impl DdsViewerOptions {
    /// The options for `file`: the facet's strings in English, the facts for the panel's words.
    fn new(gpu: &GpuContext, name: &str, file: &DdsFile, state: DdsViewState, generated: bool) -> Self {
        let (upload, gpu_format) = upload_path(gpu, file);
        let english = &dds_text::EN;
        let mut facet = DdsViewerFacet {
            state,
            name: name.to_owned(),
            info: file.info(),
            showing: String::new(),
            error: None,
            upload: upload.text(english),
            gpu_format,
        };
        facet.showing = facet.showing_in(english);
        let mut options = Self { facet, upload, generated, trouble: None };
        if generated {
            options.facet.name = options.name_in(english);
        }
        options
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
            options: DdsViewerOptions::new(gpu, SAMPLE_FILE, &file, DdsViewState::default(), true),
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
        self.options.facet.state.clamp_to(&self.file);
        let s = &self.options.facet.state;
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
    texel_render::scene_state!(options.facet.state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).code().files().options().fit().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        _frame: FrameInfo,
    ) {
        self.follow_file(gpu);
        let Some(shown) = &self.shown else { return };
        let (width, height) = target.size();
        let [w, h] = shown.size.map(|v| v as f32);
        let zoom = if self.options.facet.state.zoom > 0.0 {
            self.options.facet.state.zoom
        } else {
            (width as f32 / w).min(height as f32 / h) * 0.95
        };
        let centre = if self.options.facet.state.zoom > 0.0 {
            [self.options.facet.state.centre[0] * w, self.options.facet.state.centre[1] * h]
        } else {
            [w / 2.0, h / 2.0]
        };
        let uniform = ViewUniform {
            sizes: [w, h, width as f32, height as f32],
            placement: [centre[0], centre[1], zoom.max(1e-3), 0.0],
            channels: self.options.facet.state.channels.map(u32::from),
            options: [u32::from(self.options.facet.state.texel_grid), 0, 0, 0],
        };
        gpu.queue.write_buffer(&self.view, 0, bytemuck::bytes_of(&uniform));
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(SCENE, "pass"), unlit::lab_background());
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &shown.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

impl DdsViewerScene {
    /// The file's surface the state asks for, made ready to show; where it
    /// cannot be, the panel says why and the last good picture stays.
    fn follow_file(&mut self, gpu: &GpuContext) {
        if let Err(err) = self.ensure_shown(gpu) {
            let trouble =
                RenderError::from(FileError::NotShown { name: self.options.facet.name.clone(), why: err.into() });
            self.options.facet.error = Some(trouble.to_string());
            self.options.trouble = Some(trouble);
        }
    }
}

impl Code for DdsViewerScene {
    fn follow_state(&mut self, gpu: &GpuContext) {
        self.follow_file(gpu);
    }

    /// The open file, as the book would load it (the viewer itself shows a CPU decode).
    fn code_facts(&self) -> Option<CodeFacts> {
        use texel_core::lecture::code_path::{SrvDimension, TextureFacts};
        let facet = &self.options.facet;
        let info = &facet.info;
        let state = &facet.state;
        let (dimension, shown_layer) = if info.is_volume {
            (SrvDimension::Texture3D { depth: info.depth }, state.slice)
        } else if info.is_cube && info.array_size > 1 {
            (SrvDimension::TextureCubeArray { cubes: info.array_size }, state.layer)
        } else if info.is_cube {
            (SrvDimension::TextureCube, 0)
        } else if info.array_size > 1 {
            (SrvDimension::Texture2DArray { array_size: info.array_size }, state.layer)
        } else if info.dimension == "1D" {
            (SrvDimension::Texture1D, 0)
        } else {
            (SrvDimension::Texture2D, 0)
        };
        Some(CodeFacts::crate_demo(TextureFacts {
            name: facet.name.split(' ').next().unwrap_or("texture").to_owned(),
            dxgi_format: info.format.to_string(),
            wgpu_format: format!("{:?}", facet.gpu_format),
            width: info.width,
            height: info.height,
            mip_levels: info.mip_levels,
            heap_index: 0,
            heap_size: 1,
            dimension,
            shown_layer,
            view: Default::default(),
        }))
    }
}

impl OpenFiles for DdsViewerScene {
    fn accepted_files(&self) -> &'static str {
        ".dds"
    }

    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<Opened, RenderError> {
        match DdsFile::parse_owned(bytes, &DdsLimits::default()) {
            Ok(file) => {
                let info = file.info();
                let facts = FileFacts::Dds {
                    format: info.format,
                    width: info.width,
                    height: info.height,
                    depth: info.depth,
                    mips: info.mip_levels,
                    array_size: info.array_size,
                };
                let state = DdsViewState {
                    channels: self.options.facet.state.channels,
                    texel_grid: self.options.facet.state.texel_grid,
                    ..DdsViewState::default()
                };
                self.options = DdsViewerOptions::new(gpu, name, &file, state, false);
                self.file = file;
                self.generation += 1;
                Ok(OpenedFile { name: name.to_owned(), facts, upload: None }.now(Now::Viewer))
            }
            Err(error) => {
                let refusal = |error| RenderError::from(FileError::NotOpened { name: name.to_owned(), error });
                self.options.facet.error = Some(refusal(error.clone()).to_string());
                self.options.trouble = Some(refusal(error.clone()));
                Err(refusal(error))
            }
        }
    }
}

impl Options for DdsViewerScene {
    fn options(&mut self) -> &mut dyn std::any::Any {
        self.options.facet.showing = self.options.facet.showing_in(&dds_text::EN);
        &mut self.options
    }
}

impl FitState for DdsViewerScene {
    fn fit_state(&mut self) {
        self.options.facet.state.clamp_to(&self.file);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::words::dds_text::EN;
    use texel_core::words::dds_text_ko::KO;
    use texel_render::dds_upload::CpuReason;

    fn facet(sample: &str, state: DdsViewState) -> DdsViewerFacet {
        let bytes = texel_core::dds::samples::generate(sample).expect("sample");
        let info = DdsFile::parse_owned(bytes, &DdsLimits::default()).expect("parse").info();
        DdsViewerFacet {
            state,
            name: sample.to_owned(),
            info,
            showing: String::new(),
            error: None,
            upload: String::new(),
            gpu_format: wgpu::TextureFormat::Rgba8UnormSrgb,
        }
    }

    #[test]
    fn what_the_picture_shows_in_either_language() {
        let cube =
            facet("sample_cube.dds", DdsViewState { mip: 2, face: 4, cube_cross: false, ..DdsViewState::default() });
        assert_eq!(cube.showing_in(&EN), "mip 2 (32 x 32), face +Z");
        assert_eq!(cube.showing_in(&KO), "밉 2 (32 x 32), 면 +Z");
        let cross = facet("sample_cube.dds", DdsViewState { cube_cross: true, ..DdsViewState::default() });
        assert_eq!(cross.showing_in(&EN), "mip 0 (128 x 128), all faces");
        let volume = facet("sample_volume.dds", DdsViewState { mip: 1, slice: 3, ..DdsViewState::default() });
        assert_eq!(volume.showing_in(&EN), "mip 1 (32 x 32 x 4), slice 3");
        assert_eq!(volume.showing_in(&KO), "밉 1 (32 x 32 x 4), 깊이 슬라이스 3");
        let array = facet("sample_array.dds", DdsViewState { layer: 2, ..DdsViewState::default() });
        assert_eq!(array.showing_in(&EN), "mip 0 (128 x 128), layer 2");
    }

    #[test]
    fn the_upload_is_worded_from_its_path() {
        let native = UploadNote::Path {
            source_format: "BC7_UNORM_SRGB".to_owned(),
            path: UploadPath::NativeBc { format: wgpu::TextureFormat::Bc7RgbaUnormSrgb },
        };
        assert_eq!(native.text(&EN), "BC7_UNORM_SRGB uploaded natively");
        assert_eq!(native.text(&KO), "BC7_UNORM_SRGB: 저장된 그대로 업로드합니다");
        let decoded = UploadNote::Path {
            source_format: "BC1_UNORM".to_owned(),
            path: UploadPath::CpuDecoded {
                format: wgpu::TextureFormat::Rgba8Unorm,
                reason: CpuReason::NotBlockAligned { width: 6, height: 5 },
            },
        };
        let expected = "BC1_UNORM decoded on the CPU to RGBA8 because level 0 is 6 x 5, and WebGPU uploads BC data \
                        only when both sides are multiples of 4";
        assert_eq!(decoded.text(&EN), expected);
        // The same words as the upload module's own English line.
        let UploadNote::Path { path, .. } = &decoded else { unreachable!() };
        assert_eq!(path.describe("BC1_UNORM"), expected);
        assert!(
            decoded
                .text(&KO)
                .starts_with("BC1_UNORM: CPU에서 RGBA8 포맷으로 디코딩해 업로드합니다. 밉 수준 0의 크기가 6 x 5")
        );
        let reasons = [
            CpuReason::Forced,
            CpuReason::NoBcSupport,
            CpuReason::NoBcVolumes,
            CpuReason::NoBgraOnGl,
            CpuReason::Float32NotFilterable,
            CpuReason::NoNativeFormat { format: "B5G6R5_UNORM".to_owned() },
        ];
        for reason in reasons {
            assert_eq!(reason.text_in(&EN), reason.text(), "{reason:?}");
            assert_ne!(reason.text_in(&KO), reason.text(), "{reason:?}");
        }
        let large = UploadNote::TooLarge { width: 16384, height: 8, max: 8192 };
        assert_eq!(large.text(&EN), "not uploadable here: 16384 x 8 is over this device's 8192 texels a side");
    }
}
