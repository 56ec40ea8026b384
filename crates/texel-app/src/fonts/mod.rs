//! UI fonts. Natively egui's built-in fonts are used. The web build leaves
//! them out of the wasm (they would add ~0.7 MB to every first visit) and
//! fetches the same fonts from `assets/fonts/` instead; `cargo xtask assets`
//! copies them there from egui's font crate and drops Ubuntu-Light's and
//! Hack's hinting programs (half their size; egui hints automatically
//! without them; `crates/xtask/ui_fonts_unhinted.py`).
//!
//! Korean needs one more font, "Texel Hangul": a Hangul subset of
//! NanumGothic (SIL OFL 1.1), renamed as the OFL requires of a modified font
//! (`cargo xtask korean-font` makes it, with its licence
//! `assets/fonts/TexelHangul-OFL.txt`). It is the last fallback of both
//! families, so Latin still comes from Ubuntu-Light and Hack. The web build
//! fetches it only when Korean is shown (an English visit never does), in
//! two parts: `TexelHangul-UI.ttf` (what the Korean UI shows, ASCII
//! included) before a Korean first frame, which then draws its Latin too
//! until Ubuntu-Light arrives just after; the full subset (the 2,350 KS X
//! 1001 syllables, for text a user brings) after it. Natively the full
//! subset is built in.

#[cfg(target_arch = "wasm32")]
pub mod fetch;

use egui::{FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

/// Font files the web build fetches before an English first frame, with the
/// name egui knows them by.
pub const WEB_FONTS: [(&str, &str); 2] = [("Ubuntu-Light", "Ubuntu-Light.ttf"), ("egui-icons", "egui-icons.ttf")];

/// The Latin font, which a Korean first visit fetches after its first frame.
pub const LATIN_FONT: (&str, &str) = WEB_FONTS[0];

/// What the Korean UI shows, ASCII included (about 56 KB gzip against the
/// full subset's 235 KB): before a Korean first frame.
pub const KOREAN_UI_FONT: (&str, &str) = ("TexelHangul-UI", "TexelHangul-UI.ttf");

/// Font files the web build fetches before a Korean first frame.
pub const KOREAN_FIRST_FONTS: [(&str, &str); 2] = [("egui-icons", "egui-icons.ttf"), KOREAN_UI_FONT];

/// The monospace font, fetched on the web once the first frame is on its way
/// (code is never the first thing a page shows; until it arrives monospace
/// text is drawn in Ubuntu-Light).
pub const MONOSPACE_FONT: (&str, &str) = ("Hack", "Hack-Regular.ttf");

/// The full Korean font: the name egui knows it by and its file in
/// `assets/fonts/`. Fetched only when Korean is shown, after the first frame.
pub const KOREAN_FONT: (&str, &str) = ("TexelHangul", "TexelHangul.ttf");

/// The three syllables of "한국어" (2.9 KB, `cargo xtask korean-font` cuts
/// them from the Hangul subset), built in so an English page's language
/// picker can offer Korean without fetching the Hangul font.
pub const LANGUAGE_NAME_FONT: (&str, &[u8]) =
    ("TexelHangul-Name", include_bytes!("../../../../assets/fonts/TexelHangul-Name.ttf"));

#[cfg(not(target_arch = "wasm32"))]
fn add_language_names(definitions: &mut FontDefinitions) {
    let name = LANGUAGE_NAME_FONT.0.to_owned();
    definitions.font_data.insert(name.clone(), Arc::new(FontData::from_static(LANGUAGE_NAME_FONT.1)));
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        definitions.families.entry(family).or_default().push(name.clone());
    }
}

/// egui's default font setup, built from fetched bytes (same order as
/// `FontDefinitions::default()` with the `default_fonts` feature), the
/// language picker's "한국어" and the Hangul fonts that are here, last.
/// Until Ubuntu-Light is here (a Korean first visit) the Hangul UI subset
/// comes first and draws the Latin too.
pub fn definitions_from(fonts: Vec<(String, Vec<u8>)>) -> FontDefinitions {
    let mut definitions = FontDefinitions::empty();
    for (name, bytes) in fonts {
        definitions.font_data.insert(name, Arc::new(FontData::from_owned(bytes)));
    }
    let present = |names: &[&str]| -> Vec<String> {
        names.iter().filter(|n| definitions.font_data.contains_key(**n)).map(|n| (*n).to_owned()).collect()
    };
    let latin = present(&[LATIN_FONT.0]);
    let hangul = present(&[KOREAN_UI_FONT.0, KOREAN_FONT.0]);
    let (before, after) = if latin.is_empty() { (hangul, Vec::new()) } else { (latin, hangul) };
    let family = |first: &[&str]| -> Vec<String> {
        let mut fonts = present(first);
        fonts.extend(before.iter().cloned());
        fonts.extend(present(&["egui-icons"]));
        fonts.push(LANGUAGE_NAME_FONT.0.to_owned());
        fonts.extend(after.iter().cloned());
        fonts
    };
    let proportional = family(&[]);
    let monospace = family(&[MONOSPACE_FONT.0]);
    definitions.families.insert(FontFamily::Proportional, proportional);
    definitions.families.insert(FontFamily::Monospace, monospace);
    definitions
        .font_data
        .insert(LANGUAGE_NAME_FONT.0.to_owned(), Arc::new(FontData::from_static(LANGUAGE_NAME_FONT.1)));
    definitions
}

