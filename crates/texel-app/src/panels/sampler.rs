//! The basic sampler choice: the filter and address mode of the book's six
//! static samplers s0-s5.

use texel_core::sampler::SamplerChoice;

/// `anisotropy_supported`: whether the device filters anisotropically at all.
pub fn ui(ui: &mut egui::Ui, sampler: &mut SamplerChoice, anisotropy_supported: bool) {
    ui.horizontal(|ui| {
        ui.label("Filter");
        for filter in SamplerChoice::ALL_FILTERS {
            ui.radio_value(&mut sampler.filter, filter, filter.label());
        }
    });
    ui.horizontal(|ui| {
        ui.label("Address");
        for address in SamplerChoice::ALL_ADDRESSES {
            ui.radio_value(&mut sampler.address, address, address.label());
        }
    });
    ui.label(format!("Static sampler: {}", sampler.static_sampler_name()));
    if sampler.filter == texel_core::sampler::BasicFilter::Anisotropic {
        if anisotropy_supported {
            ui.weak("Anisotropic filtering uses linear min, mag and mip filters: WebGPU allows anisotropy only then.");
        } else {
            ui.colored_label(ui.visuals().warn_fg_color, "This device has no anisotropic filtering: it samples trilinearly.");
        }
    }
}
