//! Files the user opens: picked with the browser's file dialog or a path
//! (native), or dropped on the window (both). They arrive in an inbox the
//! app empties every frame and hands to the scene.

#[cfg(target_arch = "wasm32")]
pub mod web;

use std::cell::RefCell;
use std::rc::Rc;

/// Largest file accepted before reading it: far above any lecture texture
/// (a 16K BC7 chain is 360 MB), and a cap on what a dropped file can cost.
pub const MAX_FILE_BYTES: u64 = 512 * 1024 * 1024;

/// Opened files (name, bytes) or the reason one could not be read.
#[derive(Clone, Default)]
pub struct Inbox {
    files: Rc<RefCell<Vec<Result<(String, Vec<u8>), String>>>>,
    /// The UI to wake when a file arrives: files read asynchronously (a
    /// drop or a fetch on the web) land between frames, and egui draws the
    /// next frame only when asked.
    wake: Rc<RefCell<Option<egui::Context>>>,
}

impl Inbox {
    pub fn push(&self, file: Result<(String, Vec<u8>), String>) {
        self.files.borrow_mut().push(file);
        if let Some(ctx) = self.wake.borrow().as_ref() {
            ctx.request_repaint();
        }
    }

    pub fn take(&self) -> Vec<Result<(String, Vec<u8>), String>> {
        std::mem::take(&mut *self.files.borrow_mut())
    }

    /// Files dropped on the window this frame: read natively from their
    /// path, on the web asynchronously from the browser's file handle.
    pub fn collect_dropped(&self, ctx: &egui::Context) {
        if self.wake.borrow().is_none() {
            *self.wake.borrow_mut() = Some(ctx.clone());
        }
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for file in dropped {
            #[cfg(not(target_arch = "wasm32"))]
            self.push(read_path(file.path()));
            #[cfg(target_arch = "wasm32")]
            {
                let inbox = self.clone();
                let name = file.path().display().to_string();
                wasm_bindgen_futures::spawn_local(async move {
                    let result = file
                        .bytes_async()
                        .await
                        .map_err(|e| crate::i18n::fill(crate::i18n::ui().file_read_failed, &[&name, &e]));
                    let result = match result {
                        Ok(bytes) => web::as_opened(name, bytes).await,
                        Err(err) => Err(err),
                    };
                    inbox.push(result);
                });
            }
        }
    }
}

/// Reads a file from disk, refusing ones above [`MAX_FILE_BYTES`] before reading.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_path(path: &std::path::Path) -> Result<(String, Vec<u8>), String> {
    let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    let failed = |e: std::io::Error| crate::i18n::fill(crate::i18n::ui().file_read_failed, &[&path.display(), &e]);
    let size = std::fs::metadata(path).map_err(failed)?.len();
    if size > MAX_FILE_BYTES {
        return Err(crate::i18n::fill(
            crate::i18n::ui().file_too_large,
            &[&name, &(size >> 20), &(MAX_FILE_BYTES >> 20)],
        ));
    }
    std::fs::read(path).map(|bytes| (name, bytes)).map_err(failed)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn missing_files_are_reported_not_panicked_on() {
        let error = read_path(std::path::Path::new("/no/such/file.dds")).unwrap_err();
        assert!(error.contains("/no/such/file.dds"), "{error}");
    }
}

/// "Open a file" for the scene: the browser's file dialog, or a path
/// natively; dropping a file on the window works on both.
pub struct FileOpener<'a> {
    pub inbox: &'a Inbox,
    /// The path typed into the native "Open" field (unused on the web).
    pub path: &'a mut String,
}

impl FileOpener<'_> {
    /// The open button (web) or path field (native) for `accept` (".dds", ".png,.jpg,...").
    pub fn ui(&mut self, ui: &mut egui::Ui, accept: &str) {
        let text = crate::i18n::ui();
        #[cfg(target_arch = "wasm32")]
        if ui.button(crate::i18n::fill(text.file_open_type, &[&accept.replace(',', " / ")])).clicked() {
            web::pick_file(self.inbox.clone(), accept);
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = accept;
            ui.horizontal(|ui| {
                ui.add(egui::TextEdit::singleline(self.path).hint_text(text.file_path_hint).desired_width(180.0));
                if ui.button(text.file_open).clicked() {
                    self.inbox.push(read_path(std::path::Path::new(self.path.trim())));
                }
            });
        }
        ui.weak(text.file_drop_hint);
    }

    /// Opens one of the DDS viewer's sample files (`texel_core::dds::samples`):
    /// fetched from the site's `assets/textures/` on the web (only when
    /// chosen), made in memory natively.
    pub fn open_sample(&self, name: &str) {
        #[cfg(target_arch = "wasm32")]
        web::fetch_sample(self.inbox.clone(), name);
        #[cfg(not(target_arch = "wasm32"))]
        self.inbox.push(texel_core::dds::samples::generate(name).map(|bytes| (name.to_owned(), bytes)).map_err(
            |err| {
                let why = err.message(crate::i18n::lecture().dds_errors);
                crate::i18n::fill(crate::i18n::ui().file_sample_failed, &[&name, &why])
            },
        ));
    }
}
