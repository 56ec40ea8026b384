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

fn findings_at(link: &str, language: Language, phrases: &BTreeSet<String>, tries: &[&str]) -> Vec<String> {
    let mut harness = whole::app(link, language, egui::vec2(1280.0, 900.0));
    let mut findings = Vec::new();
    let mut look = |harness: &Harness<'_, TexelApp>, at: &str| {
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
    // more phrases, in the whole side panel (most of it scrolled out of view).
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
