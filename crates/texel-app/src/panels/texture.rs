//! The texture-transform panel: for the selected object its gTexTransform
//! (per object) and its material's gMatTransform (per material), each as
//! scale, translation and rotation with optional animation, and the 4x4
//! matrices as the HLSL shader receives them.

use texel_core::lecture::code_path::Demo;
use texel_core::lecture::transform_code::{TransformKind, cpp, vertex_shader};
use texel_core::texture_transform::{Pivot, TextureTransform};
use texel_render::scene::TransformsFacet;

/// Which object the panel edits, kept across frames.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TransformPanel {
    pub selected: usize,
}

impl TransformPanel {
    /// `demo`: the book's project the code goes into.
    pub fn ui(&mut self, ui: &mut egui::Ui, facet: TransformsFacet<'_>, time: f32, demo: Demo) {
        let TransformsFacet { transforms, links } = facet;
        if links.is_empty() {
            return;
        }
        let text = crate::i18n::ui();
        self.selected = self.selected.min(links.len() - 1);
        if links.len() > 1 {
            ui.horizontal_wrapped(|ui| {
                ui.label(text.transform_object);
                for (index, (object, _)) in links.iter().enumerate() {
                    ui.selectable_value(&mut self.selected, index, *object);
                }
            });
        }
        let (object, material) = links[self.selected];
        ui.weak(text.transform_note);
        egui::CollapsingHeader::new(crate::i18n::fill(text.transform_tex_header, &[&object])).default_open(true).show(
            ui,
            |ui| {
                let transform = transforms.objects.entry(object.to_owned()).or_default();
                transform_ui(ui, transform, time, object);
                code_ui(ui, TransformKind::Object, object, transform, demo);
            },
        );
        egui::CollapsingHeader::new(crate::i18n::fill(text.transform_mat_header, &[&material]))
            .default_open(true)
            .show(ui, |ui| {
                let transform = transforms.materials.entry(material.to_owned()).or_default();
                transform_ui(ui, transform, time, material);
                code_ui(ui, TransformKind::Material, material, transform, demo);
            });
    }
}

fn pair(ui: &mut egui::Ui, label: &str, value: &mut [f32; 2], speed: f64) {
    ui.horizontal(|ui| {
        ui.label(label);
        ui.add(egui::DragValue::new(&mut value[0]).speed(speed).prefix("u "));
        ui.add(egui::DragValue::new(&mut value[1]).speed(speed).prefix("v "));
    });
}

/// One transform's editor and matrix.
pub fn transform_ui(ui: &mut egui::Ui, transform: &mut TextureTransform, time: f32, id: &str) {
    let text = crate::i18n::ui();
    ui.horizontal(|ui| {
        ui.label(text.transform_scale);
        ui.add(egui::DragValue::new(&mut transform.scale[0]).speed(0.05).range(0.01..=64.0).prefix("u "));
        ui.add(egui::DragValue::new(&mut transform.scale[1]).speed(0.05).range(0.01..=64.0).prefix("v "));
    });
    pair(ui, text.transform_translation, &mut transform.translation, 0.01);
    ui.horizontal(|ui| {
        ui.label(text.transform_rotation);
        ui.add(egui::DragValue::new(&mut transform.rotation_degrees).speed(1.0).suffix("°"));
        ui.radio_value(&mut transform.pivot, Pivot::Origin, text.transform_about_origin);
        ui.radio_value(&mut transform.pivot, Pivot::Center, text.transform_about_centre);
    });
    pair(ui, text.transform_scroll, &mut transform.translation_per_second, 0.005);
    ui.horizontal(|ui| {
        ui.label(text.transform_spin);
        ui.add(egui::DragValue::new(&mut transform.rotation_degrees_per_second).speed(1.0).suffix("°"));
        ui.checkbox(&mut transform.wrap_translation, text.transform_wrap);
    });
    ui.label(text.transform_matrix_caption);
    matrix_ui(ui, &transform.hlsl_rows_at(time), id);
}

pub fn matrix_ui(ui: &mut egui::Ui, rows: &[[f32; 4]; 4], id: &str) {
    egui::Grid::new(("matrix", id)).striped(true).show(ui, |ui| {
        for row in rows {
            for value in row {
                ui.monospace(format!("{value:>7.3}"));
            }
            ui.end_row();
        }
    });
}

/// The C++ that builds this transform and the HLSL that applies it, with the current values.
fn code_ui(ui: &mut egui::Ui, kind: TransformKind, name: &str, transform: &TextureTransform, demo: Demo) {
    egui::CollapsingHeader::new(crate::lecture_text().transform_code)
        .id_salt(("transform_code", name))
        .default_open(false)
        .show(ui, |ui| {
            for text in [cpp(kind, name, transform, demo).text(), vertex_shader(demo).text()] {
                if ui.small_button(crate::i18n::ui().copy).clicked() {
                    ui.ctx().copy_text(text.clone());
                }
                let mut shown = text.as_str();
                ui.add(
                    egui::TextEdit::multiline(&mut shown).code_editor().desired_rows(2).desired_width(f32::INFINITY),
                );
            }
        });
}
