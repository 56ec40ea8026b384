//! Teaching in class: the presenter view (this window: the panels, the
//! lesson's notes, a clock, a small copy of the audience's picture) and the
//! audience view (a second window: the scene full-window with a large
//! caption, no panels, no input of its own). On the web the two are two
//! pages of the site talking through a `BroadcastChannel`
//! (`platform::web::present`, `texel_model::present::Message`); natively
//! they are two egui viewports of one app. The app's side is
//! `app/present.rs`; the presenter's panel `presenter.rs`; the picture
//! both show `stage_view.rs` (docs/ARCHITECTURE.md, "Presenting").

pub mod presenter;
pub mod stage_view;

use texel_model::present::Stage;

/// Seconds between two sends of a running clock's time to the audience.
pub const TIME_RESEND_SECONDS: f64 = 0.25;
/// Seconds after the last digit typed before the lesson it names opens.
pub const DIGITS_WAIT_SECONDS: f64 = 1.2;
/// Seconds between an audience view's hellos while no stage has come.
pub const HELLO_SECONDS: f64 = 0.5;

/// What a key of a presentation remote (or the keyboard) does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clicker {
    /// PageDown, → or ↓: the next try step, then the next lesson.
    Next,
    /// PageUp, ← or ↑.
    Previous,
    /// B (or `.`, what remotes send): the audience sees a black screen, or the picture again.
    Blank,
    /// F: the audience window full screen, or not.
    FullScreen,
    /// I: the texel inspector on (at the lesson's point, or the centre) or off.
    Inspector,
    /// A digit of a lesson's number.
    Digit(u8),
    /// Enter: open the lesson the digits name now.
    Enter,
}

impl Clicker {
    pub fn of_key(key: egui::Key) -> Option<Self> {
        use egui::Key;
        Some(match key {
            Key::PageDown | Key::ArrowRight | Key::ArrowDown => Self::Next,
            Key::PageUp | Key::ArrowLeft | Key::ArrowUp => Self::Previous,
            Key::B | Key::Period => Self::Blank,
            Key::F => Self::FullScreen,
            Key::I => Self::Inspector,
            Key::Enter => Self::Enter,
            Key::Num0 => Self::Digit(0),
            Key::Num1 => Self::Digit(1),
            Key::Num2 => Self::Digit(2),
            Key::Num3 => Self::Digit(3),
            Key::Num4 => Self::Digit(4),
            Key::Num5 => Self::Digit(5),
            Key::Num6 => Self::Digit(6),
            Key::Num7 => Self::Digit(7),
            Key::Num8 => Self::Digit(8),
            Key::Num9 => Self::Digit(9),
            _ => return None,
        })
    }

    /// The clicker keys pressed in this frame of `ctx` (none while a text
    /// field has the keyboard, or with Ctrl, Alt or Cmd held).
    pub fn pressed(ctx: &egui::Context) -> Vec<egui::Key> {
        if ctx.egui_wants_keyboard_input() {
            return Vec::new();
        }
        ctx.input(|input| {
            input
                .events
                .iter()
                .filter_map(|event| match event {
                    egui::Event::Key { key, pressed: true, repeat: false, modifiers, .. }
                        if !(modifiers.ctrl || modifiers.alt || modifiers.command || modifiers.mac_cmd) =>
                    {
                        Self::of_key(*key).map(|_| *key)
                    }
                    _ => None,
                })
                .collect()
        })
    }
}

