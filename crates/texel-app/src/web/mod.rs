//! The web entry point, above the app: fetch the UI fonts, start eframe on
//! the page's canvas, and show a plain message when neither WebGPU nor
//! WebGL2 works; after a device loss, start again on a fresh canvas. What
//! the browser gives (address, reports, the lost context, downloads) is in
//! the leaves of [`crate::platform::web`].

use crate::fonts::fetch;
use crate::platform::web::{CANVAS_ID, context, document, history, report::startup_mark};
use std::cell::RefCell;
use texel_ui::files::web::js_error;
use texel_ui::i18n::{self, Language};
use wasm_bindgen::JsCast;

const LOADING_ID: &str = "texel-loading";
const FAILURE_ID: &str = "texel-failure";

thread_local! {
    /// The running app's runner (destroyed and started again after a device loss).
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

pub fn start() {
    // Logs go to the browser console: info and above (the adapter, the
    // first-frame time), so a student can see what the app runs on.
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    startup_mark("wasm running (download, compile, instantiate)");
    context::on_restart(restart);
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            show_failure(&message);
        }
    });
}

/// The language the page opens in: the one saved last time, else the
/// browser's (`navigator.languages`).
fn starting_language() -> Language {
    let saved = web_sys::window()
        .and_then(|w| w.local_storage().ok().flatten())
        .and_then(|storage| storage.get_item(crate::session::STORAGE_KEY).ok().flatten())
        .and_then(|text| crate::session::Saved::from_text(&text).ok())
        .and_then(|saved| saved.language)
        .and_then(|code| Language::from_tag(&code));
    saved.unwrap_or_else(|| Language::from_preferences(&i18n::preferred_languages()))
}

async fn run() -> Result<(), String> {
    let canvas = document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or("the page has no canvas for Texel Lab")?;
    let language = starting_language();
    i18n::set_language(language);
    // A restart after a device loss reuses the fonts fetched the first time.
    let korean = language == Language::Ko;
    fetch::fetch_first(korean).await?;
    let link = history::link_from_address();
    let options = eframe::WebOptions { wgpu_options: crate::setup::wgpu_configuration(), ..Default::default() };
    let runner = eframe::WebRunner::new();
    runner
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                startup_mark("GPU device and surface ready (eframe)");
                cc.egui_ctx.set_fonts(fetch::current_definitions());
                context::set_egui_context(&cc.egui_ctx);
                let mut app = crate::app::TexelApp::new(cc, &link)?;
                match crate::platform::web::present::view_from_address() {
                    crate::platform::web::present::View::Audience => app.become_audience(),
                    crate::platform::web::present::View::Presenter(since) => app.start_presenting(since),
                    crate::platform::web::present::View::Alone => {}
                }
                startup_mark("app created (saved state, first scene, its textures and pipelines)");
                Ok(Box::new(app))
            }),
        )
        .await
        .map_err(|err| i18n::fill(i18n::ui().no_webgpu_or_webgl2, &[&js_error(err)]))?;
    RUNNER.with(|cell| *cell.borrow_mut() = Some(runner));
    // Off the first frame's path: what the first frame could do without.
    fetch::fetch_the_rest(korean);
    context::watch_for_context_loss();
    if let Some(loading) = document().and_then(|d| d.get_element_by_id(LOADING_ID)) {
        loading.remove();
    }
    Ok(())
}

/// After a device loss: the runner goes, a fresh canvas takes the old
/// one's place (a lost WebGL context stays lost on its canvas), and a new
/// runner starts a new device, egui renderer and app on the saved state.
fn restart() {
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
