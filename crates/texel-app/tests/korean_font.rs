//! The Korean font subset (`assets/fonts/TexelHangul.ttf`, "Texel Hangul",
//! made from NanumGothic by `cargo xtask korean-font`) draws every Hangul
//! syllable of KS X 1001 and every character of the Korean catalogues, is
//! renamed as the OFL requires, and texel-app's font setup puts it last in
//! both families. Its UI cut (`TexelHangul-UI.ttf`, what a Korean first
//! frame has before Ubuntu-Light arrives) draws every Korean string on its
//! own, Latin included. The English text is drawn by the web build's fonts alone
//! (no Korean font: an English visit never fetches it). When a check fails
//! it names the missing characters: re-run `cargo xtask korean-font` after
//! a Korean catalogue changes.

use skrifa::instance::{LocationRef, Size};
use skrifa::string::StringId;
use skrifa::{FontRef, GlyphId, MetadataProvider};
use texel_app::fonts;
use texel_core::words::language::Language;

const FONT_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/fonts/");

/// The 2,350 syllables of KS X 1001 (EUC-KR rows 0xB0..=0xC8), one line,
/// written by `crates/xtask/korean_font_subset.py`.
const KS_X_1001_HANGUL: &str = include_str!("data/ks_x_1001_hangul.txt");

/// The Korean catalogue sources the subset is made from
/// (`crates/xtask/korean_catalogues.txt`, which `cargo xtask korean-font`
/// reads), relative to the workspace; every topic's `words.rs` besides
/// ([`topic_word_sources`]).
const CATALOGUE_LIST: &str = include_str!("../../xtask/korean_catalogues.txt");

/// The paths of the list the font subset is made from (`cargo xtask korean-font`).
fn catalogue_sources() -> Vec<&'static str> {
    CATALOGUE_LIST.lines().map(str::trim).filter(|line| !line.is_empty() && !line.starts_with('#')).collect()
}

/// A font file of `assets/fonts/`, by name.
struct Font {
    file: &'static str,
    bytes: Vec<u8>,
}

fn font(file: &'static str) -> Font {
    let path = format!("{FONT_DIR}{file}");
    let bytes = std::fs::read(&path).unwrap_or_else(|err| panic!("{path}: {err} (run `cargo xtask assets`)"));
    FontRef::new(&bytes).unwrap_or_else(|err| panic!("{path} is not a font skrifa reads: {err}"));
    Font { file, bytes }
}

fn korean() -> Font {
    font(fonts::KOREAN_FONT.1)
}

/// The proportional family's fonts in their order, Korean last (the
/// monospace family has the same fonts and Hack first, so a character
/// drawn here is drawn there too).
fn proportional_chain() -> Vec<Font> {
    let mut fonts = english_chain();
    fonts.push(korean());
    fonts
}

/// The web build's proportional family while English is shown: Ubuntu-Light
/// and egui-icons, the files in `assets/fonts/` (the Korean font is fetched
/// only for Korean).
fn english_chain() -> Vec<Font> {
    vec![font("Ubuntu-Light.ttf"), font("egui-icons.ttf")]
}

/// Whether `font` has a real glyph for `c`: mapped, not `.notdef`, and,
/// unless `c` is white space, with an outline.
fn draws(font: &Font, c: char) -> bool {
    let font = FontRef::new(&font.bytes).expect("checked in font()");
    let Some(glyph) = font.charmap().map(c).filter(|g| *g != GlyphId::NOTDEF) else { return false };
    if c.is_whitespace() || matches!(c, '\u{3164}' | '\u{115F}' | '\u{1160}') {
        return true; // blank by design (spaces, the Hangul fillers)
    }
    let metrics = font.glyph_metrics(Size::unscaled(), LocationRef::default());
    metrics.bounds(glyph).is_some_and(|b| b.x_max > b.x_min && b.y_max > b.y_min)
}

/// The distinct characters of `text` (controls aside: no font draws a
/// newline) that none of `fonts` draws, in order.
fn missing(text: &str, fonts: &[Font]) -> Vec<char> {
    let mut chars: Vec<char> = text.chars().filter(|c| !c.is_control()).collect();
    chars.sort_unstable();
    chars.dedup();
    chars.retain(|&c| !fonts.iter().any(|f| draws(f, c)));
    chars
}

/// Fails, naming each missing character, unless `fonts` draw all of `text`.
fn assert_drawn(what: &str, text: &str, fonts: &[Font]) {
    let missing = missing(text, fonts);
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().map(|c| format!("{c} U+{:04X}", u32::from(*c))).collect();
        let files: Vec<&str> = fonts.iter().map(|f| f.file).collect();
        let hint = if files.contains(&fonts::KOREAN_FONT.1) {
            "Hangul, or a sign NanumGothic has: re-run `cargo xtask korean-font`; a sign NanumGothic \
             lacks too (the subset script lists those as \"not in the font\"): change the text or add a font"
        } else {
            "English is shown without the Korean font (only a Korean visit fetches it): use a character \
             these fonts have, or drop the sign and keep the word"
        };
        panic!(
            "{what}: {} characters have no glyph in {}: {}\n{hint}",
            missing.len(),
            files.join(", "),
            shown.join(", ")
        );
    }
}

