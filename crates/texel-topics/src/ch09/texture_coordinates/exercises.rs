//! Chapter 9, exercise 5, done beside the textured triangle: from a
//! triangle's positions and texture coordinates, a point's (s, t), its
//! position p(u, v) and the derivatives dp/du and dp/dv (the tangent and
//! bitangent of normal mapping). The maths and its check are texel-core's
//! (`texel_core::exercise::surface_maths`); the words are in `words.rs`.

use crate::exercise::{Check, Exercise};
use serde_json::Value;
use texel_core::exercise::Verdict;
use texel_core::exercise::surface_maths::{self, Answers, Problem};
use texel_core::scenes::AnyState;

pub static EXERCISES: &[Exercise] =
    &[Exercise { id: "surface-maths", book: "9.5", topic: super::ID, set: &[], check: &SurfaceMaths }];

struct SurfaceMaths;

fn answers(work: &Value) -> Result<Answers, String> {
    serde_json::from_value(work.clone()).map_err(|err| err.to_string())
}

fn point(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|v| format!("{}", (v * 1e4).round() / 1e4)).collect();
    format!("({})", parts.join(", "))
}

impl Check for SurfaceMaths {
    fn start(&self, attempt: u32) -> Value {
        serde_json::to_value(Answers { attempt, ..Answers::default() }).unwrap_or(Value::Null)
    }

    fn accepts(&self, work: &Value) -> Result<(), String> {
        answers(work).map(|_| ())
    }

    fn check(&self, work: &Value, _state: &dyn AnyState) -> Verdict {
        match answers(work) {
            Ok(answers) => Problem::of_attempt(answers.attempt).check(&answers),
            Err(_) => Problem::of_attempt(0).check(&Answers::default()),
        }
    }

    fn solution(&self, work: &Value) -> (Value, Vec<String>) {
        let attempt = answers(work).map_or(0, |a| a.attempt);
        let solved = Problem::of_attempt(attempt).solved(attempt);
        (serde_json::to_value(solved).unwrap_or(Value::Null), Vec::new())
    }

    fn givens(&self, work: &Value) -> Vec<(String, String)> {
        let problem = Problem::of_attempt(answers(work).map_or(0, |a| a.attempt));
        let mut rows = Vec::new();
        for (i, p) in problem.positions.iter().enumerate() {
            rows.push((format!("p{i}"), point(p)));
        }
        for (i, q) in problem.uvs.iter().enumerate() {
            rows.push((format!("q{i}"), point(q)));
        }
        rows.push(("(u, v)".to_owned(), point(&problem.uv)));
        rows
    }

    fn answers(&self) -> &'static [&'static str] {
        &surface_maths::FIELDS
    }

    /// One part an answer.
    fn parts(&self, _work: &Value) -> u32 {
        surface_maths::FIELDS.len() as u32
    }

    /// A new triangle each attempt.
    fn problems(&self) -> Option<u32> {
        Some(u32::MAX)
    }
}
