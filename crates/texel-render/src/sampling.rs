//! D3D12 samplers on wgpu: the plan from `texel_core::sampler_plan` turned
//! into wgpu samplers (kept apart from textures, one per distinct setting)
//! and the `SamplingParams` uniform that `shaders/sampling.wgsl` reads.

use crate::context::{Capabilities, GpuContext};
use bytemuck::{Pod, Zeroable};
use std::collections::HashMap;
use texel_core::d3d12_sampler::{FilterMode, SamplerDesc};
use texel_core::sampler_plan::{
    self, BackendSupport, NativeAddress, NativeBorder, NativeSampler, PlanOptions, SamplePath, SamplerPlan,
};

/// What this device offers the plan.
pub fn backend_support(caps: &Capabilities) -> BackendSupport {
    BackendSupport { clamp_to_border: caps.clamp_to_border, anisotropic_filtering: caps.anisotropic_filtering }
}

/// The app's plan for `desc` on this device (BORDER always emulated).
pub fn plan_for(caps: &Capabilities, desc: &SamplerDesc) -> SamplerPlan {
    sampler_plan::plan(desc, backend_support(caps), PlanOptions::default())
}

fn address(mode: NativeAddress) -> wgpu::AddressMode {
    match mode {
        NativeAddress::Repeat => wgpu::AddressMode::Repeat,
        NativeAddress::MirrorRepeat => wgpu::AddressMode::MirrorRepeat,
        NativeAddress::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        NativeAddress::ClampToBorder(_) => wgpu::AddressMode::ClampToBorder,
    }
}

fn filter(mode: FilterMode) -> wgpu::FilterMode {
    match mode {
        FilterMode::Point => wgpu::FilterMode::Nearest,
        FilterMode::Linear => wgpu::FilterMode::Linear,
    }
}

/// The wgpu sampler for a plan's native part.
pub fn descriptor(native: &NativeSampler) -> wgpu::SamplerDescriptor<'static> {
    let border = native.address.iter().find_map(|mode| match mode {
        NativeAddress::ClampToBorder(border) => Some(match border {
            NativeBorder::TransparentBlack => wgpu::SamplerBorderColor::TransparentBlack,
            NativeBorder::OpaqueBlack => wgpu::SamplerBorderColor::OpaqueBlack,
            NativeBorder::OpaqueWhite => wgpu::SamplerBorderColor::OpaqueWhite,
        }),
        _ => None,
    });
    wgpu::SamplerDescriptor {
        label: Some("texel_render::sampling::sampler"),
        address_mode_u: address(native.address[0]),
        address_mode_v: address(native.address[1]),
        address_mode_w: address(native.address[2]),
        mag_filter: filter(native.mag),
        min_filter: filter(native.min),
        mipmap_filter: match native.mip {
            FilterMode::Point => wgpu::MipmapFilterMode::Nearest,
            FilterMode::Linear => wgpu::MipmapFilterMode::Linear,
        },
        lod_min_clamp: native.lod_min_clamp(),
        lod_max_clamp: native.lod_max_clamp(),
        compare: None,
        anisotropy_clamp: native.anisotropy_clamp,
        border_color: border,
    }
}

/// One sampler object per distinct native setting, made on first use.
#[derive(Default)]
pub struct SamplerCache {
    samplers: HashMap<NativeSampler, wgpu::Sampler>,
}

impl SamplerCache {
    pub fn get(&mut self, gpu: &GpuContext, native: &NativeSampler) -> &wgpu::Sampler {
        self.samplers.entry(*native).or_insert_with(|| gpu.device.create_sampler(&descriptor(native)))
    }
}

/// Mirrors `SamplingParams` in `shaders/sampling.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct SamplingParams {
    pub border_color: [f32; 4],
    /// AddressU, AddressV, path (0 hardware, 1 manual), filter bits.
    pub modes: [u32; 4],
    /// MipLODBias, MinLOD, MaxLOD, MaxAnisotropy.
    pub lod: [f32; 4],
    /// Level 0 width, height, mip level count, unused.
    pub texture_size: [f32; 4],
}
const _: () = assert!(size_of::<SamplingParams>() == 64);

impl SamplingParams {
    pub fn new(plan: &SamplerPlan, texture: &TextureInfo) -> Self {
        let u = &plan.uniform;
        Self {
            border_color: u.border_color,
            modes: [u.address_uv[0], u.address_uv[1], u32::from(u.path == SamplePath::Manual), u.filter_bits],
            lod: [u.mip_lod_bias, u.min_lod, u.max_lod, u.max_anisotropy],
            texture_size: [texture.width as f32, texture.height as f32, texture.mip_levels as f32, 0.0],
        }
    }
}

