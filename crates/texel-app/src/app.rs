//! The app shell: scene picker and settings on the left (a sheet over the
//! picture on a phone), the viewport in the middle, the status line at the
//! bottom. Where the app is, is the model's (`texel_model::Model`): the
//! shell sends it commands and shows what it says (`commands`); links,
//! history and what a reload keeps are `navigation`; saving the picture is
//! `capture`; one frame, in the order its parts run, is `frame`.

mod capture;
mod commands;
mod files;
mod frame;
mod judge;
mod navigation;
mod present;
mod settings;

pub(crate) use commands::Source;

use crate::panels::{self, status::FrameStats, texture::TransformPanel};
use crate::viewport::SceneViewport;
use texel_core::camera::OrbitCamera;
use texel_core::link::Link;
use texel_model::{ClockCommand, Command, Model};
use texel_render::SceneEntry;
use texel_render::{GpuContext, Scene};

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
    /// The exercises panel's own: the text in its answer fields.
    exercises: panels::exercises::ExercisesPanel,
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
    /// A check's pictures on their way back from the GPU.
    judge: Option<texel_topics::judge::PictureJudge>,
    /// An exercise's target picture on its way back.
    target: Option<texel_topics::judge::PictureJudge>,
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
    /// Presenting: this window is the presenter's or the audience's view (or neither).
    present: crate::present::Role,
    /// The picture framed 4:3, as the book's 800 x 600 window (for comparing with the book).
    book_frame: bool,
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
        let overlay = crate::platform::web::report::benchmarking();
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
            exercises: Default::default(),
            inspector: panels::inspector::Inspector::default(),
            code_tab: 0,
            shown_address: String::new(),
            chosen_language,
            copied_link: None,
            capture: None,
            judge: None,
            target: None,
            capture_full_hd: false,
            overlay,
            book_values: Default::default(),
            cpu_totals: Default::default(),
            sheet_open: false,
            errors_seen: Default::default(),
            restarting: false,
            recovered: crate::recovery::take_recovered(),
            oversized: None,
            present: Default::default(),
            book_frame: false,
        };
        if app.recovered {
            app.message = Some(crate::i18n::ui().device_recovered.to_owned());
        }
        app.follow_model(None);
        app.show_link_notices(&link, &opened);
        // An exercise the link opened shows its target.
        app.start_judging(&opened);
        if let Some(saved) = saved {
            app.book_frame = saved.book_frame;
            let restore = vec![Command::SetState(saved.state), Command::Clock(ClockCommand::SetTime(saved.time))];
            if texel_model::refusals(&app.send(restore, Source::Saved)).next().is_some() {
                app.send(vec![Command::Reset], Source::Panel);
            }
        }
        if app.recovered {
            app.hold_student_code();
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
        // The audience view shows the presenter's state: what is saved is the presenter's.
        if !self.is_audience() {
            storage.set_string(crate::session::STORAGE_KEY, self.saved().to_text());
        }
    }

    fn persist_egui_memory(&self) -> bool {
        !self.is_audience()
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

    /// The picture's size in pixels, as last drawn.
    pub fn picture_size(&self) -> (u32, u32) {
        self.stats.target_size
    }

    /// CPU ms spent in [`TexelApp::frame_ui`] since the start, and where.
    pub fn cpu_totals(&self) -> &panels::status::CpuTotals {
        &self.cpu_totals
    }
}
