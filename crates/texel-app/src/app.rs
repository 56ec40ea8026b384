//! The app shell: scene picker and settings on the left (a sheet over the
//! picture on a phone), the viewport in the middle, the status line at the
//! bottom. Where the app is, is the model's (`texel_model::Model`): the
//! shell sends it commands and shows what it says (`commands`); links,
//! history and what a reload keeps are `navigation`; saving the picture is
//! `capture`.

mod capture;
mod commands;
mod files;
mod navigation;
mod settings;

pub(crate) use commands::Source;

use crate::clock::now_seconds;
use crate::panels::{self, status::FrameStats, texture::TransformPanel};
use crate::viewport::SceneViewport;
use texel_core::camera::OrbitCamera;
use texel_core::link::Link;
use texel_model::{ClockCommand, Command, Model};
use texel_render::SceneEntry;
use texel_render::{FrameInfo, GpuContext, Scene};

/// Longest error text kept for the status line.
const MAX_MESSAGE_CHARS: usize = 300;

pub struct TexelApp {
    gpu: GpuContext,
    render_state: egui_wgpu::RenderState,
    /// Where the app is: the topic, its state, the lesson, the inspected point, the clock.
    model: Model,
    /// The open topic's scene (the model's topic), with its copy of the state the panels edit.
    entry: &'static SceneEntry,
    scene: Box<dyn Scene>,
    default_camera: OrbitCamera,
    viewport: SceneViewport,
    stats: FrameStats,
    transform_panel: TransformPanel,
    last_frame_at: Option<f64>,
    /// The latest error, shown in the status line until the next one.
    message: Option<String>,
    frames_shown: u64,
    first_frame_at: Option<f64>,
    /// Where the viewport is, in points (CSS pixels on the web).
    viewport_rect: egui::Rect,
    /// Files picked or dropped, handed to the scene each frame.
    inbox: crate::file_open::Inbox,
    /// The path typed into the native "Open" field (unused on the web).
    open_path: String,
    /// The lecture panel's own: the 1D example, the byte pattern, the normal.
    lecture: panels::lecture::LecturePanel,
    /// The texel inspector: its switch, the pixel on its way back, its report.
    inspector: panels::inspector::Inspector,
    /// The code panel's tab: 0 the sampler, then the D3D12 path's steps.
    code_tab: usize,
    /// The fragment the address bar shows (`#scene=...&lesson=...`), as last written or followed.
    shown_address: String,
    /// The language the user picked (none: the browser's or the system's).
    chosen_language: Option<crate::i18n::Language>,
    /// The link the "Copy link" button made, shown for copying by hand.
    copied_link: Option<String>,
    /// A screenshot on its way back from the GPU.
    capture: Option<capture::PendingCapture>,
    /// The screenshot size: the viewport's, or 1920 x 1080.
    capture_full_hd: bool,
    /// The frame overlay (FPS, CPU and GPU ms, backend, adapter, size).
    overlay: bool,
    /// The open scene's book values (its default lighting and materials), for the panels' "book:" notes.
    book_values: panels::book::BookValues,
    /// CPU ms spent in `ui` since the start, and where (the browser benchmark's).
    cpu_totals: panels::status::CpuTotals,
    /// Phones: the settings sheet is open over the picture.
    sheet_open: bool,
    /// GPU errors already shown (each is shown and logged once, not per frame).
    errors_seen: std::collections::HashSet<String>,
    /// The device is lost and a restart has been asked for.
    restarting: bool,
    /// This app started after a device loss.
    recovered: bool,
    /// An image larger than the device allows, waiting for the user's answer to "scale it down?".
    oversized: Option<files::Oversized>,
}

impl TexelApp {
    /// Builds the app on eframe's wgpu device, opened where `link` says (a
    /// deep link or the command line): a lesson opens its scene and state,
    /// then the link's `set=` assignments apply. An unknown scene or lesson
    /// falls back to the first scene with a message.
    pub fn new(cc: &eframe::CreationContext<'_>, link: &Link) -> Result<Self, String> {
        let render_state = cc.wgpu_render_state.clone().ok_or(crate::i18n::ui().msg_no_wgpu_renderer)?;
        let stored = cc.storage.and_then(|storage| storage.get_string(crate::session::STORAGE_KEY));
        Self::with_render_state(render_state, &cc.egui_ctx, stored, link)
    }

