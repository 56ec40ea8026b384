//! A lost WebGL context (an event on the canvas, not a wgpu device loss),
//! waking the app when it happens, and the restart after a device loss:
//! the boot code (`crate::web`) says how to restart, the app asks for it.

use std::cell::{Cell, RefCell};
use wasm_bindgen::JsCast;

thread_local! {
    /// The running app's egui context (woken when the WebGL context is lost,
    /// and where fetched fonts are installed).
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
    /// The canvas lost its WebGL context (`webglcontextlost`).
    static CONTEXT_LOST: Cell<bool> = const { Cell::new(false) };
    /// How to start the app again (set by the boot code).
    static RESTART: RefCell<Option<fn()>> = const { RefCell::new(None) };
}

/// The running app's context, for what arrives later (fonts, a lost context).
pub fn set_egui_context(ctx: &egui::Context) {
    CONTEXT.with(|cell| *cell.borrow_mut() = Some(ctx.clone()));
}

pub fn egui_context() -> Option<egui::Context> {
    CONTEXT.with(|cell| cell.borrow().clone())
}

/// Listens for the canvas losing its WebGL context.
pub fn watch_for_context_loss() {
    CONTEXT_LOST.with(|lost| lost.set(false));
    let Some(canvas) = super::document().and_then(|d| d.get_element_by_id(super::CANVAS_ID)) else { return };
    let on_lost = wasm_bindgen::closure::Closure::<dyn FnMut(web_sys::Event)>::new(|event: web_sys::Event| {
        event.prevent_default();
        CONTEXT_LOST.with(|lost| lost.set(true));
        // Wake the app: the runner draws on input and on request only.
        if let Some(ctx) = egui_context() {
            ctx.request_repaint();
        }
    });
    let _ = canvas.add_event_listener_with_callback("webglcontextlost", on_lost.as_ref().unchecked_ref());
    on_lost.forget();
}

/// Why the canvas's context is gone, if it is.
pub fn context_lost() -> Option<String> {
    CONTEXT_LOST.with(Cell::get).then(|| "the WebGL context was lost".to_owned())
}

/// The boot code's way to start the app again on a fresh canvas.
pub fn on_restart(restart: fn()) {
    RESTART.with(|cell| *cell.borrow_mut() = Some(restart));
}

/// After a device loss (the app has saved its state): start again.
pub fn restart() {
    if let Some(restart) = RESTART.with(|cell| *cell.borrow()) {
        restart();
    }
}
