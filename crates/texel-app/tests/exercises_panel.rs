//! The exercises panel driven as a student would (egui_kittest, no GPU):
//! pick the exercise, read the triangle, type answers (text that is no
//! number is not taken), Check and see which answer is off, Show solution
//! and see the verdict and what the derivatives are; the same in Korean.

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
            let asked = student.panel.ui(ui, student.model.exercise());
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
    let fields: Vec<_> = harness.get_all_by_role(egui::accesskit::Role::TextInput).collect();
    assert_eq!(fields.len(), 11, "a field per answer");
    fields[0].click();
    harness.run();
    harness.get_all_by_role(egui::accesskit::Role::TextInput).next().expect("s").type_text("0.5");
    harness.run();
    let s = |h: &Harness<'_, Student>| h.state().model.exercise().and_then(|w| w.work.get("s").cloned());
    assert_eq!(s(&harness), Some(serde_json::json!(0.5)));
    harness.get_all_by_role(egui::accesskit::Role::TextInput).next().expect("s").type_text("x");
    harness.run();
    assert_eq!(s(&harness), Some(serde_json::json!(0.5)), "0.5x is not taken");
    harness.get_by_label_contains("is not a number");
    harness.get_by_label("Check").click();
    harness.run();
    harness.get_by_label("Not yet:");
    harness.get_by_label_contains("t is not answered yet");
    harness.get_by_label("Hint").click();
    harness.run();
    harness.get_by_label_contains("2 × 2 matrix");
    harness.get_by_label("Show solution").click();
    harness.run();
    harness.get_by_label("Right: every answer checks out.");
    harness.get_by_label_contains("tangent T and bitangent B");
    harness.get_by_label("New problem").click();
    harness.run();
    assert_eq!(harness.state().model.work_assignments(), ["attempt=1"]);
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
