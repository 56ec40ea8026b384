//! Uploading a parsed DDS file to the GPU, the way the lecture's "Loading
//! DDS Files" slide does it in D3D12: block-compressed data goes to the GPU
//! as it is stored whenever the device and WebGPU's size rules allow, and
//! only otherwise is it decoded on the CPU. The path taken is recorded in
//! [`UploadedDds::path`] so the UI can say what happened and why.
//!
//! Layout on the GPU:
//! - 2D textures and arrays: a 2D texture with `array_size` layers.
//! - Cube maps (and cube map arrays): a 2D texture of `6 * cubes` layers in
//!   D3D face order (+X, -X, +Y, -Y, +Z, -Z), which is the order WebGPU's
//!   cube views read, so `Cube` / `CubeArray` views work on it directly.
//! - Volumes: a 3D texture, each mip with its own (halving) depth.
//! - 1D textures: a 2D texture one texel tall (WebGPU's 1D textures cannot
//!   have mips).
//!
//! Every texture this module creates can be sampled with a filtering sampler
//! (which is why RGBA32F goes through RGBA16F on devices without
//! `FLOAT32_FILTERABLE`), so any scene can bind it without a special layout.

use crate::context::GpuContext;
use texel_core::dds::{BcFormat, DdsError, DdsFile, DecodedPixels, DxgiFormat, TextureKind};
use texel_core::words::dds_text::{self, DdsText};
use texel_core::words::template::fill;

/// Why a DDS file could not be put on the GPU: a
/// [`RenderError`](crate::error::RenderError) (which words it in any
/// language) by `From`, and `Display` its English (both in `crate::opened`).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum DdsUploadError {
    TooLarge { width: u32, height: u32, depth: String, max: u32 },
    TooManyLayers { layers: u32, max: u32 },
    NoBlockLayout { format: String },
    Dds(DdsError),
}

impl From<DdsError> for DdsUploadError {
    fn from(error: DdsError) -> Self {
        DdsUploadError::Dds(error)
    }
}

impl std::error::Error for DdsUploadError {}

/// Why the CPU decoded a file instead of uploading it as stored.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CpuReason {
    /// The caller asked for it (tests, and the viewer's "compare with CPU decode").
    Forced,
    /// The device lacks `TEXTURE_COMPRESSION_BC` (most phones, some WebGL2).
    NoBcSupport,
    /// WebGPU needs level 0 of a BC texture to be whole 4 x 4 blocks.
    NotBlockAligned { width: u32, height: u32 },
    /// BC in a 3D texture needs `TEXTURE_COMPRESSION_BC_SLICED_3D`.
    NoBcVolumes,
    /// OpenGL ES / WebGL2 cannot take BGRA texel data.
    NoBgraOnGl,
    /// RGBA32F is not filterable without `FLOAT32_FILTERABLE`.
    Float32NotFilterable,
    /// wgpu has no format with these texels (565, 4444, luminance, RXGB, ...).
    NoNativeFormat { format: String },
}

impl CpuReason {
    /// The "because ..." half of [`UploadedDds::describe`], in English.
    pub fn text(&self) -> String {
        self.text_in(&dds_text::EN)
    }

    /// The "because ..." half of [`UploadPath::describe_in`], in the words
    /// of `text` (the UI language's [`DdsText`]).
    pub fn text_in(&self, text: &DdsText) -> String {
        match self {
            CpuReason::Forced => text.reason_forced.to_owned(),
            CpuReason::NoBcSupport => text.reason_no_bc.to_owned(),
            CpuReason::NotBlockAligned { width, height } => fill(text.reason_not_block_aligned, &[width, height]),
            CpuReason::NoBcVolumes => text.reason_no_bc_volumes.to_owned(),
            CpuReason::NoBgraOnGl => text.reason_no_bgra_on_gl.to_owned(),
            CpuReason::Float32NotFilterable => text.reason_float32_not_filterable.to_owned(),
            CpuReason::NoNativeFormat { format } => fill(text.reason_no_native_format, &[format]),
        }
    }
}

/// Which way the texels reached the GPU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UploadPath {
    /// The file's BC blocks, uploaded as stored; the GPU decodes when sampling.
    NativeBc { format: wgpu::TextureFormat },
    /// Uncompressed texels uploaded as stored (RGBA8, BGRA8, RGBA16F, RGBA32F).
    Native { format: wgpu::TextureFormat },
    /// [`DdsFile::decode`] on the CPU, then RGBA8 (sRGB where the file is) or RGBA16F.
    CpuDecoded { format: wgpu::TextureFormat, reason: CpuReason },
}

