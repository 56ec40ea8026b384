//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, lesson};

pub static LESSONS: &[Lesson] = &[lesson(
    19,
    "hills-and-waves",
    super::ID,
    &[],
    &[
        &["texture_transforms.materials.water.translation_per_second=[0,0]"],
        &["texture_transforms.objects.land.scale=[1,1]"],
    ],
)];
