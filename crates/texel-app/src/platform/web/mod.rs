//! The browser's side of the app: the page's address and history, what the
//! page and the browser tests read (`window.texel*`), a lost WebGL context
//! and the restart after it, and downloads. Nothing here imports the app.

pub mod context;
pub mod download;
pub mod history;
pub mod present;
pub mod report;

/// The canvas the app draws on (web/index.html).
pub const CANVAS_ID: &str = "texel-canvas";

pub fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// Sets `window[key] = value`; failing to changes nothing on screen.
pub(crate) fn set_on_window(key: &str, value: &wasm_bindgen::JsValue) {
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &wasm_bindgen::JsValue::from_str(key), value);
    }
}