impl UploadPath {
    pub fn format(&self) -> wgpu::TextureFormat {
        match self {
            UploadPath::NativeBc { format } | UploadPath::Native { format } | UploadPath::CpuDecoded { format, .. } => {
                *format
            }
        }
    }

    /// One line for the UI about a file of `source_format` taking this
    /// path, in English.
    pub fn describe(&self, source_format: &str) -> String {
        self.describe_in(source_format, &dds_text::EN)
    }

    /// One line about a file of `source_format` taking this path, in the
    /// words of `text` (the UI language's [`DdsText`]): "BC7_UNORM uploaded
    /// natively", or what the CPU decodes it to and why.
    pub fn describe_in(&self, source_format: &str, text: &DdsText) -> String {
        match self {
            UploadPath::NativeBc { .. } | UploadPath::Native { .. } => fill(text.upload_native, &[&source_format]),
            UploadPath::CpuDecoded { format, reason } => {
                fill(text.upload_cpu, &[&source_format, &short_format_name(*format), &reason.text_in(text)])
            }
        }
    }
}

/// Options for [`upload_dds_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UploadOptions {
    /// Decode on the CPU even where a native upload is possible.
    pub force_cpu_decode: bool,
}

/// A DDS file on the GPU.
#[derive(Debug)]
pub struct UploadedDds {
    pub texture: wgpu::Texture,
    pub path: UploadPath,
    /// The view dimension that shows the whole resource: `D2`, `D2Array`,
    /// `Cube`, `CubeArray` (not on WebGL2) or `D3`.
    pub dimension: wgpu::TextureViewDimension,
    /// Array layers with texels: array size times faces (1 for volumes). On
    /// GL the texture may have one more, unused (see [`upload_dds_with`]).
    pub layers: u32,
    pub mips: u32,
    /// Faces per array element (6 for cube maps, 1 otherwise): layer of
    /// (element, face) is `element * faces + face`.
    pub faces: u32,
    /// The file's format name, e.g. `BC7_UNORM_SRGB`.
    pub source_format: String,
    /// Sampling returns signed values in [-1, 1] (native SNORM BC4 / BC5).
    /// The CPU path stores SNORM data as displayed, (v + 1) / 2, so it is false there.
    pub signed: bool,
}

impl UploadedDds {
    /// One line for the UI: "BC7_UNORM uploaded natively" or "BC1_UNORM
    /// decoded on the CPU to RGBA8 because this device has no BC support".
    pub fn describe(&self) -> String {
        self.path.describe(&self.source_format)
    }

    /// A view of the whole resource with [`Self::dimension`].
    pub fn view(&self) -> wgpu::TextureView {
        self.texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("texel_render::dds_upload::view"),
            dimension: Some(self.dimension),
            ..Default::default()
        })
    }

    /// A 2D view of one surface (array `element`, cube `face`, one `mip`),
    /// what the viewer shows at 1:1; for volumes the 3D view of that mip
    /// (the shader picks the slice). GL (WebGL2) has no texture views: there
    /// only views of the texture's own dimension work, so a viewer of
    /// layered textures on GL binds [`Self::view`] and picks the layer in
    /// the shader.
    pub fn surface_view(&self, element: u32, face: u32, mip: u32) -> wgpu::TextureView {
        let volume = self.dimension == wgpu::TextureViewDimension::D3;
        let layer = (element * self.faces + face).min(self.layers.saturating_sub(1));
        self.texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("texel_render::dds_upload::surface_view"),
            dimension: Some(if volume { wgpu::TextureViewDimension::D3 } else { wgpu::TextureViewDimension::D2 }),
            base_mip_level: mip.min(self.mips.saturating_sub(1)),
            mip_level_count: Some(1),
            base_array_layer: if volume { 0 } else { layer },
            array_layer_count: Some(1),
            ..Default::default()
        })
    }
}

/// "RGBA8", "RGBA8 sRGB", "RGBA16F" for the UI.
pub fn short_format_name(format: wgpu::TextureFormat) -> String {
    match format {
        wgpu::TextureFormat::Rgba8Unorm => "RGBA8".to_owned(),
        wgpu::TextureFormat::Rgba8UnormSrgb => "RGBA8 sRGB".to_owned(),
        wgpu::TextureFormat::Rgba16Float => "RGBA16F".to_owned(),
        other => format!("{other:?}"),
    }
}

