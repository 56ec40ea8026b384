//! The book's exercises: pick one, read what to do and what is given, type
//! the answers, take hints one at a time, Check (the verdict says which
//! answer is off and by how much), Show solution, a New problem. The work
//! and the verdict are the model's; the panel keeps only the text being
//! typed, and answers with commands.

use crate::i18n::{self, fill};
use serde_json::Value;
use texel_core::exercise::{Finding, Verdict};
use texel_model::exercise::STUDENT;
use texel_model::{Command, ExerciseWork};
use texel_topics::ch09::crate_box::mip_exercise::{CHAIN, LAMBDA};
use texel_topics::ch09::shapes::exercises::TILING;
use texel_topics::exercise::{self, ExerciseText};

/// The text in each answer field: the model holds the number, the field
/// what is being typed ("0." while typing 0.5); a shader exercise's editor.
#[derive(Debug, Default)]
pub struct ExercisesPanel {
    /// The shader exercises' editor and difference picture.
    pub code: crate::panels::exercise_code::ExerciseCode,
    /// A check's pictures are being drawn and compared.
    pub checking: bool,
    /// Field -> typed text.
    typed: std::collections::BTreeMap<&'static str, String>,
    /// Field -> the model's number when the panel last looked.
    seen: std::collections::BTreeMap<&'static str, Option<f64>>,
    /// The student id being typed, and the model's when the panel last looked.
    student: String,
    seen_student: Option<String>,
}

