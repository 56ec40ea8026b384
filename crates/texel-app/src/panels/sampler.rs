//! The sampler panel every textured scene shares: the book's six static
//! samplers as presets and every `D3D12_SAMPLER_DESC` field, with what this
//! backend emulates spelled out (texel-core's explanations, in the words of
//! the UI language's `SamplerText`).

use texel_core::d3d12_sampler::{
    AddressMode, AnisotropyUse, Filter, FilterMode, FilterReduction, MAX_MAX_ANISOTROPY, SamplerDesc,
    StaticSamplerPreset,
};
use texel_core::sampler_plan::{self, BackendSupport, PlanOptions};

/// D3D12 clamps MipLODBias to [-16, 15.99] (`D3D12_MIP_LOD_BIAS_MIN/MAX`).
const BIAS_RANGE: std::ops::RangeInclusive<f32> = -16.0..=15.99;
/// Enough for a 2^15 texel chain; beyond it MaxLOD is "no limit" (FLT_MAX).
const LOD_SLIDER_MAX: f32 = 15.0;
/// `D3D12_FLOAT32_MAX`, the book's (and CD3DX12's) MaxLOD.
const FLOAT32_MAX: f32 = f32::MAX;

/// The three border colours D3D12 static samplers can have (besides any float4), named in the UI's language.
fn border_presets() -> [(&'static str, [f32; 4]); 3] {
    let text = crate::i18n::ui();
    [
        (text.sampler_border_transparent_black, [0.0, 0.0, 0.0, 0.0]),
        (text.sampler_border_opaque_black, [0.0, 0.0, 0.0, 1.0]),
        (text.sampler_border_opaque_white, [1.0, 1.0, 1.0, 1.0]),
    ]
}

fn mode_label(mode: FilterMode) -> &'static str {
    let text = crate::i18n::ui();
    match mode {
        FilterMode::Point => text.sampler_point,
        FilterMode::Linear => text.sampler_linear,
    }
}

pub fn ui(ui: &mut egui::Ui, desc: &mut SamplerDesc, support: BackendSupport) {
    presets_ui(ui, desc);
    ui.separator();
    filter_ui(ui, desc);
    address_ui(ui, desc);
    lod_ui(ui, desc);
    anisotropy_ui(ui, desc, support);
    backend_notes_ui(ui, desc, support);
}

fn presets_ui(ui: &mut egui::Ui, desc: &mut SamplerDesc) {
    let text = crate::i18n::ui();
    let current = StaticSamplerPreset::matching(desc);
    ui.horizontal_wrapped(|ui| {
        ui.label(text.sampler_static);
        for preset in StaticSamplerPreset::all() {
            let selected = current.is_some_and(|c| c.register == preset.register);
            if ui.selectable_label(selected, preset.label()).clicked() {
                *desc = preset.desc;
            }
        }
    });
    if current.is_none() {
        // Where such a sampler goes: a seventh static sampler, or a sampler heap, and why.
        ui.weak(texel_core::lecture::code_path::sampler::binding_note(desc, crate::lecture_text().code));
    }
}

fn filter_ui(ui: &mut egui::Ui, desc: &mut SamplerDesc) {
    let text = crate::i18n::ui();
    ui.horizontal(|ui| {
        egui::ComboBox::new("sampler_filter", "Filter").selected_text(desc.filter.short_name()).width(260.0).show_ui(
            ui,
            |ui| {
                for filter in Filter::ALL {
                    let usable = filter.reduction() == FilterReduction::Standard;
                    let response =
                        ui.add_enabled(usable, egui::Button::selectable(desc.filter == filter, filter.short_name()));
                    let response = if usable {
                        response
                    } else {
                        response.on_disabled_hover_text(crate::i18n::fill(
                            text.sampler_not_on_webgpu,
                            &[&filter.webgpu_colour_support().explanation(crate::lecture_text().sampler)],
                        ))
                    };
                    if response.clicked() {
                        desc.filter = filter;
                    }
                }
            },
        );
    });
    let anisotropic = desc.filter.is_anisotropic();
    ui.add_enabled_ui(!anisotropic, |ui| {
        ui.horizontal(|ui| {
            let (mut min, mut mag, mut mip) = (desc.filter.min(), desc.filter.mag(), desc.filter.mip());
            for (id, name, mode) in [
                ("min", text.sampler_min, &mut min),
                ("mag", text.sampler_mag, &mut mag),
                ("mip", text.sampler_mip, &mut mip),
            ] {
                egui::ComboBox::new(("sampler_stage", id), name).selected_text(mode_label(*mode)).width(60.0).show_ui(
                    ui,
                    |ui| {
                        for option in [FilterMode::Point, FilterMode::Linear] {
                            ui.selectable_value(mode, option, mode_label(option));
                        }
                    },
                );
            }
            if !anisotropic {
                desc.filter = Filter::from_modes(min, mag, mip, FilterReduction::Standard);
            }
        });
    });
    if desc.filter.reduction() == FilterReduction::Comparison {
        // Only a link or `--set` gives a COMPARISON_ filter (WebGPU compares depth textures only): its function.
        egui::ComboBox::new("sampler_comparison_func", "ComparisonFunc")
            .selected_text(desc.comparison_func.short_name())
            .show_ui(ui, |ui| {
                for func in texel_core::d3d12_sampler::ComparisonFunc::ALL {
                    ui.selectable_value(&mut desc.comparison_func, func, func.short_name());
                }
            });
    }
    let mut wants_anisotropic = anisotropic;
    if ui.checkbox(&mut wants_anisotropic, "ANISOTROPIC").on_hover_text(text.sampler_anisotropic_hover).changed() {
        desc.filter = if wants_anisotropic { Filter::Anisotropic } else { Filter::MinMagMipLinear };
    }
}

