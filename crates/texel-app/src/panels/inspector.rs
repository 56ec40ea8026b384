//! The texel inspector's panel: a switch (clicks in the picture inspect
//! instead of nothing; a long press always does on a touch screen), the
//! pixel on its way back from the GPU, and its report, number by number.

use texel_core::inspect::{Magnifier, Report};
use texel_render::lit_world::PendingPixel;
use texel_render::{GpuContext, Scene};

#[derive(Default)]
pub struct Inspector {
    /// Clicks in the picture inspect the pixel under them.
    pub on: bool,
    pending: Option<PendingPixel>,
    /// The last report, or why there is none.
    shown: Option<Result<Box<Report>, String>>,
    /// The pixel the rows are about (drawn as a marker in the picture).
    pub pixel: Option<[u32; 2]>,
    /// A point (fractions of the picture) to inspect once it is drawn: a link's `inspect=`.
    pub wanted: Option<[f32; 2]>,
    /// The inspected point, in fractions of the picture (what a link carries).
    pub point: Option<[f32; 2]>,
}

impl Inspector {
    /// Off, or on and waiting to inspect `point` (fractions of the picture) once it is drawn.
    pub fn at(point: Option<[f32; 2]>) -> Self {
        Self { on: point.is_some(), wanted: point, ..Self::default() }
    }

    /// The inspected point (or the one waiting to be), while the inspector is on.
    pub fn point(&self) -> Option<[f32; 2]> {
        self.on.then_some(self.wanted.or(self.point)).flatten()
    }

    /// A new pixel to wait for (the previous one, if still on its way, is dropped).
    pub fn request(&mut self, pending: PendingPixel) {
        self.pixel = Some(pending.pixel);
        self.pending = Some(pending);
    }

    /// Forget everything (another scene).
    pub fn clear(&mut self) {
        self.wanted = None;
        self.point = None;
        self.pending = None;
        self.shown = None;
        self.pixel = None;
    }

    /// Takes the pixel's words if they are back and makes the report.
    /// Returns whether it is still waiting (the app then draws again).
    pub fn poll(&mut self, gpu: &GpuContext, scene: &mut dyn Scene) -> bool {
        let Some(pending) = &self.pending else { return false };
        let Some(words) = pending.try_take(gpu) else { return true };
        let [x, y] = pending.pixel;
        let shown = match words.and_then(|words| scene.inspection_report(pending, &words)) {
            Ok(Some(report)) => Ok(report),
            Ok(None) => Err(crate::i18n::fill(crate::i18n::ui().inspector_no_item, &[&x, &y])),
            Err(err) => Err(err.to_string()),
        };
        self.pending = None;
        self.show(shown);
        false
    }

    /// Shows a report (or why there is none) in the panel.
    pub fn show(&mut self, shown: Result<Report, String>) {
        #[cfg(target_arch = "wasm32")]
        match &shown {
            Ok(report) => crate::platform::web::report::report_inspection(report),
            Err(message) => crate::platform::web::report::report_inspection_message(message),
        }
        self.pixel = shown.as_ref().ok().map(|report| report.pixel).or(self.pixel);
        self.shown = Some(shown.map(Box::new));
    }

    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let text = crate::i18n::ui();
        ui.checkbox(&mut self.on, text.inspector_switch);
        if self.pending.is_some() {
            ui.weak(text.inspector_reading);
        }
        match &self.shown {
            None => {
                ui.weak(text.inspector_intro);
            }
            Some(Err(message)) => {
                ui.label(message);
            }
            Some(Ok(report)) => {
                if let Some(magnifier) = &report.magnifier {
                    magnifier_ui(ui, magnifier);
                }
                for (name, value) in report.rows_in(crate::lecture_text().inspect) {
                    super::value_row(ui, &name, value);
                }
            }
        }
    }
}

/// The texels around the sample on the finest level it read: each texel a
/// square in its colour, the texel boundaries drawn, the taps outlined with
/// their weights, the sample position a dot.
fn magnifier_ui(ui: &mut egui::Ui, magnifier: &Magnifier) {
    let side = ui.available_width().clamp(120.0, 240.0);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let cell = side / magnifier.side as f32;
    let encode = |v: f32| texel_core::image::srgb::linear_to_byte(v);
    for row in 0..magnifier.side {
        for column in 0..magnifier.side {
            let Some(texel) = magnifier.texels.get((row * magnifier.side + column) as usize) else { continue };
            let at = rect.min + egui::vec2(column as f32 * cell, row as f32 * cell);
            let colour = egui::Color32::from_rgb(encode(texel[0]), encode(texel[1]), encode(texel[2]));
            painter.rect_filled(egui::Rect::from_min_size(at, egui::vec2(cell, cell)), 0.0, colour);
        }
    }
    let grid = egui::Stroke::new(1.0, egui::Color32::from_black_alpha(120));
    for i in 0..=magnifier.side {
        let t = i as f32 * cell;
        painter.line_segment([rect.min + egui::vec2(t, 0.0), rect.min + egui::vec2(t, side)], grid);
        painter.line_segment([rect.min + egui::vec2(0.0, t), rect.min + egui::vec2(side, t)], grid);
    }
    let tap_stroke = egui::Stroke::new(2.0, egui::Color32::from_rgb(255, 220, 0));
    for ([column, row], weight) in &magnifier.taps {
        let at = rect.min + egui::vec2(*column as f32 * cell, *row as f32 * cell);
        let square = egui::Rect::from_min_size(at, egui::vec2(cell, cell)).shrink(1.0);
        painter.rect_stroke(square, 0.0, tap_stroke, egui::StrokeKind::Inside);
        painter.text(
            square.center(),
            egui::Align2::CENTER_CENTER,
            format!("{weight:.2}"),
            egui::FontId::monospace(10.0),
            egui::Color32::WHITE,
        );
    }
    let sample = rect.min
        + egui::vec2(
            (magnifier.at[0] - magnifier.origin[0] as f32) * cell,
            (magnifier.at[1] - magnifier.origin[1] as f32) * cell,
        );
    painter.circle_filled(sample, 3.5, egui::Color32::from_rgb(255, 60, 60));
    let last = magnifier.origin.map(|o| o + i64::from(magnifier.side) - 1);
    let at = magnifier.at.map(|a| format!("{a:.2}"));
    ui.weak(crate::i18n::fill(
        crate::i18n::ui().inspector_magnifier,
        &[&magnifier.level, &magnifier.origin[0], &magnifier.origin[1], &last[0], &last[1], &at[0], &at[1]],
    ));
}
