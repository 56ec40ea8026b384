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
}

/// `shader=<code>`, as an assignment.
pub fn shader_assignment(code: &str) -> String {
    format!("shader={}", Value::String(code.to_owned()))
}

impl Check for ShaderCheck {
    /// `held`: code kept back after the GPU was lost while it ran (the app
    /// shows it with Run instead of drawing it); none at the start.
    fn start(&self, _attempt: u32) -> Value {
        serde_json::json!({ "held": null })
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

    fn solution(&self, _work: &Value) -> (Value, Vec<String>) {
        (self.start(0), vec![shader_assignment(self.solution)])
    }

    fn givens(&self, _work: &Value) -> Vec<(String, String)> {
        Vec::new()
    }

    fn answers(&self) -> &'static [&'static str] {
        &[]
    }

    fn state_start(&self) -> Vec<String> {
        vec![shader_assignment(self.start)]
    }

    fn pictures(&self, _work: &Value, state: &dyn AnyState, start: &dyn AnyState) -> Vec<PictureFrame> {
        let code = (self.code_of)(state).unwrap_or_default();
        let student = super::pinned(start, state, self.kept);
        self.frames
            .iter()
            .filter_map(|&(view, time)| {
                Some(PictureFrame {
                    view,
                    student: (self.framed)(student.as_ref(), view, code)?,
                    reference: (self.framed)(start, view, self.solution)?,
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