/// What the sampling shader needs to know of a bound texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureInfo {
    pub width: u32,
    pub height: u32,
    pub mip_levels: u32,
}

/// A texture view with the facts `SamplingParams` needs, and what the code
/// panel says of it (its name and format).
#[derive(Clone, Debug)]
pub struct SampledTexture {
    pub view: wgpu::TextureView,
    pub info: TextureInfo,
    pub format: wgpu::TextureFormat,
    /// The last part of its label: the generated texture's or the file's name.
    pub name: String,
    /// The DXGI format of the file it came from, where that differs from
    /// what the GPU holds (a BC file decoded on the CPU).
    pub source_format: Option<String>,
    /// The texture the view is of, and its own size and levels.
    pub texture: wgpu::Texture,
    pub resource: TextureInfo,
    /// The view's mip range (the whole chain unless [`SampledTexture::with_view`] picked one).
    pub srv: texel_core::srv_view::SrvView,
}

impl SampledTexture {
    /// A view made elsewhere (a DDS upload) of `texture`, labelled `label`.
    pub fn from_view(view: wgpu::TextureView, texture: &wgpu::Texture, label: &str) -> Self {
        let info =
            TextureInfo { width: texture.width(), height: texture.height(), mip_levels: texture.mip_level_count() };
        Self {
            view,
            info,
            format: texture.format(),
            name: label.rsplit("::").next().unwrap_or(label).to_owned(),
            source_format: None,
            texture: texture.clone(),
            resource: info,
            srv: texel_core::srv_view::SrvView::default(),
        }
    }

    /// The same texture seen through a view of `srv`'s levels (`D3D12_TEX2D_SRV`'s
    /// MostDetailedMip and MipLevels): the view's level 0 is the resource's
    /// level `srv.most_detailed_mip`, and the sampling shader sees only its
    /// levels. Its ResourceMinLODClamp is the sampler's to apply
    /// ([`texel_core::srv_view::SrvView::sampler_seen`]).
    pub fn with_view(&self, srv: &texel_core::srv_view::SrvView) -> Self {
        let levels = srv.levels(self.resource.mip_levels);
        let view = self.texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some(&format!("{}::srv_{}_{}", self.name, levels.start, levels.end - levels.start)),
            base_mip_level: levels.start,
            mip_level_count: Some(levels.end - levels.start),
            ..Default::default()
        });
        let info = TextureInfo {
            width: (self.resource.width >> levels.start).max(1),
            height: (self.resource.height >> levels.start).max(1),
            mip_levels: levels.end - levels.start,
        };
        let mut srv = *srv;
        srv.sanitize(self.resource.mip_levels);
        Self { view, info, srv, ..self.clone() }
    }

    pub fn new(texture: &wgpu::Texture, label: &str) -> Self {
        let view = texture.create_view(&wgpu::TextureViewDescriptor { label: Some(label), ..Default::default() });
        Self::from_view(view, texture, label)
    }

    /// The facts the lecture's code path is filled with; `heap_index` of `heap_size` SRVs.
    pub fn facts(&self, heap_index: u32, heap_size: u32) -> texel_core::lecture::code_path::TextureFacts {
        texel_core::lecture::code_path::TextureFacts {
            name: self.name.clone(),
            dxgi_format: self.source_format.clone().unwrap_or_else(|| dxgi_name(self.format)),
            wgpu_format: format!("{:?}", self.format),
            width: self.resource.width,
            height: self.resource.height,
            mip_levels: self.resource.mip_levels,
            heap_index,
            heap_size,
            dimension: texel_core::lecture::code_path::SrvDimension::Texture2D,
            shown_layer: 0,
            view: self.srv,
        }
    }
}

