//! Samplers, kept apart from textures and made once per setting.

use std::collections::HashMap;
use texel_core::sampler::{BasicAddress, BasicFilter, SamplerChoice, BOOK_MAX_ANISOTROPY};

/// The wgpu sampler for one of the book's six static samplers.
pub fn descriptor(choice: SamplerChoice, anisotropy_supported: bool) -> wgpu::SamplerDescriptor<'static> {
    let address = match choice.address {
        BasicAddress::Wrap => wgpu::AddressMode::Repeat,
        BasicAddress::Clamp => wgpu::AddressMode::ClampToEdge,
    };
    let (filter, mip, anisotropy) = match choice.filter {
        BasicFilter::Point => (wgpu::FilterMode::Nearest, wgpu::MipmapFilterMode::Nearest, 1),
        BasicFilter::Linear => (wgpu::FilterMode::Linear, wgpu::MipmapFilterMode::Linear, 1),
        // Anisotropy needs all three filters linear (a WebGPU validation rule).
        BasicFilter::Anisotropic => (
            wgpu::FilterMode::Linear,
            wgpu::MipmapFilterMode::Linear,
            if anisotropy_supported { BOOK_MAX_ANISOTROPY } else { 1 },
        ),
    };
    wgpu::SamplerDescriptor {
        label: Some("texel_render::sampler"),
        address_mode_u: address,
        address_mode_v: address,
        address_mode_w: address,
        mag_filter: filter,
        min_filter: filter,
        mipmap_filter: mip,
        anisotropy_clamp: anisotropy,
        ..Default::default()
    }
}

/// One sampler object per distinct choice, made on first use.
#[derive(Default)]
pub struct SamplerCache {
    samplers: HashMap<SamplerChoice, wgpu::Sampler>,
}

impl SamplerCache {
    pub fn get(&mut self, gpu: &crate::GpuContext, choice: SamplerChoice) -> &wgpu::Sampler {
        self.samplers
            .entry(choice)
            .or_insert_with(|| gpu.device.create_sampler(&descriptor(choice, gpu.caps.anisotropic_filtering)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anisotropy_only_with_all_linear_filters() {
        for filter in SamplerChoice::ALL_FILTERS {
            let desc = descriptor(SamplerChoice { filter, address: BasicAddress::Wrap }, true);
            if desc.anisotropy_clamp > 1 {
                assert_eq!(desc.mag_filter, wgpu::FilterMode::Linear);
                assert_eq!(desc.min_filter, wgpu::FilterMode::Linear);
                assert_eq!(desc.mipmap_filter, wgpu::MipmapFilterMode::Linear);
            }
        }
        let aniso = descriptor(SamplerChoice { filter: BasicFilter::Anisotropic, address: BasicAddress::Clamp }, true);
        assert_eq!(aniso.anisotropy_clamp, 8);
        assert_eq!(aniso.address_mode_u, wgpu::AddressMode::ClampToEdge);
    }
}
