//! The exercises panel driven as a student would (egui_kittest, no GPU):
//! pick the exercise, read the triangle, type answers (text that is no
//! number is not taken), Check and see which answer is off, Show solution
//! and see the verdict and what the derivatives are; the same in Korean.
//! A shader exercise's editor: the code the exercise starts with, typing
//! handed to the model after a pause, an error at its line, the HLSL.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::panels::exercises::ExercisesPanel;
use texel_core::words::language::Language;
use texel_model::{Command, Model};

struct Student {
    model: Model,
    panel: ExercisesPanel,
    fonts_set: bool,
}

fn harness(language: Language) -> Harness<'static, Student> {
    texel_app::i18n::set_language(language);
    Harness::new_ui_state(
        move |ui, student: &mut Student| {
            texel_app::i18n::set_language(language);
            if !student.fonts_set {
                // The app's fonts (Korean's Hangul), from the next frame.
                texel_app::fonts::ensure_language(ui.ctx(), language);
                student.fonts_set = true;
                return;
            }
            // The scene's answer on the state's code, as the Crate gives it.
            let code = student.model.state().to_json()["shader"].as_str().map(str::to_owned);
            let prelude = texel_topics::ch09::crate_box::scene::fireball::prelude();
            let status = code.filter(|code| !code.is_empty()).map(|code| {
                let checked = texel_render::student_shader::check(&prelude, &code).map(|checked| checked.hlsl);
                (code, checked)
            });
            let asked = student.panel.ui(ui, student.model.exercise(), Some(student.model.state()), status.as_ref());
            student.model.apply_all(asked);
        },
        Student { model: Model::default(), panel: ExercisesPanel::default(), fonts_set: false },
    )
}

#[test]
fn a_student_answers_checks_and_sees_the_solution() {
    let mut harness = harness(Language::En);
    harness.run_steps(2);
    harness.get_by_label("Exercises").click();
    harness.run();
    harness.get_by_label("The texture coordinates of a point (exercise 9.5)").click();
    harness.run();
    assert_eq!(harness.state().model.topic().id(), "texture-coordinates");
    harness.get_by_label("Book exercise 9.5");
    harness.get_by_label("p0");
    harness.get_by_label("(u, v)");
    // Type s: a number goes to the model, text that is no number does not.
    // The student id first, then a field per answer.
    let fields: Vec<_> = harness.get_all_by_role(egui::accesskit::Role::TextInput).collect();
    assert_eq!(fields.len(), 12, "the student id and a field per answer");
    fields[1].click();
    harness.run();
    harness.get_all_by_role(egui::accesskit::Role::TextInput).nth(1).expect("s").type_text("0.5");
    harness.run();
    let s = |h: &Harness<'_, Student>| h.state().model.exercise().and_then(|w| w.work.get("s").cloned());
    assert_eq!(s(&harness), Some(serde_json::json!(0.5)));
    harness.get_all_by_role(egui::accesskit::Role::TextInput).nth(1).expect("s").type_text("x");
    harness.run();
    assert_eq!(s(&harness), Some(serde_json::json!(0.5)), "0.5x is not taken");
    harness.get_by_label_contains("is not a number");
    harness.get_by_label("Check").click();
    harness.run();
    harness.get_by_label("Not yet:");
    harness.get_by_label_contains("t is not answered yet");
    // The score `texel check` would give, and how it is weighed.
    harness.get_by_label_contains("the check weighs 11 parts");
    harness.get_by_label("Hint").click();
    harness.run();
    harness.get_by_label_contains("2 × 2 matrix");
    harness.get_by_label("Show solution").click();
    harness.run();
    harness.get_by_label("Right: every answer checks out.");
    harness.get_by_label_contains("tangent T and bitangent B");
    harness.get_by_label("The solution was shown: the link you copy says so.");
    assert!(harness.state().model.link().solution_shown);
    harness.get_by_label("New problem").click();
    harness.run();
    assert_eq!(harness.state().model.work_assignments(), ["attempt=1"]);
    // A student id, typed and Enter: the id's own problem, and no other.
    harness.get_by_label("Student id").click();
    harness.run();
    harness.get_by_label("Student id").type_text("2024-0001");
    harness.key_press(egui::Key::Enter);
    harness.run();
    let work = harness.state().model.exercise().expect("the exercise");
    assert_eq!(work.student.as_deref(), Some("2024-0001"));
    assert_eq!(Some(work.attempt()), work.students_attempt());
    use egui_kittest::kittest::NodeT;
    assert!(harness.get_by_label("New problem").accesskit_node().is_disabled(), "the id gives the problem");
    harness.get_by_label("Leave exercise").click();
    harness.run();
    assert!(harness.state().model.exercise().is_none());
}

