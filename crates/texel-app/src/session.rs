//! What survives a reload: JSON in eframe's storage (local storage on the
//! web, a file natively). The link to what is on screen is the model's
//! (`texel_model::Model::link`).

use serde::{Deserialize, Serialize};
use serde_json::Value;
use texel_core::link::Link;
use texel_topics::registry;

/// The key of the saved form in eframe's storage.
pub const STORAGE_KEY: &str = "texel-lab";
/// Bumped when the saved form changes in a way older forms cannot be read as.
pub const SAVED_VERSION: u32 = 1;
/// Longest saved form read back (a scene's state is a few KB).
const MAX_SAVED_BYTES: usize = 1 << 20;

/// Everything a reload keeps besides egui's own memory (panel sizes, open sections).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    pub version: u32,
    pub scene: String,
    pub lesson: Option<String>,
    /// `en` or `ko`: the language the user chose (none: the browser's).
    pub language: Option<String>,
    /// The scene's whole state, as `texel state` prints it.
    pub state: Value,
    /// The animation clock.
    #[serde(default)]
    pub time: f32,
    /// The address the page showed when this was saved: a reload opens the
    /// same address and gets the saved state, another link wins.
    #[serde(default)]
    pub address: String,
    /// The exercise being done, and its work as `path=value` (what a link carries).
    #[serde(default)]
    pub exercise: Option<String>,
    #[serde(default)]
    pub work: Vec<String>,
    /// Whose work it is, the hints shown and whether the solution was (a
    /// reload must not clear what a link would carry).
    #[serde(default)]
    pub student: Option<String>,
    #[serde(default)]
    pub hints: u32,
    #[serde(default)]
    pub solution_shown: bool,
    /// The picture framed 4:3, as the book's 800 x 600 window.
    #[serde(default)]
    pub book_frame: bool,
}

/// Why a saved form was not used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SavedError {
    TooLarge(usize),
    Unreadable(String),
    OlderVersion(u32),
    UnknownScene(String),
}

impl std::fmt::Display for SavedError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooLarge(bytes) => write!(f, "{bytes} bytes"),
            Self::Unreadable(reason) => write!(f, "{reason}"),
            Self::OlderVersion(version) => write!(f, "version {version}"),
            Self::UnknownScene(scene) => write!(f, "scene `{scene}`"),
        }
    }
}

impl Saved {
    pub fn to_text(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// The saved form, if it is one this version reads; the scene must exist
    /// (its state is checked when the scene takes it).
    pub fn from_text(text: &str) -> Result<Self, SavedError> {
        if text.len() > MAX_SAVED_BYTES {
            return Err(SavedError::TooLarge(text.len()));
        }
        let value: Value = serde_json::from_str(text).map_err(|err| SavedError::Unreadable(err.to_string()))?;
        let version = value.get("version").and_then(Value::as_u64).unwrap_or(0) as u32;
        if version != SAVED_VERSION {
            return Err(SavedError::OlderVersion(version));
        }
        let saved: Saved = serde_json::from_value(value).map_err(|err| SavedError::Unreadable(err.to_string()))?;
        if registry::find(&saved.scene).is_err() {
            return Err(SavedError::UnknownScene(saved.scene));
        }
        Ok(saved)
    }
}

/// The scene and lesson a link's address names, for the history (back and forward step through these).
pub fn address_of(link: &Link) -> Link {
    Link { scene: link.scene.clone(), lesson: link.lesson.clone(), exercise: link.exercise.clone(), ..Link::default() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn saved(scene: &str) -> Saved {
        Saved {
            version: SAVED_VERSION,
            scene: scene.to_owned(),
            lesson: None,
            language: Some("ko".into()),
            state: serde_json::json!({}),
            time: 1.5,
            address: "#scene=crate".into(),
            exercise: Some("surface-maths".into()),
            work: vec!["attempt=3".into()],
            student: Some("2024-0001".into()),
            hints: 2,
            solution_shown: true,
            book_frame: false,
        }
    }

    #[test]
    fn saved_forms_round_trip_and_bad_ones_are_refused() {
        let form = saved("crate");
        assert_eq!(Saved::from_text(&form.to_text()), Ok(form));
        assert!(matches!(Saved::from_text("{not json"), Err(SavedError::Unreadable(_))));
        assert!(matches!(Saved::from_text(r#"{"version":0,"scene":"crate"}"#), Err(SavedError::OlderVersion(0))));
        assert!(matches!(Saved::from_text(&saved("teapot").to_text()), Err(SavedError::UnknownScene(_))));
        let huge = format!("\"{}\"", "x".repeat(MAX_SAVED_BYTES + 1));
        assert!(matches!(Saved::from_text(&huge), Err(SavedError::TooLarge(_))));
        let wrong_type = SAVED_VERSION.to_string();
        assert!(matches!(
            Saved::from_text(&format!(r#"{{"version":{wrong_type},"scene":3}}"#)),
            Err(SavedError::Unreadable(_))
        ));
    }
}
