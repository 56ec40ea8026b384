//! Texel Lab's model: where the app is (the topic, its state, the lesson
//! followed, the inspected point, the animation clock), with no GPU and no
//! UI. It changes only by [`Command`]s through [`Model::apply`], which
//! answers with [`Event`]s; a link is a list of commands ([`link_commands`])
//! and so is a lesson step. The app's shell, the CLI and the tests all go
//! through it (docs/ARCHITECTURE.md, "The model and its commands").

pub mod clock;
mod command;
pub mod exercise;
mod link;
pub mod present;

pub use clock::{Clock, ClockCommand};
pub use command::{Command, Event, Refusal, SlideMove};
pub use exercise::ExerciseWork;
pub use link::link_commands;

use serde_json::Value;
use texel_core::link::Link;
use texel_core::scenes::AnyState;
use texel_core::state::diff_assignments;
use texel_topics::{Lesson, Topic};

/// Where the app is.
pub struct Model {
    topic: &'static dyn Topic,
    state: Box<dyn AnyState>,
    /// Index into [`texel_topics::lessons`].
    lesson: Option<usize>,
    /// The lesson's try steps taken: 0 at its start, `n + 1` after step `n`.
    step: usize,
    inspect: Option<[f32; 2]>,
    clock: Clock,
    /// The exercise being done (none: free, or following a lesson).
    exercise: Option<ExerciseWork>,
    /// The exercises whose solution was shown since the model began:
    /// leaving an exercise and opening it again keeps the record.
    solutions_shown: std::collections::BTreeSet<&'static str>,
    /// The latest commands done (not the clock's per-frame advances), oldest first.
    journal: std::collections::VecDeque<Command>,
}

/// How many commands [`Model::journal`] keeps.
pub const JOURNAL_LENGTH: usize = 256;

impl Clone for Model {
    fn clone(&self) -> Self {
        Self {
            topic: self.topic,
            state: self.state.clone_box(),
            lesson: self.lesson,
            step: self.step,
            inspect: self.inspect,
            clock: self.clock.clone(),
            exercise: self.exercise.clone(),
            solutions_shown: self.solutions_shown.clone(),
            journal: self.journal.clone(),
        }
    }
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Model")
            .field("topic", &self.topic.id())
            .field("lesson", &self.lesson().map(|lesson| lesson.id))
            .field("inspect", &self.inspect)
            .field("clock", &self.clock)
            .finish_non_exhaustive()
    }
}

impl Default for Model {
    /// The first topic in the book's state.
    fn default() -> Self {
        Self::at(first_topic())
    }
}

/// Where the app opens when nothing else is asked for.
pub fn first_topic() -> &'static dyn Topic {
    texel_topics::TOPICS[0]
}

impl Model {
    /// `topic` in its book state, no lesson, no inspector, the clock at 0.
    pub fn at(topic: &'static dyn Topic) -> Self {
        Self {
            topic,
            state: topic.new_state(),
            lesson: None,
            step: 0,
            inspect: None,
            clock: Clock::default(),
            exercise: None,
            solutions_shown: Default::default(),
            journal: Default::default(),
        }
    }

    /// Does `command`; what it did, in order. A refused command changes
    /// nothing, except a lesson whose own assignments fail: it still opens,
    /// from the book state (its table is checked by the tests).
    pub fn apply(&mut self, command: Command) -> Vec<Event> {
        let mut events = Vec::new();
        let kept = (!matches!(command, Command::Clock(ClockCommand::Advance(_)))).then(|| command.clone());
        match self.run(command, &mut events) {
            Ok(()) => {
                if let Some(command) = kept {
                    if self.journal.len() == JOURNAL_LENGTH {
                        self.journal.pop_front();
                    }
                    self.journal.push_back(command);
                }
            }
            Err(refusal) => events.push(Event::Refused(refusal)),
        }
        events
    }

    /// The latest commands the model did, oldest first (at most
    /// [`JOURNAL_LENGTH`]; refused ones and the clock's per-frame advances
    /// are not kept): replayed on a model where this one started, they
    /// bring it here.
    pub fn journal(&self) -> impl Iterator<Item = &Command> {
        self.journal.iter()
    }

    /// Does each command in turn (a refused one does not stop the rest).
    pub fn apply_all(&mut self, commands: impl IntoIterator<Item = Command>) -> Vec<Event> {
        commands.into_iter().flat_map(|command| self.apply(command)).collect()
    }

