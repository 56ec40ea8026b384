//! The side panel (or the phone's sheet): the site's own controls, the
//! lecture, the scene picker and each facet's section of the open scene.

use super::{Source, TexelApp};
use crate::clock::now_seconds;
use crate::panels::{self, section};
use texel_model::Command;

impl TexelApp {
    /// The side panel's sections, top to bottom; each ends with a lap for
    /// the benchmark's breakdown (`lap`).
    pub(super) fn settings_ui(&mut self, ui: &mut egui::Ui) {
        self.cpu_totals.start_laps(now_seconds());
        ui.heading("Texel Lab");
        ui.weak(crate::i18n::ui().app_subtitle);
        self.site_ui(ui);
        ui.separator();
        self.lap("site");
        self.lecture_and_picker_ui(ui);
        let panel_opens_files = self.topic_panel_ui(ui);
        self.lap("options");
        let (notes, sampler_note) = self.scene.book_notes(crate::lecture_text().book);
        self.lap("book defaults");
        if let Some(view) = self.scene.state_mut().lit_view_mut() {
            let book = crate::lecture_text().book;
            section(ui, book.colour_space_title, |ui| panels::book::colour_ui(ui, view, &notes, book));
        }
        self.lap("colour space");
        self.sampler_and_code_ui(ui, sampler_note);
        self.scene_facets_ui(ui);
        self.view_ui(ui, panel_opens_files);
        self.reset_ui(ui);
        self.lap("reset");
    }

    /// The lecture (its lessons and figures), the scene picker and the exercises.
    fn lecture_and_picker_ui(&mut self, ui: &mut egui::Ui) {
        let text = crate::lecture_text();
        let mut asked = None;
        let current = self.model.lesson_index();
        section(ui, text.lecture, |ui| asked = self.lecture.ui(ui, text, current));
        if let Some(command) = asked.take() {
            self.send(vec![command], Source::Panel);
        }
        self.lap("lecture");
        section(ui, crate::i18n::ui().section_scene, |ui| {
            if let Some(entry) = panels::scene_picker::ui(ui, self.entry.name) {
                asked = Some(Command::SwitchTopic(entry.name.to_owned()));
            }
        });
        if let Some(command) = asked {
            self.send(vec![command], Source::Panel);
        }
        self.lap("scene");
        let mut asked = Vec::new();
        // The scene's code and how it fared, for a shader exercise's editor.
        let shader_exercise = self.model.exercise().is_some_and(|work| work.exercise().check.shader_path().is_some());
        let student = if shader_exercise { self.scene.student_code_and_status() } else { None };
        // Closed until an exercise is being done (a link can open one).
        egui::CollapsingHeader::new(crate::i18n::ui().section_exercises)
            .default_open(self.model.exercise().is_some())
            .show(ui, |ui| {
                panels::in_view(ui, |ui| {
                    let state = Some(self.model.state());
                    asked = self.exercises.ui(ui, self.model.exercise(), state, student.as_ref());
                });
            });
        self.send(asked, Source::Panel);
        self.lap("exercises");
    }

    /// The open topic's own panel, on what its scene's options are (its
    /// state, or the DDS viewer's file). Returns whether it opens files itself.
    fn topic_panel_ui(&mut self, ui: &mut egui::Ui) -> bool {
        let mut files = crate::file_open::FileOpener { inbox: &self.inbox, path: &mut self.open_path };
        let shown = self
            .model
            .topic()
            .panel()
            .filter(|panel| self.scene.options().is_some_and(|options| (panel.show)(ui, options, &mut files)));
        shown.is_some_and(|panel| panel.opens_files)
    }

    /// The sampler (with the book's note on it) and, while open, the D3D12 code path for it.
    fn sampler_and_code_ui(&mut self, ui: &mut egui::Ui, sampler_note: Option<&'static str>) {
        let words = crate::i18n::ui();
        let support = texel_render::sampling::backend_support(&self.gpu.caps);
        let Some(sampler) = self.scene.state_mut().sampler_mut() else { return };
        section(ui, words.section_sampler, |ui| {
            if let Some(note) = sampler_note {
                ui.label(note);
            }
            panels::sampler::ui(ui, sampler, support);
        });
        self.cpu_totals.lap("sampler", now_seconds());
        let plan = texel_render::sampling::plan_for(&self.gpu.caps, sampler);
        let desc = *sampler;
        let selected = &mut self.code_tab;
        let (scene, gpu) = (&mut self.scene, &self.gpu);
        // Made only while the section is open: it is text for the eye, not per-frame state.
        egui::CollapsingHeader::new(words.section_code).default_open(false).show(ui, |ui| {
            panels::in_view(ui, |ui| {
                let code = texel_render::code::scene_code(scene.as_mut(), gpu, crate::lecture_text().code);
                panels::code::path_ui(ui, selected, code.as_ref(), &desc, &plan);
            });
        });
        self.lap("code path");
    }

