//! The whole app on a headless device, as the tests drive it (egui_kittest):
//! its side panel and viewport in one window, the desktop app's fonts for
//! `language`, and the language set for the harness's thread each frame.

use egui_kittest::Harness;
use texel_app::TexelApp;
use texel_app::i18n::Language;
use texel_core::link::Link;

/// The app opened at `link` (a `#scene=...` fragment), in a window of `size` points.
pub fn app(link: &str, language: Language, size: egui::Vec2) -> Harness<'static, TexelApp> {
    let (render_state, _gpu) = texel_app::setup::headless_render_state(None)
        .expect("a wgpu adapter for the app's viewport (lavapipe: apt install mesa-vulkan-drivers libvulkan1)");
    texel_app::i18n::set_language(language);
    let app = TexelApp::with_render_state(render_state, &egui::Context::default(), None, &Link::parse(link))
        .expect("the app starts");
    let mut fonts_set = false;
    let mut harness = Harness::builder().with_size(size).build_ui_state(
        move |ui, app: &mut TexelApp| {
            texel_app::i18n::set_language(language);
            if !fonts_set {
                // The desktop app's fonts (Hangul for Korean), from the next frame.
                ui.ctx().set_fonts(texel_app::fonts::native_definitions(language == Language::Ko));
                fonts_set = true;
                return;
            }
            app.frame_ui(ui, None);
        },
        app,
    );
    harness.run_steps(3);
    harness
}
