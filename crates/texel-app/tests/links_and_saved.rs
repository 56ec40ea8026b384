//! Every scene's state survives a link and a reload: for each scene's golden
//! states and each lesson's steps, the link made of what differs from where
//! the scene starts, read back, gives the same state; the saved form, read
//! back, is the same. A corrupt saved form and a malformed link are refused
//! (the app then opens the defaults with a notice; `app::navigation` tests that).

use serde_json::Value;
use texel_app::session::{self, Saved};
use texel_core::link::Link;
use texel_core::state::assign;
use texel_topics::lessons;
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

/// The state a link opens: where it starts (defaults, then the lesson), then its `set=`.
fn opened(link: &Link) -> Value {
    let lesson = link.lesson.as_deref().and_then(texel_topics::lesson::find).map(|(_, lesson)| lesson);
    let entry = registry::find(link.scene.as_deref().expect("a link names its scene")).expect("a known scene");
    let mut state = session::starting_state(entry, lesson);
    for assignment in &link.set {
        assign(&mut state, assignment).unwrap_or_else(|err| panic!("{assignment}: {err}"));
    }
    state
}

fn round_trip(entry: &'static texel_render::SceneEntry, lesson: Option<usize>, state: &Value, what: &str) {
    let link = session::link_to(entry, lesson, state, Some([0.25, 0.5]));
    let fragment = link.to_fragment();
    let read = Link::parse(&fragment);
    assert_eq!(read, link, "{what}: {fragment}");
    assert!(same(&opened(&read), state), "{what}: {fragment} does not open the same state");
    assert_eq!(read.inspect_point(), Some([0.25, 0.5]));
    let saved = Saved {
        version: session::SAVED_VERSION,
        scene: entry.name.to_owned(),
        lesson: lesson.map(|index| lessons()[index].id.to_owned()),
        language: Some("ko".to_owned()),
        state: state.clone(),
        time: 12.5,
        address: session::address_of(&link).to_fragment(),
    };
    let read = Saved::from_text(&saved.to_text()).unwrap_or_else(|err| panic!("{what}: the saved form: {err}"));
    // JSON text reads f64s back to the nearest value, the same f32 the state holds.
    assert!(same(&read.state, &saved.state), "{what}: the saved state");
    assert_eq!(Saved { state: Value::Null, ..read }, Saved { state: Value::Null, ..saved }, "{what}: the saved form");
}

#[test]
fn every_scenes_golden_states_round_trip_through_a_link_and_a_reload() {
    let mut checked = 0;
    for entry in registry::scenes() {
        let defaults = (entry.default_state)();
        let link = session::link_to(entry, None, &defaults, None);
        assert!(link.set.is_empty(), "{}: the defaults need no `set=`: {:?}", entry.name, link.set);
        for golden in entry.goldens.states {
            let mut state = defaults.clone();
            for assignment in golden.set {
                assign(&mut state, assignment).expect("a golden state's assignment");
            }
            round_trip(entry, None, &state, &format!("{} {}", entry.name, golden.name));
            checked += 1;
        }
    }
    assert!(checked > 40, "only {checked} states");
}

#[test]
fn every_lessons_steps_round_trip_with_the_lesson_in_the_link() {
    for (index, lesson) in lessons().iter().enumerate() {
        let entry = registry::find(lesson.scene).expect("the lesson's scene");
        let start = session::starting_state(entry, Some(lesson));
        let link = session::link_to(entry, Some(index), &start, None);
        assert!(link.set.is_empty(), "{}: the lesson's own start needs no `set=`: {:?}", lesson.id, link.set);
        let mut state = start;
        for (step, assignments) in lesson.tries.iter().enumerate() {
            for assignment in *assignments {
                assign(&mut state, assignment).expect("a try's assignment");
            }
            round_trip(entry, Some(index), &state, &format!("{} try {step}", lesson.id));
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
    let mut state = (registry::first().default_state)();
    assert!(assign(&mut state, "camera.radios=3").is_err(), "a typo is refused, not ignored");
}
