//! The web entry point: fetch the UI fonts, start eframe on the page's
//! canvas, report the first frame to the page (the browser tests read it),
//! and show a plain message when neither WebGPU nor WebGL2 works.

use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;

const CANVAS_ID: &str = "texel-canvas";
const LOADING_ID: &str = "texel-loading";
const FAILURE_ID: &str = "texel-failure";
/// Where Trunk copies `assets/` (see web/index.html).
const FONT_URL: &str = "assets/fonts/";

fn js_error(value: JsValue) -> String {
    value.as_string().or_else(|| js_sys::JSON::stringify(&value).ok().and_then(|s| s.as_string())).unwrap_or_default()
}

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

pub fn start() {
    // Logs go to the browser console: info and above (the adapter, the
    // first-frame time), so a student can see what the app runs on.
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            show_failure(&message);
        }
    });
}

async fn run() -> Result<(), String> {
    let canvas = document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or("the page has no canvas for Texel Lab")?;
    let fonts = fetch_fonts().await?;
    let link = link_from_address();
    let options = eframe::WebOptions { wgpu_options: crate::setup::wgpu_configuration(), ..Default::default() };
    eframe::WebRunner::new()
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                cc.egui_ctx.set_fonts(crate::fonts::definitions_from(fonts));
                Ok(Box::new(crate::TexelApp::new(cc, &link)?))
            }),
        )
        .await
        .map_err(|err| {
            format!(
                "Texel Lab needs WebGPU or WebGL2, and neither could start in this browser ({}). \
                 Try a current Chrome, Edge, Firefox or Safari, with hardware acceleration on.",
                js_error(err)
            )
        })?;
    if let Some(loading) = document().and_then(|d| d.get_element_by_id(LOADING_ID)) {
        loading.remove();
    }
    Ok(())
}

async fn fetch_bytes(promise: js_sys::Promise, url: &str) -> Result<Vec<u8>, String> {
    let response: web_sys::Response =
        JsFuture::from(promise).await.and_then(|r| r.dyn_into()).map_err(|e| format!("{url}: {}", js_error(e)))?;
    if !response.ok() {
        return Err(format!("{url}: HTTP {}", response.status()));
    }
    let buffer = JsFuture::from(response.array_buffer().map_err(js_error)?).await.map_err(js_error)?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}

/// Where Trunk copies `assets/textures/` (the DDS viewer's sample files).
const TEXTURE_URL: &str = "assets/textures/";

/// Fetches the sample file `name` into `inbox`, as if the user had opened it.
pub fn fetch_sample(inbox: crate::file_open::Inbox, name: &str) {
    let Some(window) = web_sys::window() else { return };
    let url = format!("{TEXTURE_URL}{name}");
    let promise = window.fetch_with_str(&url);
    let name = name.to_owned();
    wasm_bindgen_futures::spawn_local(async move {
        let result = fetch_bytes(promise, &url).await.map_err(|e| format!("{name} could not be fetched: {e}"));
        inbox.push(result.map(|bytes| (name, bytes)));
    });
}

/// Starts every font download at once, then collects them.
async fn fetch_fonts() -> Result<Vec<(String, Vec<u8>)>, String> {
    let window = web_sys::window().ok_or("no browser window")?;
    let pending: Vec<_> = crate::fonts::WEB_FONTS
        .iter()
        .map(|(name, file)| {
            let url = format!("{FONT_URL}{file}");
            (name, window.fetch_with_str(&url), url)
        })
        .collect();
    let mut fonts = Vec::new();
    for (name, promise, url) in pending {
        let bytes = fetch_bytes(promise, &url).await.map_err(|e| format!("the UI font could not load: {e}"))?;
        fonts.push(((*name).to_owned(), bytes));
    }
    Ok(fonts)
}

/// `#scene=NAME&lesson=ID&set=PATH=VALUE&...`: where the page opens.
fn link_from_address() -> texel_core::link::Link {
    let hash = web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default();
    texel_core::link::Link::parse(&hash)
}

/// Keeps the address bar's link on what is shown (scene and lesson).
pub fn set_link(link: &texel_core::link::Link) {
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        // Failing to update the link changes nothing on screen.
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&link.to_fragment()));
    }
    report_lesson(link.lesson.as_deref());
}

/// `window.texelStatus.lesson` and `.lessons` for the browser tests.
fn report_lesson(lesson: Option<&str>) {
    let Some(window) = web_sys::window() else { return };
    let status = js_sys::Reflect::get(&window, &JsValue::from_str("texelStatus"))
        .ok()
        .filter(|value| value.is_object())
        .unwrap_or_else(|| js_sys::Object::new().into());
    let _ =
        js_sys::Reflect::set(&status, &JsValue::from_str("lesson"), &lesson.map_or(JsValue::NULL, JsValue::from_str));
    let ids = js_sys::Array::new();
    for lesson in texel_core::lecture::lessons::LESSONS {
        ids.push(&JsValue::from_str(lesson.id));
    }
    let _ = js_sys::Reflect::set(&status, &JsValue::from_str("lessons"), &ids);
    let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelStatus"), &status);
}

fn show_failure(message: &str) {
    log::error!("{message}");
    let Some(document) = document() else { return };
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    if let Some(failure) = document.get_element_by_id(FAILURE_ID) {
        failure.set_text_content(Some(message));
        let _ = failure.remove_attribute("hidden");
    }
}

/// `window.texelStatus = { backend, adapter, firstFrameMs, viewport: [x, y,
/// width, height] }` for the page and the browser tests.
pub fn report_first_frame(
    caps: &texel_render::Capabilities,
    first_frame_seconds: f64,
    viewport: egui::Rect,
    lesson: Option<&str>,
) {
    let status = js_sys::Object::new();
    let set = |key: &str, value: JsValue| {
        let _ = js_sys::Reflect::set(&status, &JsValue::from_str(key), &value);
    };
    set("backend", JsValue::from_str(caps.backend_label()));
    set("adapter", JsValue::from_str(&caps.adapter_label()));
    set("firstFrameMs", JsValue::from_f64(first_frame_seconds * 1000.0));
    let rect = js_sys::Array::new();
    for value in [viewport.min.x, viewport.min.y, viewport.width(), viewport.height()] {
        rect.push(&JsValue::from_f64(f64::from(value)));
    }
    set("viewport", rect.into());
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelStatus"), &status);
    }
    report_lesson(lesson);
    log::info!("first frame after {:.0} ms on {}", first_frame_seconds * 1000.0, caps.backend_label());
}

/// The texel inspector's latest report as `window.texelInspection` (what
/// the browser test reads: the panel itself is drawn on the canvas).
pub fn report_inspection(report: &texel_core::inspect::Report) {
    let Ok(json) = serde_json::to_string(report) else { return };
    let Ok(value) = js_sys::JSON::parse(&json) else { return };
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelInspection"), &value);
    }
}

/// Opens the browser's file dialog; the chosen file's bytes go to `inbox`.
pub fn pick_file(inbox: crate::file_open::Inbox, accept: &str) {
    let Some(document) = document() else { return };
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
        if file.size() > crate::file_open::MAX_FILE_BYTES as f64 {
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
