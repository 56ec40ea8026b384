//! The lecture's 1D magnification example: a strip of N texels at u, the
//! slide's product, the texel nearest picks, and the two texels and weights
//! linear filtering blends, from the CPU reference sampler.

use texel_core::lecture::catalogue::Catalogue;
use texel_core::lecture::magnification::{MAX_SIZE, SLIDE_SIZE, SLIDE_U, StripExample};

/// The strip the student types in.
#[derive(Clone, Debug, PartialEq)]
pub struct Strip {
    pub size: u32,
    pub u: f64,
}

impl Default for Strip {
    fn default() -> Self {
        Self { size: SLIDE_SIZE, u: SLIDE_U }
    }
}

pub fn ui(ui: &mut egui::Ui, text: &Catalogue, strip: &mut Strip) {
    ui.strong(text.strip_title);
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(text.strip_size);
        ui.add(egui::DragValue::new(&mut strip.size).range(1..=MAX_SIZE)).labelled_by(label.id);
        let label = ui.label(text.strip_u);
        ui.add(egui::DragValue::new(&mut strip.u).range(0.0..=1.0).speed(0.0005).max_decimals(9)).labelled_by(label.id);
        if ui.button(text.strip_slide).clicked() {
            *strip = Strip::default();
        }
    });
    match StripExample::new(strip.size, strip.u) {
        Ok(example) => {
            use super::value_row;
            value_row(ui, text.strip_scaled, format!("{} × {} = {:.4}", example.size, example.u, example.scaled));
            let texel = |index: &dyn std::fmt::Display| crate::i18n::fill(crate::i18n::ui().texel_index, &[index]);
            value_row(ui, text.strip_nearest, texel(&example.point.texel));
            value_row(ui, text.strip_centred, format!("{:.4}", example.centred));
            let [a, b] = example.linear;
            value_row(
                ui,
                text.strip_linear,
                format!("{} × {:.4} + {} × {:.4}", texel(&a.texel), a.weight, texel(&b.texel), b.weight),
            );
        }
        Err(err) => {
            ui.colored_label(ui.visuals().error_fg_color, err.to_string());
        }
    }
    ui.weak(text.strip_definitions);
    ui.weak(text.strip_centres);
    ui.weak(text.strip_source);
}
