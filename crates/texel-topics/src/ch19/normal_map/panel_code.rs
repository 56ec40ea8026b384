//! The normal-map code panel: the lecture's HLSL (the NormalMap demo's
//! Default.hlsl: VertexIn with TangentU, NormalSampleToWorldSpace, the pixel
//! shader's lines, for the options on screen; texel-core writes it and the
//! test suite compiles it) beside the WGSL that runs here, cut from the
//! scene's own shader so the two cannot drift apart.

use super::scene::SHADER;
use crate::ch19::normal_map::NormalMapOptions;
use texel_core::lecture::code_path::NormalMapShader;
use texel_core::lecture::code_path::normal_map::lecture_listing;

/// The shader's options as the code path takes them.
pub fn shader_options(options: &NormalMapOptions) -> NormalMapShader {
    let mut options = options.clone();
    options.sanitize();
    NormalMapShader {
        enabled: options.enabled,
        strength: options.strength,
        flip_green: options.flip_green,
        two_channel: options.two_channel,
        reflections: options.reflections,
    }
}

/// The WGSL functions (and structs) named `names`, cut from `source`: each
/// from its `fn name(` or `struct name {` line to the closing brace at column 0.
pub fn excerpt(source: &str, names: &[&str]) -> String {
    let lines: Vec<&str> = source.lines().collect();
    let mut out = String::new();
    for name in names {
        let start = lines
            .iter()
            .position(|l| l.starts_with(&format!("fn {name}(")) || l.starts_with(&format!("struct {name} {{")));
        let Some(start) = start else { continue };
        // Keep the comment lines right above it.
        let mut first = start;
        while first > 0 && lines[first - 1].starts_with("//") {
            first -= 1;
        }
        let Some(end) = lines[start..].iter().position(|l| *l == "}") else {
            continue;
        };
        for line in &lines[first..=start + end] {
            out.push_str(line);
            out.push('\n');
        }
        out.push('\n');
    }
    out
}

pub fn ui(ui: &mut egui::Ui, options: &NormalMapOptions) {
    let words = texel_ui::i18n::ui();
    let hlsl = lecture_listing(&shader_options(options)).text();
    let wgsl = excerpt(SHADER, &["VertexIn", "decode_tangent_normal", "normal_sample_to_world_space"]);
    for (title, text) in
        [(super::words::ui().normal_code_hlsl, hlsl.as_str()), (super::words::ui().normal_code_wgsl, wgsl.as_str())]
    {
        ui.horizontal(|ui| {
            ui.strong(title);
            if ui.small_button(words.copy).clicked() {
                ui.ctx().copy_text(text.to_owned());
            }
        });
        let mut shown = text;
        ui.add(egui::TextEdit::multiline(&mut shown).code_editor().desired_rows(4).desired_width(f32::INFINITY));
    }
    ui.weak(super::words::ui().normal_code_column_major);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_excerpt_holds_the_tbn_code_of_the_running_shader() {
        let wgsl = excerpt(SHADER, &["VertexIn", "normal_sample_to_world_space"]);
        assert!(wgsl.contains("struct VertexIn {"), "{wgsl}");
        assert!(wgsl.contains("fn normal_sample_to_world_space("), "{wgsl}");
        assert!(wgsl.contains("cross("), "B = N x T is in it: {wgsl}");
        assert!(wgsl.trim_end().ends_with('}'));
    }
}
