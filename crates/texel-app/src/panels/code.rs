//! The code panel: the D3D12 C++ and HLSL that match the current sampler,
//! beside the wgpu Rust and WGSL that actually run, with copy buttons and
//! a note wherever the web needs emulation.

use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lecture::code_path::{CodeStep, TextureFacts, code_path};
use texel_core::sampler_code::{code_notes, sampler_code};
use texel_core::sampler_plan::SamplerPlan;

fn listing(ui: &mut egui::Ui, title: &str, text: &str) {
    ui.horizontal(|ui| {
        ui.strong(title);
        let words = crate::i18n::ui();
        if ui.small_button(words.copy).on_hover_text(crate::i18n::fill(words.copy_hover, &[&title])).clicked() {
            ui.ctx().copy_text(text.to_owned());
        }
    });
    let mut shown = text;
    ui.add(egui::TextEdit::multiline(&mut shown).code_editor().desired_rows(2).desired_width(f32::INFINITY));
}

pub fn ui(ui: &mut egui::Ui, desc: &SamplerDesc, plan: &SamplerPlan) {
    let text = crate::i18n::ui();
    let code = sampler_code(desc, plan);
    listing(ui, "D3D12 C++", &code.d3d12_cpp);
    listing(ui, "HLSL", &code.hlsl);
    listing(ui, "wgpu (Rust)", &code.wgpu_rust);
    listing(ui, "WGSL", &code.wgsl);
    let notes = code_notes(plan, crate::lecture_text().sampler);
    if notes.is_empty() {
        ui.weak(text.code_nothing_emulated);
    } else {
        ui.label(text.code_web_emulates);
        for note in &notes {
            ui.label(format!("• {note}"));
        }
    }
}

/// The lecture's D3D12 path for the texture on screen, one tab per step
/// (the sampler's own code first), each with the wgpu / WGSL that runs.
pub fn path_ui(
    ui: &mut egui::Ui,
    selected: &mut usize,
    texture: Option<&TextureFacts>,
    desc: &SamplerDesc,
    plan: &SamplerPlan,
    back_buffer: Option<texel_core::state::ColourSpace>,
) {
    let steps: Vec<CodeStep> = texture.map(|t| code_path(t, desc, plan, back_buffer)).unwrap_or_default();
    ui.horizontal_wrapped(|ui| {
        ui.selectable_value(selected, 0, crate::lecture_text().code_sampler_tab);
        for (index, step) in steps.iter().enumerate() {
            ui.selectable_value(selected, index + 1, step.title).on_hover_text(step.id);
        }
    });
    if let Some(texture) = texture {
        ui.weak(crate::i18n::fill(
            crate::i18n::ui().code_texture_facts,
            &[
                &crate::lecture_text().code_live_values,
                &texture.name,
                &texture.dxgi_format,
                &texture.width,
                &texture.height,
                &texture.mip_levels,
                &texture.heap_index,
                &texture.heap_size,
            ],
        ));
    }
    match selected.checked_sub(1).and_then(|index| steps.get(index)) {
        Some(step) => {
            let text = crate::lecture_text();
            listing(ui, text.code_d3d12, &step.d3d12);
            listing(ui, text.code_wgpu, &step.wgpu);
        }
        None => {
            *selected = 0;
            self::ui(ui, desc, plan);
        }
    }
}