/// The DXGI format (without `DXGI_FORMAT_`) that holds what a wgpu format holds.
pub fn dxgi_name(format: wgpu::TextureFormat) -> String {
    use wgpu::TextureFormat as F;
    let name = match format {
        F::Rgba8Unorm => "R8G8B8A8_UNORM",
        F::Rgba8UnormSrgb => "R8G8B8A8_UNORM_SRGB",
        F::Rgba8Snorm => "R8G8B8A8_SNORM",
        F::Bgra8Unorm => "B8G8R8A8_UNORM",
        F::Bgra8UnormSrgb => "B8G8R8A8_UNORM_SRGB",
        F::Rgba16Float => "R16G16B16A16_FLOAT",
        F::Rgba32Float => "R32G32B32A32_FLOAT",
        F::Rg8Unorm => "R8G8_UNORM",
        F::R8Unorm => "R8_UNORM",
        F::Bc1RgbaUnorm => "BC1_UNORM",
        F::Bc1RgbaUnormSrgb => "BC1_UNORM_SRGB",
        F::Bc2RgbaUnorm => "BC2_UNORM",
        F::Bc2RgbaUnormSrgb => "BC2_UNORM_SRGB",
        F::Bc3RgbaUnorm => "BC3_UNORM",
        F::Bc3RgbaUnormSrgb => "BC3_UNORM_SRGB",
        F::Bc4RUnorm => "BC4_UNORM",
        F::Bc4RSnorm => "BC4_SNORM",
        F::Bc5RgUnorm => "BC5_UNORM",
        F::Bc5RgSnorm => "BC5_SNORM",
        F::Bc6hRgbUfloat => "BC6H_UF16",
        F::Bc6hRgbFloat => "BC6H_SF16",
        F::Bc7RgbaUnorm => "BC7_UNORM",
        F::Bc7RgbaUnormSrgb => "BC7_UNORM_SRGB",
        other => return format!("{other:?}"),
    };
    name.to_owned()
}

/// The bind group layout entries of a sampled texture (texture, sampler,
/// `SamplingParams`) starting at `first_binding`.
pub fn layout_entries(first_binding: u32) -> [wgpu::BindGroupLayoutEntry; 3] {
    [
        crate::gpu::texture_entry(first_binding, true),
        crate::gpu::sampler_entry(first_binding + 1),
        crate::gpu::uniform_entry_sized(
            first_binding + 2,
            wgpu::ShaderStages::FRAGMENT,
            wgpu::BufferSize::new(size_of::<SamplingParams>() as u64),
        ),
    ]
}

/// A texture sampled as a D3D12 sampler would: its params buffer, and a bind
/// group per native sampler setting (made on first use).
pub struct SampledBinding {
    label: String,
    texture: SampledTexture,
    params: wgpu::Buffer,
    current: Option<SamplingParams>,
    bind_groups: HashMap<NativeSampler, wgpu::BindGroup>,
}

impl SampledBinding {
    pub fn new(gpu: &GpuContext, label: &str, texture: SampledTexture) -> Self {
        let params = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(&format!("{label}::sampling_params")),
            size: size_of::<SamplingParams>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self { label: label.to_owned(), texture, params, current: None, bind_groups: HashMap::new() }
    }

    pub fn info(&self) -> TextureInfo {
        self.texture.info
    }

    pub fn texture(&self) -> &SampledTexture {
        &self.texture
    }

    /// Replaces the texture (a loaded file, a toggled coloured-mip texture).
    pub fn set_texture(&mut self, texture: SampledTexture) {
        self.texture = texture;
        self.current = None;
        self.bind_groups.clear();
    }

    /// Uploads the params for `plan` (when they changed) and returns the bind group.
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        samplers: &mut SamplerCache,
        layout: &wgpu::BindGroupLayout,
        plan: &SamplerPlan,
    ) -> &wgpu::BindGroup {
        let params = SamplingParams::new(plan, &self.texture.info);
        if self.current != Some(params) {
            gpu.queue.write_buffer(&self.params, 0, bytemuck::bytes_of(&params));
            self.current = Some(params);
        }
        let (label, texture, buffer) = (&self.label, &self.texture, &self.params);
        self.bind_groups.entry(plan.native).or_insert_with(|| {
            gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&format!("{label}::bind_group")),
                layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&texture.view) },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(samplers.get(gpu, &plan.native)),
                    },
                    wgpu::BindGroupEntry { binding: 2, resource: buffer.as_entire_binding() },
                ],
            })
        })
    }

    /// The bind group made by the last [`Self::prepare`] for `native`.
    pub fn bind_group(&self, native: &NativeSampler) -> Option<&wgpu::BindGroup> {
        self.bind_groups.get(native)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::d3d12_sampler::StaticSamplerPreset;

    #[test]
    fn static_samplers_map_to_plain_wgpu_samplers() {
        let support = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
        let s5 = sampler_plan::plan(&StaticSamplerPreset::all()[5].desc, support, PlanOptions::default());
        let desc = descriptor(&s5.native);
        assert_eq!(desc.anisotropy_clamp, 8);
        assert_eq!(desc.address_mode_u, wgpu::AddressMode::ClampToEdge);
        assert_eq!(desc.mipmap_filter, wgpu::MipmapFilterMode::Linear);
        assert_eq!(desc.border_color, None);
        let s0 = sampler_plan::plan(&StaticSamplerPreset::all()[0].desc, support, PlanOptions::default());
        assert_eq!(descriptor(&s0.native).mag_filter, wgpu::FilterMode::Nearest);
    }
}