/// The presenter's side of a presentation.
pub struct Presenting {
    /// When presenting began (ms since 1970: the elapsed timer survives a reload).
    pub since_ms: f64,
    pub blank: bool,
    /// The laser pointer this frame (fractions of the picture).
    pub laser: Option<[f32; 2]>,
    /// The audience window's size in pixels, once it has said.
    pub audience_screen: Option<(u32, u32)>,
    /// A lesson's number being typed, and when its last digit came.
    pub digits: String,
    pub digits_at: f64,
    /// The stage last sent, and when.
    pub sent: Option<Stage>,
    pub sent_at: f64,
    /// Where the small copy was drawn last frame (the laser follows the pointer over it).
    pub copy_rect: Option<egui::Rect>,
    #[cfg(target_arch = "wasm32")]
    pub channel: Option<crate::platform::web::present::Channel>,
    /// Natively: the audience window's own picture.
    #[cfg(not(target_arch = "wasm32"))]
    pub audience: Option<crate::viewport::SceneViewport>,
    #[cfg(not(target_arch = "wasm32"))]
    pub full_screen: bool,
}

impl Presenting {
    pub fn new(since_ms: f64) -> Self {
        Self {
            since_ms,
            blank: false,
            laser: None,
            audience_screen: None,
            digits: String::new(),
            digits_at: 0.0,
            sent: None,
            sent_at: 0.0,
            copy_rect: None,
            #[cfg(target_arch = "wasm32")]
            channel: None,
            #[cfg(not(target_arch = "wasm32"))]
            audience: None,
            #[cfg(not(target_arch = "wasm32"))]
            full_screen: false,
        }
    }

    /// The audience picture's width over its height (16:9 screens until the audience says).
    pub fn picture_aspect(&self) -> f32 {
        let (width, height) = self.audience_screen.unwrap_or((1920, 1080));
        let (width, height) = stage_view::picture_size(width, height);
        width as f32 / height.max(1) as f32
    }
}

/// The audience's side: the stage it follows.
pub struct Audience {
    pub stage: Option<Stage>,
    /// The screen size last told to the presenter.
    pub told: Option<(u32, u32)>,
    pub hello_at: f64,
    /// Since when the full-screen hint shows (the view's start, or a refused request).
    pub hint_from: f64,
    #[cfg(target_arch = "wasm32")]
    pub channel: Option<crate::platform::web::present::Channel>,
}

/// Which view this window is.
#[derive(Default)]
pub enum Role {
    #[default]
    Alone,
    Presenter(Box<Presenting>),
    Audience(Box<Audience>),
}

/// `seconds` as `h:mm:ss` (or `mm:ss` under an hour).
pub fn clock_text(seconds: f64) -> String {
    let total = seconds.max(0.0) as u64;
    let (hours, minutes, seconds) = (total / 3600, total / 60 % 60, total % 60);
    if hours > 0 { format!("{hours}:{minutes:02}:{seconds:02}") } else { format!("{minutes:02}:{seconds:02}") }
}

/// Milliseconds since 1970.
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    return crate::platform::web::present::now_ms();
    #[cfg(not(target_arch = "wasm32"))]
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64() * 1000.0)
}

/// The local time of day as `hh:mm:ss`.
pub fn time_of_day() -> String {
    #[cfg(target_arch = "wasm32")]
    let (hours, minutes, seconds) = crate::platform::web::present::time_of_day();
    #[cfg(not(target_arch = "wasm32"))]
    let (hours, minutes, seconds) = {
        let now = jiff::ZonedDateTime::now();
        (now.hour() as u32, now.minute() as u32, now.second() as u32)
    };
    format!("{hours:02}:{minutes:02}:{seconds:02}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remote_keys_map_to_the_lecture_and_times_read_well() {
        assert_eq!(Clicker::of_key(egui::Key::PageDown), Some(Clicker::Next));
        assert_eq!(Clicker::of_key(egui::Key::PageUp), Some(Clicker::Previous));
        assert_eq!(Clicker::of_key(egui::Key::Period), Some(Clicker::Blank));
        assert_eq!(Clicker::of_key(egui::Key::Num7), Some(Clicker::Digit(7)));
        assert_eq!(Clicker::of_key(egui::Key::Q), None);
        assert_eq!(clock_text(65.4), "01:05");
        assert_eq!(clock_text(3725.0), "1:02:05");
        let presenting = Presenting::new(0.0);
        assert!((presenting.picture_aspect() - 1920.0 / 907.0).abs() < 1e-4);
    }
}
