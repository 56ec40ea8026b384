//! The exercise followed, in the model: which one, the student's work (the
//! exercise's own JSON: the numbers they typed, the attempt), the hints
//! shown and the latest verdict. Opening an exercise opens its topic at
//! the exercise's start and leaves any lesson; a link carries the work
//! (`exercise=<id>&work=path=value`).

use serde_json::Value;
use texel_core::exercise::Verdict;
use texel_topics::Exercise;

use crate::{Command, Event, Model, Refusal};

/// The exercise being done.
#[derive(Clone, Debug, PartialEq)]
pub struct ExerciseWork {
    /// Index into [`texel_topics::exercises`].
    pub index: usize,
    /// The student's work, in the exercise's form ([`texel_topics::exercise::Check::start`]).
    pub work: Value,
    /// How many hints are shown.
    pub hints: usize,
    /// The latest check's verdict (none since the work last changed).
    pub verdict: Option<Verdict>,
    /// A check waiting for its pictures: what it found without them.
    pub pending: Option<Vec<texel_core::exercise::Finding>>,
    /// Whose work it is (the id picks the student's problem).
    pub student: Option<String>,
    /// Whether the solution was shown (a link carries it; `texel check` reports it).
    pub solution_shown: bool,
}

/// A finding on a work whose problem is not the one its student id gives.
pub const STUDENT: &str = "student";

impl ExerciseWork {
    pub fn exercise(&self) -> &'static Exercise {
        texel_topics::exercises()[self.index]
    }

    /// The problem the student id gives, where the exercise has several.
    pub fn students_attempt(&self) -> Option<u32> {
        let problems = self.exercise().check.problems()?;
        Some(texel_topics::exercise::student_attempt(self.exercise().id, self.student.as_deref()?, problems))
    }

    /// `verdict` as a score out of 1: each finding costs one of the
    /// check's parts ([`texel_topics::exercise::Check::parts`]: 9.5's
    /// answers, 9.6's groups and floor, a picture check's pictures); code
    /// that does not compile, or another student's problem, costs all.
    pub fn score(&self, verdict: &Verdict) -> f64 {
        if verdict.passed {
            return 1.0;
        }
        let fatal = [texel_topics::exercise::SHADER, STUDENT];
        if verdict.findings.iter().any(|f| fatal.contains(&f.what.as_str())) {
            return 0.0;
        }
        let parts = self.exercise().check.parts(&self.work).max(1) as usize;
        let lost = verdict.findings.len().clamp(1, parts);
        (parts - lost) as f64 / parts as f64
    }

    /// The work's problem.
    pub fn attempt(&self) -> u32 {
        texel_topics::exercise::attempt_of(&self.work)
    }
}

