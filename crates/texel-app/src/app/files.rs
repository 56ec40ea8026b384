//! Files the user opens (picked, dropped, fetched samples): handed to the
//! scene, what it did or why it refused shown as a message in the UI's
//! language (the scene answers with facts, worded here from the catalogue).
//! A PNG or JPEG larger than the device allows is not refused outright: the
//! app offers to scale it down.

use super::TexelApp;
use crate::i18n::{fill, lecture, ui as words};

/// An image waiting for the user's answer.
pub(super) struct Oversized {
    name: String,
    bytes: Vec<u8>,
    size: (u32, u32),
}

impl TexelApp {
    /// Hands opened files to the scene; a refusal is a message, never a crash.
    pub(super) fn deliver_files(&mut self) {
        let max = self.gpu.caps.max_texture_side;
        for file in self.inbox.take() {
            let (name, bytes) = match file {
                Ok(file) => file,
                Err(err) => {
                    self.show_message(err);
                    continue;
                }
            };
            if self.scene.accepted_files().is_some()
                && let Some(size) = texel_render::texture_file::image_size(&bytes).filter(|(w, h)| *w > max || *h > max)
            {
                self.show_message(fill(words().image_too_large, &[&name, &size.0, &size.1, &max]));
                self.oversized = Some(Oversized { name, bytes, size });
                continue;
            }
            self.open(&name, bytes);
        }
    }

    fn open(&mut self, name: &str, bytes: Vec<u8>) {
        match self.scene.open_file(&self.gpu, name, bytes) {
            Ok(done) => self.message = Some(done.message(lecture())),
            Err(err) => self.show_message(err.message(lecture())),
        }
    }

    /// The offer for an image too large: scale it to fit, or leave it.
    pub(super) fn oversized_ui(&mut self, ctx: &egui::Context) {
        let Some(oversized) = &self.oversized else { return };
        let max = self.gpu.caps.max_texture_side;
        let text = words();
        let mut answer = None;
        egui::Window::new(text.image_too_large_title)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .show(ctx, |ui| {
                ui.label(fill(text.image_too_large, &[&oversized.name, &oversized.size.0, &oversized.size.1, &max]));
                ui.horizontal(|ui| {
                    if ui.button(fill(text.image_downscale, &[&max])).clicked() {
                        answer = Some(true);
                    }
                    if ui.button(text.image_keep_scene).clicked() {
                        answer = Some(false);
                    }
                });
            });
        match answer {
            Some(true) => {
                if let Some(Oversized { name, bytes, .. }) = self.oversized.take() {
                    match texel_render::texture_file::fit_within(&name, bytes, max) {
                        Ok((scaled, png)) => self.open(&scaled, png),
                        Err(err) => self.show_message(err.message(lecture())),
                    }
                }
            }
            Some(false) => self.oversized = None,
            None => {}
        }
    }
}
