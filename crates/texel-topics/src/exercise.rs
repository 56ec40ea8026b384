//! The chapter's exercises, each held by its topic (its `exercises.rs`,
//! its words in `words.rs`): what the student starts from, what they
//! change (the topic's state, and for some the exercise's own work: the
//! numbers they type), the check that gives the verdict and the solution.
//! [`all`] puts them in the book's order.

pub mod shader;

use serde_json::Value;
use std::sync::OnceLock;
use texel_core::exercise::Verdict;
use texel_core::scenes::AnyState;
use texel_core::words::language::Language;

/// How an exercise is checked, with no GPU: from the student's work (JSON,
/// the exercise's own form) and the topic's state.
pub trait Check: Sync {
    /// The work of attempt `attempt` (each attempt may be a new problem).
    fn start(&self, attempt: u32) -> Value;
    /// Whether `work` has the exercise's form (a typed answer that is not a
    /// number is refused before it is kept).
    fn accepts(&self, work: &Value) -> Result<(), String>;
    /// The verdict on the work and the state.
    fn check(&self, work: &Value, state: &dyn AnyState) -> Verdict;
    /// The solution: the work and the state's assignments that solve it.
    fn solution(&self, work: &Value) -> (Value, Vec<String>);
    /// What the problem gives the student, as rows (label, value).
    fn givens(&self, work: &Value) -> Vec<(String, String)>;
    /// The fields of the work the student types, in the panel's order.
    fn answers(&self) -> &'static [&'static str];
    /// Assignments on the topic's state at the start, after
    /// [`Exercise::set`] (a shader exercise's first code).
    fn state_start(&self) -> Vec<String> {
        Vec::new()
    }
    /// The pictures the verdict compares besides what [`Check::check`]
    /// finds, drawn by the exercise's topic on the student's GPU (none for
    /// a check by numbers). `start` is the exercise's own frame (its
    /// topic's book state after [`Exercise::set`] and [`Check::state_start`]):
    /// the reference is drawn from it, and the student's picture from it
    /// with only what the exercise lets the student change taken from
    /// `state` ([`pinned`]), so no other setting can hide the work.
    fn pictures(&self, _work: &Value, _state: &dyn AnyState, _start: &dyn AnyState) -> Vec<PictureFrame> {
        Vec::new()
    }
    /// How many parts the verdict weighs, for a score out of 1 (each
    /// finding costs one part; code that does not compile costs all).
    fn parts(&self, _work: &Value) -> u32 {
        1
    }
    /// How many problems the exercise has (`None`: one; its attempts
    /// cycle through them): a student id picks one ([`student_attempt`]).
    fn problems(&self) -> Option<u32> {
        None
    }
    /// The state path of the code a shader exercise's editor edits.
    fn shader_path(&self) -> Option<&'static str> {
        None
    }
    /// The panel shows the first picture's reference as the target to
    /// reproduce (exercise 9.1).
    fn shows_target(&self) -> bool {
        false
    }
    /// What the work and the state give now, as rows (label, value) the
    /// panel shows as they change (9.2's λ and the levels sampled).
    fn readout(&self, _work: &Value, _state: &dyn AnyState) -> Vec<(String, String)> {
        Vec::new()
    }
}

/// One picture a check compares: the topic drawn from the student's state
/// and from the reference's, at the same time; they must look the same.
#[derive(Clone, Debug, PartialEq)]
pub struct PictureFrame {
    /// Which of the exercise's views (from 1), for the finding.
    pub view: u32,
    pub student: Value,
    pub reference: Value,
    /// The scene's clock, in seconds.
    pub time: f32,
}

impl PictureFrame {
    /// The finding's `what` for this picture (`picture:0.9:2`; the panel words it).
    pub fn what(&self) -> String {
        format!("{PICTURE}:{}:{}", self.time, self.view)
    }
}

/// What a picture's finding starts with.
pub const PICTURE: &str = "picture";
/// The finding for a student's code that does not compile (`given` says where).
pub const SHADER: &str = "shader";

/// The times a picture check samples, in seconds: steps of √2, e and √11,
/// which no speed a student would pick turns into whole periods at once.
pub const TIMES: [f32; 3] = [std::f32::consts::SQRT_2, std::f32::consts::E, 3.316_625];