/// The wgpu BC format for a file's blocks. Keyed on the DXGI number rather
/// than [`DdsFile::bc_format`] alone: legacy RXGB files are BC3 blocks with
/// swizzled channels and report no DXGI format, so they must be decoded.
fn native_bc_format(dds: &DdsFile) -> Option<wgpu::TextureFormat> {
    use wgpu::TextureFormat as F;
    if dds.dxgi_format() == DxgiFormat::UNKNOWN {
        return None;
    }
    let srgb = dds.is_srgb();
    Some(match BcFormat::from_dxgi(dds.dxgi_format())? {
        BcFormat::Bc1 if srgb => F::Bc1RgbaUnormSrgb,
        BcFormat::Bc1 => F::Bc1RgbaUnorm,
        BcFormat::Bc2 if srgb => F::Bc2RgbaUnormSrgb,
        BcFormat::Bc2 => F::Bc2RgbaUnorm,
        BcFormat::Bc3 if srgb => F::Bc3RgbaUnormSrgb,
        BcFormat::Bc3 => F::Bc3RgbaUnorm,
        BcFormat::Bc4Unorm => F::Bc4RUnorm,
        BcFormat::Bc4Snorm => F::Bc4RSnorm,
        BcFormat::Bc5Unorm => F::Bc5RgUnorm,
        BcFormat::Bc5Snorm => F::Bc5RgSnorm,
        BcFormat::Bc6hUfloat => F::Bc6hRgbUfloat,
        BcFormat::Bc6hSfloat => F::Bc6hRgbFloat,
        BcFormat::Bc7 if srgb => F::Bc7RgbaUnormSrgb,
        BcFormat::Bc7 => F::Bc7RgbaUnorm,
    })
}

/// Uncompressed formats whose stored texels wgpu takes as they are.
/// (B8G8R8X8 is left out: its X byte is undefined, D3D reads alpha 1.)
fn native_plain_format(dxgi: DxgiFormat) -> Option<wgpu::TextureFormat> {
    use wgpu::TextureFormat as F;
    Some(match dxgi {
        DxgiFormat::R8G8B8A8_UNORM => F::Rgba8Unorm,
        DxgiFormat::R8G8B8A8_UNORM_SRGB => F::Rgba8UnormSrgb,
        DxgiFormat::B8G8R8A8_UNORM => F::Bgra8Unorm,
        DxgiFormat::B8G8R8A8_UNORM_SRGB => F::Bgra8UnormSrgb,
        DxgiFormat::R16G16B16A16_FLOAT => F::Rgba16Float,
        DxgiFormat::R32G32B32A32_FLOAT => F::Rgba32Float,
        _ => return None,
    })
}

/// What the CPU path uploads for this file.
fn cpu_format(dds: &DdsFile) -> wgpu::TextureFormat {
    if dds.is_float() {
        wgpu::TextureFormat::Rgba16Float
    } else if dds.is_srgb() {
        wgpu::TextureFormat::Rgba8UnormSrgb
    } else {
        wgpu::TextureFormat::Rgba8Unorm
    }
}

/// Picks the path for `dds` on `gpu` (no GPU work).
pub fn choose_path(gpu: &GpuContext, dds: &DdsFile, options: &UploadOptions) -> UploadPath {
    let cpu = |reason| UploadPath::CpuDecoded { format: cpu_format(dds), reason };
    if options.force_cpu_decode {
        return cpu(CpuReason::Forced);
    }
    let features = gpu.device.features();
    if let Some(format) = native_bc_format(dds) {
        if !gpu.caps.texture_compression_bc {
            return cpu(CpuReason::NoBcSupport);
        }
        let (width, height) = (dds.width(), dds.height());
        if !width.is_multiple_of(4) || !height.is_multiple_of(4) {
            return cpu(CpuReason::NotBlockAligned { width, height });
        }
        if dds.is_volume() && !features.contains(wgpu::Features::TEXTURE_COMPRESSION_BC_SLICED_3D) {
            return cpu(CpuReason::NoBcVolumes);
        }
        return UploadPath::NativeBc { format };
    }
    match native_plain_format(dds.dxgi_format()) {
        Some(wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb)
            if gpu.caps.backend == wgpu::Backend::Gl =>
        {
            cpu(CpuReason::NoBgraOnGl)
        }
        Some(wgpu::TextureFormat::Rgba32Float) if !features.contains(wgpu::Features::FLOAT32_FILTERABLE) => {
            cpu(CpuReason::Float32NotFilterable)
        }
        Some(format) => UploadPath::Native { format },
        None => cpu(CpuReason::NoNativeFormat { format: dds.format_name().to_owned() }),
    }
}

