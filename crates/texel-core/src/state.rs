//! Scene state: plain serde data. The app edits it, the CLI sets it with
//! `--set path=value` or a JSON file, and links will carry it.

use crate::camera::OrbitCamera;
use crate::lighting::Material;
use crate::sampler::SamplerChoice;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// State of the Crate scene (the book's Crate demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CrateState {
    pub camera: OrbitCamera,
    pub sampler: SamplerChoice,
    pub material: Material,
    /// Directional light strengths (grey), key / fill / back.
    pub light_strengths: [f32; 3],
    /// Repeats of the texture across each face: the crate's own gTexTransform
    /// scale. Above 1 it makes WRAP and CLAMP visibly different.
    pub texture_tiling: [f32; 2],
}

impl Default for CrateState {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            sampler: SamplerChoice::default(),
            material: Material::default(),
            light_strengths: [0.6, 0.3, 0.15],
            texture_tiling: [1.0, 1.0],
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum StateError {
    #[error("`{0}` is not of the form path=value (for example camera.radius=4)")]
    NotAnAssignment(String),
    #[error("the state has no field `{path}`; fields here are: {known}")]
    UnknownField { path: String, known: String },
    #[error("`{path}` cannot be set to {value}: {reason}")]
    BadValue { path: String, value: String, reason: String },
    #[error("the state is not valid: {0}")]
    Invalid(#[from] serde_json::Error),
}

/// Sets `path` (dot-separated, e.g. `camera.radius` or `light_strengths.0`)
/// in a JSON state to `raw`, read as JSON where it parses (numbers, arrays,
/// booleans) and as a string otherwise (`sampler.filter=point`). Only fields
/// that already exist can be set, so a typo is an error, not a silent no-op.
pub fn set_path(state: &mut Value, path: &str, raw: &str) -> Result<(), StateError> {
    let mut node = state;
    for part in path.split('.') {
        let known = describe_fields(node);
        node = match node {
            Value::Object(map) => map.get_mut(part),
            Value::Array(items) => part.parse::<usize>().ok().and_then(|i| items.get_mut(i)),
            _ => None,
        }
        .ok_or_else(|| StateError::UnknownField { path: path.to_owned(), known })?;
    }
    let value = serde_json::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_owned()));
    if node.is_object() && !value.is_object() {
        return Err(StateError::BadValue {
            path: path.to_owned(),
            value: raw.to_owned(),
            reason: format!("it is a group; set one of its fields ({})", describe_fields(node)),
        });
    }
    *node = value;
    Ok(())
}

fn describe_fields(node: &Value) -> String {
    match node {
        Value::Object(map) => map.keys().cloned().collect::<Vec<_>>().join(", "),
        Value::Array(items) => format!("indices 0..{}", items.len()),
        _ => "none (a value)".to_owned(),
    }
}

/// Applies `path=value` assignments to a typed state, checking the result
/// still deserialises (so `camera.radius=far` is refused with a reason).
pub fn apply_assignments<T>(state: &T, assignments: &[String]) -> Result<T, StateError>
where
    T: Serialize + for<'de> Deserialize<'de>,
{
    let mut json = serde_json::to_value(state)?;
    for assignment in assignments {
        let (path, raw) =
            assignment.split_once('=').ok_or_else(|| StateError::NotAnAssignment(assignment.clone()))?;
        set_path(&mut json, path.trim(), raw.trim())?;
        if let Err(err) = serde_json::from_value::<T>(json.clone()) {
            return Err(StateError::BadValue { path: path.to_owned(), value: raw.to_owned(), reason: err.to_string() });
        }
    }
    Ok(serde_json::from_value(json)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignments_reach_nested_fields() {
        let state = apply_assignments(
            &CrateState::default(),
            &["camera.radius=4".into(), "sampler.filter=point".into(), "light_strengths.1=0.9".into()],
        )
        .expect("valid assignments");
        assert_eq!(state.camera.radius, 4.0);
        assert_eq!(state.sampler.filter, crate::sampler::BasicFilter::Point);
        assert_eq!(state.light_strengths[1], 0.9);
    }

    #[test]
    fn typos_and_bad_values_are_refused_with_reasons() {
        let base = CrateState::default();
        let err = apply_assignments(&base, &["camera.radios=4".into()]).expect_err("typo");
        assert!(err.to_string().contains("radius"), "{err}");
        let err = apply_assignments(&base, &["camera.radius=far".into()]).expect_err("not a number");
        assert!(matches!(err, StateError::BadValue { .. }), "{err}");
        let err = apply_assignments(&base, &["camera=3".into()]).expect_err("a group");
        assert!(matches!(err, StateError::BadValue { .. }), "{err}");
        assert!(matches!(apply_assignments(&base, &["radius".into()]), Err(StateError::NotAnAssignment(_))));
    }

    #[test]
    fn partial_json_fills_in_defaults() {
        let state: CrateState = serde_json::from_str(r#"{"camera":{"radius":3}}"#).expect("partial");
        assert_eq!(state.camera.radius, 3.0);
        assert_eq!(state.camera.theta, OrbitCamera::default().theta);
        assert_eq!(state.light_strengths, [0.6, 0.3, 0.15]);
    }
}
