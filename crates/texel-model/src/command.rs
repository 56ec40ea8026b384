//! What can be asked of the model, and what it answers. Every way in (the
//! panels, the viewport, links, back and forward, the CLI, the tests) says
//! what it wants as [`Command`]s; [`crate::Model::apply`] answers each with
//! [`Event`]s.

use serde::{Deserialize, Serialize};

use crate::clock::ClockCommand;

/// One thing asked of the model (serde: `{"assign": ["camera.radius=4"]}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    /// Open topic `id` in its book state (nothing happens if it is open).
    SwitchTopic(String),
    /// Open lesson `id`: its topic in the book's state changed by the
    /// lesson's assignments, its clock at 0, the inspector where it says.
    OpenLesson(String),
    /// Follow no lesson.
    LeaveLesson,
    /// Take "try this" step `n` (from 0) of the lesson followed.
    TryStep(usize),
    /// `path=value` assignments, checked one by one: a bad one is refused
    /// with its reason (naming the fields there are) and the state stays.
    Assign(Vec<String>),
    /// Fields of a state as JSON (a saved form, a `--state` file) laid over
    /// the current one; refused as a whole if it does not fit.
    SetState(serde_json::Value),
    /// The topic's state back to the book's values and its clock to 0.
    Reset,
    /// The texel inspector on this point of the picture (fractions of its
    /// width and height from the top left), or off.
    Inspect(Option<[f32; 2]>),
    Clock(ClockCommand),
    /// A presentation remote's move through the lecture: the next or the
    /// previous try step, then lesson ([`SlideMove`]).
    Slide(SlideMove),
    /// Open exercise `id`: its topic at the exercise's start, no lesson,
    /// its first problem.
    OpenExercise(String),
    /// Do no exercise.
    LeaveExercise,
    /// `path=value` assignments on the exercise's work (`s=0.25`); one
    /// that does not fit its form is refused and the work stays.
    Work(Vec<String>),
    /// The exercise's next problem (a new triangle), the answers cleared.
    NewProblem,
    /// Whose work it is (`student=` in a link): the id picks the student's
    /// own problem, the work starting again there; none: the first problem.
    Student(Option<String>),
    /// What a link of the work recorded (`hints=`, `solution=shown`): at
    /// least this many hints were shown, and whether the solution was.
    Recorded {
        hints: usize,
        solution_shown: bool,
    },
    /// Show one more hint.
    Hint,
    /// Check the work and the state: [`Event::Checked`] with the verdict.
    Check,
    /// The solution: the work and the state as they solve it.
    ShowSolution,
    /// What the pictures of the check asked for showed (the app or
    /// `texel check` drew them on the GPU after [`Event::PicturesWanted`]):
    /// the check's verdict follows with them.
    PicturesJudged(Vec<texel_core::exercise::Finding>),
}

/// Where a presentation remote (PageDown, PageUp, a digit) moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlideMove {
    /// The lesson's next try step; after its last, the next lesson's start
    /// (with no lesson followed, the first lesson).
    Next,
    /// Back one try step (the lesson's start and the steps before it, taken
    /// again); from a lesson's start, the previous lesson's last step.
    Previous,
    /// The lesson at this place in the lecture track (from 1), at its start.
    Lesson(usize),
}

/// What a command did.
#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    /// Another topic is open, in its book state.
    TopicSwitched {
        from: &'static str,
        to: &'static str,
    },
    /// The state changed (after a topic switch too).
    StateChanged,
    LessonOpened(&'static str),
    LessonLeft,
    /// The inspected point changed.
    InspectorMoved(Option<[f32; 2]>),
    ClockChanged,
    ExerciseOpened(&'static str),
    ExerciseLeft,
    /// The exercise's work changed (its verdict is cleared).
    WorkChanged,
    /// This many hints are shown.
    HintShown(usize),
    /// The check's verdict.
    Checked(texel_core::exercise::Verdict),
    /// The check needs these pictures of `topic` drawn and compared; its
    /// verdict waits for [`Command::PicturesJudged`].
    PicturesWanted {
        topic: &'static str,
        frames: Vec<texel_topics::exercise::PictureFrame>,
    },
    /// The command could not be done: nothing it would have changed changed.
    Refused(Refusal),
}

/// Why a command was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Refusal {
    #[error("no scene is called `{name}`; scenes are: {known}")]
    UnknownTopic { name: String, known: String },
    #[error("no lesson is called `{0}`")]
    UnknownLesson(String),
    #[error("no lesson is being followed")]
    NoLesson,
    #[error("lesson `{lesson}` has try steps 1 to {steps}")]
    NoSuchStep { lesson: &'static str, steps: usize },
    /// The lesson's own starting assignments (its table is checked by tests).
    #[error("the lesson's state: {0}")]
    LessonState(String),
    /// A try step's assignments.
    #[error("the lesson's step: {0}")]
    StepState(String),
    /// An assignment or a state that does not fit the topic.
    #[error("{0}")]
    State(String),
    #[error("the lecture has lessons 1 to {0}")]
    NoSuchLesson(usize),
    #[error("this is the last step of the last lesson")]
    LectureEnd,
    #[error("this is the start of the first lesson")]
    LectureStart,
    #[error("no exercise is called `{0}`")]
    UnknownExercise(String),
    #[error("no exercise is being done")]
    NoExercise,
    #[error("the student id gives this problem: clear the id to practise others")]
    StudentsProblem,
    #[error("no check is waiting for its pictures")]
    NoPicturesWanted,
    /// An answer that does not fit the exercise's work.
    #[error("the answer: {0}")]
    Work(String),
    #[error("the inspected point ({0}, {1}) is outside the picture (0 to 1)")]
    OutsidePicture(f32, f32),
}