impl Model {
    /// The exercise commands; `Ok(false)` for a command that is not one.
    pub(crate) fn run_exercise(&mut self, command: &Command, events: &mut Vec<Event>) -> Result<bool, Refusal> {
        match command {
            Command::OpenExercise(id) => {
                let (index, exercise) =
                    texel_topics::exercise::find(id).ok_or_else(|| Refusal::UnknownExercise(id.clone()))?;
                self.open_exercise(index, exercise, events)?;
            }
            Command::LeaveExercise => self.leave_exercise(events),
            Command::Work(assignments) => {
                let work = self.exercise.as_ref().ok_or(Refusal::NoExercise)?;
                let mut json = work.work.clone();
                for assignment in assignments {
                    texel_core::state::assign(&mut json, assignment).map_err(|err| Refusal::Work(err.to_string()))?;
                }
                work.exercise().check.accepts(&json).map_err(Refusal::Work)?;
                self.take_work(json, events);
            }
            Command::NewProblem => {
                let work = self.exercise.as_ref().ok_or(Refusal::NoExercise)?;
                if work.students_attempt().is_some() {
                    return Err(Refusal::StudentsProblem);
                }
                let next = work.exercise().check.start(work.attempt().wrapping_add(1));
                self.take_work(next, events);
            }
            Command::Student(id) => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                let id = id.as_deref().map(str::trim).filter(|id| !id.is_empty()).map(str::to_owned);
                if work.student == id {
                    return Ok(true);
                }
                work.student = id;
                let attempt = work.students_attempt().unwrap_or(0);
                let start = work.exercise().check.start(attempt);
                // A new start even where the work is the same (the student changed).
                work.work = Value::Null;
                self.take_work(start, events);
            }
            Command::Recorded { hints, solution_shown } => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                if *hints > work.hints {
                    work.hints = *hints;
                    events.push(Event::HintShown(work.hints));
                }
                work.solution_shown |= *solution_shown;
                if work.solution_shown {
                    self.solutions_shown.insert(work.exercise().id);
                }
            }
            Command::Hint => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                work.hints += 1;
                events.push(Event::HintShown(work.hints));
            }
            Command::Check => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                let check = work.exercise().check;
                if let Some(theirs) = work.students_attempt().filter(|&theirs| theirs != work.attempt()) {
                    // Another problem than the student's (a classmate's link): nothing else matters.
                    let verdict = Verdict::from_findings(vec![texel_core::exercise::Finding {
                        what: STUDENT.to_owned(),
                        expected: theirs.to_string(),
                        given: work.attempt().to_string(),
                        off_by: None,
                        region: None,
                    }]);
                    work.verdict = Some(verdict.clone());
                    events.push(Event::Checked(verdict));
                    return Ok(true);
                }
                let verdict = check.check(&work.work, self.state.as_ref());
                let frames = work.exercise().pictures(&work.work, self.state.as_ref());
                if frames.is_empty() {
                    work.verdict = Some(verdict.clone());
                    events.push(Event::Checked(verdict));
                } else {
                    work.pending = Some(verdict.findings);
                    events.push(Event::PicturesWanted { topic: work.exercise().topic, frames });
                }
            }
            Command::PicturesJudged(findings) => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                let mut all = work.pending.take().ok_or(Refusal::NoPicturesWanted)?;
                all.extend(findings.iter().cloned());
                let verdict = Verdict::from_findings(all);
                work.verdict = Some(verdict.clone());
                events.push(Event::Checked(verdict));
            }
            Command::ShowSolution => {
                let work = self.exercise.as_mut().ok_or(Refusal::NoExercise)?;
                work.solution_shown = true;
                self.solutions_shown.insert(work.exercise().id);
                let (solved, set) = work.exercise().check.solution(&work.work);
                let set: Vec<&str> = set.iter().map(String::as_str).collect();
                self.assign(&set, events).map_err(Refusal::State)?;
                self.take_work(solved, events);
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// Its topic (from the book state, changed by the exercise's start), no
    /// lesson, the first attempt's work.
    fn open_exercise(
        &mut self,
        index: usize,
        exercise: &'static Exercise,
        events: &mut Vec<Event>,
    ) -> Result<(), Refusal> {
        let topic = texel_topics::find(exercise.topic).ok_or_else(|| Refusal::UnknownTopic {
            name: exercise.topic.to_owned(),
            known: texel_topics::ids().join(", "),
        })?;
        if self.lesson.take().is_some() {
            events.push(Event::LessonLeft);
        }
        if topic.id() == self.topic.id() {
            self.run(Command::Reset, events)?;
        } else {
            self.switch(topic, events);
        }
        self.exercise = Some(ExerciseWork {
            index,
            work: exercise.check.start(0),
            hints: 0,
            verdict: None,
            pending: None,
            student: None,
            solution_shown: self.solutions_shown.contains(exercise.id),
        });
        events.push(Event::ExerciseOpened(exercise.id));
        self.assign(exercise.set, events).map_err(Refusal::State)?;
        let more = exercise.check.state_start();
        self.assign(&more.iter().map(String::as_str).collect::<Vec<_>>(), events).map_err(Refusal::State)
    }

    pub(crate) fn leave_exercise(&mut self, events: &mut Vec<Event>) {
        if self.exercise.take().is_some() {
            events.push(Event::ExerciseLeft);
        }
    }

    fn take_work(&mut self, json: Value, events: &mut Vec<Event>) {
        if let Some(work) = self.exercise.as_mut()
            && work.work != json
        {
            work.work = json;
            work.verdict = None;
            work.pending = None;
            events.push(Event::WorkChanged);
        }
    }

    /// The exercise being done.
    pub fn exercise(&self) -> Option<&ExerciseWork> {
        self.exercise.as_ref()
    }

    /// The work's `path=value` differences from the first attempt's start
    /// (what a link carries as `work=`).
    pub fn work_assignments(&self) -> Vec<String> {
        self.exercise.as_ref().map_or_else(Vec::new, |work| {
            texel_core::state::diff_assignments(&work.exercise().check.start(0), &work.work)
        })
    }
}
