//! One Korean term per idea: every Korean string (the app's, the lecture's,
//! each topic's words, lessons, presenter notes and exercises) uses the
//! accepted term of `docs/glossary-ko.md` and none of its rejected
//! variants. Accepted terms are taken out before the search, so an accepted
//! term that contains a rejected one (비등방성, 비등방) is not a finding.

use texel_core::words::language::Language;

const GLOSSARY: &str = include_str!("../../../docs/glossary-ko.md");

/// The table's rows: (English, accepted, rejected variants).
fn glossary() -> Vec<(String, String, Vec<String>)> {
    GLOSSARY
        .lines()
        .filter(|line| line.starts_with("| ") && !line.starts_with("| English") && !line.starts_with("|---"))
        .map(|line| {
            let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
            assert_eq!(cells.len(), 3, "a glossary row has three cells: {line}");
            let unquote = |term: &str| term.trim_matches('`').to_owned();
            let accepted = unquote(cells[1].split(" (").next().unwrap_or(cells[1]));
            let rejected = cells[2].split(", ").map(unquote).filter(|term| !term.is_empty()).collect();
            (cells[0].to_owned(), accepted, rejected)
        })
        .collect()
}

/// Every Korean string, one per entry, with where it is from.
fn korean_strings() -> Vec<(String, String)> {
    let mut all = vec![
        ("the app's words".to_owned(), format!("{:?}", texel_app::i18n::ko::KO)),
        ("the lecture's words".to_owned(), format!("{:?}", texel_core::lecture::catalogue::KO)),
    ];
    for topic in texel_topics::TOPICS {
        let ko = Language::Ko;
        all.push((format!("{}'s words", topic.id()), format!("{:?}", topic.words(ko).all)));
        all.push((format!("{}'s lessons", topic.id()), format!("{:?}", topic.lesson_words(ko))));
        all.push((format!("{}'s presenter notes", topic.id()), format!("{:?}", topic.lesson_notes(ko))));
        all.push((format!("{}'s exercises", topic.id()), format!("{:?}", topic.exercise_words(ko))));
    }
    all
}

/// The text around byte `at` of `text`, for the message.
fn around(text: &str, at: usize) -> String {
    let start = text[..at].char_indices().rev().nth(20).map_or(0, |(i, _)| i);
    let end = text[at..].char_indices().nth(24).map_or(text.len(), |(i, _)| at + i);
    text[start..end].to_owned()
}

#[test]
fn the_glossary_reads_and_names_its_terms_once() {
    let rows = glossary();
    assert!(rows.len() >= 10, "{rows:?}");
    for (english, accepted, rejected) in &rows {
        assert!(!accepted.is_empty() && !rejected.is_empty(), "{english}");
        assert!(!rejected.contains(accepted), "{english}: {accepted} is both accepted and rejected");
    }
}

#[test]
fn korean_strings_use_the_glossarys_terms() {
    let rows = glossary();
    let mut findings = Vec::new();
    for (source, text) in korean_strings() {
        let mut text = text;
        // Accepted terms out first (longest first), so 비등방성 leaves no 비등방 behind.
        let mut accepted: Vec<&String> = rows.iter().map(|(_, accepted, _)| accepted).collect();
        accepted.sort_by_key(|term| std::cmp::Reverse(term.len()));
        for term in accepted {
            text = text.replace(term.as_str(), "\u{2063}");
        }
        for (english, accepted, rejected) in &rows {
            for variant in rejected {
                if let Some(at) = text.find(variant.as_str()) {
                    findings.push(format!(
                        "{source}: `{variant}` where the glossary says `{accepted}` ({english}): …{}…",
                        around(&text, at)
                    ));
                }
            }
        }
    }
    assert!(findings.is_empty(), "{} strings use a rejected term:\n{}", findings.len(), findings.join("\n"));
}
