//! The app's two catalogues (`texel_app::i18n::{EN, KO}`) and every topic's
//! words (`texel_topics::TOPICS`, each folder's `words.rs`): every key has
//! words in both languages, the templates agree on their `{n}` values, no
//! Korean sentence was left in English, and the panels draw in the language
//! set for their thread (egui_kittest, without a GPU).

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::i18n::{self, EN, KO, Language};
use texel_app::panels;
use texel_core::camera::OrbitCamera;

/// A catalogue's `(key, text)` pairs in declaration order, read from its
/// `Debug` output so that a field added to `UiText` or a topic's `Words`
/// is checked without being listed here.
fn fields(text: &dyn std::fmt::Debug) -> Vec<(String, String)> {
    let debug = format!("{text:#?}");
    let mut lines = debug.lines();
    assert!(lines.next().is_some_and(|line| line.ends_with(" {")), "{debug}");
    let mut fields = Vec::new();
    for line in lines {
        if line == "}" {
            break;
        }
        let line = line.trim().strip_suffix(',').unwrap_or_else(|| panic!("no comma: {line}"));
        let (key, value) = line.split_once(": ").unwrap_or_else(|| panic!("not a field: {line}"));
        assert!(key.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'), "key {key}");
        let value = value.strip_prefix('"').and_then(|v| v.strip_suffix('"')).unwrap_or_else(|| panic!("{line}"));
        fields.push((key.to_owned(), unescape(value)));
    }
    fields
}

/// Undoes `str`'s `Debug` escapes.
fn unescape(escaped: &str) -> String {
    let mut out = String::new();
    let mut chars = escaped.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('0') => out.push('\0'),
            Some('u') => {
                let code: String = chars.by_ref().skip(1).take_while(|c| *c != '}').collect();
                out.push(u32::from_str_radix(&code, 16).ok().and_then(char::from_u32).expect("a \\u{..} escape"));
            }
            Some(other) => out.push(other),
            None => panic!("a lone backslash in {escaped}"),
        }
    }
    out
}

fn is_hangul_syllable(c: char) -> bool {
    ('\u{AC00}'..='\u{D7A3}').contains(&c)
}

/// Prose, not an identifier or a formula: a space and at least one
/// lowercase English word (two or more ASCII letters, all lowercase).
fn is_prose(text: &str) -> bool {
    text.contains(' ')
        && text
            .split(|c: char| !c.is_ascii_alphabetic())
            .any(|word| word.len() >= 2 && word.chars().all(|c| c.is_ascii_lowercase()))
}

/// The app's catalogue and each topic's words: (what, English, Korean).
fn catalogues() -> Vec<(String, &'static dyn std::fmt::Debug, &'static dyn std::fmt::Debug)> {
    let mut all: Vec<(String, &'static dyn std::fmt::Debug, &'static dyn std::fmt::Debug)> =
        vec![("UiText".to_owned(), &EN, &KO)];
    for topic in texel_topics::TOPICS {
        all.push((format!("{}'s words", topic.id()), topic.words(Language::En).all, topic.words(Language::Ko).all));
    }
    all
}

#[test]
fn every_topic_has_words_in_both_languages() {
    for (what, en, ko) in catalogues().into_iter().skip(1) {
        let en = fields(en);
        let ko = fields(ko);
        assert!(en.len() >= 2, "{what}: a title and a summary at least");
        assert_eq!(en.iter().map(|(k, _)| k).collect::<Vec<_>>(), ko.iter().map(|(k, _)| k).collect::<Vec<_>>());
        for (language, fields) in [("EN", &en), ("KO", &ko)] {
            for (key, text) in fields {
                assert!(!text.trim().is_empty(), "{what}: {language}.{key} is empty");
            }
        }
    }
}

#[test]
fn every_key_has_words_in_both_languages() {
    let en = fields(&EN);
    let ko = fields(&KO);
    assert!(en.len() >= 90, "only {} keys read from the Debug output", en.len());
    let en_keys: Vec<&str> = en.iter().map(|(key, _)| key.as_str()).collect();
    let ko_keys: Vec<&str> = ko.iter().map(|(key, _)| key.as_str()).collect();
    assert_eq!(en_keys, ko_keys);
    let mut unique = en_keys.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), en_keys.len(), "a key appears twice");
    for (language, fields) in [("EN", &en), ("KO", &ko)] {
        for (key, text) in fields {
            assert!(!text.trim().is_empty(), "{language}.{key} is empty");
        }
    }
    // The reader above reads the real strings back.
    assert!(en.contains(&("camera_reset".to_owned(), EN.camera_reset.to_owned())));
    let normal = fields(&texel_topics::ch19::normal_map::words::KO);
    assert!(normal.contains(&(
        "normal_convention".to_owned(),
        texel_topics::ch19::normal_map::words::KO.normal_convention.to_owned()
    )));
}

