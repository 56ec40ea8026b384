//! The whole app natively (its side panel, its viewport on a headless
//! device), driven as a user would drive it: every way in ends as commands
//! the model did (`Model::journal`). A link opens a lesson, a lesson's try
//! button takes a step, a panel's checkbox becomes one `Assign`, the scene
//! picker switches the topic; the model's link then carries all of it.
//! egui_kittest clicks by the accessibility tree; nothing is painted.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::TexelApp;
use texel_model::Command;

mod whole;

fn app_at(link: &str) -> Harness<'static, TexelApp> {
    // English, and the desktop fonts (the language picker writes 한국어 in Hangul).
    whole::app(link, texel_app::i18n::Language::En, egui::vec2(1280.0, 4000.0))
}

fn last_command(harness: &Harness<'_, TexelApp>) -> Option<Command> {
    harness.state().model().journal().last().cloned()
}

#[test]
fn a_link_a_lesson_step_a_panel_and_the_picker_all_go_through_the_model() {
    let mut harness = app_at("#lesson=minification&set=sampler.max_lod=3");
    let model = harness.state().model();
    assert_eq!((model.topic().id(), model.lesson().map(|l| l.id)), ("filtering", Some("minification")));
    let journal: Vec<Command> = model.journal().cloned().collect();
    assert_eq!(
        journal[..3],
        [
            Command::LeaveExercise,
            Command::OpenLesson("minification".into()),
            Command::Assign(vec!["sampler.max_lod=3".into()])
        ],
        "the link, as commands"
    );

    // The lesson's first try button.
    let step = texel_topics::lesson::text("minification", texel_app::i18n::Language::En).expect("words").tries[0];
    harness.get_by_label(&format!("1. {step}")).click();
    harness.run_steps(2);
    assert_eq!(last_command(&harness), Some(Command::TryStep(0)));
    assert_eq!(harness.state().model().state_json()["sampler"]["filter"], "MIN_MAG_LINEAR_MIP_POINT");

    // A checkbox of the topic's own panel edits the scene's copy; the frame's end sends the difference.
    let heat_map = texel_topics::ch09::filtering::words::EN.filtering_heat_map;
    harness.get_by_label(heat_map).click();
    harness.run_steps(2);
    assert_eq!(last_command(&harness), Some(Command::Assign(vec!["lod_heat_map=true".into()])));
    let link = harness.state().current_link();
    assert_eq!(link.lesson.as_deref(), Some("minification"));
    assert!(link.set.contains(&"lod_heat_map=true".to_owned()), "{:?}", link.set);

    // The scene picker.
    let crate_title = texel_topics::find("crate").expect("the crate topic").words(texel_app::i18n::Language::En).title;
    harness.get_by_label(crate_title).click();
    harness.run_steps(2);
    assert_eq!(last_command(&harness), Some(Command::SwitchTopic("crate".into())));
    assert_eq!(harness.state().model().topic().id(), "crate");
    assert_eq!(harness.state().current_link().scene.as_deref(), Some("crate"));
    assert!(harness.state().current_link().set.is_empty(), "the crate in its book state");
}

#[test]
fn a_bad_link_opens_the_first_topic_and_the_app_keeps_running() {
    let mut harness = app_at("#scene=teapot&lesson=nowhere&set=camera.radios=1");
    assert_eq!(harness.state().model().topic().id(), texel_model::first_topic().id());
    assert_eq!(harness.state().model().lesson_index(), None);
    harness.run_steps(2);
    assert!(harness.state().saved().state.is_object(), "it still saves");
}

/// The 4:3 switch frames the picture as the book's 800 x 600 window, and a reload keeps it.
#[test]
fn the_book_frame_is_four_by_three() {
    let mut harness = app_at("#scene=crate");
    let (width, height) = harness.state().picture_size();
    assert!(
        (width as f32 / height as f32 - 4.0 / 3.0).abs() > 0.05,
        "the window's own shape first: {width} x {height}"
    );
    harness.get_by_label("4:3 picture, as the book's 800 × 600 window").click();
    harness.run_steps(3);
    let (width, height) = harness.state().picture_size();
    assert!((width as f32 / height as f32 - 4.0 / 3.0).abs() < 0.01, "{width} x {height}");
    assert!(harness.state().saved().book_frame, "the saved form keeps it");
}
