//! The lessons that open this topic: each one's place in the lecture's
//! slides, its starting `path=value` assignments and its "try this" steps.
//! Their words are in `words.rs` (`LESSONS_EN`, `LESSONS_KO`).

use crate::lesson::{Lesson, lesson};

pub static LESSONS: &[Lesson] = &[
    // A pixel left of and above the [0, 1] square: its taps show the address mode at work.
    Lesson {
        inspect: Some([0.35, 0.3]),
        ..lesson(
            12,
            "address-modes",
            super::ID,
            &[],
            &[
                &["sampler.address_u=mirror"],
                &["sampler.address_u=border", "sampler.address_v=border"],
                &["layout=five_up"],
            ],
        )
    },
    // A BORDER sampler: black fits a static sampler, blue needs the sampler heap, white fits again.
    Lesson {
        inspect: Some([0.35, 0.3]),
        ..lesson(
            14,
            "sampler-heap",
            super::ID,
            &["sampler.address_u=border", "sampler.address_v=border", "sampler.border_color=[0,0,0,1]"],
            &[&["sampler.border_color=[0,0,1,1]"], &["sampler.border_color=[1,1,1,1]"]],
        )
    },
];