/// Uploads `dds` natively where possible, else through the CPU decode.
pub fn upload_dds(gpu: &GpuContext, label: &str, dds: &DdsFile) -> Result<UploadedDds, DdsUploadError> {
    upload_dds_with(gpu, label, dds, &UploadOptions::default())
}

/// [`upload_dds`] with options (e.g. forcing the CPU path to compare the two).
///
/// On wgpu's GL backend (WebGL2) cube map arrays are uploaded as plain 2D
/// arrays (`dimension` says `D2Array`), and a plain array of 6N square
/// layers gets one unused layer, because that backend turns every square
/// texture of 6N layers into a cube map.
pub fn upload_dds_with(
    gpu: &GpuContext,
    label: &str,
    dds: &DdsFile,
    options: &UploadOptions,
) -> Result<UploadedDds, DdsUploadError> {
    check_limits(gpu, dds)?;
    let path = choose_path(gpu, dds, options);
    let format = path.format();
    let volume = dds.is_volume();
    let faces = dds.faces();
    let layers = if volume { 1 } else { dds.array_size() * faces };
    let mips = dds.mip_levels();
    // A 6-layer square texture is cube-compatible; partial legacy cubes
    // (fewer than six faces) can only be shown face by face.
    let square = dds.width() == dds.height();
    let mut cube = dds.is_cube() && faces == 6 && square;
    // wgpu's GL backend picks the GL target at creation and makes every
    // square texture of 6N layers a cube map (array). WebGL2 has no cube
    // map arrays, so there a cube array stays a plain 2D array; and a plain
    // array of 6N square layers gets one unused layer so it is not turned
    // into a cube behind our back.
    let gl = gpu.caps.backend == wgpu::Backend::Gl;
    if gl && cube && dds.array_size() > 1 {
        cube = false;
    }
    let pad = gl && !volume && !cube && square && layers >= 6 && layers.is_multiple_of(6);
    let allocated_layers = layers + u32::from(pad);
    let max_layers = gpu.device.limits().max_texture_array_layers;
    if !volume && allocated_layers > max_layers {
        return Err(DdsUploadError::TooManyLayers { layers: allocated_layers, max: max_layers });
    }
    let dimension = if volume {
        wgpu::TextureViewDimension::D3
    } else if cube && dds.array_size() > 1 {
        wgpu::TextureViewDimension::CubeArray
    } else if cube {
        wgpu::TextureViewDimension::Cube
    } else if layers > 1 {
        wgpu::TextureViewDimension::D2Array
    } else {
        wgpu::TextureViewDimension::D2
    };
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: dds.width(),
            height: dds.height(),
            depth_or_array_layers: if volume { dds.depth() } else { allocated_layers },
        },
        mip_level_count: mips,
        sample_count: 1,
        dimension: if volume { wgpu::TextureDimension::D3 } else { wgpu::TextureDimension::D2 },
        format,
        // COPY_SRC: the tests and the texel inspector read surfaces back.
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let signed = matches!(
        path,
        UploadPath::NativeBc { format: wgpu::TextureFormat::Bc4RSnorm | wgpu::TextureFormat::Bc5RgSnorm }
    );
    match &path {
        UploadPath::NativeBc { .. } | UploadPath::Native { .. } => write_stored(gpu, &texture, dds)?,
        UploadPath::CpuDecoded { .. } => write_decoded(gpu, &texture, dds)?,
    }
    Ok(UploadedDds {
        texture,
        path,
        dimension,
        layers,
        mips,
        faces,
        source_format: dds.format_name().to_owned(),
        signed,
    })
}

/// Refuses what the device cannot hold, before creating anything (wgpu
/// would otherwise report a validation error and hand back an invalid texture).
fn check_limits(gpu: &GpuContext, dds: &DdsFile) -> Result<(), DdsUploadError> {
    let limits = gpu.device.limits();
    let (width, height, depth) = (dds.width(), dds.height(), dds.depth());
    if dds.is_volume() {
        let max = limits.max_texture_dimension_3d.min(gpu.caps.max_texture_side);
        if width.max(height).max(depth) > max {
            return Err(DdsUploadError::TooLarge { width, height, depth: format!(" x {depth}"), max });
        }
        return Ok(());
    }
    let max = gpu.caps.max_texture_side;
    if width.max(height) > max {
        return Err(DdsUploadError::TooLarge { width, height, depth: String::new(), max });
    }
    // Checked before `array_size * faces` is used as a u32 anywhere.
    let layers = dds.array_size().saturating_mul(dds.faces());
    if layers > limits.max_texture_array_layers {
        return Err(DdsUploadError::TooManyLayers { layers, max: limits.max_texture_array_layers });
    }
    Ok(())
}

