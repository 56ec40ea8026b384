//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, LessonExtra, lesson};

pub static LESSONS: &[Lesson] = &[
    lesson(
        20,
        "normal-mapping-motivation",
        super::ID,
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.enabled=false"],
        &[&["normal_map.enabled=true"]],
    ),
    Lesson {
        extra: LessonExtra::NormalCompression,
        ..lesson(
            21,
            "normal-maps",
            super::ID,
            &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=normal_map"],
            &[&["normal_map.view=lit"], &["normal_map.flip_green=true"]],
        )
    },
    lesson(
        22,
        "texture-space",
        super::ID,
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=tangent_normal"],
        &[&["normal_map.strength=2"]],
    ),
    Lesson {
        extra: LessonExtra::TangentInputLayout,
        ..lesson(
            23,
            "vertex-tangent-space",
            super::ID,
            &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.show_tbn=true"],
            &[&["normal_map.tbn_length=0.6"]],
        )
    },
    lesson(
        24,
        "tangent-to-object-space",
        super::ID,
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=world_normal"],
        &[&["normal_map.view=lit"], &["normal_map.light_angle=270"]],
    ),
    // The stand's wall: its world normals, and in the panel one texel through TBN and back.
    Lesson {
        extra: LessonExtra::TangentToWorld,
        ..lesson(
            25,
            "tangent-to-world",
            super::ID,
            &[
                "normal_map.layout=stand",
                "normal_map.camera=orbit",
                "normal_map.view=tangent_normal",
                "normal_map.show_tbn=true",
            ],
            &[&["normal_map.view=world_normal"], &["normal_map.enabled=false"]],
        )
    },
    lesson(26, "normal-map-shader", super::ID, &[], &[&["normal_map.two_channel=true"], &["normal_map.strength=0"]]),
];