#[cfg(not(target_arch = "wasm32"))]
fn add_korean(definitions: &mut FontDefinitions, data: FontData) {
    let name = KOREAN_FONT.0.to_owned();
    definitions.font_data.insert(name.clone(), Arc::new(data));
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let fonts = definitions.families.entry(family).or_default();
        fonts.retain(|n| *n != name);
        fonts.push(name.clone());
    }
}

/// The Korean font's bytes (`assets/fonts/TexelHangul.ttf`), built into the
/// native app (about 0.75 MB; the web build fetches the same file instead).
#[cfg(not(target_arch = "wasm32"))]
pub fn native_korean_bytes() -> &'static [u8] {
    include_bytes!("../../../../assets/fonts/TexelHangul.ttf")
}

/// The native app's fonts: egui's built-in ones, plus Korean when asked.
#[cfg(not(target_arch = "wasm32"))]
pub fn native_definitions(korean: bool) -> FontDefinitions {
    let mut definitions = FontDefinitions::default();
    add_language_names(&mut definitions);
    if korean {
        add_korean(&mut definitions, FontData::from_static(native_korean_bytes()));
    }
    definitions
}

/// The fonts `language` needs: Korean adds the Hangul font (fetched on the
/// web the first time, built in natively); English needs nothing more.
pub fn ensure_language(ctx: &egui::Context, language: texel_ui::i18n::Language) {
    if language != texel_ui::i18n::Language::Ko {
        return;
    }
    // On the web the fonts are installed on the context the fetch finds when it is done.
    #[cfg(target_arch = "wasm32")]
    {
        let _ = ctx;
        fetch::ensure_korean_font();
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let id = egui::Id::unique("texel_app::fonts::korean");
        if !ctx.data(|data| data.get_temp::<bool>(id).unwrap_or(false)) {
            ctx.set_fonts(native_definitions(true));
            ctx.data_mut(|data| data.insert_temp(id, true));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn family(definitions: &FontDefinitions, family: FontFamily) -> Vec<String> {
        definitions.families.get(&family).cloned().unwrap_or_default()
    }

    fn bytes(name: &str) -> (String, Vec<u8>) {
        (name.to_owned(), vec![0u8; 4])
    }

    /// The first frame's fonts: monospace text falls back to Ubuntu-Light
    /// until Hack arrives, then Hack comes first; the proportional family
    /// never includes Hack.
    #[test]
    fn monospace_waits_for_hack() {
        let first = definitions_from(WEB_FONTS.iter().map(|(name, _)| bytes(name)).collect());
        assert_eq!(family(&first, FontFamily::Monospace), ["Ubuntu-Light", "egui-icons", LANGUAGE_NAME_FONT.0]);
        let mut all: Vec<_> = WEB_FONTS.iter().map(|(name, _)| bytes(name)).collect();
        all.push(bytes(MONOSPACE_FONT.0));
        let later = definitions_from(all);
        assert_eq!(family(&later, FontFamily::Monospace), ["Hack", "Ubuntu-Light", "egui-icons", LANGUAGE_NAME_FONT.0]);
        assert_eq!(family(&later, FontFamily::Proportional), family(&first, FontFamily::Proportional));
        assert!(!WEB_FONTS.iter().any(|(name, _)| *name == MONOSPACE_FONT.0), "Hack is not on the first frame's path");
    }

    /// A Korean first frame: the Hangul UI subset draws everything (Latin
    /// too) until Ubuntu-Light arrives; then Latin comes from Ubuntu-Light
    /// and Hangul from the UI subset, then the full subset.
    #[test]
    fn korean_draws_its_latin_until_ubuntu_arrives() {
        let first = definitions_from(KOREAN_FIRST_FONTS.iter().map(|(name, _)| bytes(name)).collect());
        assert_eq!(family(&first, FontFamily::Proportional), [KOREAN_UI_FONT.0, "egui-icons", LANGUAGE_NAME_FONT.0]);
        assert!(!KOREAN_FIRST_FONTS.contains(&LATIN_FONT) && !KOREAN_FIRST_FONTS.contains(&KOREAN_FONT));
        let mut all: Vec<_> = KOREAN_FIRST_FONTS.iter().map(|(name, _)| bytes(name)).collect();
        all.extend([bytes(LATIN_FONT.0), bytes(MONOSPACE_FONT.0), bytes(KOREAN_FONT.0)]);
        let later = definitions_from(all);
        let after_latin = ["egui-icons", LANGUAGE_NAME_FONT.0, KOREAN_UI_FONT.0, KOREAN_FONT.0];
        assert_eq!(family(&later, FontFamily::Proportional), [&["Ubuntu-Light"][..], &after_latin].concat());
        assert_eq!(family(&later, FontFamily::Monospace), [&["Hack", "Ubuntu-Light"][..], &after_latin].concat());
    }
}
