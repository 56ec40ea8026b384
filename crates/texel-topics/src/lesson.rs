//! The lecture track: the slides' topics in their order, each opening a
//! topic in a chosen state, with "try this" steps that change one setting.
//! Each topic holds its own lessons (its folder's `lessons.rs`) and their
//! words (`words.rs`, one table per language); [`all`] puts them in the
//! slides' order.

use std::sync::OnceLock;

use texel_core::words::language::Language;

/// Something a lesson shows beside its scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LessonExtra {
    None,
    /// The DXGI format table and one byte pattern read every way.
    Formats,
    /// The 1D magnification example (256 texels, u = 0.126484375).
    Magnification1d,
    /// A normal the student edits, compressed to bytes and decoded back.
    NormalCompression,
    /// The vertex with TangentU in the input layout (C++ and wgpu).
    TangentInputLayout,
    /// Chapter 9's vertex with TexC in the input layout (C++, HLSL and wgpu).
    TexCoordInputLayout,
    /// One normal-map texel taken to world space through TBN and back by its transpose, with every number.
    TangentToWorld,
}

/// One lesson: its place in the slides, the topic it opens, the
/// `path=value` assignments of its starting state, and for each "try this"
/// step the assignments it makes.
#[derive(Clone, Copy, Debug)]
pub struct Lesson {
    /// Its place in the lecture track, from 1, in the slides' order.
    pub slide: u8,
    /// Stable name for `#lesson=` links.
    pub id: &'static str,
    /// The topic it opens (its topic's `ID`).
    pub scene: &'static str,
    pub set: &'static [&'static str],
    pub extra: LessonExtra,
    pub tries: &'static [&'static [&'static str]],
    /// The texel inspector on, at this point of the picture (fractions of
    /// its width and height from the top left).
    pub inspect: Option<[f32; 2]>,
}

/// A lesson's words: its title, a few sentences, the slide's formula or
/// numbers, and for each "try this" step what to do and what to look for.
#[derive(Clone, Copy, Debug)]
pub struct LessonText {
    pub id: &'static str,
    pub title: &'static str,
    pub explanation: &'static str,
    pub formula: &'static str,
    pub tries: &'static [&'static str],
}

/// The presenter's notes on one step of a lesson (its start, or a try
/// step): what the audience sees now, and what to point at on the screen.
#[derive(Clone, Copy, Debug)]
pub struct Note {
    pub shows: &'static str,
    pub point_at: &'static str,
}

/// A lesson's presenter notes: one [`Note`] for its start, then one per try step.
#[derive(Clone, Copy, Debug)]
pub struct LessonNotes {
    pub id: &'static str,
    pub steps: &'static [Note],
}

/// A lesson with nothing beside its scene and no inspector.
pub const fn lesson(
    slide: u8,
    id: &'static str,
    scene: &'static str,
    set: &'static [&'static str],
    tries: &'static [&'static [&'static str]],
) -> Lesson {
    Lesson { slide, id, scene, set, extra: LessonExtra::None, tries, inspect: None }
}

/// Every topic's lessons, in the slides' order.
pub fn all() -> &'static [&'static Lesson] {
    static ALL: OnceLock<Vec<&'static Lesson>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut all: Vec<&'static Lesson> = crate::TOPICS.iter().flat_map(|topic| topic.lessons()).collect();
        all.sort_by_key(|lesson| lesson.slide);
        all
    })
}

/// The lesson called `id`, with its index in [`all`].
pub fn find(id: &str) -> Option<(usize, &'static Lesson)> {
    all().iter().copied().enumerate().find(|(_, lesson)| lesson.id == id)
}

/// The words of lesson `id` in `language`.
pub fn text(id: &str, language: Language) -> Option<&'static LessonText> {
    let topic = crate::find(find(id)?.1.scene)?;
    topic.lesson_words(language).iter().find(|text| text.id == id)
}

/// The presenter's notes of lesson `id` in `language`.
pub fn notes(id: &str, language: Language) -> Option<&'static LessonNotes> {
    let topic = crate::find(find(id)?.1.scene)?;
    topic.lesson_notes(language).iter().find(|notes| notes.id == id)
}

