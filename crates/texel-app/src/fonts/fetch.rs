//! The web build's fonts: fetched from `assets/fonts/` (the first frame's
//! ones before the app starts, the rest after it), kept for a restart, and
//! installed on the running app's context as they arrive.

use crate::platform::web::context::egui_context;
use crate::platform::web::report::startup_mark;
use std::cell::RefCell;
use texel_ui::files::web::fetch_bytes;
use texel_ui::i18n;
use wasm_bindgen::JsValue;

/// Where Trunk copies `assets/` (see web/index.html).
const FONT_URL: &str = "assets/fonts/";

thread_local! {
    /// The UI fonts fetched so far, each once (a restart after a device loss reuses them).
    static FONTS: RefCell<Option<Vec<(String, Vec<u8>)>>> = const { RefCell::new(None) };
    /// Fonts on their way (asked for after the start), so none is fetched twice.
    static FONTS_COMING: RefCell<Vec<&'static str>> = const { RefCell::new(Vec::new()) };
}

/// Fetches the first frame's fonts for `korean` or English, unless a
/// restart finds them here already.
pub async fn fetch_first(korean: bool) -> Result<(), String> {
    if FONTS.with(|fonts| fonts.borrow().is_some()) {
        return Ok(());
    }
    // Korean's first frame has the Hangul UI cut (its Latin too) instead of Ubuntu-Light.
    let first: &[(&str, &str)] = if korean { &super::KOREAN_FIRST_FONTS } else { &super::WEB_FONTS };
    let fonts = fetch_all(first).await?;
    startup_mark("UI fonts fetched");
    FONTS.with(|cell| *cell.borrow_mut() = Some(fonts));
    Ok(())
}

/// After the first frame: what it could do without.
pub fn fetch_the_rest(korean: bool) {
    fetch_later(super::LATIN_FONT);
    fetch_later(super::MONOSPACE_FONT);
    if korean {
        fetch_later(super::KOREAN_FONT);
    }
}

/// Korean is shown: fetch its fonts that are not here yet (the UI cut
/// first, it is small), each installed as it arrives.
pub fn ensure_korean_font() {
    fetch_later(super::KOREAN_UI_FONT);
    fetch_later(super::KOREAN_FONT);
}

fn has_font(name: &str) -> bool {
    FONTS.with(|fonts| fonts.borrow().as_ref().is_some_and(|f| f.iter().any(|(n, _)| n == name)))
}

/// The fonts fetched so far as egui's font definitions; `window.texelFonts` lists them.
pub fn current_definitions() -> egui::FontDefinitions {
    let definitions = super::definitions_from(FONTS.with(|fonts| fonts.borrow().clone()).unwrap_or_default());
    let names = js_sys::Array::new();
    for name in definitions.font_data.keys() {
        names.push(&JsValue::from_str(name));
    }
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelFonts"), &names);
    }
    definitions
}

/// Fetches one font after the start (unless it is here or on its way) and
/// installs it beside the others; marks "<file> fetched and installed".
fn fetch_later((name, file): (&'static str, &'static str)) {
    let Some(window) = web_sys::window() else { return };
    if has_font(name) || FONTS_COMING.with(|coming| coming.borrow().contains(&name)) {
        return;
    }
    FONTS_COMING.with(|coming| coming.borrow_mut().push(name));
    let url = format!("{FONT_URL}{file}");
    let promise = window.fetch_with_str(&url);
    wasm_bindgen_futures::spawn_local(async move {
        let result = fetch_bytes(promise, &url).await;
        FONTS_COMING.with(|coming| coming.borrow_mut().retain(|n| *n != name));
        match result {
            Ok(bytes) => {
                FONTS.with(|fonts| fonts.borrow_mut().get_or_insert_with(Vec::new).push((name.to_owned(), bytes)));
                if let Some(ctx) = egui_context() {
                    ctx.set_fonts(current_definitions());
                    ctx.request_repaint();
                }
                let what = if name == super::MONOSPACE_FONT.0 { "monospace font" } else { "font" };
                startup_mark(&format!("{what} {file} fetched and installed"));
            }
            // The text stays in the fonts that are here: worth a note, not a stop.
            Err(err) => log::warn!("{}", i18n::fill(i18n::ui().font_failed, &[&err])),
        }
    });
}

/// Starts every font download at once, then collects them.
async fn fetch_all(first: &[(&str, &str)]) -> Result<Vec<(String, Vec<u8>)>, String> {
    let window = web_sys::window().ok_or("no browser window")?;
    let pending: Vec<_> = first
        .iter()
        .map(|(name, file)| {
            let url = format!("{FONT_URL}{file}");
            (name, window.fetch_with_str(&url), url)
        })
        .collect();
    let mut fonts = Vec::new();
    for (name, promise, url) in pending {
        let bytes = fetch_bytes(promise, &url).await.map_err(|e| i18n::fill(i18n::ui().font_failed, &[&e]))?;
        fonts.push(((*name).to_owned(), bytes));
    }
    Ok(fonts)
}