/// The exercise's own state (`start`) with the fields at `kept` (dotted
/// paths of the state's JSON) taken from the student's `state`: what the
/// student's picture is drawn from. A field the student's state lacks is
/// left out, as the student's scene would draw it.
pub fn pinned(start: &dyn AnyState, state: &dyn AnyState, kept: &[&str]) -> Box<dyn AnyState> {
    let mut json = start.to_json();
    let theirs = state.to_json();
    for path in kept {
        let pointer = format!("/{}", path.replace('.', "/"));
        let (parent, key) = pointer.rsplit_once('/').unwrap_or(("", &pointer));
        let value = theirs.pointer(&pointer).cloned();
        let Some(Value::Object(map)) = (if parent.is_empty() { Some(&mut json) } else { json.pointer_mut(parent) })
        else {
            continue;
        };
        match value {
            Some(value) => map.insert(key.to_owned(), value),
            None => map.remove(key),
        };
    }
    let mut pinned = start.clone_box();
    // The student's fields came from a state of the same kind: they fit.
    let _ = pinned.set_json(json);
    pinned
}

/// The problem a work is for (its `attempt`; 0 for a work without one).
pub fn attempt_of(work: &Value) -> u32 {
    work.get("attempt").and_then(Value::as_u64).unwrap_or(0) as u32
}

/// The problem a student id gives an exercise with `problems` problems
/// (an FNV-1a hash of the exercise and the id, so classmates get different ones).
pub fn student_attempt(exercise: &str, student: &str, problems: u32) -> u32 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in exercise.bytes().chain([0]).chain(student.trim().bytes()) {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    (hash % u64::from(problems.max(1))) as u32
}

/// One exercise.
pub struct Exercise {
    /// Stable: `#exercise=` links, `texel check --exercise`.
    pub id: &'static str,
    /// The book's number (`9.5`: chapter 9, exercise 5).
    pub book: &'static str,
    /// The topic it is done in.
    pub topic: &'static str,
    /// The topic's state at the start (`path=value` on its book state).
    pub set: &'static [&'static str],
    pub check: &'static dyn Check,
}

impl Exercise {
    /// The exercise's own frame: its topic's book state, changed by its
    /// start ([`Exercise::set`], [`Check::state_start`]); `None` for a
    /// topic that is not one (the topics' tests prove each is).
    pub fn start_state(&self) -> Option<Box<dyn AnyState>> {
        let mut state = crate::find(self.topic)?.new_state();
        let more = self.check.state_start();
        let set: Vec<&str> = self.set.iter().copied().chain(more.iter().map(String::as_str)).collect();
        // The exercise's own assignments: the topics' tests apply each.
        state.assign(&set).ok()?;
        Some(state)
    }

    /// The pictures its check compares for `work` and `state` ([`Check::pictures`]).
    pub fn pictures(&self, work: &Value, state: &dyn AnyState) -> Vec<PictureFrame> {
        self.start_state().map_or_else(Vec::new, |start| self.check.pictures(work, state, start.as_ref()))
    }
}

/// An exercise's words in one language.
#[derive(Debug)]
pub struct ExerciseText {
    pub id: &'static str,
    pub title: &'static str,
    /// What to do.
    pub statement: &'static str,
    /// Shown one at a time.
    pub hints: &'static [&'static str],
    /// What the solution shows (said with "Show solution").
    pub solution: &'static str,
    /// The answers' labels, as [`Check::answers`] orders them.
    pub labels: &'static [&'static str],
    /// What each view of a check by picture shows, from view 1, as a
    /// finding says it ("from behind the box").
    pub views: &'static [&'static str],
}

/// Every exercise, in the book's order (chapter, then number).
pub fn all() -> &'static [&'static Exercise] {
    static ALL: OnceLock<Vec<&'static Exercise>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut all: Vec<&'static Exercise> = crate::TOPICS.iter().flat_map(|topic| topic.exercises()).collect();
        all.sort_by_key(|exercise| book_order(exercise.book));
        all
    })
}

fn book_order(number: &str) -> (u32, u32) {
    let (chapter, exercise) = number.split_once('.').unwrap_or((number, "0"));
    (chapter.parse().unwrap_or(u32::MAX), exercise.parse().unwrap_or(u32::MAX))
}

/// The exercise called `id`, with its index in [`all`].
pub fn find(id: &str) -> Option<(usize, &'static Exercise)> {
    all().iter().copied().enumerate().find(|(_, exercise)| exercise.id == id)
}

/// The exercise's words in `language` (its topic's `words.rs`).
pub fn text(id: &str, language: Language) -> Option<&'static ExerciseText> {
    let (_, exercise) = find(id)?;
    let topic = crate::find(exercise.topic)?;
    topic.exercise_words(language).iter().find(|text| text.id == id)
}
