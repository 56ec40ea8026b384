//! One Korean term per idea: every Korean string (the app's, the lecture's,
//! each topic's words, lessons, presenter notes and exercises) uses the
//! accepted term of `docs/glossary-ko.md` and none of its rejected
//! variants. Accepted terms are taken out before the search, so an accepted
//! term that contains a rejected one (비등방성, 비등방) is not a finding.

use texel_core::words::language::Language;

const GLOSSARY: &str = include_str!("../../../docs/glossary-ko.md");

/// One row of the table.
struct Row {
    english: String,
    /// The English words that say the idea (matched whole, any case); none: not matched.
    forms: Vec<String>,
    accepted: String,
    rejected: Vec<String>,
}

/// The Korean table's rows.
fn glossary() -> Vec<Row> {
    table(GLOSSARY, 5)
        .into_iter()
        .map(|cells| {
            let unquote = |term: &str| term.trim_matches('`').to_owned();
            let list =
                |cell: &str| cell.split(", ").map(unquote).filter(|term| !term.is_empty() && term != "-").collect();
            Row {
                english: cells[0].clone(),
                forms: list(&cells[1]),
                accepted: unquote(cells[2].split(" (").next().unwrap_or(&cells[2])),
                rejected: list(&cells[3]),
            }
        })
        .collect()
}

/// A markdown table's body rows, `width` cells each.
fn table(text: &str, width: usize) -> Vec<Vec<String>> {
    text.lines()
        .filter(|line| {
            line.starts_with("| ")
                && !line.starts_with("| English")
                && !line.starts_with("| idea")
                && !line.starts_with("|---")
        })
        .map(|line| {
            let cells: Vec<String> = line.trim_matches('|').split(" | ").map(|c| c.trim().to_owned()).collect();
            assert_eq!(cells.len(), width, "a glossary row has {width} cells: {line}");
            cells
        })
        .collect()
}

/// Every Korean catalogue, with where it is from ([`parallel`]'s Korean half).
fn korean_strings() -> Vec<(String, String)> {
    parallel().into_iter().map(|(source, _, korean)| (source, korean)).collect()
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
    assert!(rows.len() >= 10, "{} rows", rows.len());
    for row in &rows {
        assert!(!row.accepted.is_empty() && !row.rejected.is_empty(), "{}", row.english);
        assert!(
            !row.rejected.contains(&row.accepted),
            "{}: {} is both accepted and rejected",
            row.english,
            row.accepted
        );
    }
}

#[test]
fn korean_strings_use_the_glossarys_terms() {
    let rows = glossary();
    let mut findings = Vec::new();
    for (source, text) in korean_strings() {
        let mut text = text;
        // Accepted terms out first (longest first), so 비등방성 leaves no 비등방 behind.
        let mut accepted: Vec<&String> = rows.iter().map(|row| &row.accepted).collect();
        accepted.sort_by_key(|term| std::cmp::Reverse(term.len()));
        for term in accepted {
            text = text.replace(term.as_str(), "\u{2063}");
        }
        for row in &rows {
            for variant in &row.rejected {
                if let Some(at) = text.find(variant.as_str()) {
                    findings.push(format!(
                        "{source}: `{variant}` where the glossary says `{}` ({}): …{}…",
                        row.accepted,
                        row.english,
                        around(&text, at)
                    ));
                }
            }
        }
    }
    assert!(findings.is_empty(), "{} strings use a rejected term:\n{}", findings.len(), findings.join("\n"));
}

/// Every catalogue with its English twin: (where, English, Korean), as
/// their `Debug` prints them (the same fields in the same order).
fn parallel() -> Vec<(String, String, String)> {
    let (en, ko) = (Language::En, Language::Ko);
    let mut all = vec![
        (
            "the app's words".to_owned(),
            format!("{:?}", texel_app::i18n::en::EN),
            format!("{:?}", texel_app::i18n::ko::KO),
        ),
        (
            "the lecture's words".to_owned(),
            format!("{:?}", texel_core::lecture::catalogue::EN),
            format!("{:?}", texel_core::lecture::catalogue::KO),
        ),
    ];
    for topic in texel_topics::TOPICS {
        let id = topic.id();
        all.push((format!("{id}'s words"), format!("{:?}", topic.words(en).all), format!("{:?}", topic.words(ko).all)));
        all.push((
            format!("{id}'s lessons"),
            format!("{:?}", topic.lesson_words(en)),
            format!("{:?}", topic.lesson_words(ko)),
        ));
        all.push((
            format!("{id}'s presenter notes"),
            format!("{:?}", topic.lesson_notes(en)),
            format!("{:?}", topic.lesson_notes(ko)),
        ));
        all.push((
            format!("{id}'s exercises"),
            format!("{:?}", topic.exercise_words(en)),
            format!("{:?}", topic.exercise_words(ko)),
        ));
    }
    all
}

/// The string literals of a `Debug` print, in order, unescaped enough to search.
fn literals(debug: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut chars = debug.chars();
    while let Some(c) = chars.next() {
        if c != '"' {
            continue;
        }
        let mut literal = String::new();
        while let Some(c) = chars.next() {
            match c {
                '\\' => match chars.next() {
                    Some('n') => literal.push('\n'),
                    Some(other) => literal.push(other),
                    None => {}
                },
                '"' => break,
                c => literal.push(c),
            }
        }
        out.push(literal);
    }
    out
}