/// The presenter's note on `step` of lesson `id` (0: its start, then each try step).
pub fn note(id: &str, step: usize, language: Language) -> Option<&'static Note> {
    notes(id, language)?.steps.get(step)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn has_hangul(text: &str) -> bool {
        text.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
    }

    /// The Korean words of every lesson are Korean: its title, explanation
    /// and tries (its id is a link key and its formula may stay as it is).
    #[test]
    fn korean_lesson_words_are_korean() {
        for lesson in all() {
            let ko = text(lesson.id, Language::Ko).unwrap_or_else(|| panic!("{}: no Korean words", lesson.id));
            let en = text(lesson.id, Language::En).unwrap_or_else(|| panic!("{}: no English words", lesson.id));
            for (what, ko, en) in [("title", ko.title, en.title), ("explanation", ko.explanation, en.explanation)]
                .into_iter()
                .chain(ko.tries.iter().zip(en.tries).map(|(ko, en)| ("try", *ko, *en)))
            {
                assert!(!ko.trim().is_empty(), "{}.{what} is empty in KO", lesson.id);
                if ko.chars().count() > 20 {
                    assert!(has_hangul(ko), "{}.{what} has no Hangul: {ko}", lesson.id);
                }
                assert_eq!(ko.matches('{').count(), en.matches('{').count(), "{}.{what}", lesson.id);
            }
        }
    }

    /// The presenter screen has a note for every lesson's start and each of
    /// its try steps, in both languages, and the Korean ones are Korean.
    #[test]
    fn every_lesson_has_presenter_notes_for_each_step() {
        for lesson in all() {
            for language in [Language::En, Language::Ko] {
                let notes =
                    notes(lesson.id, language).unwrap_or_else(|| panic!("{}: no {language:?} notes", lesson.id));
                assert_eq!(notes.steps.len(), lesson.tries.len() + 1, "{} ({language:?}): start + each try", lesson.id);
                for (step, note) in notes.steps.iter().enumerate() {
                    for (what, text) in [("shows", note.shows), ("point_at", note.point_at)] {
                        assert!(!text.trim().is_empty(), "{} step {step} ({language:?}): {what} is empty", lesson.id);
                        if language == Language::Ko {
                            assert!(has_hangul(text), "{} step {step}: {what} has no Hangul: {text}", lesson.id);
                        }
                    }
                }
            }
        }
        assert!(note("address-modes", 3, Language::Ko).is_some());
        assert!(note("address-modes", 4, Language::En).is_none());
    }

    #[test]
    fn ids_are_unique_and_link_safe_and_slides_run_from_one() {
        let all = all();
        let mut ids: Vec<&str> = all.iter().map(|l| l.id).collect();
        assert!(ids.iter().all(|id| id.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')));
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), all.len());
        assert!(all.iter().all(|l| !l.tries.is_empty() && l.tries.len() <= 3), "1 to 3 things to try");
        let slides: Vec<u8> = all.iter().map(|l| l.slide).collect();
        assert_eq!(slides, (1..=all.len() as u8).collect::<Vec<_>>(), "each slide once, none missing");
        assert_eq!(find("magnification").map(|(_, l)| l.extra), Some(LessonExtra::Magnification1d));
        assert_eq!(all.first().map(|l| l.id), Some("textures-and-formats"));
    }

    #[test]
    fn each_topic_holds_only_its_own_lessons_and_their_words() {
        for topic in crate::TOPICS {
            for lesson in topic.lessons() {
                assert_eq!(lesson.scene, topic.id(), "{} is in {}'s folder", lesson.id, topic.folder());
            }
            for language in Language::ALL {
                let words = topic.lesson_words(language);
                let ids: Vec<&str> = words.iter().map(|t| t.id).collect();
                let want: Vec<&str> = topic.lessons().iter().map(|l| l.id).collect();
                assert_eq!(ids, want, "{}: {language:?} words lesson for lesson", topic.id());
                for (lesson, text) in topic.lessons().iter().zip(words) {
                    assert_eq!(text.tries.len(), lesson.tries.len(), "{}: one sentence per try", lesson.id);
                    assert!(!text.title.is_empty() && !text.explanation.is_empty() && !text.formula.is_empty());
                }
            }
        }
        assert_eq!(text("magnification", Language::En).map(|t| t.id), Some("magnification"));
        assert!(text("magnification", Language::Ko).is_some_and(|t| t.formula.contains("32.38")));
        assert!(text("no-such-lesson", Language::Ko).is_none());
    }
}