#[test]
fn korean_templates_take_the_same_values_as_the_english_ones() {
    let pairs: Vec<((String, String), (String, String))> =
        catalogues().into_iter().flat_map(|(_, en, ko)| fields(en).into_iter().zip(fields(ko))).collect();
    for ((key, en), (_, ko)) in &pairs {
        let mut en_values = i18n::placeholders(en);
        let mut ko_values = i18n::placeholders(ko);
        en_values.sort_unstable();
        ko_values.sort_unstable();
        assert_eq!(en_values, ko_values, "{key}: EN {en:?} and KO {ko:?} take different values");
        // Each value is used, numbered from 0 without gaps.
        en_values.dedup();
        assert_eq!(en_values, (0..en_values.len()).collect::<Vec<_>>(), "{key}: {en:?}");
    }
}

#[test]
fn no_korean_sentence_is_left_in_english() {
    for (key, ko) in catalogues().into_iter().flat_map(|(_, _, ko)| fields(ko)) {
        if ko.chars().count() > 20 && is_prose(&ko) {
            assert!(ko.chars().any(is_hangul_syllable), "KO.{key} reads as English: {ko:?}");
        }
    }
    // The rule catches what it should, and lets identifiers and formulas through.
    assert!(is_prose("Reset to the book's values"));
    assert!(!is_prose("D3D12_FILTER_ANISOTROPIC"));
    assert!(!is_prose("T, B, N"));
}

#[test]
fn fill_puts_the_values_into_either_languages_template() {
    assert_eq!(
        i18n::fill(EN.msg_scene_start_failed, &[&"Shapes", &"no adapter"]),
        "the Shapes scene could not start: no adapter"
    );
    assert_eq!(i18n::fill(KO.transform_tex_header, &[&"water"]), "water의 gTexTransform (물체별)");
    assert_eq!(i18n::fill("{1}, {0}, {2}", &[&1, &2.5]), "2.5, 1, {2}");
}

/// A harness that draws tofu for Hangul: these tests are about the words;
/// that the shipped Korean font draws every one of them is tests/korean_font.rs's.
fn harness<State>(state: State, app: impl FnMut(&mut egui::Ui, &mut State) + 'static) -> Harness<'static, State> {
    Harness::builder().allow_missing_glyphs().build_ui_state(app, state)
}

fn camera_harness() -> Harness<'static, OrbitCamera> {
    let default = OrbitCamera::default();
    harness(default, move |ui, camera: &mut OrbitCamera| panels::camera::ui(ui, camera, &default))
}

#[test]
fn the_camera_panel_speaks_the_threads_language() {
    assert_eq!(i18n::language(), Language::En, "English by default");
    i18n::set_language(Language::Ko);
    let mut harness = camera_harness();
    harness.run();
    harness.get_by_label("카메라 초기화");
    harness.get_by_label(KO.camera_help);
    assert!(harness.query_by_label(EN.camera_reset).is_none(), "no English left");
    drop(harness);

    i18n::set_language(Language::En);
    let mut harness = camera_harness();
    harness.run();
    harness.get_by_label("Reset camera");
    assert!(harness.query_by_label(KO.camera_reset).is_none());
}

/// Switching the language takes effect on the next frame, without a new harness.
#[test]
fn the_sampler_and_normal_map_panels_switch_language_between_frames() {
    use texel_core::sampler_plan::BackendSupport;
    use texel_topics::ch19::normal_map::NormalMapOptions;
    let support = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
    let mut harness = harness(
        (texel_core::state::book_default_sampler(), NormalMapOptions::default()),
        move |ui, (desc, options): &mut (texel_core::d3d12_sampler::SamplerDesc, NormalMapOptions)| {
            panels::sampler::ui(ui, desc, support);
            texel_topics::ch19::normal_map::panel::ui(ui, options);
        },
    );
    harness.run();
    harness.get_by_label(EN.sampler_plain_webgpu);
    use texel_topics::ch19::normal_map::words::{EN as NORMAL_EN, KO as NORMAL_KO};
    harness.get_by_label(NORMAL_EN.normal_with);
    i18n::set_language(Language::Ko);
    harness.run();
    harness.get_by_label(KO.sampler_plain_webgpu);
    harness.get_by_label(NORMAL_KO.normal_view_world);
    harness.get_by_label(NORMAL_KO.normal_without).click();
    harness.run();
    assert!(!harness.state().1.enabled);
    harness.get_by_label(NORMAL_KO.normal_without_note);
    assert!(harness.query_by_label(NORMAL_EN.normal_with).is_none());
    i18n::set_language(Language::En);
}
