//! The texel inspector's panel: a switch (clicks in the picture inspect
//! instead of nothing; a long press always does on a touch screen), the
//! pixel on its way back from the GPU, and its report, number by number.

use texel_render::lit_world::PendingPixel;
use texel_render::{GpuContext, Scene};

#[derive(Default)]
pub struct Inspector {
    /// Clicks in the picture inspect the pixel under them.
    pub on: bool,
    pending: Option<PendingPixel>,
    /// The last report's rows, or why there is none.
    shown: Option<Result<Vec<(String, String)>, String>>,
    /// The pixel the rows are about (drawn as a marker in the picture).
    pub pixel: Option<[u32; 2]>,
    /// A point (fractions of the picture) to inspect once it is drawn: a link's `inspect=`.
    pub wanted: Option<[f32; 2]>,
}

impl Inspector {
    /// Off, or on and waiting to inspect `point` (fractions of the picture) once it is drawn.
    pub fn at(point: Option<[f32; 2]>) -> Self {
        Self { on: point.is_some(), wanted: point, ..Self::default() }
    }

    /// A new pixel to wait for (the previous one, if still on its way, is dropped).
    pub fn request(&mut self, pending: PendingPixel) {
        self.pixel = Some(pending.pixel);
        self.pending = Some(pending);
    }

    /// Forget everything (another scene).
    pub fn clear(&mut self) {
        self.wanted = None;
        self.pending = None;
        self.shown = None;
        self.pixel = None;
    }

    /// Takes the pixel's words if they are back and makes the report.
    /// Returns whether it is still waiting (the app then draws again).
    pub fn poll(&mut self, gpu: &GpuContext, scene: &dyn Scene) -> bool {
        let Some(pending) = &self.pending else { return false };
        let Some(words) = pending.try_take(gpu) else { return true };
        let [x, y] = pending.pixel;
        self.shown = Some(match words.and_then(|words| scene.inspection_report(pending, &words)) {
            Ok(Some(report)) => {
                #[cfg(target_arch = "wasm32")]
                crate::web::report_inspection(&report);
                Ok(report.rows())
            }
            Ok(None) => Err(format!("pixel ({x}, {y}) shows no textured item")),
            Err(err) => Err(err.to_string()),
        });
        self.pending = None;
        false
    }

    pub fn ui(&mut self, ui: &mut egui::Ui) {
        ui.checkbox(&mut self.on, "Inspect: click a pixel (or long-press)");
        if self.pending.is_some() {
            ui.weak("Reading the pixel back from the GPU…");
        }
        match &self.shown {
            None => {
                ui.weak("How the GPU got the pixel's colour: uv, texC, derivatives, LOD, mips, taps and weights, the CPU reference beside the GPU's sample, then the lighting.");
            }
            Some(Err(message)) => {
                ui.label(message);
            }
            Some(Ok(rows)) => {
                for (name, value) in rows {
                    super::value_row(ui, name, value.clone());
                }
            }
        }
    }
}
