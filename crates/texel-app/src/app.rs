//! The app shell: scene picker and settings on the left, the viewport in
//! the middle, the status line at the bottom.

use crate::clock::now_seconds;
use crate::panels::{self, animation::AnimationClock, section, status::FrameStats, texture::TransformPanel};
use crate::viewport::SceneViewport;
use texel_core::camera::OrbitCamera;
use texel_core::lecture::lessons::LESSONS;
use texel_core::link::Link;
use texel_render::{FrameInfo, GpuContext, Scene};
use texel_render::{SceneEntry, registry};

/// Longest error text kept for the status line.
const MAX_MESSAGE_CHARS: usize = 300;

pub struct TexelApp {
    gpu: GpuContext,
    render_state: egui_wgpu::RenderState,
    entry: &'static SceneEntry,
    scene: Box<dyn Scene>,
    default_camera: OrbitCamera,
    viewport: SceneViewport,
    stats: FrameStats,
    /// The scene's animation time (play, pause, step, scrub).
    clock: AnimationClock,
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
    /// The lecture track: which lesson is followed, the 1D example, the byte pattern.
    lecture: panels::lecture::LecturePanel,
    /// The texel inspector: its switch, the pixel on its way back, its report.
    inspector: panels::inspector::Inspector,
    /// The code panel's tab: 0 the sampler, then the D3D12 path's steps.
    code_tab: usize,
}

impl TexelApp {
    /// Builds the app on eframe's wgpu device, opened where `link` says (a
    /// deep link or the command line): a lesson opens its scene and state,
    /// then the link's `set=` assignments apply. An unknown scene or lesson
    /// falls back to the first scene with a message.
    pub fn new(cc: &eframe::CreationContext<'_>, link: &Link) -> Result<Self, String> {
        let render_state =
            cc.wgpu_render_state.clone().ok_or("eframe started without its wgpu renderer, which Texel Lab needs")?;
        let gpu =
            GpuContext::from_parts(&render_state.adapter, render_state.device.clone(), render_state.queue.clone());
        log::info!(
            "Texel Lab on {} ({}), features {:?}",
            gpu.caps.adapter_name,
            gpu.caps.backend_label(),
            gpu.caps.features
        );
        let mut message = None;
        let lesson = link.lesson.as_deref().and_then(|id| {
            let found = texel_core::lecture::lessons::find(id);
            if found.is_none() {
                message = Some(format!("the link names no lesson `{id}`"));
            }
            found
        });
        let initial_scene = lesson.map(|(_, lesson)| lesson.scene).or(link.scene.as_deref());
        let entry = match initial_scene.map(registry::find) {
            Some(Ok(entry)) => entry,
            Some(Err(err)) => {
                message = Some(err.to_string());
                &registry::SCENES[0]
            }
            None => &registry::SCENES[0],
        };
        let mut scene =
            (entry.create)(&gpu).map_err(|err| format!("the {} scene could not start: {err}", entry.title))?;
        let lesson_set = lesson.filter(|(_, l)| l.scene == entry.name).map_or(&[][..], |(_, l)| l.set);
        for set in [lesson_set, &link.set.iter().map(String::as_str).collect::<Vec<_>>()] {
            if let Err(err) = texel_render::scene::apply_assignments(scene.as_mut(), set) {
                message = Some(format!("the link's state: {err}"));
            }
        }
        let mut lecture = panels::lecture::LecturePanel::new();
        lecture.current = lesson.map(|(index, _)| index);
        let viewport = SceneViewport::new(&gpu);
        Ok(Self {
            default_camera: default_camera(entry),
            gpu,
            render_state,
            entry,
            scene,
            viewport,
            stats: FrameStats::default(),
            clock: AnimationClock::default(),
            transform_panel: TransformPanel::default(),
            last_frame_at: None,
            message,
            frames_shown: 0,
            first_frame_at: None,
            viewport_rect: egui::Rect::NOTHING,
            inbox: crate::file_open::Inbox::default(),
            open_path: String::new(),
            lecture,
            inspector: panels::inspector::Inspector::at(
                link.inspect_point().or(lesson.and_then(|(_, lesson)| lesson.inspect)),
            ),
            code_tab: 0,
        })
    }

