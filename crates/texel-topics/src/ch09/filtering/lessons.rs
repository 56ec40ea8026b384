//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, LessonExtra, lesson};

pub static LESSONS: &[Lesson] = &[
    // The coloured chain through a view: the colours say which of the resource's levels each pixel reads.
    Lesson {
        inspect: Some([0.4, 0.47]),
        ..lesson(
            7,
            "srv-mip-range",
            super::ID,
            &["texture=coloured_mips", "sampler.filter=MIN_MAG_MIP_POINT"],
            &[
                &["srv.most_detailed_mip=2", "srv.mip_levels=3"],
                &["srv.most_detailed_mip=0", "srv.mip_levels=-1", "srv.resource_min_lod_clamp=2"],
                &["srv.resource_min_lod_clamp=0", "sampler.min_lod=2"],
            ],
        )
    },
    Lesson {
        extra: LessonExtra::Magnification1d,
        // A pixel of the magnified close-up in the corner.
        inspect: Some([0.9, 0.85]),
        ..lesson(
            9,
            "magnification",
            super::ID,
            &[],
            &[&["sampler.filter=MIN_MAG_MIP_POINT"], &["sampler.filter=MIN_MAG_MIP_POINT", "lod_heat_map=true"]],
        )
    },
    // The receding plane far off, where the texture is minified several levels.
    Lesson {
        inspect: Some([0.4, 0.47]),
        ..lesson(
            10,
            "minification",
            super::ID,
            &["texture=coloured_mips", "sampler.filter=MIN_MAG_MIP_LINEAR"],
            &[&["sampler.filter=MIN_MAG_LINEAR_MIP_POINT"], &["texture=checker", "sampler.max_lod=0"]],
        )
    },
    Lesson {
        inspect: Some([0.4, 0.47]),
        ..lesson(
            11,
            "anisotropic-filtering",
            super::ID,
            &["sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"],
            &[&["sampler.filter=MIN_MAG_MIP_LINEAR"], &["sampler.filter=ANISOTROPIC", "texture=coloured_mips"]],
        )
    },
];
