//! The animation clock's controls: play, pause, single step, scrub, reset,
//! speed. The clock is the model's ([`texel_model::Clock`]): the controls
//! say what they want as clock commands.

use texel_model::ClockCommand;
use texel_model::clock::{Clock, MAX_SPEED, SCRUB_SECONDS};

/// The controls for `clock`; what the user asked this frame.
pub fn ui(ui: &mut egui::Ui, clock: &Clock) -> Vec<ClockCommand> {
    let text = crate::i18n::ui();
    let mut asked = Vec::new();
    ui.horizontal(|ui| {
        let label = if clock.playing { text.animation_pause } else { text.animation_play };
        if ui.button(label).clicked() {
            asked.push(if clock.playing { ClockCommand::Pause } else { ClockCommand::Play });
        }
        if ui.button(text.animation_step).on_hover_text(text.animation_step_hover).clicked() {
            asked.push(ClockCommand::Step);
        }
        if ui.button(text.animation_reset).clicked() {
            asked.push(ClockCommand::SetTime(0.0));
        }
    });
    let mut time = clock.time;
    if ui.add(egui::Slider::new(&mut time, 0.0..=SCRUB_SECONDS).text(text.animation_time).suffix(" s")).changed() {
        asked.push(ClockCommand::SetTime(time));
    }
    let mut speed = clock.speed;
    if ui.add(egui::Slider::new(&mut speed, 0.0..=MAX_SPEED).text(text.animation_speed)).changed() {
        asked.push(ClockCommand::SetSpeed(speed));
    }
    asked
}