/// The copy extent of `mip`: WebGPU copies whole blocks, so BC levels
/// smaller than 4 x 4 (or with odd sizes) are copied at their block-aligned
/// "physical" size, which is exactly what the file stores for them.
fn physical_extent(texture: &wgpu::Texture, mip: u32, depth: u32) -> wgpu::Extent3d {
    let (bw, bh) = texture.format().block_dimensions();
    let size = texture.size().mip_level_size(mip, texture.dimension());
    wgpu::Extent3d {
        width: size.width.div_ceil(bw) * bw,
        height: size.height.div_ceil(bh) * bh,
        depth_or_array_layers: depth,
    }
}

/// Uploads the file's bytes as stored (BC blocks or plain texels).
fn write_stored(gpu: &GpuContext, texture: &wgpu::Texture, dds: &DdsFile) -> Result<(), DdsUploadError> {
    let block =
        dds.block_info().ok_or_else(|| DdsUploadError::NoBlockLayout { format: dds.format_name().to_owned() })?;
    let volume = dds.is_volume();
    let elements = if volume { 1 } else { dds.array_size() };
    for element in 0..elements {
        for face in 0..dds.faces() {
            for mip in 0..dds.mip_levels() {
                let bytes = dds.surface_bytes(element, face, mip)?;
                let (width, height, depth) = dds.mip_size(mip);
                let extent = physical_extent(texture, mip, if volume { depth } else { 1 });
                let bytes_per_row = u32::try_from(block.bytes_per_row(width))
                    .map_err(|_| DdsError::TooLargeForMemory { bytes: block.bytes_per_row(width) })?;
                // Heights are capped by `check_limits`, so the row count fits.
                let rows = u32::try_from(block.rows(height)).unwrap_or(u32::MAX);
                gpu.queue.write_texture(
                    wgpu::TexelCopyTextureInfo {
                        texture,
                        mip_level: mip,
                        origin: wgpu::Origin3d { x: 0, y: 0, z: if volume { 0 } else { element * dds.faces() + face } },
                        aspect: wgpu::TextureAspect::All,
                    },
                    bytes,
                    wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(bytes_per_row),
                        // Counted in rows of blocks (as WebGPU does): the file
                        // packs a volume's slices back to back.
                        rows_per_image: Some(rows),
                    },
                    extent,
                );
            }
        }
    }
    Ok(())
}

/// Decodes every surface on the CPU and uploads RGBA8 or RGBA16F.
fn write_decoded(gpu: &GpuContext, texture: &wgpu::Texture, dds: &DdsFile) -> Result<(), DdsUploadError> {
    let volume = dds.kind() == TextureKind::Volume;
    let elements = if volume { 1 } else { dds.array_size() };
    for element in 0..elements {
        for face in 0..dds.faces() {
            for mip in 0..dds.mip_levels() {
                let (_, _, depth) = dds.mip_size(mip);
                let slices = if volume { depth } else { 1 };
                for slice in 0..slices {
                    let image = dds.decode(element, face, mip, slice)?;
                    let (bytes, texel_bytes) = match image.pixels {
                        DecodedPixels::Rgba8 { pixels, .. } => (pixels, 4),
                        DecodedPixels::RgbaF32 { pixels } => (to_f16_bytes(&pixels), 8),
                    };
                    let z = if volume { slice } else { element * dds.faces() + face };
                    gpu.queue.write_texture(
                        wgpu::TexelCopyTextureInfo {
                            texture,
                            mip_level: mip,
                            origin: wgpu::Origin3d { x: 0, y: 0, z },
                            aspect: wgpu::TextureAspect::All,
                        },
                        &bytes,
                        wgpu::TexelCopyBufferLayout {
                            offset: 0,
                            bytes_per_row: Some(image.width * texel_bytes),
                            rows_per_image: Some(image.height),
                        },
                        wgpu::Extent3d { width: image.width, height: image.height, depth_or_array_layers: 1 },
                    );
                }
            }
        }
    }
    Ok(())
}

/// RGBA32F to little-endian RGBA16F (round to nearest even; beyond 65504
/// becomes infinity, as a GPU's own conversion does).
pub fn to_f16_bytes(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|&v| half::f16::from_f32(v).to_bits().to_le_bytes()).collect()
}
