//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, LessonExtra, lesson};

pub static LESSONS: &[Lesson] = &[
    Lesson {
        extra: LessonExtra::Formats,
        ..lesson(1, "textures-and-formats", super::ID, &[], &[&["channels=[true,false,false,false]"], &["mip=4"]])
    },
    lesson(4, "creating-and-loading", super::ID, &[], &[&["mip=3", "zoom=8"], &["channels=[false,false,false,true]"]]),
];