    /// [`TexelApp::new`] from its parts: egui's wgpu renderer and device, the
    /// context, the stored session (if any) and where to open (also what
    /// `texel bench --ui` builds the app from, without a window).
    pub fn with_render_state(
        render_state: egui_wgpu::RenderState,
        egui_ctx: &egui::Context,
        stored: Option<String>,
        link: &Link,
    ) -> Result<Self, String> {
        let gpu =
            GpuContext::from_parts(&render_state.adapter, render_state.device.clone(), render_state.queue.clone());
        log::info!(
            "Texel Lab on {} ({}), features {:?}",
            gpu.caps.adapter_name,
            gpu.caps.backend_label(),
            gpu.caps.features
        );
        let ctx = egui_ctx.clone();
        gpu.errors.on_lost(move || ctx.request_repaint());
        let (link, saved, dropped) = navigation::starting_point(link, stored);
        let chosen_language =
            saved.as_ref().and_then(|saved| saved.language.as_deref()).and_then(crate::i18n::Language::from_tag);
        crate::i18n::set_language(chosen_language.unwrap_or_else(crate::i18n::preferred_language));
        // Where the link opens, before any scene starts: only that topic's scene is made.
        let mut model = Model::default();
        let opened = model.apply_all(texel_model::link_commands(&link));
        let entry = model.topic().scene();
        let scene = (entry.create)(&gpu).map_err(|err| {
            crate::i18n::fill(crate::i18n::ui().msg_scene_start_failed, &[&crate::scene_words(entry).0, &err])
        })?;
        let viewport = SceneViewport::new(&gpu);
        // The browser benchmark (tests/browser/bench.mjs) reads the overlay's numbers, redrawn every frame.
        #[cfg(target_arch = "wasm32")]
        let overlay = crate::web::benchmarking();
        #[cfg(not(target_arch = "wasm32"))]
        let overlay = false;
        let mut app = Self {
            default_camera: default_camera(entry),
            gpu,
            render_state,
            model,
            entry,
            scene,
            viewport,
            stats: FrameStats::default(),
            transform_panel: TransformPanel::default(),
            last_frame_at: None,
            message: dropped,
            frames_shown: 0,
            first_frame_at: None,
            viewport_rect: egui::Rect::NOTHING,
            inbox: crate::file_open::Inbox::default(),
            open_path: String::new(),
            lecture: panels::lecture::LecturePanel::new(),
            inspector: panels::inspector::Inspector::default(),
            code_tab: 0,
            shown_address: String::new(),
            chosen_language,
            copied_link: None,
            capture: None,
            capture_full_hd: false,
            overlay,
            book_values: Default::default(),
            cpu_totals: Default::default(),
            sheet_open: false,
            errors_seen: Default::default(),
            restarting: false,
            recovered: crate::recovery::take_recovered(),
            oversized: None,
        };
        if app.recovered {
            app.message = Some(crate::i18n::ui().device_recovered.to_owned());
        }
        app.follow_model(None);
        app.show_link_notices(&link, &opened);
        if let Some(saved) = saved {
            let restore = vec![Command::SetState(saved.state), Command::Clock(ClockCommand::SetTime(saved.time))];
            if texel_model::refusals(&app.send(restore, Source::Saved)).next().is_some() {
                app.send(vec![Command::Reset], Source::Panel);
            }
        }
        Ok(app)
    }

    fn show_message(&mut self, message: String) {
        log::warn!("{message}");
        self.message = Some(message.chars().take(MAX_MESSAGE_CHARS).collect());
    }
}

/// The scene's default camera, for double-click and "Reset camera".
fn default_camera(entry: &SceneEntry) -> OrbitCamera {
    (entry.default_state)()
        .get("camera")
        .and_then(|camera| serde_json::from_value(camera.clone()).ok())
        .unwrap_or_default()
}

impl eframe::App for TexelApp {
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(crate::session::STORAGE_KEY, self.saved().to_text());
    }

    /// A setting changed just before a reload or a crash is still there.
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(2)
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.frame_ui(ui, frame.storage_mut());
    }
}

impl TexelApp {
    /// Where the app is: what the commands from its panels, its viewport and its links made.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// CPU ms spent in [`TexelApp::frame_ui`] since the start, and where.
    pub fn cpu_totals(&self) -> &panels::status::CpuTotals {
        &self.cpu_totals
    }

