//! The web entry point: fetch the UI fonts, start eframe on the page's
//! canvas, report the first frame to the page (the browser tests read it),
//! and show a plain message when neither WebGPU nor WebGL2 works.

use texel_ui::files::web::{fetch_bytes, js_error};
use wasm_bindgen::{JsCast, JsValue};

const CANVAS_ID: &str = "texel-canvas";
const LOADING_ID: &str = "texel-loading";
const FAILURE_ID: &str = "texel-failure";
/// Where Trunk copies `assets/` (see web/index.html).
const FONT_URL: &str = "assets/fonts/";

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

thread_local! {
    /// The UI fonts fetched so far, each once (a restart after a device loss reuses them).
    static FONTS: std::cell::RefCell<Option<Vec<(String, Vec<u8>)>>> = const { std::cell::RefCell::new(None) };
    /// Fonts on their way (asked for after the start), so none is fetched twice.
    static FONTS_COMING: std::cell::RefCell<Vec<&'static str>> = const { std::cell::RefCell::new(Vec::new()) };
    /// The running app's egui context (woken when the WebGL context is lost).
    static CONTEXT: std::cell::RefCell<Option<egui::Context>> = const { std::cell::RefCell::new(None) };
    /// The running app's runner (destroyed and started again after a device loss).
    static RUNNER: std::cell::RefCell<Option<eframe::WebRunner>> = const { std::cell::RefCell::new(None) };
}

/// A start-up milestone: logged as `start-up: <phase> at <ms> ms` (since
/// navigation began) and kept in `window.texelStartup` ([{phase, ms}]), so
/// the browser benchmark can say where the time to the first frame goes.
pub fn startup_mark(phase: &str) {
    let ms = crate::clock::now_seconds() * 1000.0;
    log::info!("start-up: {phase} at {ms:.0} ms");
    let Some(window) = web_sys::window() else { return };
    let key = JsValue::from_str("texelStartup");
    let marks = js_sys::Reflect::get(&window, &key)
        .ok()
        .and_then(|value| value.dyn_into::<js_sys::Array>().ok())
        .unwrap_or_else(|| {
            let created = js_sys::Array::new();
            let _ = js_sys::Reflect::set(&window, &key, &created);
            created
        });
    let mark = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&mark, &JsValue::from_str("phase"), &JsValue::from_str(phase));
    let _ = js_sys::Reflect::set(&mark, &JsValue::from_str("ms"), &JsValue::from_f64(ms));
    marks.push(&mark);
}

pub fn start() {
    // Logs go to the browser console: info and above (the adapter, the
    // first-frame time), so a student can see what the app runs on.
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    startup_mark("wasm running (download, compile, instantiate)");
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            show_failure(&message);
        }
    });
}

/// The language the page opens in: the one saved last time, else the
/// browser's (`navigator.languages`).
fn starting_language() -> crate::i18n::Language {
    let saved = web_sys::window()
        .and_then(|w| w.local_storage().ok().flatten())
        .and_then(|storage| storage.get_item(crate::session::STORAGE_KEY).ok().flatten())
        .and_then(|text| crate::session::Saved::from_text(&text).ok())
        .and_then(|saved| saved.language)
        .and_then(|code| crate::i18n::Language::from_tag(&code));
    saved.unwrap_or_else(|| crate::i18n::Language::from_preferences(&texel_ui::i18n::preferred_languages()))
}

