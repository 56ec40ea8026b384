//! The browser's side of opening files: its file dialog and fetching the
//! site's own files (the DDS viewer's samples). A leaf: it knows only the
//! inbox the bytes go to.

use super::{Inbox, MAX_FILE_BYTES};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

/// Where Trunk copies `assets/textures/` (the DDS viewer's sample files).
const TEXTURE_URL: &str = "assets/textures/";

/// A JavaScript error as text.
pub fn js_error(value: JsValue) -> String {
    value.as_string().or_else(|| js_sys::JSON::stringify(&value).ok().and_then(|s| s.as_string())).unwrap_or_default()
}

/// The bytes a `fetch` promise answers with, or why not.
pub async fn fetch_bytes(promise: js_sys::Promise, url: &str) -> Result<Vec<u8>, String> {
    let response: web_sys::Response =
        JsFuture::from(promise).await.and_then(|r| r.dyn_into()).map_err(|e| format!("{url}: {}", js_error(e)))?;
    if !response.ok() {
        return Err(format!("{url}: HTTP {}", response.status()));
    }
    let buffer = JsFuture::from(response.array_buffer().map_err(js_error)?).await.map_err(js_error)?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}

/// Fetches the sample file `name` into `inbox`, as if the user had opened it.
pub fn fetch_sample(inbox: Inbox, name: &str) {
    let Some(window) = web_sys::window() else { return };
    let url = format!("{TEXTURE_URL}{name}");
    let promise = window.fetch_with_str(&url);
    let name = name.to_owned();
    wasm_bindgen_futures::spawn_local(async move {
        let result = fetch_bytes(promise, &url).await.map_err(|e| format!("{name} could not be fetched: {e}"));
        inbox.push(result.map(|bytes| (name, bytes)));
    });
}

/// Opens the browser's file dialog; the chosen file's bytes go to `inbox`.
pub fn pick_file(inbox: Inbox, accept: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else { return };
    let Ok(element) = document.create_element("input") else {
        return;
    };
    let Ok(input) = element.dyn_into::<web_sys::HtmlInputElement>() else {
        return;
    };
    input.set_type("file");
    input.set_accept(accept);
    let reader_input = input.clone();
    let on_change = wasm_bindgen::closure::Closure::once_into_js(move || {
        let Some(file) = reader_input.files().and_then(|files| files.get(0)) else {
            return;
        };
        let name = file.name();
        if file.size() > MAX_FILE_BYTES as f64 {
            inbox.push(Err(format!("{name} is too large to open ({} MB)", (file.size() / 1_048_576.0) as u64)));
            return;
        }
        wasm_bindgen_futures::spawn_local(async move {
            let result = JsFuture::from(file.array_buffer())
                .await
                .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                .map_err(|e| format!("{name} could not be read: {}", js_error(e)));
            inbox.push(result.map(|bytes| (name, bytes)));
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
}
