//! The browser's side of opening files: its file dialog, fetching the
//! site's own files (the DDS viewer's samples), and JPEG files decoded by
//! the browser (handed on as PNG, so the site carries no JPEG decoder of its
//! own: the first visit stays small). A leaf: it knows only the inbox the
//! bytes go to.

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
        let result = fetch_bytes(promise, &url)
            .await
            .map_err(|e| crate::i18n::fill(crate::i18n::ui().file_fetch_failed, &[&name, &e]));
        inbox.push(result.map(|bytes| (name, bytes)));
    });
}

/// Whether `bytes` are a JPEG file (its start-of-image marker).
pub fn is_jpeg(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0xFF, 0xD8, 0xFF])
}

/// A file as the scenes take it: a JPEG decoded by the browser and encoded
/// again as PNG (its bytes as stored: no colour-space conversion, no
/// premultiplied alpha), anything else as it is.
pub async fn as_opened(name: String, bytes: Vec<u8>) -> Result<(String, Vec<u8>), String> {
    if !is_jpeg(&bytes) {
        return Ok((name, bytes));
    }
    let png = jpeg_to_png(&bytes).await.map_err(|e| {
        let text = crate::i18n::ui();
        crate::i18n::fill(text.file_read_failed, &[&name, &crate::i18n::fill(text.file_browser_decode_failed, &[&e])])
    })?;
    Ok((name, png))
}

async fn jpeg_to_png(bytes: &[u8]) -> Result<Vec<u8>, String> {
    let window = web_sys::window().ok_or("no window")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let kind = web_sys::BlobPropertyBag::new();
    kind.set_type("image/jpeg");
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &kind).map_err(js_error)?;
    let options = web_sys::ImageBitmapOptions::new();
    options.set_color_space_conversion(web_sys::ColorSpaceConversion::None);
    options.set_premultiply_alpha(web_sys::PremultiplyAlpha::None);
    let promise = window.create_image_bitmap_with_blob_and_image_bitmap_options(&blob, &options).map_err(js_error)?;
    let bitmap: web_sys::ImageBitmap = JsFuture::from(promise).await.map_err(js_error)?.dyn_into().map_err(js_error)?;
    let canvas = web_sys::OffscreenCanvas::new(bitmap.width(), bitmap.height()).map_err(js_error)?;
    let context: web_sys::OffscreenCanvasRenderingContext2d =
        canvas.get_context("2d").map_err(js_error)?.ok_or("no 2D canvas")?.dyn_into().map_err(|_| "no 2D canvas")?;
    context.draw_image_with_image_bitmap(&bitmap, 0.0, 0.0).map_err(js_error)?;
    bitmap.close();
    let encode = web_sys::ImageEncodeOptions::new();
    encode.set_type("image/png");
    let png: web_sys::Blob = JsFuture::from(canvas.convert_to_blob_with_options(&encode).map_err(js_error)?)
        .await
        .map_err(js_error)?
        .dyn_into()
        .map_err(js_error)?;
    let buffer = JsFuture::from(png.array_buffer()).await.map_err(js_error)?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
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
            let size = (file.size() / 1_048_576.0) as u64;
            let text = crate::i18n::fill(crate::i18n::ui().file_too_large, &[&name, &size, &(MAX_FILE_BYTES >> 20)]);
            inbox.push(Err(text));
            return;
        }
        wasm_bindgen_futures::spawn_local(async move {
            let result = JsFuture::from(file.array_buffer())
                .await
                .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                .map_err(|e| crate::i18n::fill(crate::i18n::ui().file_read_failed, &[&name, &js_error(e)]));
            let result = match result {
                Ok(bytes) => as_opened(name, bytes).await,
                Err(err) => Err(err),
            };
            inbox.push(result);
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
}
