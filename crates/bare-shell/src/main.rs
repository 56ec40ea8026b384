//! The baseline of the browser benchmark (`tests/browser/bench.mjs`): what
//! any eframe + wgpu page costs before it draws anything of its own. It
//! clears, shows one side panel and egui's default window, and reports to
//! the page exactly what Texel Lab reports, measured the same way:
//! `window.texelStatus.firstFrameMs` (the end of the first frame's UI code,
//! in `performance.now()` milliseconds) and, while `window.texelBench`
//! exists, `frames` and `cpuMsTotal` (time spent in `ui`) in that object.
//! It repaints continuously only then, as Texel Lab does with its overlay.

#[derive(Default)]
struct Shell {
    /// "WebGPU" or "WebGL2", as Texel Lab names them.
    backend: &'static str,
    frames: u64,
    first_frame_ms: Option<f64>,
    cpu_ms_total: f64,
}

impl eframe::App for Shell {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let start = now_ms();
        if self.frames == 1 {
            report(
                "texelStatus",
                &[("firstFrameMs", self.first_frame_ms.unwrap_or(start))],
                &[("backend", self.backend)],
            );
        }
        egui::Panel::left("bare_shell::side").default_size(300.0).show(ui, |ui| {
            ui.heading("Bare shell");
            ui.label("eframe + wgpu, one side panel, egui's default window.");
        });
        egui::CentralPanel::default().show(ui, |_ui| {});
        egui::Window::new("egui").show(ui.ctx(), |ui| {
            ui.label("Hello");
        });
        let end = now_ms();
        self.frames += 1;
        if self.frames == 1 {
            self.first_frame_ms = Some(end);
        }
        self.cpu_ms_total += end - start;
        if benchmarking() {
            report("texelBench", &[("frames", self.frames as f64), ("cpuMsTotal", self.cpu_ms_total)], &[]);
            ui.ctx().request_repaint();
        } else if self.frames == 1 {
            ui.ctx().request_repaint();
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn now_ms() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map_or(0.0, |p| p.now())
}

#[cfg(target_arch = "wasm32")]
fn benchmarking() -> bool {
    use wasm_bindgen::JsValue;
    web_sys::window().is_some_and(|w| js_sys::Reflect::has(&w, &JsValue::from_str("texelBench")).unwrap_or(false))
}

/// Sets `window[object][key] = value` for each pair, creating the object once.
#[cfg(target_arch = "wasm32")]
fn report(object: &str, values: &[(&str, f64)], texts: &[(&str, &str)]) {
    use wasm_bindgen::JsValue;
    let Some(window) = web_sys::window() else { return };
    let key = JsValue::from_str(object);
    let target = js_sys::Reflect::get(&window, &key).ok().filter(JsValue::is_object).unwrap_or_else(|| {
        let created = js_sys::Object::new().into();
        let _ = js_sys::Reflect::set(&window, &key, &created);
        created
    });
    for (name, value) in values {
        let _ = js_sys::Reflect::set(&target, &JsValue::from_str(name), &JsValue::from_f64(*value));
    }
    for (name, text) in texts {
        let _ = js_sys::Reflect::set(&target, &JsValue::from_str(name), &JsValue::from_str(text));
    }
}

/// `window.texelStartup.push({phase, ms})`, as Texel Lab marks its start-up.
#[cfg(target_arch = "wasm32")]
fn startup_mark(phase: &str) {
    use wasm_bindgen::{JsCast, JsValue};
    let Some(window) = web_sys::window() else { return };
    let key = JsValue::from_str("texelStartup");
    let marks = js_sys::Reflect::get(&window, &key)
        .ok()
        .and_then(|v| v.dyn_into::<js_sys::Array>().ok())
        .unwrap_or_else(|| {
            let created = js_sys::Array::new();
            let _ = js_sys::Reflect::set(&window, &key, &created);
            created
        });
    let mark = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&mark, &JsValue::from_str("phase"), &JsValue::from_str(phase));
    let _ = js_sys::Reflect::set(&mark, &JsValue::from_str("ms"), &JsValue::from_f64(now_ms()));
    marks.push(&mark);
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use wasm_bindgen::JsCast;
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    startup_mark("wasm running (download, compile, instantiate)");
    wasm_bindgen_futures::spawn_local(async {
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("bare-canvas"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            log::error!("the page has no canvas #bare-canvas");
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    startup_mark("GPU device and surface ready (eframe)");
                    Ok(Box::new(Shell::new(cc)))
                }),
            )
            .await;
        if let Err(err) = started {
            log::error!("the bare shell could not start: {err:?}");
        }
    });
}

#[cfg(not(target_arch = "wasm32"))]
fn now_ms() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64() * 1000.0
}

#[cfg(not(target_arch = "wasm32"))]
fn benchmarking() -> bool {
    false
}

#[cfg(not(target_arch = "wasm32"))]
fn report(_object: &str, _values: &[(&str, f64)], _texts: &[(&str, &str)]) {}

impl Shell {
    fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let backend = match cc.wgpu_render_state.as_ref().map(|state| state.adapter.get_info().backend) {
            Some(wgpu::Backend::BrowserWebGpu) => "WebGPU",
            Some(wgpu::Backend::Gl) => "WebGL2",
            Some(_) => "native",
            None => "none",
        };
        Self { backend, ..Self::default() }
    }
}

/// Natively the same window on the desktop (the benchmark itself runs in the browser).
#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    eframe::run_native("Bare shell", eframe::NativeOptions::default(), Box::new(|cc| Ok(Box::new(Shell::new(cc)))))
}