async fn run() -> Result<(), String> {
    let canvas = document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or("the page has no canvas for Texel Lab")?;
    let language = starting_language();
    crate::i18n::set_language(language);
    // A restart after a device loss reuses the fonts fetched the first time.
    let korean = language == crate::i18n::Language::Ko;
    if FONTS.with(|fonts| fonts.borrow().is_none()) {
        // Korean's first frame has the Hangul UI cut (its Latin too) instead of Ubuntu-Light.
        let first: &[(&str, &str)] = if korean { &crate::fonts::KOREAN_FIRST_FONTS } else { &crate::fonts::WEB_FONTS };
        let fonts = fetch_fonts(first).await?;
        startup_mark("UI fonts fetched");
        FONTS.with(|cell| *cell.borrow_mut() = Some(fonts));
    }
    let link = link_from_address();
    let options = eframe::WebOptions { wgpu_options: crate::setup::wgpu_configuration(), ..Default::default() };
    let runner = eframe::WebRunner::new();
    runner
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                startup_mark("GPU device and surface ready (eframe)");
                cc.egui_ctx.set_fonts(current_definitions());
                CONTEXT.with(|ctx| *ctx.borrow_mut() = Some(cc.egui_ctx.clone()));
                let app = crate::TexelApp::new(cc, &link)?;
                startup_mark("app created (saved state, first scene, its textures and pipelines)");
                Ok(Box::new(app))
            }),
        )
        .await
        .map_err(|err| crate::i18n::fill(crate::i18n::ui().no_webgpu_or_webgl2, &[&js_error(err)]))?;
    RUNNER.with(|cell| *cell.borrow_mut() = Some(runner));
    // Off the first frame's path: what the first frame could do without.
    fetch_later(crate::fonts::LATIN_FONT);
    fetch_later(crate::fonts::MONOSPACE_FONT);
    if korean {
        fetch_later(crate::fonts::KOREAN_FONT);
    }
    watch_for_context_loss();
    if let Some(loading) = document().and_then(|d| d.get_element_by_id(LOADING_ID)) {
        loading.remove();
    }
    Ok(())
}

thread_local! {
    /// The canvas lost its WebGL context (`webglcontextlost`).
    static CONTEXT_LOST: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// A lost WebGL context is an event on the canvas, not a wgpu device loss.
fn watch_for_context_loss() {
    CONTEXT_LOST.with(|lost| lost.set(false));
    let Some(canvas) = document().and_then(|d| d.get_element_by_id(CANVAS_ID)) else { return };
    let on_lost = wasm_bindgen::closure::Closure::<dyn FnMut(web_sys::Event)>::new(|event: web_sys::Event| {
        event.prevent_default();
        CONTEXT_LOST.with(|lost| lost.set(true));
        // Wake the app: the runner draws on input and on request only.
        CONTEXT.with(|ctx| {
            if let Some(ctx) = ctx.borrow().as_ref() {
                ctx.request_repaint();
            }
        });
    });
    let _ = canvas.add_event_listener_with_callback("webglcontextlost", on_lost.as_ref().unchecked_ref());
    on_lost.forget();
}

/// Why the canvas's context is gone, if it is.
pub fn context_lost() -> Option<String> {
    CONTEXT_LOST.with(std::cell::Cell::get).then(|| "the WebGL context was lost".to_owned())
}

/// After a device loss: the runner goes, a fresh canvas takes the old
/// one's place (a lost WebGL context stays lost on its canvas), and a new
/// runner starts a new device, egui renderer and app on the saved state.
pub fn restart() {
    wasm_bindgen_futures::spawn_local(async {
        if let Some(runner) = RUNNER.with(|cell| cell.borrow_mut().take()) {
            runner.destroy();
        }
        if let Some(old) = document().and_then(|d| d.get_element_by_id(CANVAS_ID))
            && let Ok(fresh) = old.clone_node()
        {
            let _ = old.replace_with_with_node_1(&fresh);
        }
        crate::recovery::mark_recovered();
        if let Err(message) = run().await {
            show_failure(&message);
        }
    });
}

/// Korean is shown: fetch its fonts that are not here yet (the UI cut
/// first, it is small), each installed as it arrives.
pub fn ensure_korean_font() {
    fetch_later(crate::fonts::KOREAN_UI_FONT);
    fetch_later(crate::fonts::KOREAN_FONT);
}

fn has_font(name: &str) -> bool {
    FONTS.with(|fonts| fonts.borrow().as_ref().is_some_and(|f| f.iter().any(|(n, _)| n == name)))
}

/// The fonts fetched so far as egui's font definitions; `window.texelFonts` lists them.
fn current_definitions() -> egui::FontDefinitions {
    let definitions = crate::fonts::definitions_from(FONTS.with(|fonts| fonts.borrow().clone()).unwrap_or_default());
    let names = js_sys::Array::new();
    for name in definitions.font_data.keys() {
        names.push(&JsValue::from_str(name));
    }
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelFonts"), &names);
    }
    definitions
}

