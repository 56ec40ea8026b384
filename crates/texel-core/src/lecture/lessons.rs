//! The lecture track: the slides' topics in their order, each opening a
//! scene in a chosen state, with "try this" steps that change one setting.
//! The words are in the catalogue ([`super::catalogue`]), one per language;
//! this table holds only what is not words.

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
}

/// One lesson: the scene it opens, the `path=value` assignments of its
/// starting state, and for each "try this" step the assignments it makes.
#[derive(Clone, Copy, Debug)]
pub struct Lesson {
    /// Stable name for `#lesson=` links.
    pub id: &'static str,
    pub scene: &'static str,
    pub set: &'static [&'static str],
    pub extra: LessonExtra,
    pub tries: &'static [&'static [&'static str]],
    /// The texel inspector on, at this point of the picture (fractions of
    /// its width and height from the top left).
    pub inspect: Option<[f32; 2]>,
}

const fn lesson(
    id: &'static str,
    scene: &'static str,
    set: &'static [&'static str],
    tries: &'static [&'static [&'static str]],
) -> Lesson {
    Lesson { id, scene, set, extra: LessonExtra::None, tries, inspect: None }
}

/// The lecture "Direct3D Foundations 9: Texturing", slide by slide.
pub static LESSONS: &[Lesson] = &[
    Lesson {
        extra: LessonExtra::Formats,
        ..lesson("textures-and-formats", "dds-viewer", &[], &[&["channels=[true,false,false,false]"], &["mip=4"]])
    },
    lesson(
        "texture-coordinates",
        "texture-coordinates",
        &[],
        &[&["perspective=false"], &["vertices.1.uv=[2,0]", "vertices.2.uv=[0,2]"], &["vertices.1.depth=1"]],
    ),
    lesson("creating-and-loading", "dds-viewer", &[], &[&["mip=3", "zoom=8"], &["channels=[false,false,false,true]"]]),
    lesson("srv-descriptor-heap", "crate", &[], &[&["sampler.filter=MIN_MAG_MIP_LINEAR"]]),
    lesson("binding-to-the-pipeline", "crate", &[], &[&["texture_transforms.objects.box.scale=[2,2]"]]),
    Lesson {
        extra: LessonExtra::Magnification1d,
        // A pixel of the magnified close-up in the corner.
        inspect: Some([0.9, 0.85]),
        ..lesson(
            "magnification",
            "filtering",
            &[],
            &[&["sampler.filter=MIN_MAG_MIP_POINT"], &["sampler.filter=MIN_MAG_MIP_POINT", "lod_heat_map=true"]],
        )
    },
    // The receding plane far off, where the texture is minified several levels.
    Lesson {
        inspect: Some([0.4, 0.47]),
        ..lesson(
            "minification",
            "filtering",
            &["texture=coloured_mips", "sampler.filter=MIN_MAG_MIP_LINEAR"],
            &[&["sampler.filter=MIN_MAG_LINEAR_MIP_POINT"], &["texture=checker", "sampler.max_lod=0"]],
        )
    },
    Lesson {
        inspect: Some([0.4, 0.47]),
        ..lesson(
            "anisotropic-filtering",
            "filtering",
            &["sampler.filter=ANISOTROPIC", "sampler.max_anisotropy=16"],
            &[&["sampler.filter=MIN_MAG_MIP_LINEAR"], &["texture=coloured_mips"]],
        )
    },
    // A pixel left of and above the [0, 1] square: its taps show the address mode at work.
    Lesson {
        inspect: Some([0.35, 0.3]),
        ..lesson(
            "address-modes",
            "address-modes",
            &[],
            &[
                &["sampler.address_u=mirror"],
                &["sampler.address_u=border", "sampler.address_v=border"],
                &["layout=five_up"],
            ],
        )
    },
    lesson(
        "static-samplers",
        "crate",
        &["camera.radius=1.2", "camera.phi=1.5708", "camera.theta=4.7124"],
        &[
            &["sampler.filter=MIN_MAG_MIP_LINEAR"],
            &["sampler.address_u=clamp", "texture_transforms.objects.box.scale=[3,3]"],
        ],
    ),
    lesson(
        "sampling-in-a-shader",
        "crate",
        &[],
        &[&["sampler.mip_lod_bias=3"], &["sampler.max_lod=0", "camera.radius=6"]],
    ),
    lesson("crate-demo", "crate", &[], &[&["light_strengths.0=0.1"], &["camera.radius=1.5"]]),
    lesson(
        "texture-transforms",
        "crate",
        &["texture_transforms.objects.box.scale=[3,3]"],
        &[
            &["texture_transforms.objects.box.rotation_degrees=45"],
            &["texture_transforms.objects.box.translation_per_second=[0.25,0]"],
        ],
    ),
    lesson(
        "hills-and-waves",
        "hills-waves",
        &[],
        &[
            &["texture_transforms.materials.water.translation_per_second=[0,0]"],
            &["texture_transforms.objects.land.scale=[1,1]"],
        ],
    ),
    lesson(
        "normal-mapping-motivation",
        "normal-map",
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.enabled=false"],
        &[&["normal_map.enabled=true"]],
    ),
    Lesson {
        extra: LessonExtra::NormalCompression,
        ..lesson(
            "normal-maps",
            "normal-map",
            &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=normal_map"],
            &[&["normal_map.view=lit"], &["normal_map.flip_green=true"]],
        )
    },
    lesson(
        "texture-space",
        "normal-map",
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=tangent_normal"],
        &[&["normal_map.strength=2"]],
    ),
    Lesson {
        extra: LessonExtra::TangentInputLayout,
        ..lesson(
            "vertex-tangent-space",
            "normal-map",
            &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.show_tbn=true"],
            &[&["normal_map.tbn_length=0.6"]],
        )
    },
    lesson(
        "tangent-to-object-space",
        "normal-map",
        &["normal_map.layout=stand", "normal_map.camera=orbit", "normal_map.view=world_normal"],
        &[&["normal_map.view=lit"], &["normal_map.light_angle=270"]],
    ),
    lesson("normal-map-shader", "normal-map", &[], &[&["normal_map.two_channel=true"], &["normal_map.strength=0"]]),
];

/// The lesson called `id`.
pub fn find(id: &str) -> Option<(usize, &'static Lesson)> {
    LESSONS.iter().enumerate().find(|(_, lesson)| lesson.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_link_safe() {
        let mut ids: Vec<&str> = LESSONS.iter().map(|l| l.id).collect();
        assert!(ids.iter().all(|id| id.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')));
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), LESSONS.len());
        assert!(LESSONS.iter().all(|l| !l.tries.is_empty() && l.tries.len() <= 3), "1 to 3 things to try");
        assert_eq!(find("magnification").map(|(_, l)| l.extra), Some(LessonExtra::Magnification1d));
    }
}
