//! The browser's side of presenting: which view this page is (the query's
//! `view=audience` or `view=presenter`, kept across a reload), opening the
//! audience window, the `BroadcastChannel` between the two pages of the
//! site, and full screen. The app passes and gets plain text
//! (`texel_model::present::Message`).

use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

/// The channel both views of the site listen on.
pub const CHANNEL: &str = "texel-lab-present";
/// The audience window's name (pressing Present again reuses it).
const AUDIENCE_WINDOW: &str = "texel-lab-audience";

/// Which view this page is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum View {
    Alone,
    /// Presenting since this time (ms since 1970), kept across a reload.
    Presenter(f64),
    Audience,
}

fn query(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    web_sys::UrlSearchParams::new_with_str(&search).ok()?.get(name)
}

/// The view the page's address names.
pub fn view_from_address() -> View {
    match query("view").as_deref() {
        Some("audience") => View::Audience,
        Some("presenter") => View::Presenter(query("since").and_then(|s| s.parse().ok()).unwrap_or_else(now_ms)),
        _ => View::Alone,
    }
}

/// Milliseconds since 1970 (the wall clock, for the elapsed timer across a reload).
pub fn now_ms() -> f64 {
    js_sys::Date::now()
}

/// The local time of day (hours, minutes, seconds).
pub fn time_of_day() -> (u32, u32, u32) {
    let now = js_sys::Date::new_0();
    (now.get_hours(), now.get_minutes(), now.get_seconds())
}

/// The page's address keeps this view (a reload presents again), with its fragment.
pub fn keep_view_in_address(view: View) {
    let Some(window) = web_sys::window() else { return };
    let location = window.location();
    let path = location.pathname().unwrap_or_default();
    let hash = location.hash().unwrap_or_default();
    let query = match view {
        View::Alone => String::new(),
        View::Presenter(since) => format!("?view=presenter&since={since:.0}"),
        View::Audience => "?view=audience".to_owned(),
    };
    if let Ok(history) = window.history() {
        // Failing to keep it only loses the view on a reload.
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("{path}{query}{hash}")));
    }
}

/// Opens (or reuses) the audience window; false when the browser blocked it.
pub fn open_audience_window() -> bool {
    let Some(window) = web_sys::window() else { return false };
    let path = window.location().pathname().unwrap_or_default();
    window
        .open_with_url_and_target_and_features(&format!("{path}?view=audience"), AUDIENCE_WINDOW, "popup")
        .ok()
        .flatten()
        .is_some()
}

/// The page's side of the channel: what arrived, waiting for the next frame.
pub struct Channel {
    channel: web_sys::BroadcastChannel,
    inbox: Rc<RefCell<Vec<String>>>,
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
}

impl Channel {
    /// Listens on [`CHANNEL`]; `wake` is called when a message arrives (the app draws on request only).
    pub fn open(wake: impl Fn() + 'static) -> Option<Self> {
        let channel = web_sys::BroadcastChannel::new(CHANNEL).ok()?;
        let inbox: Rc<RefCell<Vec<String>>> = Rc::default();
        let kept = Rc::clone(&inbox);
        let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |event: web_sys::MessageEvent| {
            if let Some(text) = event.data().as_string() {
                kept.borrow_mut().push(text);
                wake();
            }
        });
        channel.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        Some(Self { channel, inbox, _on_message: on_message })
    }

    pub fn send(&self, text: &str) {
        // A closed channel (the page is leaving) has no one to tell.
        let _ = self.channel.post_message(&wasm_bindgen::JsValue::from_str(text));
    }

    /// The messages that arrived since the last call, oldest first.
    pub fn take(&self) -> Vec<String> {
        std::mem::take(&mut *self.inbox.borrow_mut())
    }
}

impl Drop for Channel {
    fn drop(&mut self) {
        self.channel.set_onmessage(None);
        self.channel.close();
    }
}

pub fn is_full_screen() -> bool {
    super::document().and_then(|d| d.fullscreen_element()).is_some()
}

/// Into full screen, or out of it (the browser allows it just after a key or a click in this window).
pub fn toggle_full_screen() {
    let Some(document) = super::document() else { return };
    if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    } else if let Some(root) = document.document_element() {
        // Refused without a recent key or click in this window (the page then
        // shows how to ask for it): the refusal is expected, not an error.
        let request = js_sys::Reflect::get(&root, &wasm_bindgen::JsValue::from_str("requestFullscreen"))
            .ok()
            .and_then(|method| method.dyn_into::<js_sys::Function>().ok());
        if let Some(promise) = request
            .and_then(|method| method.call0(&root).ok())
            .and_then(|result| result.dyn_into::<js_sys::Promise>().ok())
        {
            let refused = Closure::<dyn FnMut(wasm_bindgen::JsValue)>::new(|_| log::info!("full screen was refused"));
            let _ = promise.catch(&refused);
            refused.forget();
        }
    }
}
