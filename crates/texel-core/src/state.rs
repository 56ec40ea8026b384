//! Scene state: plain serde data. The app edits it, the CLI sets it with
//! `--set path=value` or a JSON file, and links will carry it.

use crate::camera::OrbitCamera;
use crate::d3d12_sampler::{SamplerDesc, StaticSamplerPreset};
use crate::lighting::Material;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// What every lit, textured scene lets the user change: the camera, the
/// sampler, the three lights and the texture transforms. Flattened into each
/// scene's state, so its fields sit at the top level (`camera.radius`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LitView {
    pub camera: OrbitCamera,
    /// The full `D3D12_SAMPLER_DESC`; the book's scenes start with s4 anisotropicWrap.
    pub sampler: SamplerDesc,
    /// Directional light strengths (grey), key / fill / back.
    pub light_strengths: [f32; 3],
    /// The objects' gTexTransform and the materials' gMatTransform.
    pub texture_transforms: TextureTransforms,
}

impl Default for LitView {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            sampler: book_default_sampler(),
            light_strengths: [0.5; 3],
            texture_transforms: TextureTransforms::default(),
        }
    }
}

/// State of the Crate scene (the book's Crate demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CrateState {
    /// A texture scale above 1 makes WRAP and CLAMP visibly different.
    #[serde(flatten)]
    pub view: LitView,
    pub material: Material,
}

impl Default for CrateState {
    fn default() -> Self {
        Self {
            view: LitView {
                camera: OrbitCamera::default(),
                sampler: book_default_sampler(),
                light_strengths: [0.6, 0.3, 0.15],
                texture_transforms: transforms(
                    &[("box", [1.0, 1.0])],
                    &[("wood_crate", crate::texture_transform::TextureTransform::default())],
                ),
            },
            material: Material::default(),
        }
    }
}

/// The sampler every lit scene of the book starts with: s4 anisotropicWrap.
pub fn book_default_sampler() -> SamplerDesc {
    StaticSamplerPreset::all()[4].desc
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
/// booleans) and as a string otherwise (`sampler.filter=MIN_MAG_MIP_POINT`). Only fields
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

/// Overlays `patch` on `base`, object by object (arrays and values replace).
pub fn merge(base: &mut Value, patch: Value) {
    match (base, patch) {
        (Value::Object(base), Value::Object(patch)) => {
            for (key, value) in patch {
                merge(base.entry(key).or_insert(Value::Null), value);
            }
        }
        (base, patch) => *base = patch,
    }
}

/// A typed state from JSON that may name only some fields: the rest keep
/// the scene's defaults (not each field type's own default: the Hills
/// camera is not the Crate camera).
pub fn from_partial_json<T>(partial: Value) -> Result<T, StateError>
where
    T: Default + Serialize + for<'de> Deserialize<'de>,
{
    let mut full = serde_json::to_value(T::default())?;
    merge(&mut full, partial);
    Ok(serde_json::from_value(full)?)
}

/// Applies `path=value` assignments to a typed state, checking the result
/// still deserialises (so `camera.radius=far` is refused with a reason).
pub fn apply_assignments<T>(state: &T, assignments: &[String]) -> Result<T, StateError>
where
    T: Serialize + for<'de> Deserialize<'de>,
{
    let mut json = serde_json::to_value(state)?;
    for assignment in assignments {
        let (path, raw) = assignment.split_once('=').ok_or_else(|| StateError::NotAnAssignment(assignment.clone()))?;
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
            &["camera.radius=4".into(), "sampler.filter=min_mag_mip_point".into(), "light_strengths.1=0.9".into()],
        )
        .expect("valid assignments");
        assert_eq!(state.view.camera.radius, 4.0);
        assert_eq!(state.view.sampler.filter, crate::d3d12_sampler::Filter::MinMagMipPoint);
        assert_eq!(state.view.light_strengths[1], 0.9);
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
}

/// Texture transforms of a scene, by name: each object's `gTexTransform`
/// and each material's `gMatTransform`. A name a scene does not know is
/// ignored; one it knows but the state lacks is the identity.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TextureTransforms {
    pub objects: std::collections::BTreeMap<String, crate::texture_transform::TextureTransform>,
    pub materials: std::collections::BTreeMap<String, crate::texture_transform::TextureTransform>,
}