    fn run(&mut self, command: Command, events: &mut Vec<Event>) -> Result<(), Refusal> {
        if self.run_exercise(&command, events)? {
            return Ok(());
        }
        match command {
            Command::SwitchTopic(id) => {
                let topic = texel_topics::find(&id)
                    .ok_or_else(|| Refusal::UnknownTopic { name: id.clone(), known: texel_topics::ids().join(", ") })?;
                self.switch(topic, events);
            }
            Command::OpenLesson(id) => {
                let (index, lesson) = texel_topics::lesson::find(&id).ok_or(Refusal::UnknownLesson(id))?;
                self.open_lesson(index, lesson, events)?;
            }
            Command::LeaveLesson => {
                if self.lesson.take().is_some() {
                    events.push(Event::LessonLeft);
                }
            }
            Command::TryStep(step) => {
                let (index, lesson) = self.lesson_followed().ok_or(Refusal::NoLesson)?;
                let set = lesson
                    .tries
                    .get(step)
                    .ok_or(Refusal::NoSuchStep { lesson: lesson.id, steps: lesson.tries.len() })?;
                if lesson.scene != self.topic.id() {
                    self.open_lesson(index, lesson, events)?;
                }
                self.assign(set, events).map_err(Refusal::StepState)?;
                self.step = step + 1;
            }
            Command::Slide(to) => self.slide(to, events)?,
            Command::Assign(assignments) => {
                let set: Vec<&str> = assignments.iter().map(String::as_str).collect();
                self.assign(&set, events).map_err(Refusal::State)?;
            }
            Command::SetState(fields) => {
                let mut json = self.state.to_json();
                texel_core::state::merge(&mut json, fields);
                let mut state = self.state.clone_box();
                state.set_json(json).map_err(|err| Refusal::State(err.to_string()))?;
                self.take_state(state, events);
            }
            Command::Reset => {
                self.take_state(self.topic.new_state(), events);
                if self.clock != Clock::default() {
                    self.clock = Clock::default();
                    events.push(Event::ClockChanged);
                }
            }
            Command::Inspect(point) => {
                if let Some([x, y]) = point.filter(|p| !p.iter().all(|c| (0.0..=1.0).contains(c))) {
                    return Err(Refusal::OutsidePicture(x, y));
                }
                self.inspect_at(point, events);
            }
            Command::Clock(command) => {
                if self.clock.apply(command) {
                    events.push(Event::ClockChanged);
                }
            }
            // Done by `run_exercise`.
            Command::OpenExercise(_)
            | Command::LeaveExercise
            | Command::Work(_)
            | Command::NewProblem
            | Command::Student(_)
            | Command::Recorded { .. }
            | Command::Hint
            | Command::Check
            | Command::ShowSolution
            | Command::PicturesJudged(_) => {}
        }
        Ok(())
    }

    /// Opens `topic` in its book state with a new clock and no inspector.
    pub(crate) fn switch(&mut self, topic: &'static dyn Topic, events: &mut Vec<Event>) {
        if topic.id() == self.topic.id() {
            return;
        }
        events.push(Event::TopicSwitched { from: self.topic.id(), to: topic.id() });
        if self.exercise.as_ref().is_some_and(|work| work.exercise().topic != topic.id()) {
            self.leave_exercise(events);
        }
        self.topic = topic;
        self.state = topic.new_state();
        events.push(Event::StateChanged);
        self.clock = Clock::default();
        events.push(Event::ClockChanged);
        self.inspect_at(None, events);
    }

    /// The one lesson opener: its topic, reset, its assignments, its inspector.
    fn open_lesson(&mut self, index: usize, lesson: &'static Lesson, events: &mut Vec<Event>) -> Result<(), Refusal> {
        let topic = texel_topics::find(lesson.scene).ok_or_else(|| Refusal::UnknownTopic {
            name: lesson.scene.to_owned(),
            known: texel_topics::ids().join(", "),
        })?;
        self.leave_exercise(events);
        if topic.id() == self.topic.id() {
            self.run(Command::Reset, events)?;
        } else {
            self.switch(topic, events);
        }
        self.lesson = Some(index);
        self.step = 0;
        events.push(Event::LessonOpened(lesson.id));
        // A lesson on filtering or addressing opens with the inspector on its pixel.
        self.inspect_at(lesson.inspect, events);
        self.assign(lesson.set, events).map_err(Refusal::LessonState)
    }

    /// A presentation remote's move ([`SlideMove`]).
    fn slide(&mut self, to: SlideMove, events: &mut Vec<Event>) -> Result<(), Refusal> {
        let lessons = texel_topics::lessons();
        let at_step = |model: &mut Self, index: usize, steps: usize, events: &mut Vec<Event>| {
            let lesson = lessons[index];
            model.open_lesson(index, lesson, events)?;
            for step in 0..steps.min(lesson.tries.len()) {
                model.assign(lesson.tries[step], events).map_err(Refusal::StepState)?;
                model.step = step + 1;
            }
            Ok(())
        };
        match (to, self.lesson_followed()) {
            (SlideMove::Lesson(number), _) => {
                let index = number.checked_sub(1).filter(|index| *index < lessons.len());
                at_step(self, index.ok_or(Refusal::NoSuchLesson(lessons.len()))?, 0, events)
            }
            (SlideMove::Next, None) => at_step(self, 0, 0, events),
            (SlideMove::Next, Some((index, lesson))) => {
                if self.step < lesson.tries.len() {
                    let step = self.step;
                    self.run(Command::TryStep(step), events)
                } else if index + 1 < lessons.len() {
                    at_step(self, index + 1, 0, events)
                } else {
                    Err(Refusal::LectureEnd)
                }
            }
            (SlideMove::Previous, None) => Err(Refusal::NoLesson),
            (SlideMove::Previous, Some((index, lesson))) => {
                let step = self.step.min(lesson.tries.len());
                if step > 0 {
                    at_step(self, index, step - 1, events)
                } else if index > 0 {
                    at_step(self, index - 1, usize::MAX, events)
                } else {
                    Err(Refusal::LectureStart)
                }
            }
        }
    }