#[test]
fn the_panel_speaks_korean() {
    let mut harness = harness(Language::Ko);
    harness.state_mut().model.apply(Command::OpenExercise("surface-maths".into()));
    harness.run_steps(2);
    harness.get_by_label("교재 연습문제 9.5");
    harness.get_by_label("확인").click();
    harness.run();
    harness.get_by_label("아직 아닙니다:");
    assert_eq!(harness.get_all_by_label_contains("아직 답하지 않았습니다").count(), 11, "every answer");
    harness.get_by_label("풀이 보기").click();
    harness.run();
    harness.get_by_label("정답입니다: 모든 답이 맞습니다.");
}

#[test]
fn a_shader_exercise_edits_the_code_and_shows_where_it_fails() {
    let mut harness = harness(Language::En);
    harness.state_mut().model.apply(Command::OpenExercise("fireball".into()));
    harness.run_steps(2);
    harness.get_by_label("Book exercise 9.3");
    harness.get_by_label("It compiles: the scene draws it.");
    harness.get_by_label("The same functions in HLSL").click();
    harness.run();
    harness.get_by_label_contains("float4 exercise_colour(float2");
    // Type a line without its semicolon at the end of the code.
    let editor = harness.get_by_role(egui::accesskit::Role::MultilineTextInput);
    editor.click();
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::End);
    harness.run();
    harness.get_by_role(egui::accesskit::Role::MultilineTextInput).type_text("fn broken() -> f32 { return 1.0 }");
    harness.step();
    let shader = |h: &Harness<'_, Student>| h.state().model.state().to_json()["shader"].as_str().map(str::to_owned);
    assert!(!shader(&harness).unwrap_or_default().contains("broken"), "not handed on while typing");
    // The harness's clock runs on while the editor waits for the pause.
    harness.run();
    assert!(shader(&harness).unwrap_or_default().contains("fn broken()"), "handed on after the pause");
    harness.get_by_label_contains("Line 5: expected `;`");
    // The solution replaces the text; it compiles again.
    harness.get_by_label("Show solution").click();
    harness.run_steps(2);
    assert!(shader(&harness).unwrap_or_default().contains("fire * mask"));
    harness.get_by_label("It compiles: the scene draws it.");
}

#[test]
fn code_held_back_after_a_device_loss_is_kept_and_run_by_hand() {
    let mut harness = harness(Language::En);
    let code = texel_topics::ch09::crate_box::exercises::FIREBALL;
    // What the app does when it starts again after a device loss.
    harness.state_mut().model.apply_all([
        Command::OpenExercise("fireball".into()),
        Command::Work(vec![format!("held={}", serde_json::Value::String(code.to_owned()))]),
        Command::Assign(vec!["shader=\"\"".into()]),
    ]);
    harness.run_steps(2);
    harness.get_by_label_contains("The GPU was lost while this code ran");
    let shader = |h: &Harness<'_, Student>| h.state().model.state().to_json()["shader"].as_str().map(str::to_owned);
    assert_eq!(shader(&harness).as_deref(), Some(""), "not drawn");
    // The held code is in the link too: a reload keeps it.
    assert!(harness.state().model.work_assignments().iter().any(|a| a.starts_with("held=") && a.contains("mask")));
    harness.get_by_label("Run").click();
    harness.run_steps(2);
    assert_eq!(shader(&harness).as_deref(), Some(code));
    assert!(harness.query_by_label_contains("The GPU was lost").is_none());
    harness.get_by_label("It compiles: the scene draws it.");
}

/// A numbered exercise of the book says its number; one set on a chapter's
/// material (chapter 19's) says the chapter, in both languages.
#[test]
fn the_exercises_say_the_books_number_or_its_chapter() {
    for (language, exercises, chapter) in [
        (Language::En, "Exercises", "An exercise on the book's chapter 19"),
        (Language::Ko, "연습문제", "교재 19장의 연습문제"),
    ] {
        let mut harness = harness(language);
        harness.run_steps(2);
        harness.get_by_label(exercises).click();
        harness.run();
        let title = texel_topics::ch19::normal_map::words::EXERCISES_EN[0].title;
        let title =
            if language == Language::En { title } else { texel_topics::ch19::normal_map::words::EXERCISES_KO[0].title };
        harness.get_by_label(title).click();
        harness.run();
        harness.get_by_label(chapter);
        assert!(
            harness.query_by_label("Book exercise 19").is_none()
                && harness.query_by_label("교재 연습문제 19").is_none()
        );
    }
}