    /// One frame of the app: `storage` is where a lost device's last state is saved.
    pub fn frame_ui(&mut self, ui: &mut egui::Ui, storage: Option<&mut (dyn eframe::Storage + 'static)>) {
        let frame_start = now_seconds();
        if self.frames_shown == 1 {
            // The first frame has been presented by the time the second starts.
            #[cfg(target_arch = "wasm32")]
            crate::web::report_first_frame(
                &self.gpu.caps,
                self.first_frame_at.unwrap_or(frame_start),
                self.viewport_rect,
                self.model.lesson().map(|lesson| lesson.id),
                self.recovered,
            );
        }
        if self.check_device(ui.ctx(), storage) {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        self.follow_address_bar();
        self.inbox.collect_dropped(ui.ctx());
        if self.inspector.poll(&self.gpu, self.scene.as_ref()) {
            ui.ctx().request_repaint();
        }
        self.poll_capture(ui.ctx());
        self.deliver_files();
        self.oversized_ui(ui.ctx());
        for error in self.gpu.errors.take() {
            if self.errors_seen.insert(error.clone()) {
                self.show_message(crate::i18n::fill(crate::i18n::ui().gpu_error, &[&error]));
            }
        }

        egui::Panel::bottom("texel_app::status").show(ui, |ui| {
            panels::status::ui(ui, &self.gpu.caps, &self.stats, self.message.as_deref());
        });
        let phone = panels::layout::is_phone(ui.available_width());
        let mut settings_rect = None;
        if phone {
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
            if self.sheet_open {
                let height = ui.available_height() * 0.55;
                let sheet =
                    egui::Panel::bottom("texel_app::sheet").resizable(true).default_size(height).show(ui, |ui| {
                        panels::layout::touch_style(ui);
                        // Anything wider than the phone scrolls inside the sheet instead of widening it.
                        egui::ScrollArea::both().auto_shrink([false, true]).show(ui, |ui| {
                            ui.set_max_width(ui.available_width());
                            self.settings_ui(ui);
                        });
                    });
                settings_rect = Some(sheet.response.rect);
            }
        } else {
            // The viewport keeps at least half the window: long panel content wraps instead of widening it.
            let max_panel = (ui.available_width() * 0.5).max(280.0);
            let panel = egui::Panel::left("texel_app::settings")
                .resizable(true)
                .default_size(300.0)
                .max_size(max_panel)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.settings_ui(ui));
                });
            settings_rect = Some(panel.response.rect);
        }
        let interval = self.last_frame_at.map_or(0.0, |last| frame_start - last);
        if self.scene.is_animated() {
            self.model.apply(Command::Clock(ClockCommand::Advance(interval as f32)));
        }
        let frame_info = FrameInfo { time: self.model.clock().time, interactive: true };
        let viewport_start = now_seconds();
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
        let viewport_end = now_seconds();
        // The panels' and the viewport's edits of this frame go to the model.
        self.commit_edits();
        self.viewport_rect = shown.response.rect;
        match shown.inner {
            Ok(size) => self.stats.target_size = size,
            Err(err) => self.show_message(err.to_string()),
        }
        self.stats.gpu_ms = self.viewport.gpu_ms(&self.gpu);
        if self.overlay {
            panels::overlay::show(
                ui.ctx(),
                self.viewport_rect,
                &self.gpu.caps,
                &self.stats,
                self.viewport.has_gpu_timer(),
            );
        }

        let frame_end = now_seconds();
        self.stats.record((frame_end - frame_start) * 1000.0, interval * 1000.0);
        self.cpu_totals.add(frame_start, viewport_start, viewport_end, frame_end);
        self.last_frame_at = Some(frame_start);
        self.frames_shown += 1;
        if self.frames_shown == 1 {
            self.first_frame_at = Some(frame_end);
            // Where the first frame's own time went (the browser benchmark lists the marks).
            #[cfg(target_arch = "wasm32")]
            crate::web::startup_mark(&format!(
                "first frame: panels {:.0} ms (slowest sections: {}), viewport {:.0} ms (the scene's first encode and submit, its pipelines' first use)",
                self.cpu_totals.panels,
                self.cpu_totals.slowest_sections(3),
                self.cpu_totals.viewport
            ));
        }
        #[cfg(target_arch = "wasm32")]
        {
            let interacted = ui.input(|i| !i.events.is_empty());
            let link = (interacted || self.frames_shown % 30 == 1).then(|| self.current_link().to_fragment());
            crate::web::report_layout(ui.ctx(), self.viewport_rect, settings_rect, (phone, self.sheet_open), link);
            crate::web::report_bench(self.frames_shown, &self.cpu_totals);
        }
        #[cfg(not(target_arch = "wasm32"))]
        let _ = settings_rect;
        if self.frames_shown == 1 || (self.scene.is_animated() && self.model.clock().playing) || self.overlay {
            ui.ctx().request_repaint();
        }
    }
}

impl TexelApp {
    /// A lost device: save what there is, ask for a new device (the page's
    /// runner or the desktop loop starts the app again) and draw nothing more.
    fn check_device(&mut self, ctx: &egui::Context, storage: Option<&mut (dyn eframe::Storage + 'static)>) -> bool {
        #[cfg(target_arch = "wasm32")]
        let lost = self.gpu.errors.device_lost().or_else(crate::web::context_lost);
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
            crate::web::restart();
            #[cfg(not(target_arch = "wasm32"))]
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        let _ = ctx;
        true
    }
}
