//! The screenshot button: the scene rendered again at the viewport's size
//! (or 1920 x 1080) into its own target, read back without stalling the
//! frame loop, encoded as PNG and saved (a download in the browser, a file
//! natively). It is the picture `texel render --link <the copied link>` makes.

use super::TexelApp;
use texel_render::FrameInfo;
use texel_render::readback::PendingImage;

/// A screenshot on its way back from the GPU.
pub(super) struct PendingCapture {
    image: PendingImage,
    name: String,
}

/// The PNG file of a picture.
pub fn encode_png(image: &texel_core::RgbaImage) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::new();
    image::codecs::png::PngEncoder::new(&mut bytes)
        .write_image(&image.pixels, image.width, image.height, image::ExtendedColorType::Rgba8)
        .map_err(|err| err.to_string())?;
    Ok(bytes)
}

use image::ImageEncoder;

/// `texel-crate-1280x720.png`.
pub fn file_name(scene: &str, (width, height): (u32, u32)) -> String {
    format!("texel-{scene}-{width}x{height}.png")
}

impl TexelApp {
    pub(super) fn start_capture(&mut self) {
        let size = if self.capture_full_hd { (1920, 1080) } else { self.stats.target_size };
        let frame = FrameInfo { time: self.model.clock().time, interactive: false };
        match PendingImage::render(&self.gpu, self.scene.as_mut(), size, frame) {
            Ok(image) => self.capture = Some(PendingCapture { image, name: file_name(self.entry.name, size) }),
            Err(err) => self.show_message(crate::i18n::fill(crate::i18n::ui().screenshot_failed, &[&err])),
        }
    }

    /// Saves the screenshot once it is back; keeps the app drawing until then.
    pub(super) fn poll_capture(&mut self, ctx: &egui::Context) {
        let Some(capture) = &self.capture else { return };
        let Some(result) = capture.image.try_take(&self.gpu) else {
            ctx.request_repaint();
            return;
        };
        let name = capture.name.clone();
        self.capture = None;
        let saved =
            result.map_err(|err| err.to_string()).and_then(|image| encode_png(&image)).and_then(|png| save(&name, png));
        match saved {
            Ok(place) => self.message = Some(crate::i18n::fill(crate::i18n::ui().screenshot_saved, &[&place])),
            Err(err) => self.show_message(crate::i18n::fill(crate::i18n::ui().screenshot_failed, &[&err])),
        }
    }
}

/// A download in the browser.
#[cfg(target_arch = "wasm32")]
fn save(name: &str, png: Vec<u8>) -> Result<String, String> {
    crate::platform::web::download::download(name, "image/png", &png)?;
    Ok(name.to_owned())
}

/// A file in the working folder (the folder the app was started in).
#[cfg(not(target_arch = "wasm32"))]
fn save(name: &str, png: Vec<u8>) -> Result<String, String> {
    let path = std::env::current_dir().map_err(|err| err.to_string())?.join(name);
    std::fs::write(&path, png).map_err(|err| format!("{}: {err}", path.display()))?;
    Ok(path.display().to_string())
}
