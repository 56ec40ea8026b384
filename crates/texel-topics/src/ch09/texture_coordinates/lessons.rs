//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, lesson};

pub static LESSONS: &[Lesson] = &[lesson(
    2,
    "texture-coordinates",
    super::ID,
    &[],
    &[&["perspective=false"], &["vertices.1.uv=[2,0]", "vertices.2.uv=[0,2]"], &["vertices.1.depth=1"]],
)];
