//! A press held still on a touch screen inspects the pixel under it.
//!
//! egui's own `Response::long_touched` is true only on the one frame where
//! the hold crosses `max_click_duration`; when no frame lands inside the hold
//! (a slow software GPU, a throttled tab) the press is lost. This tracker
//! fires during the hold when a frame comes, and at the latest on release.

use egui::Pos2;

/// How far (in points) a finger may wander and still count as held still.
pub const SLOP_POINTS: f32 = 8.0;

/// One frame's view of the pointer, as the tracker needs it.
#[derive(Clone, Copy, Debug)]
pub struct PointerFrame {
    /// Seconds on egui's clock.
    pub time: f64,
    /// A touch (not a mouse) is on the screen, or was released this frame.
    pub touch: bool,
    /// More than one finger is down.
    pub multi: bool,
    /// The primary button (the first finger) is down on the viewport.
    pub down_on_viewport: bool,
    /// The primary button is down anywhere.
    pub down: bool,
    pub pos: Option<Pos2>,
}

/// What one frame of the tracker decided.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outcome {
    /// Inspect here (where the press began).
    pub fire_at: Option<Pos2>,
    /// Ask for a frame this many seconds from now so the hold is seen while it lasts.
    pub wake_in: Option<f64>,
    /// The current press already fired: its release is not also a click.
    pub fired: bool,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct LongPress {
    press: Option<Press>,
}

#[derive(Clone, Copy, Debug)]
struct Press {
    start: f64,
    at: Pos2,
    fired: bool,
    cancelled: bool,
}

impl LongPress {
    /// Reads this frame's pointer over `response` (the viewport), asks for a
    /// frame when the hold will become long, and says whether to inspect.
    pub fn observe(&mut self, ui: &egui::Ui, response: &egui::Response) -> Outcome {
        let hold = ui.ctx().options(|o| o.input_options.max_click_duration);
        let frame = ui.input(|i| PointerFrame {
            time: i.time,
            touch: i.any_touches(),
            multi: i.multi_touch().is_some(),
            down_on_viewport: response.is_pointer_button_down_on(),
            down: i.pointer.primary_down(),
            pos: i.pointer.interact_pos(),
        });
        let outcome = self.update(frame, hold);
        if let Some(seconds) = outcome.wake_in {
            ui.ctx().request_repaint_after(std::time::Duration::from_secs_f64(seconds.max(0.0)));
        }
        outcome
    }

    /// Feeds one frame; `hold` is the press length that counts as long (seconds).
    pub fn update(&mut self, frame: PointerFrame, hold: f64) -> Outcome {
        if self.press.is_none()
            && frame.touch
            && frame.down_on_viewport
            && !frame.multi
            && let Some(at) = frame.pos
        {
            self.press = Some(Press { start: frame.time, at, fired: false, cancelled: false });
        }
        let Some(press) = self.press.as_mut() else { return Outcome::default() };
        if frame.multi || frame.pos.is_some_and(|pos| pos.distance(press.at) > SLOP_POINTS) {
            press.cancelled = true;
        }
        let held = frame.time - press.start;
        let mut outcome = Outcome::default();
        if !press.fired && !press.cancelled {
            if held >= hold {
                press.fired = true;
                outcome.fire_at = Some(press.at);
            } else if frame.down {
                outcome.wake_in = Some(hold - held);
            }
        }
        outcome.fired = press.fired;
        if !frame.down {
            self.press = None;
        }
        outcome
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOLD: f64 = 0.8;

    fn frame(time: f64, down: bool, pos: Pos2) -> PointerFrame {
        PointerFrame { time, touch: true, multi: false, down_on_viewport: down, down, pos: Some(pos) }
    }

    #[test]
    fn a_hold_fires_once_during_the_hold() {
        let mut tracker = LongPress::default();
        let at = Pos2::new(100.0, 100.0);
        let first = tracker.update(frame(10.0, true, at), HOLD);
        assert_eq!(first.fire_at, None);
        assert!((first.wake_in.expect("a wake-up") - HOLD).abs() < 1e-9, "asks for a frame when the hold becomes long");
        assert_eq!(tracker.update(frame(10.5, true, at), HOLD).fire_at, None);
        let long = tracker.update(frame(10.85, true, at + egui::vec2(3.0, 0.0)), HOLD);
        assert_eq!(long.fire_at, Some(at));
        assert!(long.fired);
        let release = tracker.update(frame(11.5, false, at), HOLD);
        assert_eq!(release.fire_at, None, "fires once per press");
        assert!(release.fired, "the release is not also a click");
    }

    #[test]
    fn a_hold_with_no_frame_inside_fires_on_release() {
        let mut tracker = LongPress::default();
        let at = Pos2::new(5.0, 5.0);
        tracker.update(frame(1.0, true, at), HOLD);
        let release = tracker.update(frame(2.5, false, at), HOLD);
        assert_eq!(release.fire_at, Some(at));
        // The next press starts afresh.
        assert_eq!(tracker.update(frame(3.0, true, at), HOLD).fire_at, None);
    }

    #[test]
    fn taps_drags_pinches_and_mice_do_not_fire() {
        let at = Pos2::new(50.0, 50.0);
        let mut tap = LongPress::default();
        tap.update(frame(0.0, true, at), HOLD);
        assert_eq!(tap.update(frame(0.2, false, at), HOLD), Outcome::default());

        let mut drag = LongPress::default();
        drag.update(frame(0.0, true, at), HOLD);
        drag.update(frame(0.3, true, at + egui::vec2(20.0, 0.0)), HOLD);
        assert_eq!(drag.update(frame(1.0, true, at), HOLD).fire_at, None, "a finger that moved is a drag");

        let mut pinch = LongPress::default();
        pinch.update(frame(0.0, true, at), HOLD);
        let mut two = frame(1.0, true, at);
        two.multi = true;
        assert_eq!(pinch.update(two, HOLD).fire_at, None);

        let mut mouse = LongPress::default();
        let mut held = frame(0.0, true, at);
        held.touch = false;
        mouse.update(held, HOLD);
        held.time = 2.0;
        assert_eq!(mouse.update(held, HOLD).fire_at, None, "a held mouse button is not a long press");
    }

    #[test]
    fn a_press_that_begins_off_the_viewport_is_ignored() {
        let mut tracker = LongPress::default();
        let at = Pos2::new(1.0, 1.0);
        let mut off = frame(0.0, true, at);
        off.down_on_viewport = false;
        tracker.update(off, HOLD);
        off.time = 2.0;
        assert_eq!(tracker.update(off, HOLD).fire_at, None);
    }
}