fn install_fonts(ctx: &egui::Context) {
    ctx.set_fonts(current_definitions());
    ctx.request_repaint();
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
                if let Some(ctx) = CONTEXT.with(|ctx| ctx.borrow().clone()) {
                    install_fonts(&ctx);
                }
                let what = if name == crate::fonts::MONOSPACE_FONT.0 { "monospace font" } else { "font" };
                startup_mark(&format!("{what} {file} fetched and installed"));
            }
            // The text stays in the fonts that are here: worth a note, not a stop.
            Err(err) => log::warn!("{}", crate::i18n::fill(crate::i18n::ui().font_failed, &[&err])),
        }
    });
}

/// Starts every font download at once, then collects them.
async fn fetch_fonts(first: &[(&str, &str)]) -> Result<Vec<(String, Vec<u8>)>, String> {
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
        let bytes =
            fetch_bytes(promise, &url).await.map_err(|e| crate::i18n::fill(crate::i18n::ui().font_failed, &[&e]))?;
        fonts.push(((*name).to_owned(), bytes));
    }
    Ok(fonts)
}

/// `#scene=NAME&lesson=ID&set=PATH=VALUE&...`: where the page opens.
fn link_from_address() -> texel_core::link::Link {
    let hash = web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default();
    texel_core::link::Link::parse(&hash)
}

/// The address bar shows `link` (scene and lesson): a new history entry, so
/// the back button returns to what was shown before; the first one replaces
/// the page's own entry.
pub fn push_address(link: &texel_core::link::Link) {
    let fragment = link.to_fragment();
    if let Some(window) = web_sys::window()
        && let Ok(history) = window.history()
    {
        let hash = window.location().hash().unwrap_or_default();
        // Failing to update the link changes nothing on screen.
        if hash.is_empty() || hash == "#" {
            let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&fragment));
        } else if hash != fragment {
            let _ = history.push_state_with_url(&JsValue::NULL, "", Some(&fragment));
        }
    }
    report_lesson(link.lesson.as_deref());
}

/// The page's fragment now (the back and forward buttons change it).
pub fn location_hash() -> String {
    web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default()
}

/// The page's address with `fragment` in place of its own.
pub fn page_address(fragment: &str) -> String {
    let href = web_sys::window().and_then(|w| w.location().href().ok()).unwrap_or_default();
    let page = href.split_once('#').map_or(href.as_str(), |(page, _)| page);
    format!("{page}{fragment}")
}

/// Saves `bytes` as a download called `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let parts = js_sys::Array::new();
    parts.push(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(js_error)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_error)?;
    let document = document().ok_or("no document")?;
    let anchor: web_sys::HtmlAnchorElement =
        document.create_element("a").map_err(js_error)?.dyn_into().map_err(|_| "no anchor element")?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    // The download has started by the next task; then the blob can go.
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(window) = web_sys::window() {
        let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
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
    for lesson in texel_topics::lessons() {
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
    recovered: bool,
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
    set("language", JsValue::from_str(crate::i18n::language().code()));
    set("recovered", JsValue::from_bool(recovered));
    set("timestamps", JsValue::from_bool(caps.timestamp_query));
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelStatus"), &status);
    }
    report_lesson(lesson);
    log::info!("first frame after {:.0} ms on {}", first_frame_seconds * 1000.0, caps.backend_label());
    startup_mark("second frame started (the first has been presented)");
}

