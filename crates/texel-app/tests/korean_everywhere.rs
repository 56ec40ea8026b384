//! No English reaches the Korean UI: the whole app in Korean (egui_kittest,
//! a headless device), every topic and every lesson (with its inspector,
//! its extras and its try steps), and every text on screen is checked
//! against the English catalogues. A text that holds an English sentence or
//! phrase the catalogues have (a template's fixed parts included) and the
//! Korean catalogues do not is a finding, with where it was seen.

use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use std::collections::BTreeSet;
use texel_app::TexelApp;
use texel_app::i18n::Language;

mod whole;

/// Every string literal of a catalogue's `Debug` output (nested texts included).
fn strings_of(debug: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut chars = debug.chars();
    while let Some(c) = chars.next() {
        if c != '"' {
            continue;
        }
        let mut text = String::new();
        while let Some(c) = chars.next() {
            match c {
                '"' => break,
                '\\' => match chars.next() {
                    Some('n') => text.push('\n'),
                    Some('u') => {
                        let code: String = chars.by_ref().skip(1).take_while(|c| *c != '}').collect();
                        text.extend(u32::from_str_radix(&code, 16).ok().and_then(char::from_u32));
                    }
                    Some(other) => text.push(other),
                    None => {}
                },
                c => text.push(c),
            }
        }
        out.push(text);
    }
    out
}

/// Every catalogue in `language`, as one `Debug` text each.
fn catalogues(language: Language) -> Vec<String> {
    let mut all = vec![
        format!("{:?}", if language == Language::Ko { &texel_app::i18n::KO } else { &texel_app::i18n::EN }),
        format!(
            "{:?}",
            if language == Language::Ko {
                &texel_core::lecture::catalogue::KO
            } else {
                &texel_core::lecture::catalogue::EN
            }
        ),
    ];
    for topic in texel_topics::TOPICS {
        all.push(format!("{:?}", topic.words(language).all));
        all.push(format!("{:?}", topic.lesson_words(language)));
        all.push(format!("{:?}", topic.lesson_notes(language)));
        all.push(format!("{:?}", topic.exercise_words(language)));
    }
    all
}

/// An English phrase: at least 12 characters with two lowercase English words of three or more letters.
fn is_english_phrase(text: &str) -> bool {
    let words = text
        .split(|c: char| !c.is_ascii_alphabetic())
        .filter(|word| word.len() >= 3 && word.chars().all(|c| c.is_ascii_lowercase()))
        .count();
    text.chars().count() >= 12 && words >= 2
}

/// The English catalogues' phrases the Korean ones lack: each string, or
/// for a template each fixed part between its `{n}` values.
fn english_phrases() -> BTreeSet<String> {
    let korean: BTreeSet<String> = catalogues(Language::Ko).iter().flat_map(|debug| strings_of(debug)).collect();
    let mut phrases = BTreeSet::new();
    for text in catalogues(Language::En).iter().flat_map(|debug| strings_of(debug)) {
        if korean.contains(&text) {
            continue;
        }
        for part in text.split(|c| c == '{' || c == '}').filter(|part| part.parse::<u32>().is_err()) {
            let part = part.trim();
            if is_english_phrase(part) && !korean.iter().any(|ko| ko.contains(part)) {
                phrases.insert(part.to_owned());
            }
        }
    }
    phrases
}

/// Every label and value on screen.
fn texts_on_screen(harness: &Harness<'_, TexelApp>) -> Vec<String> {
    harness
        .query_all(By::new())
        .flat_map(|node| {
            let node = node.accesskit_node();
            [node.label(), node.value()]
        })
        .flatten()
        .filter(|text| !text.is_empty())
        .collect()
}

/// The app at `link` in a window taller than its side panel, the picture
/// framed 4:3 as a user would tick it: the side panel lays out only what is
/// in view, and here all of it is.
fn whole_panel(link: &str, language: Language) -> Harness<'static, TexelApp> {
    let mut harness = whole::app(link, language, egui::vec2(1280.0, 6000.0));
    harness.get_by_label(texel_app::i18n::ui().book_frame).click();
    harness.run_steps(2);
    harness
}

/// The side panel's last row is on screen, so every section above it was laid out.
fn assert_whole_panel(harness: &Harness<'_, TexelApp>, at: &str) {
    let last = texel_app::i18n::ui().reset_everything;
    assert!(texts_on_screen(harness).iter().any(|text| text == last), "{at}: the side panel's end is out of view");
}

fn findings_at(link: &str, language: Language, phrases: &BTreeSet<String>, tries: &[&str]) -> Vec<String> {
    let mut harness = whole_panel(link, language);
    let mut findings = Vec::new();
    let mut look = |harness: &Harness<'_, TexelApp>, at: &str| {
        assert_whole_panel(harness, at);
        for text in texts_on_screen(harness) {
            for phrase in phrases.iter().filter(|phrase| text.contains(phrase.as_str())) {
                findings.push(format!("{at}: \"{phrase}\" in \"{text}\""));
            }
        }
    };
    // A few frames for the inspector's read-back and the lazy panels.
    harness.run_steps(6);
    look(&harness, link);
    for (step, sentence) in tries.iter().enumerate() {
        // The try step's button, as a student clicks it.
        harness.get_by_label(&format!("{}. {sentence}", step + 1)).click();
        harness.run_steps(4);
        look(&harness, &format!("{link} after try step {}", step + 1));
    }
    findings
}

