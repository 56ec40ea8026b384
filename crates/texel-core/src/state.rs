//! Scene state: plain serde data. The app edits it, the CLI sets it with
//! `--set path=value` or a JSON file, and links will carry it.

use crate::camera::OrbitCamera;
use crate::d3d12_sampler::{SamplerDesc, StaticSamplerPreset};
use crate::lighting::{AMBIENT_LIGHT, Material};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// What every lit, textured scene lets the user change: the camera (with
/// its lens), the sampler, the lights, each material and its texture's mip
/// levels, the texture transforms and the colour space. Flattened into each
/// scene's state, so its fields sit at the top level (`camera.radius`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LitView {
    pub camera: OrbitCamera,
    /// The full `D3D12_SAMPLER_DESC`; the book's scenes start with s4 anisotropicWrap.
    pub sampler: SamplerDesc,
    /// Directional light strengths (grey), key / fill / back.
    pub light_strengths: [f32; 3],
    /// `gAmbientLight`.
    pub ambient_light: [f32; 4],
    /// Each material's constants (`DiffuseAlbedo`, `FresnelR0`, `Roughness`), by name.
    pub materials: BTreeMap<String, Material>,
    /// Each material's diffuse texture: its full mip chain, or one level as
    /// the book's bricks, stone and tile files have. A name not listed has the full chain.
    pub mip_levels: BTreeMap<String, MipLevels>,
    /// As the book (UNORM textures and back buffer) or sRGB-correct.
    pub colour_space: ColourSpace,
    /// The left half as the book, the right half sRGB-correct.
    pub split_view: bool,
    /// The objects' gTexTransform and the materials' gMatTransform.
    pub texture_transforms: TextureTransforms,
}

impl Default for LitView {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            sampler: book_default_sampler(),
            light_strengths: [0.5; 3],
            ambient_light: AMBIENT_LIGHT,
            materials: BTreeMap::new(),
            mip_levels: BTreeMap::new(),
            colour_space: ColourSpace::Book,
            split_view: false,
            texture_transforms: TextureTransforms::default(),
        }
    }
}

impl LitView {
    /// Material `name`'s constants (the Crate's `woodCrate` values for a name the state lacks).
    pub fn material(&self, name: &str) -> Material {
        self.materials.get(name).copied().unwrap_or_default()
    }

    pub fn mip_levels(&self, name: &str) -> MipLevels {
        self.mip_levels.get(name).copied().unwrap_or_default()
    }

    /// Values a link or a panel may have pushed out of range, back in.
    pub fn sanitize(&mut self) {
        self.camera.clamp();
        let finite = |v: &mut f32, max: f32| *v = if v.is_finite() { v.clamp(0.0, max) } else { 0.0 };
        self.light_strengths.iter_mut().for_each(|s| finite(s, 10.0));
        self.ambient_light.iter_mut().for_each(|s| finite(s, 10.0));
        for material in self.materials.values_mut() {
            material.diffuse_albedo.iter_mut().for_each(|s| finite(s, 1.0));
            material.fresnel_r0.iter_mut().for_each(|s| finite(s, 1.0));
            finite(&mut material.roughness, 1.0);
        }
    }
}

/// How a lit scene treats colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColourSpace {
    /// The book: textures and back buffer are `R8G8B8A8_UNORM`, so the
    /// shader lights the stored (gamma-encoded) bytes and the screen shows
    /// its result as is.
    #[default]
    Book,
    /// `_SRGB` textures and back buffer: the hardware decodes texels to
    /// linear light, the shader lights in linear, the output is encoded back.
    SrgbCorrect,
}

impl ColourSpace {
    pub const ALL: [ColourSpace; 2] = [ColourSpace::Book, ColourSpace::SrgbCorrect];

    /// Whether colour textures and the target are `_SRGB` formats.
    pub fn is_srgb(self) -> bool {
        self == ColourSpace::SrgbCorrect
    }

    /// The DXGI format of colour textures and the back buffer.
    pub fn dxgi_format(self) -> &'static str {
        match self {
            ColourSpace::Book => "DXGI_FORMAT_R8G8B8A8_UNORM",
            ColourSpace::SrgbCorrect => "DXGI_FORMAT_R8G8B8A8_UNORM_SRGB",
        }
    }
}

/// A texture's mip levels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MipLevels {
    /// The whole chain down to 1 x 1, filtered in linear light (sRGB) or on the bytes (UNORM).
    #[default]
    Full,
    /// Level 0 only, as the book's bricks, stone and tile DDS files are.
    One,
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

/// The `path=value` assignments that turn `base` into `current` (what a
/// link carries: only what differs from the scene's defaults). Objects are
/// compared field by field; an array or value that differs is written whole;
/// a field `base` lacks is written with its parent object. Applying the
/// result to `base` with [`assign`] gives `current` back.
pub fn diff_assignments(base: &Value, current: &Value) -> Vec<String> {
    let mut out = Vec::new();
    diff_into(base, current, "", &mut out);
    out
}

