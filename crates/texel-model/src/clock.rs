//! The animation clock: play, pause, single step, scrub, speed. Scenes draw
//! the picture of a given time, so scrubbing back shows exactly what was there.

use serde::{Deserialize, Serialize};

/// Longest time the scrub bar reaches, seconds.
pub const SCRUB_SECONDS: f32 = 120.0;
/// One step is the wave solver's step as the book takes it (every other
/// frame at 60 Hz, 1/30 s): each click moves the water once.
pub const STEP_SECONDS: f32 = 1.0 / 30.0;
/// Fastest playback, animation seconds per real second.
pub const MAX_SPEED: f32 = 4.0;
/// Latest time a command may set: a day (the CLI's `--time` limit).
pub const MAX_TIME: f32 = 86_400.0;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Clock {
    pub playing: bool,
    /// Seconds of animation time.
    pub time: f32,
    /// Animation seconds per real second.
    pub speed: f32,
}

impl Default for Clock {
    fn default() -> Self {
        Self { playing: true, time: 0.0, speed: 1.0 }
    }
}

/// What the clock is asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClockCommand {
    Play,
    Pause,
    /// Pause and move one wave step on.
    Step,
    /// Seconds of animation time (scrubbing, a saved time, `--time`).
    SetTime(f32),
    SetSpeed(f32),
    /// A frame's real duration has passed: advances while playing (long
    /// pauses, such as a hidden tab, count as one 0.1 s frame).
    Advance(f32),
}

impl Clock {
    /// Does what `command` asks; returns whether anything changed.
    pub fn apply(&mut self, command: ClockCommand) -> bool {
        let before = self.clone();
        let finite = |x: f32, max: f32| if x.is_finite() { x.clamp(0.0, max) } else { 0.0 };
        match command {
            ClockCommand::Play => self.playing = true,
            ClockCommand::Pause => self.playing = false,
            ClockCommand::Step => {
                self.playing = false;
                self.time = finite(self.time + STEP_SECONDS, MAX_TIME);
            }
            ClockCommand::SetTime(time) => self.time = finite(time, MAX_TIME),
            ClockCommand::SetSpeed(speed) => self.speed = finite(speed, MAX_SPEED),
            ClockCommand::Advance(real_seconds) => {
                if self.playing && real_seconds.is_finite() && real_seconds > 0.0 {
                    self.time = finite(self.time + real_seconds.min(0.1) * self.speed, MAX_TIME);
                }
            }
        }
        *self != before
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_advances_only_while_playing_and_clamps_long_frames() {
        let mut clock = Clock::default();
        clock.apply(ClockCommand::Advance(0.05));
        assert!((clock.time - 0.05).abs() < 1e-6);
        clock.apply(ClockCommand::Advance(10.0));
        assert!((clock.time - 0.15).abs() < 1e-6);
        assert!(clock.apply(ClockCommand::Pause));
        assert!(!clock.apply(ClockCommand::Advance(0.05)), "paused: nothing changes");
        assert!((clock.time - 0.15).abs() < 1e-6);
        clock.apply(ClockCommand::Advance(f32::NAN));
        assert!(clock.time.is_finite());
        clock.apply(ClockCommand::SetTime(f32::INFINITY));
        assert_eq!(clock.time, 0.0, "a time that is not a number is refused as 0");
        clock.apply(ClockCommand::SetSpeed(100.0));
        assert_eq!(clock.speed, MAX_SPEED);
        clock.apply(ClockCommand::Play);
        clock.apply(ClockCommand::Step);
        assert!(!clock.playing && (clock.time - STEP_SECONDS).abs() < 1e-6);
    }
}
