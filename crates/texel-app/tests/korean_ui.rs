//! The UI in Korean, drawn as a user sees it: the scene picker and a lesson
//! with the Hangul font the site ships. egui_kittest fails on any glyph the
//! fonts lack (a box), and the picture is compared with a golden image that
//! was looked at when it was blessed (`TEXEL_BLESS=1`).

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::i18n::{self, Language};
use texel_app::panels;
use texel_topics::lesson as lessons;

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/goldens/korean_panel.png");
/// Mean difference per channel (of 255) the picture may have from the golden:
/// the same fonts and tessellation give the same pixels; a driver's rounding a little.
const MEAN_LIMIT: f64 = 1.0;

struct Shown {
    lecture: panels::lecture::LecturePanel,
    scene: &'static str,
    fonts_set: bool,
}

fn korean_harness() -> Harness<'static, Shown> {
    i18n::set_language(Language::Ko);
    let lecture = panels::lecture::LecturePanel::new();
    let current = lessons::find("magnification").map(|(index, _)| index);
    let mut harness = Harness::builder().with_size(egui::vec2(420.0, 900.0)).wgpu().build_ui_state(
        move |ui, shown: &mut Shown| {
            if !shown.fonts_set {
                // The app's fonts for Korean (they take effect from the next frame).
                texel_app::fonts::ensure_language(ui.ctx(), Language::Ko);
                shown.fonts_set = true;
                return;
            }
            i18n::set_language(Language::Ko);
            ui.heading("Texel Lab");
            ui.weak(i18n::ui().app_subtitle);
            panels::section(ui, i18n::ui().section_scene, |ui| {
                if let Some(entry) = panels::scene_picker::ui(ui, shown.scene) {
                    shown.scene = entry.name;
                }
            });
            let text = i18n::lecture();
            panels::section(ui, text.lecture, |ui| {
                shown.lecture.ui(ui, text, current);
            });
        },
        Shown { lecture, scene: "crate", fonts_set: false },
    );
    harness.run();
    harness
}

#[test]
fn the_scene_picker_and_a_lesson_show_hangul() {
    let mut harness = korean_harness();
    // The Korean words are on screen (the accessibility tree has the labels as drawn).
    let picker = texel_topics::find("filtering").expect("the filtering topic").words(Language::Ko).title;
    harness.get_by_label(picker).click();
    harness.run();
    assert_eq!(harness.state().scene, "filtering", "the Korean picker picks scenes");
    let lesson = texel_topics::lesson::text("magnification", Language::Ko).expect("a Korean lesson");
    harness.get_by_label_contains(lesson.title);
    let image = harness.render().expect("the harness renders on the test's GPU (lavapipe: mesa-vulkan-drivers)");
    compare_with_golden(&image);
}

fn compare_with_golden(image: &image::RgbaImage) {
    if std::env::var("TEXEL_BLESS").is_ok_and(|value| value == "1") {
        image.save(GOLDEN).expect("writing the golden");
        eprintln!("blessed {GOLDEN}: look at it before committing");
        return;
    }
    let golden = image::open(GOLDEN)
        .unwrap_or_else(|err| panic!("no golden {GOLDEN} ({err}); `TEXEL_BLESS=1` writes it: look at it first"))
        .to_rgba8();
    assert_eq!(golden.dimensions(), image.dimensions(), "the picture's size changed");
    let total: u64 = golden.as_raw().iter().zip(image.as_raw()).map(|(a, b)| u64::from(a.abs_diff(*b))).sum();
    let mean = total as f64 / golden.as_raw().len() as f64;
    if mean > MEAN_LIMIT {
        let path = std::env::temp_dir().join("korean_panel.actual.png");
        let _ = image.save(&path);
        panic!(
            "the Korean panel differs from its golden by {mean:.2} of 255 a channel (limit {MEAN_LIMIT}); see {}",
            path.display()
        );
    }
}

#[test]
fn every_scene_has_korean_words() {
    for topic in texel_topics::TOPICS {
        let words = topic.words(Language::Ko);
        let (title, summary) = (words.title, words.summary);
        assert!(title.chars().any(|c| ('\u{ac00}'..='\u{d7a3}').contains(&c)), "{title}");
        assert!(summary.chars().any(|c| ('\u{ac00}'..='\u{d7a3}').contains(&c)), "{summary}");
    }
}