fn diff_into(base: &Value, current: &Value, path: &str, out: &mut Vec<String>) {
    if base == current {
        return;
    }
    match (base, current) {
        // The same f32 written from an f64 (a typed state) and from text (a lesson's assignment).
        (Value::Number(a), Value::Number(b)) if a.as_f64().map(|x| x as f32) == b.as_f64().map(|x| x as f32) => {}
        (Value::Object(base_map), Value::Object(current_map))
            if !path.is_empty() || current_map.keys().all(|key| base_map.contains_key(key)) =>
        {
            if current_map.keys().any(|key| !base_map.contains_key(key)) {
                out.push(format!("{path}={}", assigned_value(current)));
                return;
            }
            for (key, value) in current_map {
                let child = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
                diff_into(&base_map[key], value, &child, out);
            }
        }
        _ if path.is_empty() => {}
        _ => out.push(format!("{path}={}", assigned_value(current))),
    }
}

/// A value as [`set_path`] reads it back: a string bare where it would not
/// read as JSON (`sampler.filter=MIN_MAG_MIP_POINT`), everything else as JSON.
fn assigned_value(value: &Value) -> String {
    match value {
        Value::String(text) if serde_json::from_str::<Value>(text).is_err() && text.trim() == text => text.clone(),
        other => compact_json(other),
    }
}

/// JSON with numbers that are exact `f32`s written as the shortest `f32`
/// (0.3, not 0.30000001192092896), so links stay readable and read back the same.
pub fn compact_json(value: &Value) -> String {
    match value {
        Value::Number(number) => match number.as_f64() {
            Some(x) if !number.is_i64() && !number.is_u64() && f64::from(x as f32) == x => {
                let short = x as f32;
                if short != 0.0 && !(1e-5..1e7).contains(&short.abs()) {
                    format!("{short:e}")
                } else {
                    format!("{short}")
                }
            }
            _ => number.to_string(),
        },
        Value::String(text) => serde_json::to_string(text).unwrap_or_default(),
        Value::Array(items) => format!("[{}]", items.iter().map(compact_json).collect::<Vec<_>>().join(",")),
        Value::Object(map) => format!(
            "{{{}}}",
            map.iter()
                .map(|(key, value)| format!(
                    "{}:{}",
                    serde_json::to_string(key).unwrap_or_default(),
                    compact_json(value)
                ))
                .collect::<Vec<_>>()
                .join(",")
        ),
        other => other.to_string(),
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
pub fn apply_assignments<T, S>(state: &T, assignments: &[S]) -> Result<T, StateError>
where
    T: Serialize + for<'de> Deserialize<'de>,
    S: AsRef<str>,
{
    let mut json = serde_json::to_value(state)?;
    for assignment in assignments {
        let (path, raw) = assign(&mut json, assignment.as_ref())?;
        if let Err(err) = serde_json::from_value::<T>(json.clone()) {
            return Err(StateError::BadValue { path: path.to_owned(), value: raw.to_owned(), reason: err.to_string() });
        }
    }
    Ok(serde_json::from_value(json)?)
}

/// One `path=value` assignment (a link's `set=`, the CLI's `--set`, a golden
/// state) on a JSON state, with [`set_path`]'s rules. Returns the path and
/// the value as written.
pub fn assign<'a>(state: &mut Value, assignment: &'a str) -> Result<(&'a str, &'a str), StateError> {
    let (path, raw) = assignment.split_once('=').ok_or_else(|| StateError::NotAnAssignment(assignment.to_owned()))?;
    let (path, raw) = (path.trim(), raw.trim());
    set_path(state, path, raw)?;
    Ok((path, raw))
}

/// Texture transforms of a scene, by name: each object's `gTexTransform`
/// and each material's `gMatTransform`. A name a scene does not know is
/// ignored; one it knows but the state lacks is the identity.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TextureTransforms {
    pub objects: BTreeMap<String, crate::texture_transform::TextureTransform>,
    pub materials: BTreeMap<String, crate::texture_transform::TextureTransform>,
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

/// Materials by name, from (name, constants) pairs.
pub fn materials(list: &[(&str, Material)]) -> BTreeMap<String, Material> {
    list.iter().map(|(name, m)| ((*name).to_owned(), *m)).collect()
}

/// Transforms from (object, tiling) and (material, transform) pairs.
pub fn transforms(
    objects: &[(&str, [f32; 2])],
    materials: &[(&str, crate::texture_transform::TextureTransform)],
) -> TextureTransforms {
    use crate::texture_transform::TextureTransform;
    TextureTransforms {
        objects: objects.iter().map(|(name, [u, v])| ((*name).to_owned(), TextureTransform::tiling(*u, *v))).collect(),
        materials: materials.iter().map(|(name, t)| ((*name).to_owned(), *t)).collect(),
    }
}
