//! The native command line: render any scene and state to PNG, list the
//! scenes, print a scene's state; with no arguments, the desktop app.

mod bench;
mod check;
mod code;
mod dds;
mod frame;
mod inspect;
mod sample;
pub mod slides;

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use texel_core::link::Link;
use texel_topics::registry;

pub use frame::RenderArgs;

#[derive(Debug, Parser)]
#[command(name = "texel", version, about = "Texel Lab: the texturing lecture's scenes, rendered with wgpu")]
struct Cli {
    #[command(subcommand)]
    command: Option<Action>,
}

#[derive(Debug, Subcommand)]
enum Action {
    /// Open the desktop app (the default without arguments).
    App {
        /// Scene to start with.
        #[arg(long)]
        scene: Option<String>,
        /// Lesson to start with (`texel lessons` lists them): its scene and state.
        #[arg(long)]
        lesson: Option<String>,
        /// Teach with it: a second window is the audience view (the scene with a large caption, for
        /// the projector), this one the presenter's (notes, clock, a small copy). PageDown/PageUp
        /// step through the lecture, B blanks, F full screen, I inspector, hold L for the laser.
        #[arg(long)]
        present: bool,
    },
    /// Render one frame of a scene to a PNG file, without a window.
    Render(RenderArgs),
    /// Frame benchmark: render a scene offscreen many times and report frame times.
    Bench(bench::BenchArgs),
    /// One sample from the CPU reference sampler (and with --gpu from the GPU), with the taps it used.
    Sample(sample::SampleArgs),
    /// DDS files: `dds info FILE`, `dds decode FILE --mip N --out level.png`, `dds encode IN.png --format bc7 --out OUT.dds`.
    Dds(dds::DdsArgs),
    /// Print the lecture's D3D12 code path (C++, HLSL, texconv) for a scene's texture and sampler,
    /// with the wgpu / WGSL that runs here; `--open FILE` for your own texture.
    Code(code::CodeArgs),
    /// List the scenes (their topics, in the site's order); `--json` for scripts.
    Scenes {
        /// One JSON array: each scene's name, title and summary.
        #[arg(long)]
        json: bool,
    },
    /// List the lecture's lessons in the slides' order: id, scene, title.
    Lessons,
    /// List the book's exercises: id, the book's number, scene, title.
    Exercises {
        /// Instead, each exercise's start and solution as links (`id<TAB>start|solution<TAB>link`):
        /// a grader's smoke test, and what `cargo xtask bench-grading` grades.
        #[arg(long)]
        links: bool,
    },
    /// Grade students' links (the browser's check): a verdict a link as text, JSON Lines,
    /// Gradescope's results.json or CSV; exit status 0 when all pass.
    Check(check::CheckArgs),
    /// The texel inspector for one pixel: uv, texC, derivatives, LOD, mips, taps and weights, the CPU
    /// reference against what the GPU sampled, and in the lit scenes the lighting.
    Inspect(inspect::InspectArgs),
    /// Figures for slides: every lesson's start and each try step as the audience view shows it
    /// (PNG files with the caption), and an index.md naming each file.
    Slides(slides::SlidesArgs),
    /// Print a scene's default state as JSON (edit it and pass it to `render --state`).
    State {
        #[arg(long)]
        scene: String,
    },
}

/// The language a `--lang` option names (`en`, `ko`, `ko-KR`...).
fn language_arg(tag: &str) -> anyhow::Result<crate::i18n::Language> {
    crate::i18n::Language::from_tag(tag).ok_or_else(|| anyhow::anyhow!("`--lang {tag}`: the languages are en and ko"))
}

