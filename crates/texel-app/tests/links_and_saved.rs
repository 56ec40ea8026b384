//! Every scene's state survives a link and a reload: for each scene's golden
//! states and each lesson's steps, the model's link (what differs from where
//! the scene starts), read back as commands, gives the same state; the
//! saved form, read back, is the same. A corrupt saved form and a malformed
//! link are refused (the model then opens the first topic with a refusal
//! each; `texel-model`'s tests check that).

use serde_json::Value;
use texel_app::session::{self, Saved};
use texel_core::link::Link;
use texel_model::{Command, Model, link_commands, refusals};
use texel_topics::registry;

/// Equal, with numbers compared as the f32s the scene's state holds.
fn same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => x.as_f64().map(|v| v as f32) == y.as_f64().map(|v| v as f32),
        (Value::Array(x), Value::Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(x, y)| same(x, y)),
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(key, value)| y.get(key).is_some_and(|other| same(value, other)))
        }
        _ => a == b,
    }
}

fn apply(model: &mut Model, commands: Vec<Command>, what: &str) {
    let events = model.apply_all(commands);
    let refused: Vec<String> = refusals(&events).map(ToString::to_string).collect();
    assert!(refused.is_empty(), "{what}: {refused:?}");
}

fn round_trip(model: &mut Model, what: &str) {
    apply(model, vec![Command::Inspect(Some([0.25, 0.5]))], what);
    let link = model.link();
    let fragment = link.to_fragment();
    let read = Link::parse(&fragment);
    assert_eq!(read, link, "{what}: {fragment}");
    let mut opened = Model::default();
    apply(&mut opened, link_commands(&read), what);
    assert!(opened.state().same_as(model.state()), "{what}: {fragment} does not open the same state");
    assert_eq!((opened.lesson_index(), opened.inspected()), (model.lesson_index(), Some([0.25, 0.5])), "{what}");
    let saved = Saved {
        version: session::SAVED_VERSION,
        scene: model.topic().id().to_owned(),
        lesson: model.lesson().map(|lesson| lesson.id.to_owned()),
        language: Some("ko".to_owned()),
        state: model.state_json(),
        time: 12.5,
        address: session::address_of(&link).to_fragment(),
        exercise: None,
        work: Vec::new(),
        student: None,
        hints: 0,
        solution_shown: false,
        book_frame: true,
    };
    let read = Saved::from_text(&saved.to_text()).unwrap_or_else(|err| panic!("{what}: the saved form: {err}"));
    // JSON text reads f64s back to the nearest value, the same f32 the state holds.
    assert!(same(&read.state, &saved.state), "{what}: the saved state");
    let mut reloaded = Model::default();
    apply(&mut reloaded, link_commands(&Link::parse(&read.address)), what);
    apply(&mut reloaded, vec![Command::SetState(read.state.clone())], what);
    assert!(reloaded.state().same_as(model.state()), "{what}: the reload's state");
    assert_eq!(Saved { state: Value::Null, ..read }, Saved { state: Value::Null, ..saved }, "{what}: the saved form");
}

#[test]
fn every_scenes_golden_states_round_trip_through_a_link_and_a_reload() {
    let mut checked = 0;
    for topic in texel_topics::TOPICS {
        let book = Model::at(*topic);
        assert!(book.link().set.is_empty(), "{}: the defaults need no `set=`: {:?}", topic.id(), book.link().set);
        for golden in topic.scene().goldens.states {
            let mut model = Model::at(*topic);
            let what = format!("{} {}", topic.id(), golden.name);
            apply(&mut model, vec![Command::Assign(golden.set.iter().map(|s| (*s).to_owned()).collect())], &what);
            round_trip(&mut model, &what);
            checked += 1;
        }
    }
    assert!(checked > 40, "only {checked} states");
}

#[test]
fn every_lessons_steps_round_trip_with_the_lesson_in_the_link() {
    for lesson in texel_topics::lessons() {
        let mut model = Model::default();
        apply(&mut model, vec![Command::OpenLesson(lesson.id.to_owned())], lesson.id);
        assert!(
            model.link().set.is_empty(),
            "{}: the lesson's own start needs no `set=`: {:?}",
            lesson.id,
            model.link().set
        );
        for step in 0..lesson.tries.len() {
            let what = format!("{} try {step}", lesson.id);
            apply(&mut model, vec![Command::TryStep(step)], &what);
            round_trip(&mut model, &what);
        }
    }
}

#[test]
fn corrupt_saved_forms_and_malformed_links_are_refused() {
    for text in ["", "{", "[1,2]", "null", r#"{"version":1}"#, r#"{"version":99,"scene":"crate"}"#] {
        assert!(Saved::from_text(text).is_err(), "{text:?} was read");
    }
    let odd = Link::parse("#scene=teapot&%zz&set=camera.radios=3&inspect=9,9");
    assert_eq!(odd.ignored, ["%zz"]);
    assert_eq!(odd.inspect_point(), None);
    assert!(registry::find("teapot").is_err());
    let mut model = Model::default();
    let events = model.apply_all(link_commands(&odd));
    let refused: Vec<String> = refusals(&events).map(ToString::to_string).collect();
    assert_eq!(refused.len(), 2, "the scene and the typo: {refused:?}");
    assert!(refused[1].contains("camera.radios"), "a typo is refused, not ignored: {refused:?}");
    assert_eq!(model.state_json(), registry::first().default_state.clone()(), "the first scene's book state");
}