    /// What the scene can do: the inspector, the animation's clock, the texture transforms.
    fn scene_facets_ui(&mut self, ui: &mut egui::Ui) {
        let words = crate::i18n::ui();
        if self.scene.can_inspect() {
            section(ui, words.section_inspector, |ui| self.inspector.ui(ui));
            self.lap("inspector");
        }
        if self.scene.is_animated() {
            let mut asked = Vec::new();
            section(ui, words.section_animation, |ui| asked = panels::animation::ui(ui, self.model.clock()));
            self.send(asked.into_iter().map(Command::Clock).collect(), Source::Panel);
            self.lap("animation");
        }
        let time = self.model.clock().time;
        if let Some(facet) = self.scene.texture_transforms() {
            let demo = self.entry.demo;
            section(ui, words.section_texture_transform, |ui| self.transform_panel.ui(ui, facet, time, demo));
            self.lap("texture transform");
        }
    }

    /// How the scene is seen and lit: camera, lights, your texture, materials.
    fn view_ui(&mut self, ui: &mut egui::Ui, panel_opens_files: bool) {
        let words = crate::i18n::ui();
        let book_text = crate::lecture_text().book;
        // Borrowed where it is used, not copied each frame (the materials' section below).
        let book_ambient = self.book_values.of(self.entry).ambient_light;
        if let Some(camera) = self.scene.state_mut().camera_mut() {
            let default = self.default_camera;
            section(ui, words.section_camera, |ui| {
                panels::camera::ui(ui, camera, &default);
                texel_ui::widgets::lens_ui(ui, &mut camera.lens, &default.lens, book_text);
            });
            self.lap("camera");
        }
        if let Some(view) = self.scene.state_mut().lit_view_mut() {
            section(ui, words.section_lights, |ui| {
                panels::lighting::lights_ui(ui, &mut view.light_strengths);
                panels::book::ambient_ui(ui, &mut view.ambient_light, book_ambient, book_text);
            });
            self.lap("lights");
        }
        if let Some(accept) = self.scene.accepted_files().filter(|_| !panel_opens_files) {
            section(ui, words.section_your_texture, |ui| {
                ui.weak(words.your_texture_hint);
                crate::file_open::FileOpener { inbox: &self.inbox, path: &mut self.open_path }.ui(ui, accept);
            });
            self.lap("your texture");
        }
        if let Some(view) = self.scene.state_mut().lit_view_mut().filter(|view| !view.materials.is_empty()) {
            let book = self.book_values.of(self.entry);
            section(ui, book_text.materials_title, |ui| panels::book::materials_ui(ui, view, book, book_text));
            self.lap("materials");
        }
    }

    /// Back to the book's values (this scene), or to everything's start.
    fn reset_ui(&mut self, ui: &mut egui::Ui) {
        let words = crate::i18n::ui();
        ui.separator();
        let mut reset = false;
        ui.horizontal_wrapped(|ui| {
            reset = ui.button(words.reset_to_book).clicked();
            if ui.button(words.reset_everything).on_hover_text(words.reset_everything_hint).clicked() {
                self.reset_everything(ui.ctx());
            }
        });
        if reset {
            self.send(vec![Command::Reset], Source::Panel);
        }
    }

    /// The section `id` of the side panel ends now (the benchmark's breakdown of `panels`).
    fn lap(&mut self, id: &'static str) {
        self.cpu_totals.lap(id, now_seconds());
    }

    /// The site's own controls: language, link, screenshot, overlay, reset everything.
    fn site_ui(&mut self, ui: &mut egui::Ui) {
        let text = crate::i18n::ui();
        ui.horizontal_wrapped(|ui| {
            ui.label(text.language);
            for language in crate::i18n::Language::ALL {
                let selected = crate::i18n::language() == language;
                let button = ui.selectable_label(selected, language.native_name());
                panels::layout::mark(ui, &format!("language:{}", language.code()), &button);
                if button.clicked() && !selected {
                    self.set_language(ui.ctx(), language);
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            let copy = ui.button(text.copy_link).on_hover_text(text.copy_link_hint);
            panels::layout::mark(ui, "copyLink", &copy);
            if copy.clicked() {
                let link = self.current_link().to_fragment();
                let address = crate::web_address(&link);
                ui.ctx().copy_text(address.clone());
                #[cfg(target_arch = "wasm32")]
                crate::platform::web::report::report_copied_link(&address);
                self.copied_link = Some(address);
            }
            let save = ui.button(text.screenshot).on_hover_text(text.screenshot_hint);
            panels::layout::mark(ui, "screenshot", &save);
            if save.clicked() {
                self.start_capture();
            }
            ui.checkbox(&mut self.capture_full_hd, "1920 × 1080");
        });
        if !self.presenting() {
            let present = ui.button(text.present).on_hover_text(text.present_hint);
            panels::layout::mark(ui, "present", &present);
            if present.clicked() {
                self.begin_presenting();
            }
        }
        if let Some(link) = &mut self.copied_link {
            ui.add(egui::TextEdit::singleline(link).desired_width(f32::INFINITY));
        }
        ui.checkbox(&mut self.overlay, text.overlay);
        let frame = ui.checkbox(&mut self.book_frame, text.book_frame).on_hover_text(text.book_frame_hint);
        panels::layout::mark(ui, "bookFrame", &frame);
    }

    /// Switches the UI's words (and, on the web, fetches the Hangul font first time).
    fn set_language(&mut self, ctx: &egui::Context, language: crate::i18n::Language) {
        self.chosen_language = Some(language);
        crate::i18n::set_language(language);
        crate::fonts::ensure_language(ctx, language);
    }
}
