//! Presenting: what the audience view shows ([`Stage`]), as the presenter's
//! model makes it, and the commands that bring the audience's own model to
//! it. The two views are two windows (two pages of the site, or two egui
//! viewports natively); the presenter sends its stage whenever it changes
//! and the audience follows through [`Stage::commands_for`], so the
//! audience's model changes only by commands, as every model does
//! (docs/ARCHITECTURE.md, "Presenting").

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::{ClockCommand, Command, Model};

/// How far (animation seconds) the audience's clock may run from the
/// presenter's before it is set to the presenter's time.
pub const CLOCK_SLACK_SECONDS: f32 = 0.05;

/// What the audience view shows: the presenter's topic, lesson and step,
/// state, inspected point and clock, and the presenter's own marks (a black
/// screen, the laser pointer).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Stage {
    pub topic: String,
    pub lesson: Option<String>,
    /// The lesson's try steps taken ([`Model::step`]).
    pub step: usize,
    /// The topic's whole state as JSON.
    pub state: Value,
    pub inspect: Option<[f32; 2]>,
    pub time: f32,
    pub playing: bool,
    pub speed: f32,
    /// `B`: the audience sees a black screen.
    pub blank: bool,
    /// The laser pointer, as fractions of the picture from its top left.
    pub laser: Option<[f32; 2]>,
    /// The language the presenter shows (`en`, `ko`).
    pub language: String,
}

impl Stage {
    /// The stage of `model`, with the presenter's marks and language.
    pub fn of(model: &Model, blank: bool, laser: Option<[f32; 2]>, language: &str) -> Self {
        let clock = model.clock();
        Self {
            topic: model.topic().id().to_owned(),
            lesson: model.lesson().map(|lesson| lesson.id.to_owned()),
            step: model.step(),
            state: model.state_json(),
            inspect: model.inspected(),
            time: clock.time,
            playing: clock.playing,
            speed: clock.speed,
            blank,
            laser,
            language: language.to_owned(),
        }
    }

    /// Whether `other` differs in more than the clock's time (a running
    /// clock changes every frame; its time is sent a few times a second).
    pub fn same_but_time(&self, other: &Stage) -> bool {
        Stage { time: 0.0, ..self.clone() } == Stage { time: 0.0, ..other.clone() }
    }

    /// The commands that bring `model` (the audience's) to this stage:
    /// only what differs, so following an unchanged stage does nothing.
    pub fn commands_for(&self, model: &Model) -> Vec<Command> {
        let mut commands = Vec::new();
        let lesson = model.lesson().map(|lesson| lesson.id);
        if lesson != self.lesson.as_deref() {
            match &self.lesson {
                Some(id) => commands.push(Command::OpenLesson(id.clone())),
                None => commands.push(Command::LeaveLesson),
            }
        }
        // The step first (it may open the lesson's topic again), then the topic.
        let step = if lesson != self.lesson.as_deref() { 0 } else { model.step() };
        if self.lesson.is_some() && self.step != step && self.step > 0 {
            commands.push(Command::TryStep(self.step - 1));
        }
        if model.topic().id() != self.topic {
            commands.push(Command::SwitchTopic(self.topic.clone()));
        }
        // The rest against the model as those leave it (a lesson opens with its own inspector and clock).
        let mut opened;
        let model = if commands.is_empty() {
            model
        } else {
            opened = model.clone();
            opened.apply_all(commands.clone());
            &opened
        };
        // Compared as the typed state: JSON numbers need not read back to the same bits.
        let mut wanted = model.state().clone_box();
        if wanted.set_json(self.state.clone()).is_err() || !wanted.same_as(model.state()) {
            commands.push(Command::SetState(self.state.clone()));
        }
        if model.inspected() != self.inspect {
            commands.push(Command::Inspect(self.inspect));
        }
        let clock = model.clock();
        if clock.playing != self.playing {
            commands.push(Command::Clock(if self.playing { ClockCommand::Play } else { ClockCommand::Pause }));
        }
        if clock.speed != self.speed {
            commands.push(Command::Clock(ClockCommand::SetSpeed(self.speed)));
        }
        if (clock.time - self.time).abs() > CLOCK_SLACK_SECONDS || (!self.playing && clock.time != self.time) {
            commands.push(Command::Clock(ClockCommand::SetTime(self.time)));
        }
        commands
    }
}