impl ExercisesPanel {
    /// The panel on `current` (the model's exercise, if one is being done);
    /// what the student asked this frame.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        current: Option<&ExerciseWork>,
        state: Option<&dyn texel_core::scenes::AnyState>,
        student: Option<&crate::panels::exercise_code::StudentCode>,
    ) -> Vec<Command> {
        let mut asked = Vec::new();
        let words = i18n::ui();
        let language = i18n::language();
        let title_of = |id: &str| exercise::text(id, language).map_or(id.to_owned(), |t| t.title.to_owned());
        let shown = current.map_or_else(|| words.exercise_none.to_owned(), |work| title_of(work.exercise().id));
        let picker = egui::ComboBox::from_id_salt("texel_app::exercise")
            .selected_text(shown)
            .truncate()
            .width(ui.available_width().clamp(120.0, 300.0))
            .show_ui(ui, |ui| {
                for candidate in texel_topics::exercises() {
                    let chosen = current.is_some_and(|work| work.exercise().id == candidate.id);
                    if ui.selectable_label(chosen, title_of(candidate.id)).clicked() && !chosen {
                        asked.push(Command::OpenExercise(candidate.id.to_owned()));
                    }
                }
            });
        // Its name for screen readers (and the tests): the section's.
        picker.response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, words.section_exercises));
        let Some(work) = current else {
            self.typed.clear();
            self.seen.clear();
            return asked;
        };
        let Some(text) = exercise::text(work.exercise().id, language) else { return asked };
        // "9.5" is a numbered exercise of the book; "19" one on the chapter's material.
        let book = work.exercise().book;
        let template = if book.contains('.') { words.exercise_book } else { words.exercise_chapter };
        ui.weak(fill(template, &[&book]));
        asked.extend(self.student_ui(ui, work));
        ui.label(text.statement);
        if work.exercise().check.shows_target() {
            self.code.target_ui(ui);
        }
        self.givens_ui(ui, work);
        if let Some(state) = state {
            readout_ui(ui, work, state);
        }
        asked.extend(self.answers_ui(ui, work, text));
        if let Some(path) = work.exercise().check.shader_path() {
            asked.extend(self.code.ui(ui, path, &work.work, student));
        }
        asked.extend(buttons_ui(ui, work, text));
        for (n, hint) in text.hints.iter().take(work.hints).enumerate() {
            ui.label(format!("{} {}: {hint}", words.exercise_hint, n + 1));
        }
        if work.solution_shown {
            ui.weak(words.exercise_solution_was_shown);
        }
        if self.checking {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label(words.exercise_checking);
            });
        } else if let Some(verdict) = &work.verdict {
            verdict_ui(ui, verdict, work, text);
            if !verdict.passed {
                self.code.difference_ui(ui);
            }
        }
        asked
    }

    /// The student id (sent on Enter or when the field loses focus), for
    /// exercises with problems of their own.
    fn student_ui(&mut self, ui: &mut egui::Ui, work: &ExerciseWork) -> Option<Command> {
        work.exercise().check.problems()?;
        if self.seen_student != work.student {
            self.seen_student.clone_from(&work.student);
            self.student = work.student.clone().unwrap_or_default();
        }
        let words = i18n::ui();
        let edit = ui
            .horizontal(|ui| {
                let name = ui.label(words.exercise_student);
                let edit =
                    ui.add(egui::TextEdit::singleline(&mut self.student).desired_width(120.0)).labelled_by(name.id);
                crate::panels::layout::mark(ui, "exerciseStudent", &edit);
                edit
            })
            .inner
            .on_hover_text(words.exercise_student_note);
        let typed = Some(self.student.trim().to_owned()).filter(|id| !id.is_empty());
        (edit.lost_focus() && typed != work.student).then(|| Command::Student(typed))
    }

    fn givens_ui(&self, ui: &mut egui::Ui, work: &ExerciseWork) {
        let givens = work.exercise().check.givens(&work.work);
        if givens.is_empty() {
            return;
        }
        ui.strong(i18n::ui().exercise_given);
        egui::Grid::new("texel_app::exercise_givens").num_columns(2).show(ui, |ui| {
            for (label, value) in givens {
                ui.monospace(label);
                ui.monospace(value);
                ui.end_row();
            }
        });
    }

    /// A field per answer; a typed number goes to the model as it is typed,
    /// cleared text clears the answer.
    fn answers_ui(&mut self, ui: &mut egui::Ui, work: &ExerciseWork, text: &ExerciseText) -> Vec<Command> {
        let fields = work.exercise().check.answers();
        if fields.is_empty() {
            return Vec::new();
        }
        // When the model's number changes (the solution, a new problem, a
        // link), the field shows it, unless its text already says it (what
        // was just typed); otherwise the text stays as typed.
        for field in fields {
            let held = work.work.get(*field).and_then(Value::as_f64);
            if self.seen.get(field) == Some(&held) {
                continue;
            }
            self.seen.insert(field, held);
            let typed = self.typed.entry(field).or_default();
            if typed.trim().parse::<f64>().ok() != held {
                *typed = held.map(|number| format!("{number}")).unwrap_or_default();
            }
        }
        let mut asked = Vec::new();
        ui.strong(i18n::ui().exercise_answers);
        egui::Grid::new("texel_app::exercise_answers").num_columns(2).show(ui, |ui| {
            for (field, label) in fields.iter().zip(text.labels) {
                let name = ui.monospace(*label);
                let typed = self.typed.entry(field).or_default();
                let edit = ui.add(egui::TextEdit::singleline(typed).desired_width(90.0)).labelled_by(name.id);
                crate::panels::layout::mark(ui, &format!("answer:{field}"), &edit);
                if edit.changed() {
                    let trimmed = typed.trim();
                    if trimmed.is_empty() {
                        asked.push(Command::Work(vec![format!("{field}=null")]));
                    } else if let Ok(number) = trimmed.parse::<f64>() {
                        asked.push(Command::Work(vec![format!("{field}={number}")]));
                    }
                }
                if !typed.trim().is_empty() && typed.trim().parse::<f64>().is_err() {
                    ui.colored_label(
                        ui.visuals().warn_fg_color,
                        fill(i18n::ui().exercise_not_a_number, &[&typed.trim()]),
                    );
                }
                ui.end_row();
            }
        });
        asked
    }
}

/// What the state gives now (9.2's λ and the levels sampled), as it changes.
fn readout_ui(ui: &mut egui::Ui, work: &ExerciseWork, state: &dyn texel_core::scenes::AnyState) {
    let rows = work.exercise().check.readout(&work.work, state);
    if rows.is_empty() {
        return;
    }
    ui.strong(i18n::ui().exercise_now);
    egui::Grid::new("texel_app::exercise_readout").num_columns(2).show(ui, |ui| {
        for (label, value) in rows {
            ui.monospace(label);
            let value = ui.monospace(value);
            crate::panels::layout::mark(ui, "exerciseReadout", &value);
            ui.end_row();
        }
    });
}