    fn switch_to(&mut self, entry: &'static SceneEntry) {
        match (entry.create)(&self.gpu) {
            Ok(scene) => {
                self.scene = scene;
                self.entry = entry;
                self.inspector.clear();
                self.default_camera = default_camera(entry);
                self.clock = AnimationClock::default();
                self.transform_panel = TransformPanel::default();
                self.update_link();
            }
            Err(err) => self.show_message(format!("the {} scene could not start: {err}", entry.title)),
        }
    }

    /// The address bar's link: the scene, and the lesson while one is followed.
    fn update_link(&self) {
        let link = Link {
            scene: Some(self.entry.name.to_owned()),
            lesson: self.lecture.current.map(|index| LESSONS[index].id.to_owned()),
            ..Link::default()
        };
        #[cfg(target_arch = "wasm32")]
        crate::web::set_link(&link);
        #[cfg(not(target_arch = "wasm32"))]
        let _ = link;
    }

    /// Opens lesson `index`: its scene in the book's state changed by the lesson's assignments.
    fn open_lesson(&mut self, index: usize) {
        let Some(lesson) = LESSONS.get(index) else { return };
        self.lecture.current = Some(index);
        match registry::find(lesson.scene) {
            Ok(entry) if entry.name != self.entry.name => self.switch_to(entry),
            Ok(_) => {
                self.scene.reset();
                self.clock = AnimationClock::default();
                self.update_link();
            }
            Err(err) => return self.show_message(err.to_string()),
        }
        if let Err(err) = texel_render::scene::apply_assignments(self.scene.as_mut(), lesson.set) {
            self.show_message(format!("the lesson's state: {err}"));
        }
        // A lesson on filtering or addressing opens with the inspector on its pixel.
        self.inspector = panels::inspector::Inspector::at(lesson.inspect);
    }

    fn lesson_action(&mut self, action: panels::lecture::LessonAction) {
        use panels::lecture::LessonAction;
        match action {
            LessonAction::Open(index) => self.open_lesson(index),
            LessonAction::Try(step) => {
                let Some(lesson) = self.lecture.current.and_then(|index| LESSONS.get(index)) else { return };
                if lesson.scene != self.entry.name {
                    self.open_lesson(self.lecture.current.unwrap_or(0));
                }
                let set = lesson.tries.get(step).copied().unwrap_or(&[]);
                if let Err(err) = texel_render::scene::apply_assignments(self.scene.as_mut(), set) {
                    self.show_message(format!("the lesson's step: {err}"));
                }
            }
        }
    }

    /// Hands opened files to the scene; a refusal is a message, never a crash.
    fn deliver_files(&mut self) {
        for file in self.inbox.take() {
            let result =
                file.and_then(|(name, bytes)| self.scene.open_file(&self.gpu, &name, bytes).map_err(|e| e.to_string()));
            match result {
                Ok(done) => self.message = Some(done),
                Err(err) => self.show_message(err),
            }
        }
    }

    fn show_message(&mut self, message: String) {
        log::warn!("{message}");
        self.message = Some(message.chars().take(MAX_MESSAGE_CHARS).collect());
    }

