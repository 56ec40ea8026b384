//! The page's address: where the page opens (`#scene=...`), the address bar
//! following what is shown (back and forward return to it), and the page's
//! own address for a link.

use texel_core::link::Link;
use wasm_bindgen::JsValue;

/// `#scene=NAME&lesson=ID&set=PATH=VALUE&...`: where the page opens.
pub fn link_from_address() -> Link {
    Link::parse(&location_hash())
}

/// The address bar shows `link` (scene and lesson): a new history entry, so
/// the back button returns to what was shown before; the first one replaces
/// the page's own entry.
pub fn push_address(link: &Link) {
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
    super::report::report_lesson(link.lesson.as_deref());
}

/// The page's fragment now (the back and forward buttons change it).
pub fn location_hash() -> String {
    web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default()
}

/// The page's address with `fragment` in place of its own (without its
/// query: a presenter's `?view=presenter` is not part of a shared link).
pub fn page_address(fragment: &str) -> String {
    let href = web_sys::window().and_then(|w| w.location().href().ok()).unwrap_or_default();
    let page = href.split(['#', '?']).next().unwrap_or_default();
    format!("{page}{fragment}")
}