fn buttons_ui(ui: &mut egui::Ui, work: &ExerciseWork, text: &ExerciseText) -> Vec<Command> {
    let words = i18n::ui();
    let mut asked = Vec::new();
    ui.horizontal_wrapped(|ui| {
        let check = ui.button(words.exercise_check);
        crate::panels::layout::mark(ui, "exerciseCheck", &check);
        if check.clicked() {
            asked.push(Command::Check);
        }
        if ui.add_enabled(work.hints < text.hints.len(), egui::Button::new(words.exercise_hint)).clicked() {
            asked.push(Command::Hint);
        }
        let solution = ui.button(words.exercise_solution);
        crate::panels::layout::mark(ui, "exerciseSolution", &solution);
        if solution.clicked() {
            asked.extend([Command::ShowSolution, Command::Check]);
        }
        // Exercises with problems of their own number them (`attempt`).
        let own = work.students_attempt().is_none();
        if work.work.get("attempt").is_some()
            && ui.add_enabled(own, egui::Button::new(words.exercise_new_problem)).clicked()
        {
            asked.push(Command::NewProblem);
        }
        if ui.button(words.exercise_leave).clicked() {
            asked.push(Command::LeaveExercise);
        }
    });
    asked
}

/// A finding in the UI's words, with the answer's label.
pub fn finding_text(finding: &Finding, work: &ExerciseWork, text: &ExerciseText) -> String {
    let words = i18n::ui();
    if let Some(picture) = finding.what.strip_prefix(exercise::PICTURE).and_then(|p| p.strip_prefix(':')) {
        let (time, view) = picture.split_once(':').unwrap_or((picture, "1"));
        let time = time.parse::<f32>().map_or_else(|_| time.to_owned(), |t| format!("{t:.2}"));
        let named = view.parse::<usize>().ok().and_then(|n| text.views.get(n.wrapping_sub(1))).copied();
        let view = named.map_or_else(|| view.to_owned(), str::to_owned);
        let region = finding
            .region
            .map_or_else(String::new, |[x, y, w, h]| fill(words.exercise_picture_region, &[&w, &h, &x, &y]));
        return fill(words.exercise_picture_differs, &[&time, &view, &finding.given, &finding.expected, &region]);
    }
    if let Some(group) = finding.what.strip_prefix(TILING).and_then(|g| g.strip_prefix('.')) {
        return fill(words.exercise_tiling, &[&group, &finding.given, &finding.expected]);
    }
    match finding.what.as_str() {
        "levels" => {
            let (a, b) = finding.given.split_once(',').unwrap_or((&finding.given, ""));
            return fill(words.exercise_levels_alike, &[&a, &b]);
        }
        exercise::SHADER if finding.given.is_empty() => return fill(words.exercise_no_code, &[&finding.expected]),
        exercise::SHADER => return fill(words.exercise_code_fails, &[&finding.given]),
        STUDENT => {
            let id = work.student.as_deref().unwrap_or_default();
            return fill(words.exercise_students_problem, &[&id]);
        }
        CHAIN => return words.exercise_chain_off.to_owned(),
        LAMBDA if finding.given.is_empty() => return words.exercise_lambda_no_box.to_owned(),
        LAMBDA => return fill(words.exercise_lambda_off, &[&finding.given, &finding.expected]),
        "sampler.filter" => return fill(words.exercise_filter_wanted, &[&finding.given, &finding.expected]),
        _ => {}
    }
    let fields = work.exercise().check.answers();
    let label = fields.iter().position(|f| *f == finding.what).and_then(|i| text.labels.get(i)).copied();
    let label = label.unwrap_or(finding.what.as_str());
    // Which way it is off, not by how much (that would give the answer away).
    match finding.off_by {
        Some(off) if off < 0.0 => fill(words.exercise_too_small, &[&label, &finding.given]),
        Some(_) => fill(words.exercise_off_by, &[&label, &finding.given]),
        None if finding.given.is_empty() => fill(words.exercise_unanswered, &[&label]),
        None => fill(words.exercise_not_yet, &[&label, &finding.given]),
    }
}

fn verdict_ui(ui: &mut egui::Ui, verdict: &Verdict, work: &ExerciseWork, text: &ExerciseText) {
    let words = i18n::ui();
    if verdict.passed {
        let by_picture = work.exercise().check.shader_path().is_some() || work.exercise().check.shows_target();
        let passed = if by_picture { words.exercise_passed_pictures } else { words.exercise_passed };
        let label = ui.colored_label(egui::Color32::from_rgb(60, 170, 90), passed);
        crate::panels::layout::mark(ui, "exercisePassed", &label);
        ui.label(text.solution);
        return;
    }
    ui.colored_label(ui.visuals().warn_fg_color, words.exercise_failed);
    for finding in &verdict.findings {
        ui.label(format!("- {}", finding_text(finding, work, text)));
    }
    // What `texel check` gives this work.
    let score = (work.score(verdict) * 100.0).round() / 100.0;
    let parts = work.exercise().check.parts(&work.work);
    ui.weak(fill(words.exercise_score, &[&score, &parts]));
}
