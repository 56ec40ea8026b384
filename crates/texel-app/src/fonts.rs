//! UI fonts. Natively egui's built-in fonts are used. The web build leaves
//! them out of the wasm (they would add ~0.7 MB to every first visit) and
//! fetches the same files from `assets/fonts/` instead; `cargo xtask assets`
//! copies them there from egui's font crate.

use egui::{FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

/// Font files the web build fetches, with the name egui knows them by.
pub const WEB_FONTS: [(&str, &str); 3] =
    [("Ubuntu-Light", "Ubuntu-Light.ttf"), ("Hack", "Hack-Regular.ttf"), ("egui-icons", "egui-icons.ttf")];

/// egui's default font setup, built from fetched bytes (same order as
/// `FontDefinitions::default()` with the `default_fonts` feature).
pub fn definitions_from(fonts: Vec<(String, Vec<u8>)>) -> FontDefinitions {
    let mut definitions = FontDefinitions::empty();
    for (name, bytes) in fonts {
        definitions.font_data.insert(name, Arc::new(FontData::from_owned(bytes)));
    }
    let present = |names: &[&str]| -> Vec<String> {
        names.iter().filter(|n| definitions.font_data.contains_key(**n)).map(|n| (*n).to_owned()).collect()
    };
    let proportional = present(&["Ubuntu-Light", "egui-icons"]);
    let monospace = present(&["Hack", "Ubuntu-Light", "egui-icons"]);
    definitions.families.insert(FontFamily::Proportional, proportional);
    definitions.families.insert(FontFamily::Monospace, monospace);
    definitions
}