/// Everything `language`'s catalogues say, as one string (the lecture
/// catalogue's `{:?}` includes its book, sampler, inspector and DDS texts;
/// each topic's words, its lessons' words and their presenter notes follow).
fn catalogue_strings(language: Language) -> String {
    let topics: String = texel_topics::TOPICS
        .iter()
        .map(|t| format!("{:?}{:?}{:?}", t.words(language).all, t.lesson_words(language), t.lesson_notes(language)))
        .collect();
    format!("{:?}{:?}{topics}", texel_app::i18n::text_of(language), language.catalogue())
}

fn korean_strings() -> String {
    catalogue_strings(Language::Ko)
}

fn english_strings() -> String {
    catalogue_strings(Language::En)
}

fn ks_x_1001_hangul() -> Vec<char> {
    KS_X_1001_HANGUL.trim_end_matches('\n').chars().collect()
}

#[test]
fn the_ks_x_1001_list_is_the_2350_syllables() {
    let syllables = ks_x_1001_hangul();
    assert_eq!(syllables.len(), 2350);
    assert!(syllables.windows(2).all(|w| w[0] < w[1]), "in Unicode order, no repeats");
    assert!(syllables.iter().all(|c| ('가'..='힣').contains(c)), "only Hangul syllables");
    assert_eq!((syllables[0], syllables[2349]), ('가', '힝'));
    // Famously not in KS X 1001 (so not in the subset, unless a catalogue uses them).
    assert!(!syllables.contains(&'똠') && !syllables.contains(&'뷁'));
}

#[test]
fn every_ks_x_1001_syllable_has_a_glyph() {
    let syllables: String = ks_x_1001_hangul().into_iter().collect();
    assert_drawn("KS X 1001 Hangul", &syllables, &[korean()]);
    let jamo: String = ('\u{3131}'..='\u{318E}').collect();
    assert_drawn("Hangul Compatibility Jamo", &jamo, &[korean()]);
}

#[test]
fn the_check_names_what_is_missing() {
    let fonts = proportional_chain();
    assert_eq!(missing("가나다 abc\n→θ", &fonts), Vec::<char>::new());
    assert_eq!(missing("똠가뷁", &fonts), vec!['똠', '뷁']);
    let failure = std::panic::catch_unwind(|| assert_drawn("a test", "가똠", &proportional_chain()))
        .expect_err("똠 is not in the subset");
    let message = failure.downcast_ref::<String>().expect("a formatted message");
    assert!(message.contains("똠 U+B620"), "{message}");
}

#[test]
fn the_korean_catalogues_have_glyphs() {
    assert_drawn("the Korean catalogues", &korean_strings(), &proportional_chain());
}

/// A Korean first frame on the web: the UI cut, egui-icons and the built-in
/// "한국어" only (Ubuntu-Light and the full subset come after it).
fn korean_first_frame_chain() -> Vec<Font> {
    let mut chain: Vec<Font> = fonts::KOREAN_FIRST_FONTS.iter().map(|(_, file)| font(file)).collect();
    chain.push(font("TexelHangul-Name.ttf"));
    chain
}

#[test]
fn a_korean_first_frame_draws_every_korean_string_before_ubuntu_arrives() {
    let chain = korean_first_frame_chain();
    assert_eq!(chain[1].file, fonts::KOREAN_UI_FONT.1);
    assert_drawn("the Korean catalogues, first frame", &korean_strings(), &chain);
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../");
    for source in catalogue_sources() {
        let Ok(text) = std::fs::read_to_string(format!("{root}{source}")) else { continue };
        assert_drawn(source, &text, &chain);
    }
    // It is a cut, not the whole subset: the syllables no catalogue uses are left to the full one.
    let ks: String = ks_x_1001_hangul().into_iter().collect();
    let left = missing(&ks, &chain);
    assert!(left.len() > 1500, "the UI cut has {} of the 2,350 syllables", 2350 - left.len());
    assert!(missing(&ks, &proportional_chain()).is_empty());
}

/// An English visit has Ubuntu-Light and egui-icons only (Hack is the
/// monospace family's first font, not a fallback of the proportional one).
#[test]
fn the_english_catalogues_have_glyphs_without_the_korean_font() {
    let fonts = english_chain();
    assert_drawn("the English catalogues", &english_strings(), &fonts);
    // The check has teeth: Ubuntu-Light has no arrows (the Korean font does).
    assert_eq!(missing("Play → ▶", &fonts), vec!['→', '▶']);
}