/// What goes between the two views.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Message {
    /// From the presenter: what to show.
    Stage(Stage),
    /// From a view that has just started (or reloaded): from the audience,
    /// "send the stage"; from the presenter, "say your size".
    Hello,
    /// From the audience: its picture's size in pixels (the presenter frames its copy the same).
    Picture { width: u32, height: u32 },
    /// From the audience: a key pressed there, for the presenter to act on
    /// (the clicker works with the focus in either window).
    Key(String),
    /// From the presenter: the audience window should go full screen (or leave it).
    FullScreen,
    /// From the presenter: presenting has stopped.
    Bye,
}

impl Message {
    pub fn to_text(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// A message read back; anything else on the channel is `None`.
    pub fn from_text(text: &str) -> Option<Self> {
        serde_json::from_str(text).ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SlideMove;

    /// The audience follows the presenter through lessons, steps, edits, the
    /// inspector and the clock, by commands, and an unchanged stage is no command.
    #[test]
    fn the_audience_follows_the_presenters_stage() {
        let mut presenter = Model::default();
        let mut audience = Model::default();
        let follow = |presenter: &Model, audience: &mut Model| {
            let stage = Stage::of(presenter, false, None, "en");
            let events = audience.apply_all(stage.commands_for(audience));
            assert!(crate::refusals(&events).next().is_none(), "{events:?}");
            let followed = Stage::of(audience, false, None, "en");
            assert_eq!(Stage { state: Value::Null, ..followed }, Stage { state: Value::Null, ..stage.clone() });
            assert!(stage.commands_for(audience).is_empty(), "followed: nothing more to do");
        };
        follow(&presenter, &mut audience);
        for _ in 0..4 {
            presenter.apply(Command::Slide(SlideMove::Next));
            follow(&presenter, &mut audience);
        }
        presenter.apply(Command::Assign(vec!["camera.radius=3".into()]));
        presenter.apply(Command::Inspect(Some([0.25, 0.5])));
        presenter.apply(Command::Clock(ClockCommand::Pause));
        presenter.apply(Command::Clock(ClockCommand::SetTime(2.5)));
        follow(&presenter, &mut audience);
        presenter.apply(Command::LeaveLesson);
        presenter.apply(Command::SwitchTopic("crate".into()));
        follow(&presenter, &mut audience);
        assert_eq!(audience.topic().id(), "crate");
    }

    #[test]
    fn a_running_clock_is_set_only_when_it_drifts() {
        let mut presenter = Model::default();
        let mut audience = Model::default();
        presenter.apply(Command::Clock(ClockCommand::Advance(0.02)));
        assert!(Stage::of(&presenter, false, None, "en").commands_for(&audience).is_empty());
        presenter.apply(Command::Clock(ClockCommand::Advance(0.05)));
        let commands = Stage::of(&presenter, false, None, "en").commands_for(&audience);
        assert_eq!(commands, vec![Command::Clock(ClockCommand::SetTime(presenter.clock().time))]);
        audience.apply_all(commands);
        assert!(Stage::of(&presenter, false, None, "en").same_but_time(&Stage::of(&audience, false, None, "en")));
    }

    #[test]
    fn messages_read_back_and_other_text_is_none() {
        let stage = Stage {
            state: serde_json::json!({ "camera": { "radius": 3.5 } }),
            ..Stage::of(&Model::default(), true, Some([0.5, 0.5]), "ko")
        };
        for message in [
            Message::Stage(stage),
            Message::Hello,
            Message::Picture { width: 1920, height: 930 },
            Message::Key("PageDown".into()),
            Message::FullScreen,
            Message::Bye,
        ] {
            assert_eq!(Message::from_text(&message.to_text()), Some(message));
        }
        assert_eq!(Message::from_text("{\"stage\": 3}"), None);
        assert_eq!(Message::from_text("hello"), None);
    }
}
