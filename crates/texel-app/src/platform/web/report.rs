//! What the page and the browser tests read: `window.texelStartup`,
//! `texelStatus`, `texelLayout`, `texelLink`, `texelBench`,
//! `texelCopiedLink`, `texelInspection`. The app passes plain data.

use wasm_bindgen::{JsCast, JsValue};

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

/// `window.texelStatus.lesson` and `.lessons` for the browser tests.
pub fn report_lesson(lesson: Option<&str>) {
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
    set("language", JsValue::from_str(texel_ui::i18n::language().code()));
    set("recovered", JsValue::from_bool(recovered));
    set("timestamps", JsValue::from_bool(caps.timestamp_query));
    super::set_on_window("texelStatus", &status);
    report_lesson(lesson);
    log::info!("first frame after {:.0} ms on {}", first_frame_seconds * 1000.0, caps.backend_label());
    startup_mark("second frame started (the first has been presented)");
}

/// Where the picture and the panels are, for [`report_layout`].
pub struct Layout {
    pub viewport: egui::Rect,
    pub settings: Option<egui::Rect>,
    pub screen: egui::Rect,
    pub phone: bool,
    pub sheet_open: bool,
    /// The frame's marked controls, by name.
    pub controls: Vec<(String, egui::Rect)>,
}

/// `window.texelLayout = { viewport, settings, screen, phone, sheetOpen, language, controls }`
/// and `window.texelLink` (the link to what is on screen, now and then)
/// for the browser tests: where the picture and the panels are (points), and
/// the smallest control's height. Written when it changes.
pub fn report_layout(layout: Layout, link: Option<String>) {
    thread_local! {
        static LAST: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    }
    let rect = |r: egui::Rect| [r.min.x, r.min.y, r.width(), r.height()];
    let controls: serde_json::Map<String, serde_json::Value> = layout
        .controls
        .into_iter()
        .filter(|(_, r)| r.is_positive())
        .map(|(name, r)| (name, serde_json::json!(rect(r))))
        .collect();
    let json = serde_json::json!({
        "viewport": rect(layout.viewport),
        "settings": layout.settings.map(rect),
        "screen": rect(layout.screen),
        "phone": layout.phone,
        "sheetOpen": layout.sheet_open,
        "language": texel_ui::i18n::language().code(),
        "controls": controls,
    })
    .to_string();
    if let Some(link) = link {
        super::set_on_window("texelLink", &JsValue::from_str(&link));
    }
    let changed = LAST.with(|last| {
        let changed = *last.borrow() != json;
        if changed {
            *last.borrow_mut() = json.clone();
        }
        changed
    });
    if changed && let Ok(value) = js_sys::JSON::parse(&json) {
        super::set_on_window("texelLayout", &value);
    }
}

/// The browser benchmark (tests/browser/bench.mjs) is running: it made `window.texelBench`.
pub fn benchmarking() -> bool {
    web_sys::window().is_some_and(|w| js_sys::Reflect::has(&w, &JsValue::from_str("texelBench")).unwrap_or(false))
}

/// The CPU milliseconds spent in `ui` so far, for [`report_bench`].
pub struct CpuFigures<'a> {
    pub frames: u64,
    /// The whole of `ui` (update + encode + egui layout).
    pub all: f64,
    pub panels: f64,
    pub viewport: f64,
    /// The side panel's sections, by id.
    pub sections: &'a [(&'static str, f64)],
}

/// While benchmarking, `window.texelBench.frames` and `.cpuMsTotal` (ms spent
/// in `ui`, update + encode + egui layout), exactly as the bare shell
/// (crates/bare-shell) reports them, and `.cpuMsParts` (`panels`, `viewport`, and the panel's `sections`).
pub fn report_bench(cpu: &CpuFigures<'_>) {
    let Some(window) = web_sys::window() else { return };
    let Ok(bench) = js_sys::Reflect::get(&window, &JsValue::from_str("texelBench")) else { return };
    if !bench.is_object() {
        return;
    }
    let set = |object: &JsValue, key: &str, value: f64| {
        let _ = js_sys::Reflect::set(object, &JsValue::from_str(key), &JsValue::from_f64(value));
    };
    set(&bench, "frames", cpu.frames as f64);
    set(&bench, "cpuMsTotal", cpu.all);
    // Where it went (the bare shell has no such parts).
    let parts: JsValue = js_sys::Object::new().into();
    set(&parts, "panels", cpu.panels);
    set(&parts, "viewport", cpu.viewport);
    // The side panel's sections (`panels` is these plus the status line and the polls).
    let sections: JsValue = js_sys::Object::new().into();
    for (id, ms) in cpu.sections {
        set(&sections, id, *ms);
    }
    let _ = js_sys::Reflect::set(&parts, &JsValue::from_str("sections"), &sections);
    let _ = js_sys::Reflect::set(&bench, &JsValue::from_str("cpuMsParts"), &parts);
}

/// `window.texelCopiedLink`: the address the "Copy link" button just copied.
pub fn report_copied_link(address: &str) {
    super::set_on_window("texelCopiedLink", &JsValue::from_str(address));
}

/// The texel inspector's latest report as `window.texelInspection` (what
/// the browser test reads: the panel itself is drawn on the canvas).
pub fn report_inspection(report: &texel_core::inspect::Report) {
    let Ok(json) = serde_json::to_string(report) else { return };
    if let Ok(value) = js_sys::JSON::parse(&json) {
        super::set_on_window("texelInspection", &value);
    }
}

/// Why the latest inspection gave no report, as `window.texelInspectionMessage`.
pub fn report_inspection_message(message: &str) {
    super::set_on_window("texelInspectionMessage", &JsValue::from_str(message));
}

/// The exercise being done as `window.texelExercise` (`{ id, work, verdict }`,
/// JSON the app made), or none; written when it changes.
pub fn report_exercise(json: Option<String>) {
    thread_local! {
        static LAST: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
    }
    LAST.with(|last| set_json_on_change(last, "texelExercise", json));
}

/// Where a presentation is, as `window.texelPresent` (JSON the app made:
/// the view, the lesson and step, the link, the marks), or none; written when it changes.
pub fn report_present(json: Option<String>) {
    thread_local! {
        static LAST: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
    }
    LAST.with(|last| set_json_on_change(last, "texelPresent", json));
}

/// `window[key]` = the parsed `json` (null for none), only when it differs from `last`.
fn set_json_on_change(last: &std::cell::RefCell<Option<String>>, key: &str, json: Option<String>) {
    if *last.borrow() == json {
        return;
    }
    last.borrow_mut().clone_from(&json);
    let value = json.and_then(|text| js_sys::JSON::parse(&text).ok()).unwrap_or(JsValue::NULL);
    super::set_on_window(key, &value);
}