/// OFL section 3: a Modified Version (the subset is one) may not use the
/// Reserved Font Names (Nanum, Naver Nanum, NanumGothic, ...). Only the
/// copyright, trademark, description and licence records may name the
/// original.
#[test]
fn the_subsets_are_renamed() {
    for subset in [korean(), font(fonts::KOREAN_UI_FONT.1), font("TexelHangul-Name.ttf")] {
        assert_renamed(&subset);
    }
    assert_eq!(fonts::KOREAN_FONT, ("TexelHangul", "TexelHangul.ttf"));
    let path = format!("{FONT_DIR}TexelHangul-OFL.txt");
    let licence = std::fs::read_to_string(&path).unwrap_or_else(|err| panic!("{path}: {err}"));
    assert!(licence.contains("Modified Version") && licence.contains("SIL OPEN FONT LICENSE"), "{path}");
    assert!(licence.contains(fonts::KOREAN_UI_FONT.1), "the licence names the UI cut too");
}

fn assert_renamed(subset: &Font) {
    let font = FontRef::new(&subset.bytes).expect("checked in font()");
    let strings =
        |id: u16| -> Vec<String> { font.localized_strings(StringId::new(id)).map(|s| s.to_string()).collect() };
    for (id, expected) in
        [(1, "Texel Hangul"), (4, "Texel Hangul Regular"), (6, "TexelHangul-Regular"), (16, "Texel Hangul")]
    {
        let found = strings(id);
        assert!(!found.is_empty() && found.iter().all(|s| s == expected), "name ID {id}: {found:?}, not {expected:?}");
    }
    assert!(strings(3).iter().all(|s| s.starts_with("Texel Hangul")), "unique ID: {:?}", strings(3));
    assert!(strings(10).iter().any(|s| s.contains("subset of NanumGothic")), "description: {:?}", strings(10));
    assert!(strings(13).iter().any(|s| !s.is_empty()), "the licence record is kept");
    let attribution = [0, 7, 10, 13, 14];
    let left: Vec<(u16, String)> = (0..=255u16)
        .filter(|id| !attribution.contains(id))
        .flat_map(|id| strings(id).into_iter().map(move |s| (id, s)))
        .filter(|(_, s)| s.to_lowercase().contains("nanum") || s.contains("나눔"))
        .collect();
    assert!(left.is_empty(), "{}: Reserved Font Names left in the name table: {left:?}", subset.file);
}

/// Every topic's `words.rs` (each has its Korean words and its lessons'), relative to the workspace.
fn topic_word_sources() -> Vec<String> {
    texel_topics::TOPICS.iter().map(|t| format!("crates/texel-topics/src/{}/words.rs", t.folder())).collect()
}

/// Every character of the Korean catalogue sources, comments included
/// (the subset is made from the same files, so this also covers a
/// catalogue not yet reachable from `korean_strings`): it fails when a
/// catalogue gained a character and the font was not remade.
#[test]
fn catalogue_sources_are_drawn() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../");
    let fonts = proportional_chain();
    let topics = topic_word_sources();
    for source in catalogue_sources().into_iter().chain(topics.iter().map(String::as_str)) {
        let text = std::fs::read_to_string(format!("{root}{source}"))
            .unwrap_or_else(|err| panic!("{source}, a Korean catalogue the font subset is made from: {err}"));
        assert_drawn(source, &text, &fonts);
    }
}

#[test]
fn the_korean_font_is_the_last_fallback_of_both_families() {
    use egui::FontFamily;
    let name = fonts::KOREAN_FONT.0.to_owned();
    let english = fonts::native_definitions(false);
    assert!(!english.font_data.contains_key(&name), "English needs no Korean font");
    let with_ko = fonts::native_definitions(true);
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let mut expected = english.families[&family].clone();
        expected.push(name.clone());
        assert_eq!(with_ko.families[&family], expected, "{family:?}: egui's fonts, then Korean");
    }
    // The web build's way (fetched bytes): once Ubuntu-Light is here, the Hangul fonts come last.
    let fetched = |file: &'static str| font(file).bytes;
    let web = fonts::definitions_from(vec![
        ("Ubuntu-Light".to_owned(), fetched("Ubuntu-Light.ttf")),
        ("Hack".to_owned(), fetched("Hack-Regular.ttf")),
        (name.clone(), korean().bytes),
    ]);
    let names = fonts::LANGUAGE_NAME_FONT.0.to_owned();
    assert_eq!(web.families[&FontFamily::Monospace], ["Hack", "Ubuntu-Light", &names, &name]);
    assert_eq!(web.families[&FontFamily::Proportional], ["Ubuntu-Light", &names, &name]);
}

#[test]
fn an_english_page_can_draw_the_word_for_korean() {
    // The language picker shows each language in itself; the built-in name font covers "한국어".
    let mut chain = english_chain();
    chain.push(font("TexelHangul-Name.ttf"));
    let names: String = Language::ALL.iter().map(|l| l.native_name()).collect();
    let missing = missing(&names, &chain);
    assert!(missing.is_empty(), "the language picker cannot draw {missing:?} without the Hangul font");
    assert_eq!(
        fonts::LANGUAGE_NAME_FONT.1.len(),
        std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/fonts/TexelHangul-Name.ttf"))
            .map(|b| b.len())
            .unwrap_or(0)
    );
}