    /// Core's assignment engine on the typed state: each step checked.
    pub(crate) fn assign(&mut self, set: &[&str], events: &mut Vec<Event>) -> Result<(), String> {
        if set.is_empty() {
            return Ok(());
        }
        let mut state = self.state.clone_box();
        state.assign(set).map_err(|err| err.to_string())?;
        self.take_state(state, events);
        Ok(())
    }

    fn take_state(&mut self, state: Box<dyn AnyState>, events: &mut Vec<Event>) {
        if !state.same_as(self.state.as_ref()) {
            self.state = state;
            events.push(Event::StateChanged);
        }
    }

    fn inspect_at(&mut self, point: Option<[f32; 2]>, events: &mut Vec<Event>) {
        if point != self.inspect {
            self.inspect = point;
            events.push(Event::InspectorMoved(point));
        }
    }

    fn lesson_followed(&self) -> Option<(usize, &'static Lesson)> {
        self.lesson.and_then(|index| texel_topics::lessons().get(index).map(|lesson| (index, *lesson)))
    }

    pub fn topic(&self) -> &'static dyn Topic {
        self.topic
    }

    pub fn state(&self) -> &dyn AnyState {
        self.state.as_ref()
    }

    /// The state as JSON (what `texel state` prints, what a reload keeps).
    pub fn state_json(&self) -> Value {
        self.state.to_json()
    }

    /// The lesson followed.
    pub fn lesson(&self) -> Option<&'static Lesson> {
        self.lesson_followed().map(|(_, lesson)| lesson)
    }

    /// The lesson's try steps taken: 0 at its start, `n + 1` after try step `n`.
    pub fn step(&self) -> usize {
        self.lesson.map_or(0, |_| self.step)
    }

    /// Its index in [`texel_topics::lessons`].
    pub fn lesson_index(&self) -> Option<usize> {
        self.lesson
    }

    pub fn inspected(&self) -> Option<[f32; 2]> {
        self.inspect
    }

    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    /// The assignments that turn `state` (a scene's, edited by a panel or a
    /// drag) into this model's state's successor: what the shell sends as
    /// one [`Command::Assign`]. Empty when they are the same.
    pub fn changes_in(&self, state: &dyn AnyState) -> Vec<String> {
        if state.same_as(self.state.as_ref()) {
            return Vec::new();
        }
        diff_assignments(&self.state.to_json(), &state.to_json())
    }

    /// Where the topic starts: its book state, changed by the lesson's
    /// assignments when the lesson followed is on this topic.
    pub fn starting_state(&self) -> Value {
        let mut start = self.topic.new_state();
        if let Some(lesson) = self.lesson().filter(|lesson| lesson.scene == self.topic.id()) {
            // The lesson table's own assignments are checked by its tests.
            let _ = start.assign(lesson.set);
        }
        if let Some(exercise) = self.exercise().map(ExerciseWork::exercise) {
            // Checked by texel-topics' tests, as the lessons' are.
            let _ = start.assign(exercise.set);
        }
        start.to_json()
    }

    /// The link to exactly this: the topic, the lesson, each setting that
    /// differs from where they start, and the inspected point.
    pub fn link(&self) -> Link {
        Link {
            scene: Some(self.topic.id().to_owned()),
            lesson: self.lesson().map(|lesson| lesson.id.to_owned()),
            set: diff_assignments(&self.starting_state(), &self.state.to_json()),
            inspect: self.inspect.map(|[x, y]| format!("{x:.4},{y:.4}")),
            exercise: self.exercise().map(|work| work.exercise().id.to_owned()),
            work: self.work_assignments(),
            student: self.exercise().and_then(|work| work.student.clone()),
            hints: self.exercise().map_or(0, |work| work.hints as u32),
            solution_shown: self.exercise().is_some_and(|work| work.solution_shown),
            ignored: Vec::new(),
        }
    }

    /// The address bar's part of [`Model::link`]: the topic and the lesson
    /// (back and forward step through these).
    pub fn address(&self) -> Link {
        Link {
            scene: Some(self.topic.id().to_owned()),
            lesson: self.lesson().map(|lesson| lesson.id.to_owned()),
            exercise: self.exercise().map(|work| work.exercise().id.to_owned()),
            ..Link::default()
        }
    }
}

/// The refusals among `events`.
pub fn refusals(events: &[Event]) -> impl Iterator<Item = &Refusal> {
    events.iter().filter_map(|event| match event {
        Event::Refused(refusal) => Some(refusal),
        _ => None,
    })
}

#[cfg(test)]
mod tests;
