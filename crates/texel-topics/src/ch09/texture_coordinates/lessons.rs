//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, LessonExtra, lesson};

pub static LESSONS: &[Lesson] = &[
    lesson(
        2,
        "texture-coordinates",
        super::ID,
        &[],
        &[&["perspective=false"], &["vertices.1.uv=[2,0]", "vertices.2.uv=[0,2]"], &["vertices.1.depth=1"]],
    ),
    // Each vertex's TexC is the two floats at byte 24 of its vertex: editing them moves the texture.
    Lesson {
        extra: LessonExtra::TexCoordInputLayout,
        ..lesson(
            3,
            "vertex-texture-coordinates",
            super::ID,
            &[],
            &[&["vertices.1.uv=[0.5,0]"], &["vertices.2.uv=[0,0.5]"]],
        )
    },
];
