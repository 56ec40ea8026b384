//! The app's own words (the side panels, the file opener, the shell's
//! sections and messages), one catalogue per language: [`EN`] and [`KO`],
//! both a [`UiText`]. The lecture track's words are texel-core's
//! `lecture::catalogue`. D3D12, DXGI, HLSL, WGSL and wgpu identifiers,
//! code and numbers stay as they are in every language.
//!
//! The language is per thread: tests run in parallel threads and
//! egui_kittest draws on the test's own thread, so one test's language
//! never leaks into another's.

pub mod en;
pub mod ko;
pub mod ui_text;

pub use en::EN;
pub use ko::KO;
pub use ui_text::UiText;

use std::cell::Cell;

/// The languages the app speaks: texel-core's, so the lecture track and the
/// app's panels always switch together.
pub use texel_core::words::language::Language;

thread_local! {
    static LANGUAGE: Cell<Language> = Cell::new(Language::default());
}

/// Switches this thread's UI language (the next frame draws in it).
pub fn set_language(language: Language) {
    LANGUAGE.with(|cell| cell.set(language));
}

/// This thread's UI language (English unless set).
pub fn language() -> Language {
    LANGUAGE.with(Cell::get)
}

/// The current language's app words.
pub fn ui() -> &'static UiText {
    text_of(language())
}

/// The lecture track's words in the current language.
pub fn lecture() -> &'static texel_core::lecture::catalogue::Catalogue {
    language().catalogue()
}

/// The language the user's system or browser prefers (`navigator.languages`
/// on the web; `LC_ALL`, `LC_MESSAGES` or `LANG` natively), English when it
/// is neither of ours.
pub fn preferred_language() -> Language {
    #[cfg(target_arch = "wasm32")]
    let tags = preferred_languages();
    #[cfg(not(target_arch = "wasm32"))]
    let tags: Vec<String> = ["LC_ALL", "LC_MESSAGES", "LANG"]
        .iter()
        .filter_map(|name| std::env::var(name).ok())
        .filter(|value| !value.is_empty() && value != "C" && value != "POSIX")
        .take(1)
        .collect();
    Language::from_preferences(&tags)
}

/// `navigator.languages`, most preferred first.
#[cfg(target_arch = "wasm32")]
pub fn preferred_languages() -> Vec<String> {
    web_sys::window()
        .map(|w| w.navigator().languages().iter().filter_map(|tag| tag.as_string()).collect())
        .unwrap_or_default()
}

/// One language's app words.
pub fn text_of(language: Language) -> &'static UiText {
    match language {
        Language::En => &EN,
        Language::Ko => &KO,
    }
}

/// `template` with each `{n}` replaced by `args[n]`: the core's one
/// implementation, shared with the lecture catalogues.
pub use texel_core::words::template::fill;

/// The placeholders `{n}` of a template, in order of appearance.
pub fn placeholders(template: &str) -> Vec<usize> {
    let mut found = Vec::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        if digits > 0
            && after[digits..].starts_with('}')
            && let Ok(index) = after[..digits].parse()
        {
            found.push(index);
        }
        rest = after;
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_replaces_numbered_placeholders_in_any_order() {
        assert_eq!(
            fill("the {0} scene could not start: {1}", &[&"Shapes", &"no adapter"]),
            "the Shapes scene could not start: no adapter"
        );
        assert_eq!(fill("{1} / {0} / {1}", &[&1, &2.5]), "2.5 / 1 / 2.5");
        assert_eq!(fill("{0}의 gTexTransform", &[&"water"]), "water의 gTexTransform");
    }

    #[test]
    fn fill_leaves_other_braces_and_missing_arguments_alone() {
        assert_eq!(fill("struct V { float3 p; } {0}", &[&7]), "struct V { float3 p; } 7");
        assert_eq!(fill("{2} and {} and {x} and {", &[&0]), "{2} and {} and {x} and {");
        assert_eq!(fill("no placeholders", &[]), "no placeholders");
        assert_eq!(fill("{{0}}", &[&"a"]), "{a}");
    }

    #[test]
    fn placeholders_are_listed_in_order() {
        assert_eq!(placeholders("({0}, {1}) -> texel ({2}, {3})"), vec![0, 1, 2, 3]);
        assert_eq!(placeholders("{1} {0} { } {x}"), vec![1, 0]);
        assert!(placeholders("plain").is_empty());
    }

    #[test]
    fn the_language_is_per_thread_and_english_by_default() {
        assert_eq!(language(), Language::En);
        set_language(Language::Ko);
        assert_eq!(ui().camera_reset, KO.camera_reset);
        std::thread::spawn(|| assert_eq!(language(), Language::En)).join().expect("thread");
        set_language(Language::En);
        assert_eq!(ui().camera_reset, EN.camera_reset);
    }
}
