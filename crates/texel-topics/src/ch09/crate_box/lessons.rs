//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, lesson};

pub static LESSONS: &[Lesson] = &[
    lesson(
        5,
        "texture-resources",
        super::ID,
        &["render_to_texture=true"],
        &[&["camera.radius=1.2", "camera.phi=1.5708", "camera.theta=4.7124"], &["render_to_texture=false"]],
    ),
    lesson(6, "srv-descriptor-heap", super::ID, &[], &[&["sampler.filter=MIN_MAG_MIP_LINEAR"]]),
    lesson(8, "binding-to-the-pipeline", super::ID, &[], &[&["texture_transforms.objects.box.scale=[2,2]"]]),
    lesson(
        13,
        "static-samplers",
        super::ID,
        &["camera.radius=1.2", "camera.phi=1.5708", "camera.theta=4.7124"],
        &[
            &["sampler.filter=MIN_MAG_MIP_LINEAR"],
            &["sampler.address_u=clamp", "sampler.address_v=clamp", "texture_transforms.objects.box.scale=[3,3]"],
        ],
    ),
    lesson(
        15,
        "sampling-in-a-shader",
        super::ID,
        &[],
        &[&["sampler.mip_lod_bias=3"], &["sampler.max_lod=0", "camera.radius=6"]],
    ),
    lesson(16, "crate-demo", super::ID, &[], &[&["light_strengths.0=0.1"], &["camera.radius=1.5"]]),
    lesson(
        18,
        "texture-transforms",
        super::ID,
        &["texture_transforms.objects.box.scale=[3,3]"],
        &[
            &["texture_transforms.objects.box.rotation_degrees=45"],
            &["texture_transforms.objects.box.translation_per_second=[0.25,0]"],
        ],
    ),
];
