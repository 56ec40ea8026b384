//! The code panel: the D3D12 C++ and HLSL of the scene on screen (the
//! sampler where a D3D12 program puts it, and the resource path step by
//! step), beside the wgpu Rust and WGSL that actually run, with copy
//! buttons, why the sampler goes where it goes, and a note wherever the web
//! needs emulation. The text is `texel_render::code::scene_code`'s, which
//! `texel code` prints and the test suite compiles.

use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lecture::code_path::sampler::{binding_note, range_notes, w_note};
use texel_core::lecture::code_path::sampler_code::{SamplerCode, code_notes, sampler_code};
use texel_core::sampler_plan::SamplerPlan;
use texel_render::code::SceneCode;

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

/// The sampler tab for a sampler alone (the Crate's 2D texture).
pub fn ui(ui: &mut egui::Ui, desc: &SamplerDesc, plan: &SamplerPlan) {
    sampler_tab(ui, desc, desc, plan, &sampler_code(desc, plan, None));
}

/// The sampler tab: where the sampler goes and why (the code's sampler,
/// `desc`, with a note where the state's AddressW does not count), its four
/// listings, and what the web emulates.
fn sampler_tab(ui: &mut egui::Ui, state: &SamplerDesc, desc: &SamplerDesc, plan: &SamplerPlan, code: &SamplerCode) {
    let text = crate::i18n::ui();
    let words = crate::lecture_text().code;
    ui.label(binding_note(desc, words));
    if let Some(note) = w_note(state, desc, words) {
        ui.label(note);
    }
    for note in range_notes(desc, words) {
        ui.colored_label(ui.visuals().warn_fg_color, note);
    }
    listing(ui, "D3D12 C++", &code.d3d12_cpp.text());
    listing(ui, "HLSL", &code.hlsl.text());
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

/// The lecture's D3D12 path for the scene on screen, one tab per step (the
/// sampler's own code first), each with the wgpu / WGSL that runs. A scene
/// that shows no texture has the sampler tab only.
pub fn path_ui(
    ui: &mut egui::Ui,
    selected: &mut usize,
    code: Option<&SceneCode>,
    desc: &SamplerDesc,
    plan: &SamplerPlan,
) {
    let steps = code.map_or(&[][..], |code| code.steps.as_slice());
    ui.horizontal_wrapped(|ui| {
        ui.selectable_value(selected, 0, crate::lecture_text().code_sampler_tab);
        for (index, step) in steps.iter().enumerate() {
            ui.selectable_value(selected, index + 1, step.title).on_hover_text(step.id);
        }
    });
    if let Some(code) = code {
        let texture = &code.facts.texture;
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
            listing(ui, text.code_d3d12, &step.d3d12.text());
            listing(ui, text.code_wgpu, &step.wgpu);
        }
        None => {
            *selected = 0;
            match code {
                Some(code) => sampler_tab(ui, &code.state_sampler, &code.sampler, &code.plan, &code.sampler_code),
                None => self::ui(ui, desc, plan),
            }
        }
    }
}
