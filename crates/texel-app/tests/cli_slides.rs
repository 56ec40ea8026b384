//! `texel slides` renders every lesson's start and each try step, in the
//! lecture's order, as the audience view shows it: the files are as many
//! as the lessons' steps, the index names each with its link, and each
//! file's picture is what `texel render --link` renders for that link,
//! under a caption band with the lesson's words in it.

use std::path::Path;
use std::process::{Command, Output};

const WIDTH: u32 = 320;
const HEIGHT: u32 = 180;

fn texel(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_texel")).env("LANG", "C").args(args).output().expect("the texel binary runs")
}

fn succeeded(output: &Output, what: &str) {
    assert!(
        output.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
}

fn png(path: &Path) -> image::RgbaImage {
    image::open(path).unwrap_or_else(|err| panic!("{}: {err}", path.display())).to_rgba8()
}

/// The index's rows: (file, link).
fn rows(index: &str) -> Vec<(String, String)> {
    index
        .lines()
        .filter(|line| line.starts_with("| ["))
        .map(|line| {
            let cells: Vec<&str> = line.split(" | ").collect();
            let file = cells[0].trim_start_matches("| [").split(']').next().unwrap_or_default().to_owned();
            let link = cells.last().unwrap_or(&"").trim_end_matches(" |").trim_matches('`').to_owned();
            (file, link)
        })
        .collect()
}

#[test]
fn every_lesson_step_is_a_slide_of_the_audience_view() {
    let out = std::env::temp_dir().join(format!("texel-slides-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let size = [WIDTH.to_string(), HEIGHT.to_string()];
    let dir = out.to_string_lossy().to_string();
    let made = texel(&["slides", "--out", &dir, "--width", &size[0], "--height", &size[1]]);
    succeeded(&made, "texel slides");
    let lessons = texel_topics::lessons();
    let steps: usize = lessons.iter().map(|lesson| lesson.tries.len() + 1).sum();
    let index = std::fs::read_to_string(out.join("index.md")).expect("index.md");
    let rows = rows(&index);
    assert_eq!(rows.len(), steps, "one row per lesson step:\n{index}");
    let pngs = std::fs::read_dir(&out)
        .expect("the folder")
        .filter(|entry| entry.as_ref().is_ok_and(|entry| entry.path().extension().is_some_and(|ext| ext == "png")));
    assert_eq!(pngs.count(), steps, "one file per lesson step");
    // In the lecture's order: each lesson's start, then its steps.
    let expected: Vec<String> = lessons
        .iter()
        .enumerate()
        .flat_map(|(index, lesson)| {
            (0..=lesson.tries.len()).map(move |step| format!("{:02}-{}-{step}.png", index + 1, lesson.id))
        })
        .collect();
    assert_eq!(rows.iter().map(|(file, _)| file.clone()).collect::<Vec<_>>(), expected);

    // The caption band is the bottom 16 % (`present::stage_view::layout`); the picture above it.
    let picture_height = HEIGHT - (HEIGHT as f32 * 0.16).round() as u32;
    let mut captions = Vec::new();
    // A lesson's start, a try step, and the lecture's last step.
    for (file, link) in [&rows[0], &rows[1], rows.last().expect("rows")] {
        let slide = png(&out.join(file));
        assert_eq!(slide.dimensions(), (WIDTH, HEIGHT), "{file}");
        let render_path = out.join(format!("render-{file}"));
        let height = picture_height.to_string();
        let rendered = texel(&[
            "render",
            "--link",
            link,
            "--width",
            &size[0],
            "--height",
            &height,
            "--out",
            &render_path.to_string_lossy(),
        ]);
        succeeded(&rendered, &format!("texel render --link {link}"));
        let render = png(&render_path);
        let mut worst = 0u8;
        for (x, y, pixel) in render.enumerate_pixels() {
            let shown = slide.get_pixel(x, y);
            for channel in 0..3 {
                worst = worst.max(pixel[channel].abs_diff(shown[channel]));
            }
        }
        assert!(worst <= 1, "{file}: the picture differs from `texel render --link {link}` by {worst}/255");
        let band: Vec<u8> = (picture_height..HEIGHT)
            .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
            .map(|(x, y)| slide.get_pixel(x, y)[0])
            .collect();
        let lit = band.iter().filter(|value| **value > 128).count();
        assert!(lit > 50, "{file}: the caption band has no words in it ({lit} light pixels)");
        captions.push(band);
    }
    assert_ne!(captions[0], captions[2], "another lesson, another caption");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn korean_slides_and_bad_arguments() {
    let out = std::env::temp_dir().join(format!("texel-slides-ko-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let dir = out.to_string_lossy().to_string();
    let lesson = texel_topics::lessons()[0];
    let made =
        texel(&["slides", "--out", &dir, "--lang", "ko", "--lesson", lesson.id, "--width", "320", "--height", "180"]);
    succeeded(&made, "texel slides --lang ko");
    let index = std::fs::read_to_string(out.join("index.md")).expect("index.md");
    assert_eq!(rows(&index).len(), lesson.tries.len() + 1, "only that lesson:\n{index}");
    let title = texel_topics::lesson::text(lesson.id, texel_core::words::language::Language::Ko).expect("words").title;
    assert!(index.contains(title), "the Korean title in the index:\n{index}");
    let _ = std::fs::remove_dir_all(&out);
    for (args, says) in [
        (vec!["--lang", "fr"], "the languages are en and ko"),
        (vec!["--lesson", "no-such-lesson"], "no lesson is called `no-such-lesson`"),
        (vec!["--width", "100000"], "between 16 and"),
    ] {
        let mut all = vec!["slides", "--out", &dir];
        all.extend(args);
        let output = texel(&all);
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(says), "{all:?}: {stderr}");
    }
}