fn address_ui(ui: &mut egui::Ui, desc: &mut SamplerDesc) {
    ui.horizontal_wrapped(|ui| {
        for (name, mode) in
            [("AddressU", &mut desc.address_u), ("AddressV", &mut desc.address_v), ("AddressW", &mut desc.address_w)]
        {
            egui::ComboBox::new(("sampler_address", name), name)
                .selected_text(mode.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_"))
                .show_ui(ui, |ui| {
                    for option in AddressMode::ALL {
                        ui.selectable_value(
                            mode,
                            option,
                            option.d3d12_name().trim_start_matches("D3D12_TEXTURE_ADDRESS_MODE_"),
                        );
                    }
                });
        }
    });
    let border_used = [desc.address_u, desc.address_v, desc.address_w].contains(&AddressMode::Border);
    ui.horizontal_wrapped(|ui| {
        ui.label("BorderColor");
        let mut rgba = egui::Rgba::from_rgba_premultiplied(
            desc.border_color[0],
            desc.border_color[1],
            desc.border_color[2],
            desc.border_color[3],
        );
        if egui::color_picker::color_edit_button_rgba(ui, &mut rgba, egui::color_picker::Alpha::OnlyBlend).changed() {
            desc.border_color = rgba.to_array();
        }
        for (name, value) in border_presets() {
            if ui.selectable_label(desc.border_color == value, name).clicked() {
                desc.border_color = value;
            }
        }
    });
    if !border_used {
        ui.weak(crate::i18n::ui().sampler_border_unused);
    }
}

fn lod_ui(ui: &mut egui::Ui, desc: &mut SamplerDesc) {
    ui.add(egui::Slider::new(&mut desc.mip_lod_bias, BIAS_RANGE).text("MipLODBias").step_by(0.05));
    ui.add(egui::Slider::new(&mut desc.min_lod, 0.0..=LOD_SLIDER_MAX).text("MinLOD").step_by(0.05));
    let mut unlimited = desc.max_lod >= FLOAT32_MAX;
    ui.horizontal(|ui| {
        if ui.checkbox(&mut unlimited, "MaxLOD = D3D12_FLOAT32_MAX").changed() {
            desc.max_lod = if unlimited { FLOAT32_MAX } else { LOD_SLIDER_MAX };
        }
    });
    if !unlimited {
        ui.add(egui::Slider::new(&mut desc.max_lod, 0.0..=LOD_SLIDER_MAX).text("MaxLOD").step_by(0.05));
    }
    if desc.min_lod > desc.max_lod {
        ui.colored_label(ui.visuals().warn_fg_color, crate::i18n::ui().sampler_min_above_max);
    }
}

fn anisotropy_ui(ui: &mut egui::Ui, desc: &mut SamplerDesc, support: BackendSupport) {
    ui.add(egui::Slider::new(&mut desc.max_anisotropy, 1..=MAX_MAX_ANISOTROPY).text("MaxAnisotropy"));
    match desc.anisotropy_use() {
        Ok(AnisotropyUse::Off) => {}
        Ok(AnisotropyUse::Active { .. }) if !support.anisotropic_filtering => {
            ui.colored_label(ui.visuals().warn_fg_color, crate::i18n::ui().sampler_no_anisotropy);
        }
        Ok(rule) => {
            ui.weak(rule.explanation(crate::lecture_text().sampler));
        }
        Err(err) => {
            ui.colored_label(ui.visuals().error_fg_color, err.describe(crate::lecture_text().sampler));
        }
    }
}

fn backend_notes_ui(ui: &mut egui::Ui, desc: &SamplerDesc, support: BackendSupport) {
    let plan = sampler_plan::plan(desc, support, PlanOptions::default());
    let text = crate::i18n::ui();
    if plan.emulations.is_empty() {
        ui.weak(text.sampler_plain_webgpu);
        return;
    }
    ui.label(text.sampler_emulated);
    for emulation in &plan.emulations {
        ui.label(format!("• {}", emulation.text(crate::lecture_text().sampler)));
    }
}
