//! The verdicts in the formats graders use: a line of text a link, JSON
//! Lines (one object a link), Gradescope's `results.json`, and CSV for an
//! LMS gradebook.

use super::grade::Graded;
use serde_json::{Value, json};

/// How `texel check` writes its verdicts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// `pass  LINK` or `fail  LINK: why`, a line a link.
    #[default]
    Text,
    /// One JSON object a line: exercise, student, pass, score, findings, hints, solution shown.
    Json,
    /// Gradescope's `results.json`: a test a link.
    Gradescope,
    /// student, exercise, score, passed, hints, solution_shown, reason.
    Csv,
}

/// The whole report for `graded`, in `format`.
pub fn write(format: Format, graded: &[Graded]) -> String {
    match format {
        Format::Text => graded.iter().map(text_line).collect(),
        Format::Json => graded.iter().map(|g| format!("{}\n", serde_json::to_string(g).unwrap_or_default())).collect(),
        Format::Gradescope => format!("{:#}\n", gradescope(graded)),
        Format::Csv => csv(graded),
    }
}

fn record(graded: &Graded) -> String {
    let mut said = Vec::new();
    if graded.solution_shown {
        said.push("solution shown".to_owned());
    }
    match graded.hints {
        0 => {}
        1 => said.push("1 hint".to_owned()),
        n => said.push(format!("{n} hints")),
    }
    if said.is_empty() { String::new() } else { format!(" [{}]", said.join(", ")) }
}

fn text_line(graded: &Graded) -> String {
    if graded.passed {
        format!("pass  {}{}\n", graded.link, record(graded))
    } else {
        format!("fail  {}: {}{}\n", graded.link, graded.reason, record(graded))
    }
}

/// A link's test name: the exercise and whose work it is.
fn test_name(graded: &Graded) -> String {
    let exercise = match (&graded.book, &graded.exercise) {
        (Some(book), Some(id)) => format!("{book} {id}"),
        _ => "a link that is no exercise's".to_owned(),
    };
    match &graded.student {
        Some(student) => format!("{exercise} (student {student}, line {})", graded.line),
        None => format!("{exercise} (line {})", graded.line),
    }
}

/// Gradescope's autograder results: `score` the sum of the tests', each
/// test out of 1 with its status and what the check said.
pub fn gradescope(graded: &[Graded]) -> Value {
    let tests: Vec<Value> = graded
        .iter()
        .map(|g| {
            let output = if g.passed { format!("Passed.{}", record(g)) } else { format!("{}{}", g.reason, record(g)) };
            json!({
                "name": test_name(g),
                "score": round(g.score),
                "max_score": 1.0,
                "status": if g.passed { "passed" } else { "failed" },
                "output": output,
                "visibility": "visible",
            })
        })
        .collect();
    let total: f64 = graded.iter().map(|g| round(g.score)).sum();
    let passed = graded.iter().filter(|g| g.passed).count();
    json!({
        "score": round(total),
        "output": format!("{passed} of {} links pass.", graded.len()),
        "visibility": "visible",
        "tests": tests,
    })
}

fn round(score: f64) -> f64 {
    (score * 1000.0).round() / 1000.0
}

/// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
fn csv_field(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}

fn csv(graded: &[Graded]) -> String {
    let mut out = String::from("student,exercise,score,passed,hints,solution_shown,reason\n");
    for g in graded {
        let row = [
            g.student.clone().unwrap_or_default(),
            g.exercise.clone().unwrap_or_default(),
            format!("{}", round(g.score)),
            g.passed.to_string(),
            g.hints.to_string(),
            g.solution_shown.to_string(),
            g.reason.clone(),
        ];
        out.push_str(&row.iter().map(|field| csv_field(field)).collect::<Vec<_>>().join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_what_needs_it() {
        assert_eq!(csv_field("plain"), "plain");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    }
}
