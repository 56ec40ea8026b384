//! The frame overlay over the picture: FPS, the app's CPU time per frame
//! (update, encoding and egui's layout), the GPU time from timestamp
//! queries where the device has them, the backend, the adapter and the
//! target's size.

use super::status::FrameStats;
use texel_render::Capabilities;

/// The overlay's rows.
pub fn rows(caps: &Capabilities, stats: &FrameStats, has_timer: bool) -> Vec<(&'static str, String)> {
    let text = crate::i18n::ui();
    let shown = &stats.shown;
    let fps = if shown.interval_ms > 0.0 { format!("{:.0}", 1000.0 / shown.interval_ms) } else { "—".to_owned() };
    let gpu = match (has_timer, shown.gpu_ms) {
        (true, Some(ms)) => format!("{ms:.2} ms"),
        (true, None) => "…".to_owned(),
        (false, _) => text.overlay_not_available.to_owned(),
    };
    vec![
        ("FPS", fps),
        (text.overlay_cpu, format!("{:.2} ms", shown.cpu_ms)),
        (text.overlay_gpu, gpu),
        (text.overlay_backend, caps.backend_label().to_owned()),
        (text.overlay_adapter, caps.adapter_label()),
        (text.overlay_target, format!("{} × {}", stats.target_size.0, stats.target_size.1)),
    ]
}

/// Draws the overlay in the picture's top right corner.
pub fn show(ctx: &egui::Context, viewport: egui::Rect, caps: &Capabilities, stats: &FrameStats, has_timer: bool) {
    if !viewport.is_positive() {
        return;
    }
    egui::Area::new(egui::Id::unique("texel_app::overlay"))
        .fixed_pos(viewport.right_top() + egui::vec2(-8.0, 8.0))
        .pivot(egui::Align2::RIGHT_TOP)
        .interactable(false)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).fill(egui::Color32::from_black_alpha(190)).show(ui, |ui| {
                egui::Grid::new("texel_app::overlay::grid").num_columns(2).show(ui, |ui| {
                    for (name, value) in rows(caps, stats, has_timer) {
                        ui.label(name);
                        ui.monospace(value);
                        ui.end_row();
                    }
                });
            });
        });
}