#[test]
fn no_english_reaches_the_korean_ui_in_any_topic_or_lesson() {
    let phrases = english_phrases();
    assert!(phrases.len() > 200, "the English catalogues give {} phrases", phrases.len());
    // The check can fail: in English it finds the lesson's words and many
    // more phrases, in the whole side panel.
    let english = findings_at("#lesson=static-samplers", Language::En, &phrases, &[]);
    let title = texel_topics::lesson::text("static-samplers", Language::En).expect("words").title;
    assert!(english.iter().any(|f| f.contains(title)), "the English UI shows no English? {english:?}");
    assert!(english.len() > 20, "only {} English texts seen in the English UI: {english:?}", english.len());
    eprintln!("the English UI shows {} of the English catalogues' phrases", english.len());
    let mut findings = Vec::new();
    for topic in texel_topics::TOPICS {
        findings.extend(findings_at(&format!("#scene={}", topic.id()), Language::Ko, &phrases, &[]));
    }
    for lesson in texel_topics::lessons() {
        let words = texel_topics::lesson::text(lesson.id, Language::Ko).expect("Korean words");
        findings.extend(findings_at(&format!("#lesson={}", lesson.id), Language::Ko, &phrases, words.tries));
    }
    findings.dedup();
    assert!(findings.is_empty(), "{} English texts in the Korean UI:\n{}", findings.len(), findings.join("\n"));
}

/// A file dropped on the window, as the native shell hands it over: its
/// path, read when the app asks.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|err| err.to_string())
    }
}

fn has_hangul(text: &str) -> bool {
    text.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
}

/// English prose: four or more lowercase English words (two letters or more) and no Hangul.
fn is_english_prose(text: &str) -> bool {
    let words = text
        .split(|c: char| !c.is_ascii_alphabetic())
        .filter(|word| word.len() >= 2 && word.chars().all(|c| c.is_ascii_lowercase()))
        .count();
    words >= 4 && !has_hangul(text)
}

/// Drops each file on the app at `link` in Korean; after each, what is on
/// screen is checked: no English catalogue phrase, no English prose, and
/// the file's message shown (a text naming it, in Korean).
fn findings_after_drops(link: &str, folder: &std::path::Path, files: &[(&str, Vec<u8>)]) -> Vec<String> {
    let phrases = english_phrases();
    let mut harness = whole_panel(link, Language::Ko);
    harness.run_steps(4);
    assert_whole_panel(&harness, link);
    let before: BTreeSet<String> = texts_on_screen(&harness).into_iter().collect();
    let mut findings = Vec::new();
    for (name, bytes) in files {
        let path = folder.join(name);
        std::fs::write(&path, bytes).expect("write the file to drop");
        harness.input_mut().dropped_files.push(std::sync::Arc::new(Dropped(path)));
        harness.run_steps(4);
        let texts = texts_on_screen(&harness);
        let at = format!("{link} after dropping {name}");
        for text in &texts {
            for phrase in phrases.iter().filter(|phrase| text.contains(phrase.as_str())) {
                findings.push(format!("{at}: \"{phrase}\" in \"{text}\""));
            }
            // The panels' code listings are the same in every language: only new texts are prose to
            // check, and a message wrapped over rows as the whole message (a third-party detail after
            // a Korean sentence may fill a row of its own).
            let row_of_longer = texts.iter().any(|other| other.len() > text.len() && other.contains(text.as_str()));
            if !before.contains(text) && !row_of_longer && is_english_prose(text) {
                findings.push(format!("{at}: English \"{text}\""));
            }
        }
        match texts.iter().find(|text| text.contains(name) && has_hangul(text)) {
            Some(message) => eprintln!("{at}: {message}"),
            None => findings.push(format!("{at}: no Korean message names {name}: {texts:?}")),
        }
    }
    findings
}

#[test]
fn opening_files_is_worded_in_korean() {
    assert!(is_english_prose("the file is too short to be a DDS file"));
    assert!(!is_english_prose("파일이 너무 짧습니다: the file is short"));
    assert!(!is_english_prose("BC7_UNORM_SRGB 256 x 256"));
    let folder = std::env::temp_dir().join(format!("texel-korean-drops-{}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("a temporary folder");
    let good = texel_core::dds::samples::generate("sample_bricks_bc7.dds").expect("the sample");
    let broken_dds = b"DDS not really a header".to_vec();
    let mut broken_png = b"\x89PNG\r\n\x1a\n".to_vec();
    broken_png.extend_from_slice(b"this is no chunk at all, only garbage");
    let notes = b"Notes for the lecture, not an image.".to_vec();
    let mut findings = findings_after_drops(
        "#scene=crate",
        &folder,
        &[("good.dds", good), ("broken.dds", broken_dds.clone()), ("broken.png", broken_png), ("notes.txt", notes)],
    );
    findings.extend(findings_after_drops("#scene=dds-viewer", &folder, &[("broken.dds", broken_dds)]));
    let _ = std::fs::remove_dir_all(&folder);
    assert!(findings.is_empty(), "{} English texts while opening files:\n{}", findings.len(), findings.join("\n"));
}
