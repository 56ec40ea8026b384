//! The one assignment engine (texel-core's `state`: `path=value` checked at
//! every step, naming the valid fields; the JSON round trip of a typed
//! state) on real topics' states.

use texel_core::camera::OrbitCamera;
use texel_core::scenes::AnyState;
use texel_core::state::*;
use texel_topics::ch09::crate_box::CrateState;
use texel_topics::ch09::hills_waves::HillsWavesState;

#[test]
fn assignments_reach_nested_fields() {
    let state = apply_assignments(
        &CrateState::default(),
        &["camera.radius=4", "sampler.filter=min_mag_mip_point", "light_strengths.1=0.9"],
    )
    .expect("valid assignments");
    assert_eq!(state.view.camera.radius, 4.0);
    assert_eq!(state.view.sampler.filter, texel_core::d3d12_sampler::Filter::MinMagMipPoint);
    assert_eq!(state.view.light_strengths[1], 0.9);
}

#[test]
fn typos_and_bad_values_are_refused_with_reasons() {
    let base = CrateState::default();
    let err = apply_assignments(&base, &["camera.radios=4"]).expect_err("typo");
    assert!(err.to_string().contains("radius"), "{err}");
    let err = apply_assignments(&base, &["camera.radius=far"]).expect_err("not a number");
    assert!(matches!(err, StateError::BadValue { .. }), "{err}");
    let err = apply_assignments(&base, &["camera=3"]).expect_err("a group");
    assert!(matches!(err, StateError::BadValue { .. }), "{err}");
    assert!(matches!(apply_assignments(&base, &["radius"]), Err(StateError::NotAnAssignment(_))));
}

#[test]
fn a_diff_applied_to_its_base_gives_the_state_back() {
    let base = serde_json::to_value(CrateState::default()).expect("JSON");
    let changed = apply_assignments(
        &CrateState::default(),
        &["camera.radius=4.5", "sampler.filter=min_mag_mip_point", "light_strengths=[0.3,0.2,0.1]"],
    )
    .expect("valid");
    let current = serde_json::to_value(&changed).expect("JSON");
    let diff = diff_assignments(&base, &current);
    assert!(diff.contains(&"camera.radius=4.5".to_owned()), "{diff:?}");
    assert!(diff.contains(&"light_strengths=[0.3,0.2,0.1]".to_owned()), "{diff:?}");
    let mut back = base.clone();
    for assignment in &diff {
        assign(&mut back, assignment).expect("the diff's assignments apply");
    }
    let typed: CrateState = serde_json::from_value(back).expect("the state reads back");
    assert_eq!(serde_json::to_value(typed).expect("JSON"), current);
    assert!(diff_assignments(&base, &base).is_empty());
    assert_eq!(compact_json(&serde_json::json!(f32::MAX)), "3.4028235e38");
    assert_eq!(
        compact_json(&serde_json::json!({"a": 0.3f32, "b": "x y", "c": [1, 2.5]})),
        r#"{"a":0.3,"b":"x y","c":[1,2.5]}"#
    );
}

#[test]
fn partial_json_keeps_each_scenes_own_defaults() {
    let partial = serde_json::from_str(r#"{"camera":{"radius":3},"seed":9}"#).expect("JSON");
    let state: HillsWavesState = from_partial_json(partial).expect("partial");
    assert_eq!((state.view.camera.radius, state.seed), (3.0, 9));
    assert_eq!(state.view.camera.phi, HillsWavesState::default().view.camera.phi);
    assert_eq!(state.view.light_strengths, [0.9, 0.5, 0.2]);
    assert_eq!(state.view.texture_transforms, HillsWavesState::default().view.texture_transforms);
}

#[test]
fn partial_json_fills_in_defaults() {
    let partial = serde_json::from_str(r#"{"camera":{"radius":3}}"#).expect("JSON");
    let state: CrateState = from_partial_json(partial).expect("partial");
    assert_eq!(state.view.camera.radius, 3.0);
    assert_eq!(state.view.camera.theta, OrbitCamera::default().theta);
    assert_eq!(state.view.light_strengths, [0.6, 0.3, 0.15]);
}

#[test]
fn set_json_keeps_the_old_state_on_refusal_and_sanitises() {
    let mut state = CrateState::default();
    let err = AnyState::set_json(&mut state, serde_json::json!({"camera": {"radius": "far"}}));
    assert!(err.is_err());
    assert_eq!(state, CrateState::default());
    AnyState::set_json(&mut state, serde_json::json!({"camera": {"radius": -5.0}})).expect("a number");
    let mut clamped = state.view.camera;
    clamped.clamp();
    assert_eq!(state.view.camera, clamped, "sanitised");
    AnyState::reset(&mut state);
    assert_eq!(state, CrateState::default());
}
