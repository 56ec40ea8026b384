//! One frame of the app, in the order its parts run: what arrived since the
//! last frame (a lost device, the address bar, files, the inspector's
//! pixel, errors), the panels (a side panel, or a sheet on a phone), the
//! viewport, then the frame's figures and, on the web, what the page reads.

use super::TexelApp;
use crate::clock::now_seconds;
use crate::panels;
use texel_model::{ClockCommand, Command};
use texel_render::FrameInfo;

/// The book's window, 800 x 600.
const BOOK_FRAME_ASPECT: f32 = 800.0 / 600.0;

/// When a frame's parts began and ended (seconds, [`now_seconds`]).
struct FrameTimes {
    start: f64,
    viewport_start: f64,
    viewport_end: f64,
    /// Since the previous frame began.
    interval: f64,
}

impl TexelApp {
    /// One frame of the app: `storage` is where a lost device's last state is saved.
    pub fn frame_ui(&mut self, ui: &mut egui::Ui, storage: Option<&mut (dyn eframe::Storage + 'static)>) {
        let start = now_seconds();
        #[cfg(target_arch = "wasm32")]
        self.report_first_frame(start);
        if self.check_device(ui.ctx(), storage) {
            return;
        }
        if self.is_audience() {
            self.take_arrivals(ui.ctx());
            self.audience_frame(ui);
            self.frames_shown += 1;
            return;
        }
        self.take_arrivals(ui.ctx());
        self.present_key(ui.ctx());
        self.presenter_input(ui.ctx());
        let (phone, settings_rect) = self.panels_ui(ui);
        let interval = self.last_frame_at.map_or(0.0, |last| start - last);
        if self.scene.is_animated() {
            self.model.apply(Command::Clock(ClockCommand::Advance(interval as f32)));
        }
        let viewport_start = now_seconds();
        self.viewport_ui(ui);
        let times = FrameTimes { start, viewport_start, viewport_end: now_seconds(), interval };
        // The panels' and the viewport's edits of this frame go to the model.
        self.commit_edits();
        self.presenter_output(ui.ctx());
        self.finish_frame(&times);
        #[cfg(target_arch = "wasm32")]
        self.report_to_page(ui, phone, settings_rect);
        #[cfg(not(target_arch = "wasm32"))]
        let _ = (phone, settings_rect);
        if self.frames_shown == 1 || (self.scene.is_animated() && self.model.clock().playing) || self.overlay {
            ui.ctx().request_repaint();
        }
        if self.presenting() {
            // The presenter's clock and timer tick; the native audience window draws with this one.
            ui.ctx().request_repaint_after(std::time::Duration::from_millis(500));
        }
    }

    /// P starts presenting (with no text field taking the keys).
    fn present_key(&mut self, ctx: &egui::Context) {
        if !self.presenting() && !ctx.egui_wants_keyboard_input() && ctx.input(|i| i.key_pressed(egui::Key::P)) {
            self.begin_presenting();
        }
    }

    /// What arrived since the last frame: the address bar, dropped and
    /// picked files, the inspected pixel, a saved picture, GPU errors.
    fn take_arrivals(&mut self, ctx: &egui::Context) {
        #[cfg(target_arch = "wasm32")]
        self.follow_address_bar();
        self.inbox.collect_dropped(ctx);
        if self.inspector.poll(&self.gpu, self.scene.as_mut()) {
            ctx.request_repaint();
        }
        self.poll_capture(ctx);
        self.poll_judge(ctx);
        self.follow_picture_size();
        self.deliver_files();
        self.oversized_ui(ctx);
        for error in self.gpu.errors.take() {
            if self.errors_seen.insert(error.clone()) {
                self.show_message(crate::i18n::fill(crate::i18n::ui().gpu_error, &[&error]));
            }
        }
    }

    /// The status line and the settings: a side panel, or on a phone a bar
    /// with a sheet under the picture. Returns (phone, the settings' rect).
    fn panels_ui(&mut self, ui: &mut egui::Ui) -> (bool, Option<egui::Rect>) {
        egui::Panel::bottom("texel_app::status").show(ui, |ui| {
            panels::status::ui(ui, &self.gpu.caps, &self.stats, self.message.as_deref());
        });
        let phone = panels::layout::is_phone(ui.available_width());
        if self.presenting() {
            self.presenter_panel(ui);
        }
        if phone {
            return (true, self.phone_sheet_ui(ui));
        }
        // The viewport keeps at least half the window: long panel content wraps instead of widening it.
        let max_panel = (ui.available_width() * 0.5).max(280.0);
        let panel = egui::Panel::left("texel_app::settings")
            .resizable(true)
            .default_size(300.0)
            .max_size(max_panel)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.settings_ui(ui));
            });
        (false, Some(panel.response.rect))
    }

    /// A phone: the bar that opens the settings sheet, and the sheet when open.
    fn phone_sheet_ui(&mut self, ui: &mut egui::Ui) -> Option<egui::Rect> {
        egui::Panel::top("texel_app::sheet_bar").show(ui, |ui| {
            panels::layout::touch_style(ui);
            ui.horizontal(|ui| {
                let text = crate::i18n::ui();
                let label = if self.sheet_open { text.hide_settings } else { text.show_settings };
                let toggle = ui.button(label);
                panels::layout::mark(ui, "sheet", &toggle);
                if toggle.clicked() {
                    self.sheet_open = !self.sheet_open;
                }
                ui.strong(crate::scene_words(self.entry).0);
            });
        });
        if !self.sheet_open {
            return None;
        }
        let height = ui.available_height() * 0.55;
        let sheet = egui::Panel::bottom("texel_app::sheet").resizable(true).default_size(height).show(ui, |ui| {
            panels::layout::touch_style(ui);
            // Anything wider than the phone scrolls inside the sheet instead of widening it.
            egui::ScrollArea::both().auto_shrink([false, true]).show(ui, |ui| {
                ui.set_max_width(ui.available_width());
                self.settings_ui(ui);
            });
        });
        Some(sheet.response.rect)
    }

    /// The picture: the scene drawn at the model's time, with the frame overlay on top.
    fn viewport_ui(&mut self, ui: &mut egui::Ui) {
        // Presenting frames the picture as the audience's; else 4:3 when asked, as the book's window.
        if !self.presenting() {
            self.viewport.aspect = self.book_frame.then_some(BOOK_FRAME_ASPECT);
        }
        self.viewport.times_gpu = self.overlay;
        let frame_info = FrameInfo { time: self.model.clock().time, interactive: true };
        let shown = egui::CentralPanel::default().frame(egui::Frame::NONE).show(ui, |ui| {
            self.viewport.show(
                ui,
                (&self.gpu, &self.render_state),
                self.scene.as_mut(),
                frame_info,
                &self.default_camera,
                &mut self.inspector,
            )
        });
        self.viewport_rect = shown.response.rect;
        match shown.inner {
            Ok(size) => self.stats.target_size = size,
            Err(err) => self.show_message(err.to_string()),
        }
        if self.overlay {
            self.stats.gpu_ms = self.viewport.gpu_ms(&self.gpu);
            panels::overlay::show(
                ui.ctx(),
                self.viewport_rect,
                &self.gpu.caps,
                &self.stats,
                self.viewport.has_gpu_timer(),
            );
        }
    }

    /// The frame's figures: its time, where it went, and after the first
    /// frame where the first frame's time went.
    fn finish_frame(&mut self, times: &FrameTimes) {
        let end = now_seconds();
        self.stats.record((end - times.start) * 1000.0, times.interval * 1000.0);
        self.cpu_totals.add(times.start, times.viewport_start, times.viewport_end, end);
        self.last_frame_at = Some(times.start);
        self.frames_shown += 1;
        if self.frames_shown == 1 {
            self.first_frame_at = Some(end);
            // Where the first frame's own time went (the browser benchmark lists the marks).
            #[cfg(target_arch = "wasm32")]
            crate::platform::web::report::startup_mark(&format!(
                "first frame: panels {:.0} ms (slowest sections: {}), viewport {:.0} ms (the scene's first encode and submit, its pipelines' first use)",
                self.cpu_totals.panels,
                self.cpu_totals.slowest_sections(3),
                self.cpu_totals.viewport
            ));
        }
    }

    /// The first frame has been presented by the time the second starts.
    #[cfg(target_arch = "wasm32")]
    fn report_first_frame(&self, frame_start: f64) {
        if self.frames_shown == 1 {
            crate::platform::web::report::report_first_frame(
                &self.gpu.caps,
                self.first_frame_at.unwrap_or(frame_start),
                self.viewport_rect,
                self.model.lesson().map(|lesson| lesson.id),
                self.recovered,
            );
        }
    }

    /// What the page and the browser tests read: the layout, the link, the CPU figures.
    #[cfg(target_arch = "wasm32")]
    fn report_to_page(&mut self, ui: &egui::Ui, phone: bool, settings: Option<egui::Rect>) {
        use crate::platform::web::report;
        let interacted = ui.input(|i| !i.events.is_empty());
        let link = (interacted || self.frames_shown % 30 == 1).then(|| self.current_link().to_fragment());
        let layout = report::Layout {
            viewport: self.viewport_rect,
            settings,
            screen: ui.ctx().content_rect(),
            phone,
            sheet_open: self.sheet_open,
            controls: panels::layout::take_controls(ui.ctx()).0.into_iter().collect(),
        };
        report::report_layout(layout, link);
        let cpu = &self.cpu_totals;
        // A shader exercise's code as the scene took it: compiling, or the line it fails at.
        let code = self.model.exercise().and_then(|work| work.exercise().check.shader_path()).and_then(|_| {
            self.scene.student_code().map(|status| match status {
                Ok(_) => serde_json::json!({ "ok": true }),
                Err(err) => serde_json::json!({ "ok": false, "line": err.line, "message": err.message }),
            })
        });
        let checking = self.exercises.checking;
        let exercise = self.model.exercise().map(|work| {
            let id = work.exercise().id;
            serde_json::json!({
                "id": id,
                "work": work.work,
                "verdict": work.verdict,
                "code": code,
                "checking": checking,
                "student": work.student,
                "hints": work.hints,
                "solutionShown": work.solution_shown,
            })
            .to_string()
        });
        report::report_exercise(exercise);
        report::report_bench(&report::CpuFigures {
            frames: self.frames_shown,
            all: cpu.all,
            panels: cpu.panels,
            viewport: cpu.viewport,
            sections: &cpu.sections,
        });
    }

    /// A lost device: save what there is, ask for a new device (the page's
    /// runner or the desktop loop starts the app again) and draw nothing more.
    fn check_device(&mut self, ctx: &egui::Context, storage: Option<&mut (dyn eframe::Storage + 'static)>) -> bool {
        #[cfg(target_arch = "wasm32")]
        let lost = self.gpu.errors.device_lost().or_else(crate::platform::web::context::context_lost);
        #[cfg(not(target_arch = "wasm32"))]
        let lost = self.gpu.errors.device_lost();
        let Some(lost) = lost else { return false };
        if !self.restarting {
            self.restarting = true;
            log::warn!("the GPU device was lost ({lost}); starting a new one");
            if let Some(storage) = storage {
                eframe::App::save(self, storage);
                storage.flush();
            }
            crate::recovery::request_restart();
            #[cfg(target_arch = "wasm32")]
            crate::platform::web::context::restart();
            #[cfg(not(target_arch = "wasm32"))]
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        let _ = ctx;
        true
    }
}
