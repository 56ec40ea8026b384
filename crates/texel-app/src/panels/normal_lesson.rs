//! The vertex lessons' extras: a normal the student edits, stored as bytes
//! f(x) = 255 (0.5 x + 0.5) and decoded back; the vertex with TexC
//! (chapter 9) and with TangentU (normal mapping) in the book's input
//! layout beside the wgpu vertex layout here; and one texel taken from
//! tangent space to world space and back (`texel_core::lecture::tbn`).

use glam::Vec3;
use texel_core::lecture::catalogue::Catalogue;

/// What runs here: texel_core::mesh::Vertex and its wgpu layout (texel_render::lit).
const WGPU_LAYOUT: &str = "// texel_core::mesh::Vertex { position, normal, tangent, uv } (44 bytes)\n\
wgpu::VertexBufferLayout {\n\
\x20   array_stride: 44,\n\
\x20   step_mode: wgpu::VertexStepMode::Vertex,\n\
\x20   attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32x2],\n\
}\n\
// shader.wgsl: struct VertexIn { @location(0) position, @location(1) normal, @location(2) tangent_u, @location(3) uv }\n";

fn code(ui: &mut egui::Ui, text: &str) {
    let mut shown = text;
    ui.add(egui::TextEdit::multiline(&mut shown).code_editor().desired_rows(2).desired_width(f32::INFINITY));
}

pub fn texcoord_layout_ui(ui: &mut egui::Ui, text: &Catalogue) {
    ui.strong(text.texc_layout_title);
    let (cpp, hlsl) = texel_core::lecture::code_path::texcoord_input_layout();
    code(ui, &format!("{}\n{}", cpp.text(), hlsl.text()));
    ui.label(text.texc_layout_here);
    code(ui, WGPU_LAYOUT);
}

/// What the tangent-to-world example starts from (the student edits both).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TbnInput {
    pub yaw_degrees: f32,
    pub stored: [u8; 3],
}

impl Default for TbnInput {
    fn default() -> Self {
        Self { yaw_degrees: 30.0, stored: [200, 128, 220] }
    }
}

fn vector(v: Vec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

pub fn tbn_ui(ui: &mut egui::Ui, text: &Catalogue, input: &mut TbnInput) {
    use super::value_row;
    ui.strong(text.tbn_title);
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(text.tbn_yaw);
        ui.add(egui::DragValue::new(&mut input.yaw_degrees).range(-180.0..=180.0).speed(1.0).max_decimals(1))
            .labelled_by(label.id);
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(text.tbn_stored);
        for value in &mut input.stored {
            ui.add(egui::DragValue::new(value).range(0..=255)).labelled_by(label.id);
        }
    });
    let e = texel_core::lecture::tbn::example(input.yaw_degrees, input.stored);
    value_row(ui, text.tbn_normal_w, vector(e.normal_w));
    value_row(ui, text.tbn_tangent_w, vector(e.tangent_w));
    value_row(ui, text.tbn_t, vector(e.t));
    value_row(ui, text.tbn_b, vector(e.b));
    value_row(ui, text.tbn_normal_t, vector(e.normal_t));
    value_row(ui, text.tbn_bumped, vector(e.bumped_w));
    value_row(ui, text.tbn_back, vector(e.back_t));
    ui.weak(text.tbn_note);
}

pub fn input_layout_ui(ui: &mut egui::Ui, text: &Catalogue) {
    ui.strong(text.layout_title);
    let (cpp, hlsl) = texel_core::lecture::code_path::normal_map::input_layout();
    code(ui, &format!("{}\n{}", cpp.text(), hlsl.text()));
    code(ui, WGPU_LAYOUT);
}

/// `normal` is what the student edits (any length; it is normalised).
pub fn compression_ui(ui: &mut egui::Ui, text: &Catalogue, normal: &mut [f32; 3]) {
    ui.strong(text.compression_title);
    ui.horizontal_wrapped(|ui| {
        for (value, name) in normal.iter_mut().zip(["x", "y", "z"]) {
            let label = ui.label(name);
            ui.add(egui::DragValue::new(value).range(-1.0..=1.0).speed(0.01).max_decimals(3)).labelled_by(label.id);
        }
    });
    let n = Vec3::from(*normal).normalize_or(Vec3::Z);
    let stored = texel_core::normal_map::encode_texel(n, 1.0);
    let exact = n.to_array().map(|x| 255.0 * (0.5 * x + 0.5));
    let decoded = texel_core::normal_map::decode_texel_normal(stored);
    let error = n.dot(decoded).clamp(-1.0, 1.0).acos().to_degrees();
    use super::value_row;
    value_row(ui, text.compression_normal, format!("({:.4}, {:.4}, {:.4})", n.x, n.y, n.z));
    value_row(
        ui,
        text.compression_stored,
        format!("({:.2}, {:.2}, {:.2}) -> ({}, {}, {})", exact[0], exact[1], exact[2], stored[0], stored[1], stored[2]),
    );
    value_row(ui, text.compression_decoded, format!("({:.4}, {:.4}, {:.4})", decoded.x, decoded.y, decoded.z));
    value_row(ui, text.compression_error, format!("{error:.3}°"));
    ui.weak(text.compression_typo);
}