/// Whether `text` says `form` as whole words, in any case but all capitals
/// (`ANISOTROPIC` is the API's name, which the Korean keeps as it is).
fn says(text: &str, form: &str) -> bool {
    let (lower, form) = (text.to_lowercase(), form.to_lowercase());
    if lower.len() != text.len() {
        return lower.contains(&form);
    }
    lower.match_indices(&form).any(|(at, _)| {
        let before = text[..at].chars().next_back().is_none_or(|c| !c.is_alphanumeric() && c != '_');
        let after = text[at + form.len()..].chars().next().is_none_or(|c| !c.is_alphanumeric() && c != '_');
        let word = &text[at..at + form.len()];
        let capitals = word.chars().any(char::is_alphabetic) && !word.chars().any(char::is_lowercase);
        before && after && !capitals
    })
}

/// Where an English string of `pairs` says a row's idea and its Korean twin
/// lacks the row's term: the findings.
fn misaligned(rows: &[Row], pairs: Vec<(String, String, String)>) -> Vec<String> {
    let mut findings = Vec::new();
    for (source, en, ko) in pairs {
        let (en, ko) = (literals(&en), literals(&ko));
        assert_eq!(en.len(), ko.len(), "{source}: the English and Korean catalogues are not parallel");
        // A string the same in both is a name (an id, code), not words.
        for (english, korean) in en.iter().zip(&ko).filter(|(english, korean)| english != korean) {
            for row in rows.iter().filter(|row| row.forms.iter().any(|form| says(english, form))) {
                if !korean.contains(row.accepted.as_str()) {
                    findings
                        .push(format!("{source}: `{}` without {} ({}): {korean}", row.forms[0], row.accepted, english));
                }
            }
        }
    }
    findings
}

/// The Korean and English tables are parallel: where an English string says
/// a glossary row's idea (one of its English forms), the Korean string of the
/// same field says the row's Korean term. A variant no row lists fails too.
#[test]
fn each_korean_string_says_the_term_its_english_twin_says() {
    let findings = misaligned(&glossary(), parallel());
    assert!(
        findings.is_empty(),
        "{} Korean strings lack their English twin's term:\n{}",
        findings.len(),
        findings.join("\n")
    );
}

/// The check finds a variant it was never told of: a planted one fails.
#[test]
fn the_alignment_finds_a_planted_variant() {
    let planted = vec![(
        "a planted catalogue".to_owned(),
        r#"Words { title: "Textures of the render items", id: "shapes", zoom: "Zoom" }"#.to_owned(),
        r#"Words { title: "렌더 아이템의 텍스처", id: "shapes", zoom: "줌 배율" }"#.to_owned(),
    )];
    let findings = misaligned(&glossary(), planted);
    assert_eq!(findings.len(), 2, "{findings:?}");
    assert!(findings[0].contains("without 렌더 항목") && findings[1].contains("without 확대/축소"), "{findings:?}");
    assert!(says("A render item's texture", "render item") && !says("render items2", "render item"));
    assert!(!says("D3D12_FILTER_ANISOTROPIC", "anisotropic") && !says("ANISOTROPIC filters", "anisotropic"));
    assert!(says("Anisotropic filtering", "anisotropic"));
    assert_eq!(literals(r#"Words { a: "x \"y\"", b: ["z"] }"#), ["x \"y\"", "z"]);
}

const GLOSSARY_EN: &str = include_str!("../../../docs/glossary-en.md");

/// The English strings of `pairs` that use a rejected variant of `rows`
/// (`docs/glossary-en.md`: idea, term, rejected variants).
fn english_variants(rows: &[Vec<String>], pairs: &[(String, String, String)]) -> Vec<String> {
    let mut findings = Vec::new();
    for (source, en, _) in pairs {
        for text in literals(en) {
            for cells in rows {
                for variant in cells[2].split(", ").filter(|v| !v.is_empty()) {
                    if says(&text, variant) {
                        findings.push(format!("{source}: `{variant}` where the glossary says `{}`: {text}", cells[1]));
                    }
                }
            }
        }
    }
    findings
}

/// One English term per idea (`docs/glossary-en.md`): no English string
/// uses a rejected variant; a planted one is found.
#[test]
fn english_strings_use_one_term_per_idea() {
    let rows = table(GLOSSARY_EN, 3);
    assert!(rows.len() >= 5);
    let planted =
        [("planted".to_owned(), r#"Words { a: "3 array layers, mostly light blue" }"#.to_owned(), String::new())];
    assert_eq!(english_variants(&rows, &planted).len(), 2, "the planted variants are found");
    let findings = english_variants(&rows, &parallel());
    assert!(findings.is_empty(), "{} English strings use a rejected term:\n{}", findings.len(), findings.join("\n"));
}

/// The first lesson (in the slides' order) that uses a glossary term in
/// Korean gives the English in parentheses right after it, as the
/// glossary's preface asks: `렌더 항목(render item)`.
#[test]
fn a_terms_first_use_in_the_lessons_gives_the_english() {
    let rows = glossary();
    let mut findings = Vec::new();
    for row in rows.iter().filter(|row| !row.forms.is_empty()) {
        let first = texel_topics::lessons().iter().find_map(|lesson| {
            let text = texel_topics::lesson::text(lesson.id, Language::Ko)?;
            let all = format!("{} {} {}", text.title, text.explanation, text.tries.join(" "));
            all.contains(row.accepted.as_str()).then_some((lesson.id, all))
        });
        let Some((id, text)) = first else { continue };
        let glossed = row.forms.iter().any(|form| {
            [format!("{}({form}", row.accepted), format!("{} ({form}", row.accepted)]
                .iter()
                .any(|with| text.to_lowercase().contains(&with.to_lowercase()))
        });
        if !glossed {
            findings.push(format!("{id}: the first {} gives no ({})", row.accepted, row.forms[0]));
        }
    }
    assert!(
        findings.is_empty(),
        "{} terms are first used without their English:\n{}",
        findings.len(),
        findings.join("\n")
    );
}
