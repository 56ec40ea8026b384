//! A lit material's diffuse texture in the form the frame asks for: a
//! generated texture or an opened PNG/JPEG is uploaded as UNORM (as the
//! book's files are) or `_SRGB` (sRGB-correct), with its full mip chain or
//! one level (as the book's bricks, stone and tile files); a DDS file goes
//! up once, as its header says. Variants are made when first asked for.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache};
use std::collections::HashMap;
use std::sync::Arc;
use texel_core::RgbaImage;
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::sampler_plan::SamplerPlan;
use texel_core::state::{ColourSpace, MipLevels};

/// The levels `variant` of an image has, and the colour space they are
/// filtered (and uploaded, and decoded) in: what the GPU gets and what the
/// inspector's CPU reference reads are made by this one function.
fn chain(image: &RgbaImage, variant: Variant) -> Result<(MipChain, ColorSpace), RenderError> {
    let space = if variant.srgb { ColorSpace::Srgb } else { ColorSpace::Linear };
    let chain = if variant.full_chain {
        MipChain::generate(image.clone(), space)?
    } else {
        MipChain { levels: vec![image.clone()] }
    };
    Ok((chain, space))
}

/// Where a material's diffuse texture comes from.
#[derive(Clone)]
pub enum TextureSource {
    /// Generated in code or decoded from a PNG/JPEG: no format of its own,
    /// so it is uploaded as the colour space and mip switch say.
    Image(Arc<RgbaImage>),
    /// A DDS file, uploaded as stored (its DXGI format, its own mips).
    Stored(SampledTexture),
}

/// Which upload of an image: `_SRGB` or UNORM, full chain or one level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Variant {
    pub srgb: bool,
    pub full_chain: bool,
}

impl Variant {
    pub fn new(colour_space: ColourSpace, mips: MipLevels) -> Self {
        Self { srgb: colour_space.is_srgb(), full_chain: mips == MipLevels::Full }
    }
}

pub struct MaterialTexture {
    label: String,
    source: TextureSource,
    bindings: HashMap<Variant, SampledBinding>,
}

impl MaterialTexture {
    pub fn new(label: &str, source: TextureSource) -> Self {
        Self { label: label.to_owned(), source, bindings: HashMap::new() }
    }

    /// A stored file has one upload whatever is asked.
    fn key(&self, variant: Variant) -> Variant {
        match self.source {
            TextureSource::Image(_) => variant,
            TextureSource::Stored(_) => Variant { srgb: false, full_chain: true },
        }
    }

    pub fn set_source(&mut self, source: TextureSource) {
        self.source = source;
        self.bindings.clear();
    }

    /// Uploads `variant` if it is not yet on the GPU and writes its sampling
    /// parameters for `plan`.
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        variant: Variant,
        samplers: &mut SamplerCache,
        layout: &wgpu::BindGroupLayout,
        plan: &SamplerPlan,
    ) -> Result<(), RenderError> {
        let key = self.key(variant);
        if !self.bindings.contains_key(&key) {
            let texture = self.upload(gpu, key)?;
            let label = format!(
                "{}::{}{}",
                self.label,
                if key.srgb { "srgb" } else { "unorm" },
                if key.full_chain { "" } else { "::one_level" }
            );
            self.bindings.insert(key, SampledBinding::new(gpu, &label, texture));
        }
        if let Some(binding) = self.bindings.get_mut(&key) {
            binding.prepare(gpu, samplers, layout, plan);
        }
        Ok(())
    }

    fn upload(&self, gpu: &GpuContext, key: Variant) -> Result<SampledTexture, RenderError> {
        match &self.source {
            TextureSource::Stored(texture) => Ok(texture.clone()),
            TextureSource::Image(image) => {
                let (chain, space) = chain(image, key)?;
                let label = format!("{}::{}", self.label, if key.srgb { "srgb" } else { "unorm" });
                crate::texture::upload_mip_chain(gpu, &label, &chain, space)
            }
        }
    }

    /// The texture as the shader reads `variant`, for the CPU reference
    /// sampler: levels decoded to linear for `_SRGB`, stored values for UNORM.
    pub fn cpu_texture(&self, variant: Variant) -> Result<texel_core::d3d12_sampler::Texture2d, RenderError> {
        let TextureSource::Image(image) = &self.source else {
            return Err(RenderError::Readback(
                "the inspector's CPU reference reads generated, PNG and JPEG textures; for a DDS file use `texel sample`"
                    .to_owned(),
            ));
        };
        let (chain, space) = chain(image, variant)?;
        texel_core::d3d12_sampler::Texture2d::from_mip_chain(&chain, space)
            .map_err(|e| RenderError::Readback(format!("the texture could not be read for the CPU reference: {e}")))
    }

    pub fn binding(&self, variant: Variant) -> Option<&SampledBinding> {
        self.bindings.get(&self.key(variant))
    }

    /// What `variant` is (or will be, once drawn) on the GPU, for the code
    /// path's live values.
    pub fn facts(
        &self,
        variant: Variant,
        heap_index: u32,
        heap_size: u32,
    ) -> texel_core::lecture::code_path::TextureFacts {
        let name = || match &self.source {
            TextureSource::Stored(texture) => texture.name.clone(),
            TextureSource::Image(_) => self.label.rsplit("::").next().unwrap_or(&self.label).to_owned(),
        };
        if let Some(binding) = self.binding(variant) {
            // The upload's own label names the variant (`unorm`): the texture keeps its name.
            return texel_core::lecture::code_path::TextureFacts {
                name: name(),
                ..binding.texture().facts(heap_index, heap_size)
            };
        }
        match &self.source {
            TextureSource::Stored(texture) => texture.facts(heap_index, heap_size),
            TextureSource::Image(image) => {
                let format =
                    if variant.srgb { wgpu::TextureFormat::Rgba8UnormSrgb } else { wgpu::TextureFormat::Rgba8Unorm };
                texel_core::lecture::code_path::TextureFacts {
                    name: name(),
                    dxgi_format: crate::sampling::dxgi_name(format),
                    wgpu_format: format!("{format:?}"),
                    width: image.width,
                    height: image.height,
                    mip_levels: if variant.full_chain {
                        texel_core::mip::full_mip_count(image.width, image.height)
                    } else {
                        1
                    },
                    heap_index,
                    heap_size,
                    dimension: texel_core::lecture::code_path::SrvDimension::Texture2D,
                    shown_layer: 0,
                    view: Default::default(),
                }
            }
        }
    }
}