/// `window.texelLayout = { viewport, settings, screen, phone, sheetOpen, language, controls }`
/// and `window.texelLink` (the link to what is on screen, now and then)
/// for the browser tests: where the picture and the panels are (points), and
/// the smallest control's height. Written when it changes.
pub fn report_layout(
    ctx: &egui::Context,
    viewport: egui::Rect,
    settings: Option<egui::Rect>,
    (phone, sheet_open): (bool, bool),
    link: Option<String>,
) {
    thread_local! {
        static LAST: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    }
    let rect = |r: egui::Rect| [r.min.x, r.min.y, r.width(), r.height()];
    let controls: serde_json::Map<String, serde_json::Value> = crate::panels::layout::take_controls(ctx)
        .0
        .into_iter()
        .filter(|(_, r)| r.is_positive())
        .map(|(name, r)| (name, serde_json::json!(rect(r))))
        .collect();
    let json = serde_json::json!({
        "viewport": rect(viewport),
        "settings": settings.map(rect),
        "screen": rect(ctx.content_rect()),
        "phone": phone,
        "sheetOpen": sheet_open,
        "language": crate::i18n::language().code(),
        "controls": controls,
    })
    .to_string();
    if let (Some(link), Some(window)) = (link, web_sys::window()) {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelLink"), &JsValue::from_str(&link));
    }
    let changed = LAST.with(|last| {
        let changed = *last.borrow() != json;
        if changed {
            *last.borrow_mut() = json.clone();
        }
        changed
    });
    if changed && let (Some(window), Ok(value)) = (web_sys::window(), js_sys::JSON::parse(&json)) {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelLayout"), &value);
    }
}

/// The browser benchmark (tests/browser/bench.mjs) is running: it made `window.texelBench`.
pub fn benchmarking() -> bool {
    web_sys::window().is_some_and(|w| js_sys::Reflect::has(&w, &JsValue::from_str("texelBench")).unwrap_or(false))
}

/// While benchmarking, `window.texelBench.frames` and `.cpuMsTotal` (ms spent
/// in `ui`, update + encode + egui layout), exactly as the bare shell
/// (crates/bare-shell) reports them, and `.cpuMsParts` (`panels`, `viewport`, and the panel's `sections`).
pub fn report_bench(frames: u64, cpu: &crate::panels::status::CpuTotals) {
    let Some(window) = web_sys::window() else { return };
    let Ok(bench) = js_sys::Reflect::get(&window, &JsValue::from_str("texelBench")) else { return };
    if !bench.is_object() {
        return;
    }
    let set = |object: &JsValue, key: &str, value: f64| {
        let _ = js_sys::Reflect::set(object, &JsValue::from_str(key), &JsValue::from_f64(value));
    };
    set(&bench, "frames", frames as f64);
    set(&bench, "cpuMsTotal", cpu.all);
    // Where it went (the bare shell has no such parts).
    let parts: JsValue = js_sys::Object::new().into();
    set(&parts, "panels", cpu.panels);
    set(&parts, "viewport", cpu.viewport);
    // The side panel's sections (`panels` is these plus the status line and the polls).
    let sections: JsValue = js_sys::Object::new().into();
    for (id, ms) in &cpu.sections {
        set(&sections, id, *ms);
    }
    let _ = js_sys::Reflect::set(&parts, &JsValue::from_str("sections"), &sections);
    let _ = js_sys::Reflect::set(&bench, &JsValue::from_str("cpuMsParts"), &parts);
}

/// `window.texelCopiedLink`: the address the "Copy link" button just copied.
pub fn report_copied_link(address: &str) {
    if let Some(window) = web_sys::window() {
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("texelCopiedLink"), &JsValue::from_str(address));
    }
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

/// Why the latest inspection gave no report, as `window.texelInspectionMessage`.
pub fn report_inspection_message(message: &str) {
    if let Some(window) = web_sys::window() {
        let _ =
            js_sys::Reflect::set(&window, &JsValue::from_str("texelInspectionMessage"), &JsValue::from_str(message));
    }
}
