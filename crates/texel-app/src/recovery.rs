//! Starting again after the GPU device is lost (a driver reset, a tab the
//! browser put to sleep, `GPUDevice.destroy()`, a lost WebGL context). The
//! app saves what it has, asks for a restart and the shell (the web page's
//! runner, or the desktop app's loop) starts a new device, a new egui
//! renderer and a new app, which reads the saved state back and tells the
//! user once.

use std::sync::atomic::{AtomicBool, Ordering};

static RESTART: AtomicBool = AtomicBool::new(false);
static RECOVERED: AtomicBool = AtomicBool::new(false);

/// The app asks the shell to start it again on a new device.
pub fn request_restart() {
    RESTART.store(true, Ordering::SeqCst);
}

/// The shell: was a restart asked for (and forget the request)?
pub fn take_restart() -> bool {
    RESTART.swap(false, Ordering::SeqCst)
}

/// The shell: the next app is the one after a device loss.
pub fn mark_recovered() {
    RECOVERED.store(true, Ordering::SeqCst);
}

/// The new app: is it the one after a device loss (once)?
pub fn take_recovered() -> bool {
    RECOVERED.swap(false, Ordering::SeqCst)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_restart_is_asked_for_and_told_once() {
        request_restart();
        assert!(take_restart());
        assert!(!take_restart());
        mark_recovered();
        assert!(take_recovered());
        assert!(!take_recovered());
    }
}
