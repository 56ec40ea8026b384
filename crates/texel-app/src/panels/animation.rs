//! The animation clock: play, pause, single step, scrub, reset. Scenes draw
//! the picture of a given time, so scrubbing back shows exactly what was there.

/// Longest time the scrub bar reaches, seconds.
pub const SCRUB_SECONDS: f32 = 120.0;
/// One step is the wave solver's time step (0.03 s): each click moves the water once.
pub const STEP_SECONDS: f32 = 0.03;

#[derive(Clone, Debug, PartialEq)]
pub struct AnimationClock {
    pub playing: bool,
    /// Seconds of animation time.
    pub time: f32,
    /// Animation seconds per real second.
    pub speed: f32,
}

impl Default for AnimationClock {
    fn default() -> Self {
        Self { playing: true, time: 0.0, speed: 1.0 }
    }
}

impl AnimationClock {
    /// Advances by a frame's real duration while playing (long pauses, such
    /// as a hidden tab, count as one 0.1 s frame).
    pub fn advance(&mut self, real_seconds: f32) {
        if self.playing && real_seconds.is_finite() && real_seconds > 0.0 {
            self.time = (self.time + real_seconds.min(0.1) * self.speed).max(0.0);
        }
    }

    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let text = crate::i18n::ui();
        ui.horizontal(|ui| {
            let label = if self.playing { text.animation_pause } else { text.animation_play };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
            }
            if ui.button(text.animation_step).on_hover_text(text.animation_step_hover).clicked() {
                self.playing = false;
                self.time += STEP_SECONDS;
            }
            if ui.button(text.animation_reset).clicked() {
                self.time = 0.0;
            }
        });
        ui.add(egui::Slider::new(&mut self.time, 0.0..=SCRUB_SECONDS).text(text.animation_time).suffix(" s"));
        ui.add(egui::Slider::new(&mut self.speed, 0.0..=4.0).text(text.animation_speed));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_advances_only_while_playing_and_clamps_long_frames() {
        let mut clock = AnimationClock::default();
        clock.advance(0.05);
        assert!((clock.time - 0.05).abs() < 1e-6);
        clock.advance(10.0);
        assert!((clock.time - 0.15).abs() < 1e-6);
        clock.playing = false;
        clock.advance(0.05);
        assert!((clock.time - 0.15).abs() < 1e-6);
        clock.advance(f32::NAN);
        assert!(clock.time.is_finite());
    }
}