pub fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = Cli::parse();
    let result = match cli.command {
        None => run_app(Link::default(), false),
        Some(Action::App { scene, lesson, present }) => run_app(Link { scene, lesson, ..Link::default() }, present),
        Some(Action::Render(args)) => frame::render(&args),
        Some(Action::Slides(args)) => slides::run(&args),
        Some(Action::Bench(args)) => bench::bench(&args),
        Some(Action::Sample(args)) => sample::run(&args),
        Some(Action::Dds(args)) => dds::run(&args),
        Some(Action::Code(args)) => code::code(&args),
        Some(Action::Inspect(args)) => inspect::run(&args),
        Some(Action::Lessons) => {
            let language = crate::i18n::language();
            for lesson in texel_topics::lessons() {
                let title = texel_topics::lesson::text(lesson.id, language).map_or("", |t| t.title);
                println!("{:<28} {:<14} {title}", lesson.id, lesson.scene);
            }
            Ok(())
        }
        Some(Action::Scenes { json }) => print_scenes(json),
        Some(Action::Exercises { links: true }) => {
            for exercise in texel_topics::exercises() {
                for (name, link) in check::reference_links(exercise.id) {
                    println!("{}\t{name}\t{link}", exercise.id);
                }
            }
            Ok(())
        }
        Some(Action::Exercises { links: false }) => {
            let language = crate::i18n::language();
            for exercise in texel_topics::exercises() {
                let title = texel_topics::exercise::text(exercise.id, language).map_or("", |t| t.title);
                println!("{:<20} {:<6} {:<20} {title}", exercise.id, exercise.book, exercise.topic);
            }
            Ok(())
        }
        Some(Action::Check(args)) => check::run(&args),
        Some(Action::State { scene }) => print_state(&scene),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

/// The scenes, one line each, or (`json`) as the JSON array that the
/// browser benchmark reads instead of a list of its own.
fn print_scenes(json: bool) -> anyhow::Result<()> {
    if json {
        let scenes: Vec<serde_json::Value> = registry::scenes()
            .map(|entry| {
                let (title, summary) = crate::scene_words(entry);
                serde_json::json!({ "name": entry.name, "title": title, "summary": summary })
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&scenes)?);
    } else {
        for entry in registry::scenes() {
            println!("{:<16} {}", entry.name, crate::scene_words(entry).1);
        }
    }
    Ok(())
}

fn print_state(scene: &str) -> anyhow::Result<()> {
    let entry = registry::find(scene)?;
    println!("{}", serde_json::to_string_pretty(&(entry.default_state)())?);
    Ok(())
}

/// The desktop app. After a lost GPU device the app saves and closes its
/// window, and this loop opens a new one (a new device and egui renderer)
/// on the saved state.
fn run_app(link: Link, present: bool) -> anyhow::Result<()> {
    let mut link = link;
    loop {
        let options = eframe::NativeOptions {
            viewport: egui::ViewportBuilder::default().with_title("Texel Lab").with_inner_size([1280.0, 800.0]),
            renderer: eframe::Renderer::Wgpu,
            wgpu_options: crate::setup::wgpu_configuration(),
            ..Default::default()
        };
        let opened = link.clone();
        eframe::run_native(
            "Texel Lab",
            options,
            Box::new(move |cc| {
                cc.egui_ctx.set_fonts(crate::fonts::native_definitions(false));
                let mut app = crate::app::TexelApp::new(cc, &opened)?;
                crate::fonts::ensure_language(&cc.egui_ctx, crate::i18n::language());
                if present {
                    app.start_presenting(crate::present::now_ms());
                }
                Ok(Box::new(app))
            }),
        )
        .map_err(|err| anyhow::anyhow!("the desktop app could not start: {err}"))?;
        if !crate::recovery::take_restart() {
            return Ok(());
        }
        crate::recovery::mark_recovered();
        // The saved state, not the command line's link, is where the app was.
        link = Link::default();
    }
}

#[cfg(test)]
mod tests {
    use super::frame::{frame_model, parse_time};
    use super::*;
    use texel_model::Model;

    fn model_of(argv: &[&str]) -> anyhow::Result<Model> {
        match Cli::parse_from(["texel", "render"].iter().chain(argv)).command {
            Some(Action::Render(args)) => frame_model(&args),
            other => panic!("parsed as {other:?}"),
        }
    }

    #[test]
    fn state_builds_from_defaults_and_assignments() {
        let model =
            model_of(&["--set", "camera.radius=4", "--set", "sampler.filter=MIN_MAG_MIP_POINT"]).expect("valid");
        let state = model.state_json();
        assert_eq!(state["camera"]["radius"], 4.0);
        assert_eq!(state["sampler"]["filter"], "MIN_MAG_MIP_POINT");
        let err = model_of(&["--set", "camera.radios=4"]).err().map(|err| err.to_string()).unwrap_or_default();
        assert!(err.starts_with("`--set camera.radios=4`: the state has no field `camera.radios`"), "{err}");
        assert!(model_of(&["--set", "radius"]).is_err());
        assert!(model_of(&["--scene", "teapot"]).is_err());
    }

    #[test]
    fn a_lesson_sets_its_scene_and_state_before_the_sets() {
        let model = model_of(&["--lesson", "minification", "--set", "sampler.max_lod=2"]).expect("valid");
        assert_eq!(model.topic().id(), "filtering");
        let state = model.state_json();
        assert_eq!(state["texture"], "coloured_mips");
        assert_eq!(state["sampler"]["max_lod"], 2.0);
        assert!(model_of(&["--lesson", "no-such"]).is_err());
    }

    #[test]
    fn a_link_opens_its_lesson_and_settings_and_the_sets_come_after() {
        let link = "https://example.invalid/#lesson=minification&set=sampler.max_lod=1&set=camera.radius=3";
        let model = model_of(&["--link", link, "--set", "camera.radius=5"]).expect("valid");
        assert_eq!((model.topic().id(), model.lesson().map(|l| l.id)), ("filtering", Some("minification")));
        assert_eq!(
            (model.state_json()["sampler"]["max_lod"].clone(), model.state_json()["camera"]["radius"].clone()),
            (1.0.into(), 5.0.into())
        );
        assert!(model_of(&["--link", "#scene=crate&zzz"]).is_err(), "parts that are not Texel Lab's");
        assert!(model_of(&["--link", "#lesson=nowhere"]).is_err(), "no fallback on the command line");
    }

    #[test]
    fn times_outside_the_simulated_range_are_refused() {
        assert_eq!(parse_time("2.5"), Ok(2.5));
        assert!(parse_time("-1").is_err());
        assert!(parse_time("1e9").is_err());
        assert!(parse_time("NaN").is_err());
        assert!(parse_time("soon").is_err());
    }
}
