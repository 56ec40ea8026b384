//! Presenting natively (egui_kittest, the whole app on a headless device;
//! the audience window is an egui viewport, embedded here): P makes this
//! window the presenter's, whose panel shows the clock, the small copy, the
//! lesson step's notes (what is on screen, what to point at) and what comes
//! next, in English and in Korean; the remote's keys step through the
//! lecture, blank the audience view and jump to a lesson by its number.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::TexelApp;
use texel_app::i18n::Language;

mod whole;

fn app(language: Language) -> Harness<'static, TexelApp> {
    whole::app("#scene=crate", language, egui::vec2(1600.0, 1000.0))
}

fn press(harness: &mut Harness<'_, TexelApp>, key: egui::Key) {
    harness.key_press(key);
    harness.run_steps(2);
}

/// Where the presenter is: (lesson, step), from the stage the audience is sent.
fn at(harness: &Harness<'_, TexelApp>) -> (Option<String>, usize) {
    let stage = harness.state().stage().expect("presenting");
    (stage.lesson, stage.step)
}

fn notes_are_shown(harness: &Harness<'_, TexelApp>, language: Language) {
    let model = harness.state().model();
    let lesson = model.lesson().expect("a lesson");
    let note = texel_topics::lesson::note(lesson.id, model.step(), language).expect("a note for this step");
    harness.get_by_label(note.shows);
    harness.get_by_label(note.point_at);
}

#[test]
fn the_presenter_steps_through_the_lecture_with_its_notes() {
    let mut harness = app(Language::En);
    assert!(harness.state().stage().is_none(), "not presenting yet");
    press(&mut harness, egui::Key::P);
    assert_eq!(at(&harness), (None, 0), "presenting, no lesson yet");
    harness.get_by_label("Presenter");
    harness.get_by_label("Clock");
    harness.get_by_label("Elapsed");
    harness.get_by_label("No lesson is open: PageDown opens the first.");
    let lessons = texel_topics::lessons();

    press(&mut harness, egui::Key::PageDown);
    assert_eq!(at(&harness), (Some(lessons[0].id.to_owned()), 0));
    notes_are_shown(&harness, Language::En);
    let first_try = texel_topics::lesson::text(lessons[0].id, Language::En).expect("words").tries[0];
    harness.get_by_label(&format!("Try step 1: {first_try}"));

    press(&mut harness, egui::Key::PageDown);
    assert_eq!(at(&harness), (Some(lessons[0].id.to_owned()), 1), "the first try step");
    notes_are_shown(&harness, Language::En);
    press(&mut harness, egui::Key::PageUp);
    assert_eq!(at(&harness), (Some(lessons[0].id.to_owned()), 0), "back to the lesson's start");

    // B blanks the audience view and brings it back.
    press(&mut harness, egui::Key::B);
    assert!(harness.state().stage().expect("presenting").blank);
    press(&mut harness, egui::Key::B);
    assert!(!harness.state().stage().expect("presenting").blank);

    // 1, 0 and Enter: lesson 10, at its start; its last step says which lesson comes next.
    for key in [egui::Key::Num1, egui::Key::Num0, egui::Key::Enter] {
        press(&mut harness, key);
    }
    assert_eq!(at(&harness), (Some(lessons[9].id.to_owned()), 0));
    for _ in 0..lessons[9].tries.len() {
        press(&mut harness, egui::Key::PageDown);
    }
    let next = texel_topics::lesson::text(lessons[10].id, Language::En).expect("words").title;
    harness.get_by_label(&format!("Lesson 11: {next}"));

    // I puts the inspector on at the lesson's point (or the centre) and takes it off
    // (a lesson that opens with it on, as lesson 10 may, starts from on).
    let inspecting = |harness: &Harness<'_, TexelApp>| harness.state().stage().expect("presenting").inspect.is_some();
    let before = inspecting(&harness);
    press(&mut harness, egui::Key::I);
    assert_ne!(inspecting(&harness), before, "I toggles the inspector");
    press(&mut harness, egui::Key::I);
    assert_eq!(inspecting(&harness), before, "and back");

    harness.get_by_label("Stop presenting").click();
    harness.run_steps(2);
    assert!(harness.state().stage().is_none(), "stopped");
}

#[test]
fn the_presenters_notes_in_korean() {
    let mut harness = app(Language::Ko);
    harness.get_by_label("발표하기").click();
    harness.run_steps(2);
    harness.get_by_label("발표자");
    harness.get_by_label("경과 시간");
    press(&mut harness, egui::Key::PageDown);
    notes_are_shown(&harness, Language::Ko);
    harness.get_by_label("화면");
    harness.get_by_label("가리킬 곳");
    press(&mut harness, egui::Key::PageDown);
    notes_are_shown(&harness, Language::Ko);
    assert_eq!(harness.state().stage().expect("presenting").language, "ko");
}
