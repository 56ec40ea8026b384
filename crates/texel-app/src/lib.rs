//! Texel Lab's app: the eframe shell, its panels and the viewport that
//! shows a scene's render target. The same crate builds the web app
//! (`web`), the desktop app and the `texel` command line (`cli`).

pub mod app;
pub mod clock;
pub mod fonts;
pub mod long_press;
pub mod panels;
pub mod platform;
pub mod present;
pub mod recovery;
pub mod session;
pub mod setup;
pub mod viewport;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::TexelApp;
/// The words and the file opener are texel-ui's, shared with the topics' panels.
pub use texel_ui::{files as file_open, i18n, lecture_text};

/// A scene's title and summary in the current language (its topic's words).
pub fn scene_words(entry: &texel_render::SceneEntry) -> (&'static str, &'static str) {
    texel_topics::find(entry.name).map_or((entry.name, ""), |topic| {
        let words = topic.words(i18n::language());
        (words.title, words.summary)
    })
}

/// The address that opens `fragment` (`#scene=...`): on the web the page's
/// own address with it; natively the fragment, which `texel render --link` takes.
pub fn web_address(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    return platform::web::history::page_address(fragment);
    #[cfg(not(target_arch = "wasm32"))]
    fragment.to_owned()
}
