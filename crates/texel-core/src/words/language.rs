//! The languages the lecture track is written in, and which one a browser's
//! `navigator.languages` (BCP-47 tags, most preferred first) asks for.

/// A language of the lecture track. English is the default and the fallback.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Language {
    #[default]
    En,
    Ko,
}

impl Language {
    /// Every language, in the order a language picker lists them.
    pub const ALL: [Language; 2] = [Language::En, Language::Ko];

    /// The ISO 639-1 code: "en", "ko".
    pub fn code(self) -> &'static str {
        match self {
            Language::En => "en",
            Language::Ko => "ko",
        }
    }

    /// The language's name in itself, for a language picker.
    pub fn native_name(self) -> &'static str {
        match self {
            Language::En => "English",
            Language::Ko => "한국어",
        }
    }

    /// The language of a BCP-47 tag such as "ko", "ko-KR" or "en-US"
    /// (case-insensitive, `_` accepted for `-`): only its primary subtag
    /// counts. `None` for a language the lecture is not written in.
    pub fn from_tag(tag: &str) -> Option<Language> {
        let primary = tag.trim().split(['-', '_']).next().unwrap_or_default();
        Language::ALL.into_iter().find(|language| primary.eq_ignore_ascii_case(language.code()))
    }

    /// The first of the user's preferred tags (most preferred first, as
    /// `navigator.languages` lists them) that names a language of the
    /// lecture; English when none does.
    pub fn from_preferences<S: AsRef<str>>(tags: &[S]) -> Language {
        tags.iter().find_map(|tag| Language::from_tag(tag.as_ref())).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tags_map_by_their_primary_subtag() {
        for tag in ["ko", "ko-KR", "KO_kr", " ko-Kore-KR "] {
            assert_eq!(Language::from_tag(tag), Some(Language::Ko), "{tag}");
        }
        for tag in ["en", "en-US", "EN-gb"] {
            assert_eq!(Language::from_tag(tag), Some(Language::En), "{tag}");
        }
        for tag in ["", "fr-FR", "de", "kok", "eng", "k", "-ko"] {
            assert_eq!(Language::from_tag(tag), None, "{tag}");
        }
    }

    #[test]
    fn preferences_pick_the_first_tag_that_maps() {
        assert_eq!(Language::from_preferences(&["fr-FR", "ko-KR", "en"]), Language::Ko);
        assert_eq!(Language::from_preferences(&["en-US", "ko"]), Language::En);
        assert_eq!(Language::from_preferences(&["de"]), Language::En);
        assert_eq!(Language::from_preferences::<&str>(&[]), Language::En);
        let owned = vec![String::from("ja-JP"), String::from("ko")];
        assert_eq!(Language::from_preferences(&owned), Language::Ko);
    }

    #[test]
    fn codes_names_serde_and_catalogues_agree() {
        for language in Language::ALL {
            assert_eq!(Language::from_tag(language.code()), Some(language));
            assert_eq!(language.catalogue().language, language.native_name());
            let json = serde_json::to_string(&language).expect("serialise");
            assert_eq!(json, format!("\"{}\"", language.code()));
            assert_eq!(serde_json::from_str::<Language>(&json).expect("deserialise"), language);
        }
        assert_eq!(Language::default(), Language::En);
    }
}