    fn settings_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading("Texel Lab");
        ui.weak("Direct3D Foundations 9: Texturing");
        ui.separator();
        let text = crate::lecture_text();
        let mut action = None;
        section(ui, text.lecture, |ui| action = self.lecture.ui(ui, text));
        if let Some(action) = action {
            self.lesson_action(action);
        }
        section(ui, "Scene", |ui| {
            if let Some(entry) = panels::scene_picker::ui(ui, self.entry.name) {
                self.switch_to(entry);
            }
        });
        let mut files = crate::file_open::FileOpener { inbox: &self.inbox, path: &mut self.open_path };
        let shown = self
            .scene
            .options_mut()
            .and_then(|options| panels::OPTION_PANELS.iter().find(|panel| (panel.show)(ui, &mut *options, &mut files)));
        let panel_opens_files = shown.is_some_and(|panel| panel.opens_files);
        let support = texel_render::sampling::backend_support(&self.gpu.caps);
        let book_text = text.book;
        let notes = self.scene.book_notes();
        let book = panels::book::book_view(&(self.entry.default_state)());
        if let Some(view) = self.scene.lit_view_mut() {
            section(ui, book_text.colour_space_title, |ui| panels::book::colour_ui(ui, view, &notes, book_text));
        }
        let sampler_note = self.scene.sampler_note();
        if let Some(sampler) = self.scene.sampler_mut() {
            section(ui, "Sampler", |ui| {
                if let Some(note) = sampler_note {
                    ui.label(note);
                }
                panels::sampler::ui(ui, sampler, support);
            });
            let plan = texel_render::sampling::plan_for(&self.gpu.caps, sampler);
            let desc = *sampler;
            let texture = self.scene.texture_facts();
            let back_buffer = self.scene.state().lit_view().map(|view| view.colour_space);
            let selected = &mut self.code_tab;
            egui::CollapsingHeader::new("Code: D3D12 and WebGPU").default_open(false).show(ui, |ui| {
                panels::code::path_ui(ui, selected, texture.as_ref(), &desc, &plan, back_buffer);
            });
        }
        if self.scene.can_inspect() {
            section(ui, "Texel inspector", |ui| self.inspector.ui(ui));
        }
        if self.scene.is_animated() {
            section(ui, "Animation", |ui| self.clock.ui(ui));
        }
        let time = self.clock.time;
        if let Some(facet) = self.scene.texture_transforms_mut() {
            section(ui, "Texture transform", |ui| self.transform_panel.ui(ui, facet, time));
        }
        if let Some(camera) = self.scene.camera_mut() {
            let default = self.default_camera;
            section(ui, "Camera", |ui| {
                panels::camera::ui(ui, camera, &default);
                panels::book::lens_ui(ui, &mut camera.lens, &default.lens, book_text);
            });
        }
        if let Some(view) = self.scene.lit_view_mut() {
            section(ui, "Lights", |ui| {
                panels::lighting::lights_ui(ui, &mut view.light_strengths);
                panels::book::ambient_ui(ui, &mut view.ambient_light, book.ambient_light, book_text);
            });
        }
        if let Some(accept) = self.scene.accepted_files().filter(|_| !panel_opens_files) {
            section(ui, "Your texture", |ui| {
                ui.weak("A PNG, JPEG or DDS file replaces the scene's first texture (the normal-map scene: *_n.png or *normal* files are normal maps).");
                crate::file_open::FileOpener { inbox: &self.inbox, path: &mut self.open_path }.ui(ui, accept);
            });
        }
        if let Some(view) = self.scene.lit_view_mut().filter(|view| !view.materials.is_empty()) {
            section(ui, book_text.materials_title, |ui| panels::book::materials_ui(ui, view, &book, book_text));
        }
        ui.separator();
        if ui.button("Reset to the book's values").clicked() {
            self.scene.reset();
            self.clock = AnimationClock::default();
        }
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
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let frame_start = now_seconds();
        if self.frames_shown == 1 {
            // The first frame has been presented by the time the second starts.
            #[cfg(target_arch = "wasm32")]
            crate::web::report_first_frame(
                &self.gpu.caps,
                self.first_frame_at.unwrap_or(frame_start),
                self.viewport_rect,
                self.lecture.current.map(|index| LESSONS[index].id),
            );
        }
        self.inbox.collect_dropped(ui.ctx());
        if self.inspector.poll(&self.gpu, self.scene.as_ref()) {
            ui.ctx().request_repaint();
        }
        self.deliver_files();
        for error in self.gpu.errors.take() {
            self.show_message(format!("GPU error: {error}"));
        }
        if let Some(lost) = self.gpu.errors.device_lost() {
            self.message = Some(format!("The GPU device was lost ({lost}). Reload the page to start again."));
        }

        egui::Panel::bottom("texel_app::status").show(ui, |ui| {
            panels::status::ui(ui, &self.gpu.caps, &self.stats, self.message.as_deref());
        });
        // The viewport keeps at least half the window: long panel content wraps instead of widening it.
        let max_panel = (ui.available_width() * 0.5).max(280.0);
        egui::Panel::left("texel_app::settings").resizable(true).default_size(300.0).max_size(max_panel).show(
            ui,
            |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.settings_ui(ui));
            },
        );
        let interval = self.last_frame_at.map_or(0.0, |last| frame_start - last);
        if self.scene.is_animated() {
            self.clock.advance(interval as f32);
        }
        let frame_info = FrameInfo { time: self.clock.time, interactive: true };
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

        let frame_end = now_seconds();
        self.stats.record((frame_end - frame_start) * 1000.0, interval * 1000.0);
        self.last_frame_at = Some(frame_start);
        self.frames_shown += 1;
        if self.frames_shown == 1 {
            self.first_frame_at = Some(frame_end);
        }
        if self.frames_shown == 1 || (self.scene.is_animated() && self.clock.playing) {
            ui.ctx().request_repaint();
        }
    }
}
