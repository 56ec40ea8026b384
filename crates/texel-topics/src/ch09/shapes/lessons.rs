//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, lesson};

/// Chapter 8's LitColumns colours (Colors::ForestGreen, LightSteelBlue,
/// LightGray), which TexColumns replaces by white so the texture shows as it is.
const CHAPTER_8_ALBEDOS: [&str; 3] = [
    "materials.bricks0.diffuse_albedo=[0.1333,0.5451,0.1333,1]",
    "materials.stone0.diffuse_albedo=[0.6902,0.7686,0.8706,1]",
    "materials.tile0.diffuse_albedo=[0.8275,0.8275,0.8275,1]",
];

pub static LESSONS: &[Lesson] =
    &[lesson(17, "render-items", super::ID, &[], &[&["textures.box=bricks0"], &CHAPTER_8_ALBEDOS])];