impl TextureTransforms {
    pub fn object(&self, name: &str) -> crate::texture_transform::TextureTransform {
        self.objects.get(name).copied().unwrap_or_default()
    }

    pub fn material(&self, name: &str) -> crate::texture_transform::TextureTransform {
        self.materials.get(name).copied().unwrap_or_default()
    }

    pub fn is_animated(&self) -> bool {
        self.objects.values().chain(self.materials.values()).any(|t| t.is_animated())
    }
}

fn transforms(
    objects: &[(&str, [f32; 2])],
    materials: &[(&str, crate::texture_transform::TextureTransform)],
) -> TextureTransforms {
    use crate::texture_transform::TextureTransform;
    TextureTransforms {
        objects: objects.iter().map(|(name, [u, v])| ((*name).to_owned(), TextureTransform::tiling(*u, *v))).collect(),
        materials: materials.iter().map(|(name, t)| ((*name).to_owned(), *t)).collect(),
    }
}

/// State of the Hills and Waves scene (the book's TexWaves demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct HillsWavesState {
    #[serde(flatten)]
    pub view: LitView,
    /// Seed of the random disturbances: the same seed and time give the same waves.
    pub seed: u64,
    /// The demo's random disturbance every 0.25 s.
    pub disturbances: bool,
}

impl Default for HillsWavesState {
    fn default() -> Self {
        use crate::texture_transform::TextureTransform;
        let scrolling_water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        Self {
            view: LitView {
                camera: OrbitCamera::new(1.5 * std::f32::consts::PI, std::f32::consts::FRAC_PI_2 - 0.1, 50.0),
                sampler: book_default_sampler(),
                light_strengths: [0.9, 0.5, 0.2],
                texture_transforms: transforms(
                    &[("land", [5.0, 5.0]), ("water", [5.0, 5.0]), ("box", [2.0, 3.0])],
                    &[
                        ("grass", TextureTransform::default()),
                        ("water", scrolling_water),
                        ("wood_crate", TextureTransform::default()),
                    ],
                ),
            },
            seed: 7,
            disturbances: true,
        }
    }
}

/// State of the Shapes scene (the book's TexColumns demo).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ShapesState {
    #[serde(flatten)]
    pub view: LitView,
}

impl Default for ShapesState {
    fn default() -> Self {
        use crate::texture_transform::TextureTransform;
        Self {
            view: LitView {
                camera: OrbitCamera::new(1.5 * std::f32::consts::PI, 0.2 * std::f32::consts::PI, 15.0),
                sampler: book_default_sampler(),
                light_strengths: [0.8, 0.4, 0.2],
                texture_transforms: transforms(
                    &[("grid", [8.0, 8.0]), ("box", [1.0, 1.0]), ("cylinders", [1.0, 1.0]), ("spheres", [1.0, 1.0])],
                    &[
                        ("tile0", TextureTransform::default()),
                        ("stone0", TextureTransform::default()),
                        ("bricks0", TextureTransform::default()),
                    ],
                ),
            },
        }
    }
}

#[cfg(test)]
mod scene_state_tests {
    use super::*;

    #[test]
    fn hills_waves_defaults_follow_the_book_and_the_slides() {
        let state = HillsWavesState::default();
        assert_eq!(state.view.texture_transforms.object("land").scale, [5.0, 5.0]);
        assert_eq!(state.view.texture_transforms.object("box").scale, [2.0, 3.0]);
        assert_eq!(state.view.texture_transforms.material("water").translation_per_second, [0.1, 0.02]);
        assert!(state.view.texture_transforms.is_animated());
        assert_eq!(state.view.camera.radius, 50.0);
        let edited =
            apply_assignments(&state, &["texture_transforms.objects.land.scale=[8,8]".into(), "seed=3".into()])
                .expect("nested names are settable");
        assert_eq!(edited.view.texture_transforms.object("land").scale, [8.0, 8.0]);
        assert_eq!(edited.seed, 3);
    }

    #[test]
    fn shapes_grid_tiles_eight_times() {
        assert_eq!(ShapesState::default().view.texture_transforms.object("grid").scale, [8.0, 8.0]);
        assert!(!ShapesState::default().view.texture_transforms.is_animated());
    }
}
