//! A shader exercise's check: the student's function is a string in the
//! topic's state (at `shader`); the verdict compares pictures of the
//! topic drawn with it and with the solution (each view at its time), and
//! notes a state with no code at all. The topic says how its state is
//! framed for each view and where its code is. Both pictures are drawn
//! from the exercise's own frame: the student's keeps only the code and
//! the fields the exercise lets the student change ([`ShaderCheck::kept`]).

use super::{Check, PictureFrame, SHADER};
use serde_json::Value;
use texel_core::exercise::{Finding, Verdict};
use texel_core::scenes::AnyState;

pub struct ShaderCheck {
    /// The function the student writes (named in the finding for no code).
    pub function: &'static str,
    /// The code the exercise starts with.
    pub start: &'static str,
    pub solution: &'static str,
    /// Each picture: its view (from 1) and time.
    pub frames: &'static [(u32, f32)],
    /// What besides the code the student's picture takes from the
    /// student's state (dotted paths of its JSON: 9.4's texture transforms,
    /// the book's way of turning the texture); the rest is the exercise's.
    pub kept: &'static [&'static str],
    /// A state as drawn for a view, with a code (`None`: not the topic's state).
    pub framed: fn(&dyn AnyState, u32, &str) -> Option<Value>,
    /// The code in the state.
    pub code_of: fn(&dyn AnyState) -> Option<&str>,
    /// The exercise's problems, where a student id picks one of several.
    pub variants: Option<&'static Variants>,
}

/// A shader exercise's problems: each its own numbers (9.4's speed, the
/// water's velocities, the fireball's tint), shown under Given. Problem 0
/// has the statement's own numbers; the work's `attempt` says which.
pub struct Variants {
    pub count: u32,
    /// The solution's code for problem `n`.
    pub solution: fn(u32) -> String,
    /// What problem `n` gives the student, as rows (label, value).
    pub givens: fn(u32) -> Vec<(String, String)>,
}

impl ShaderCheck {
    fn attempt(&self, work: &Value) -> u32 {
        self.variants.map_or(0, |variants| super::attempt_of(work) % variants.count.max(1))
    }

    /// The solution's code for `work`'s problem.
    pub fn solution_code(&self, work: &Value) -> String {
        match self.variants {
            Some(variants) => (variants.solution)(self.attempt(work)),
            None => self.solution.to_owned(),
        }
    }
}

/// A number as WGSL writes a float (`1.0`, `0.05`).
pub fn wgsl_float(value: f32) -> String {
    let text = format!("{value}");
    if text.contains('.') { text } else { format!("{text}.0") }
}

/// `shader=<code>`, as an assignment.
pub fn shader_assignment(code: &str) -> String {
    format!("shader={}", Value::String(code.to_owned()))
}

impl Check for ShaderCheck {
    /// `held`: code kept back after the GPU was lost while it ran (the app
    /// shows it with Run instead of drawing it); none at the start.
    fn start(&self, attempt: u32) -> Value {
        match self.variants {
            Some(variants) => serde_json::json!({ "held": null, "attempt": attempt % variants.count.max(1) }),
            None => serde_json::json!({ "held": null }),
        }
    }

    fn accepts(&self, _work: &Value) -> Result<(), String> {
        Ok(())
    }

    /// Without the pictures: only whether there is code to draw.
    fn check(&self, _work: &Value, state: &dyn AnyState) -> Verdict {
        if (self.code_of)(state).is_some_and(|code| !code.trim().is_empty()) {
            return Verdict::from_findings(Vec::new());
        }
        Verdict::from_findings(vec![Finding {
            what: SHADER.to_owned(),
            expected: self.function.to_owned(),
            given: String::new(),
            off_by: None,
            region: None,
        }])
    }

    fn solution(&self, work: &Value) -> (Value, Vec<String>) {
        (self.start(self.attempt(work)), vec![shader_assignment(&self.solution_code(work))])
    }

    fn givens(&self, work: &Value) -> Vec<(String, String)> {
        self.variants.map_or_else(Vec::new, |variants| (variants.givens)(self.attempt(work)))
    }

    fn problems(&self) -> Option<u32> {
        self.variants.map(|variants| variants.count)
    }

    fn answers(&self) -> &'static [&'static str] {
        &[]
    }

    fn state_start(&self) -> Vec<String> {
        vec![shader_assignment(self.start)]
    }

    fn pictures(&self, work: &Value, state: &dyn AnyState, start: &dyn AnyState) -> Vec<PictureFrame> {
        let code = (self.code_of)(state).unwrap_or_default();
        let solution = self.solution_code(work);
        let student = super::pinned(start, state, self.kept);
        self.frames
            .iter()
            .filter_map(|&(view, time)| {
                Some(PictureFrame {
                    view,
                    student: (self.framed)(student.as_ref(), view, code)?,
                    reference: (self.framed)(start, view, &solution)?,
                    time,
                })
            })
            .collect()
    }

    fn parts(&self, _work: &Value) -> u32 {
        self.frames.len() as u32
    }

    fn shader_path(&self) -> Option<&'static str> {
        Some("shader")
    }
}
