//! The native command line: render any scene and state to PNG, list the
//! scenes, print a scene's state; with no arguments, the desktop app.

use anyhow::{Context, bail};
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use texel_core::link::Link;
use texel_render::{FrameInfo, GpuContext, SceneEntry, scene::render_to_image};
use texel_topics::registry;

#[derive(Debug, Parser)]
#[command(name = "texel", version, about = "Texel Lab: the texturing lecture's scenes, rendered with wgpu")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Open the desktop app (the default without arguments).
    App {
        /// Scene to start with.
        #[arg(long)]
        scene: Option<String>,
        /// Lesson to start with (`texel lessons` lists them): its scene and state.
        #[arg(long)]
        lesson: Option<String>,
    },
    /// Render one frame of a scene to a PNG file, without a window.
    Render(RenderArgs),
    /// Frame benchmark: render a scene offscreen many times and report frame times.
    Bench(crate::cli_bench::BenchArgs),
    /// One sample from the CPU reference sampler (and with --gpu from the GPU), with the taps it used.
    Sample(crate::cli_sample::SampleArgs),
    /// DDS files: `dds info FILE`, `dds decode FILE --mip N --out level.png`, `dds encode IN.png --format bc7 --out OUT.dds`.
    Dds(crate::cli_dds::DdsArgs),
    /// Print the lecture's D3D12 code path (C++, HLSL, texconv) for a scene's texture and sampler,
    /// with the wgpu / WGSL that runs here; `--open FILE` for your own texture.
    Code(crate::cli_code::CodeArgs),
    /// List the scenes.
    Scenes,
    /// List the lecture's lessons in the slides' order: id, scene, title.
    Lessons,
    /// The texel inspector for one pixel: uv, texC, derivatives, LOD, mips, taps and weights, the CPU
    /// reference against what the GPU sampled, and in the lit scenes the lighting.
    Inspect(crate::cli_inspect::InspectArgs),
    /// Print a scene's default state as JSON (edit it and pass it to `render --state`).
    State {
        #[arg(long)]
        scene: String,
    },
}

#[derive(Clone, Debug, clap::Args)]
pub struct RenderArgs {
    #[arg(long, default_value = "crate")]
    pub scene: String,
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    #[arg(long, default_value_t = 720)]
    pub height: u32,
    #[arg(long, default_value = "texel.png")]
    pub out: PathBuf,
    /// A JSON state file (as `texel state` prints; missing fields keep their defaults).
    #[arg(long)]
    pub state: Option<PathBuf>,
    /// A file for the scene to open first (the DDS viewer: a .dds file).
    #[arg(long)]
    pub open: Option<PathBuf>,
    /// Set one part of the state, e.g. `--set camera.radius=4 --set sampler.filter=MIN_MAG_MIP_POINT`.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub assignments: Vec<String>,
    /// Start from a lesson (`texel lessons` lists them): its scene and state, before any `--set`.
    #[arg(long)]
    pub lesson: Option<String>,
    /// Seconds into the scene's animation (0 to 86400).
    #[arg(long, default_value_t = 0.0, value_parser = parse_time)]
    pub time: f32,
    /// A link from the site's "Copy link" button (the whole address or its
    /// `#scene=...&set=...` part): its scene, lesson and settings, before any `--set`.
    #[arg(long)]
    pub link: Option<String>,
    /// Seed of the scene's random source (the waves' disturbances): same seed and time, same picture.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Adapter to render on: part of its name or backend (`llvmpipe`, `lavapipe`, `nvidia`, `vulkan`, `gl`).
    #[arg(long)]
    pub adapter: Option<String>,
}

/// Latest `--time`: a day. The water reaches any time in the cost of two
/// simulated minutes (older waves have died away), and an f32 still
/// resolves a day to 8 ms.
const MAX_TIME_SECONDS: f32 = 86_400.0;

fn parse_time(text: &str) -> Result<f32, String> {
    let max = MAX_TIME_SECONDS;
    match text.parse::<f32>() {
        Ok(time) if (0.0..=max).contains(&time) => Ok(time),
        Ok(_) => Err(format!("the time must be between 0 and {max} seconds")),
        Err(_) => Err(format!("`{text}` is not a number of seconds")),
    }
}

pub fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = Cli::parse();
    let result = match cli.command {
        None => run_app(Link::default()),
        Some(Command::App { scene, lesson }) => run_app(Link { scene, lesson, ..Link::default() }),
        Some(Command::Render(args)) => render(&args),
        Some(Command::Bench(args)) => crate::cli_bench::bench(&args),
        Some(Command::Sample(args)) => crate::cli_sample::run(&args),
        Some(Command::Dds(args)) => crate::cli_dds::run(&args),
        Some(Command::Code(args)) => crate::cli_code::code(&args),
        Some(Command::Inspect(args)) => crate::cli_inspect::run(&args),
        Some(Command::Lessons) => {
            let language = crate::i18n::language();
            for lesson in texel_topics::lessons() {
                let title = texel_topics::lesson::text(lesson.id, language).map_or("", |t| t.title);
                println!("{:<28} {:<14} {title}", lesson.id, lesson.scene);
            }
            Ok(())
        }
        Some(Command::Scenes) => {
            for entry in registry::scenes() {
                println!("{:<16} {}", entry.name, crate::scene_words(entry).1);
            }
            Ok(())
        }
        Some(Command::State { scene }) => print_state(&scene),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

fn print_state(scene: &str) -> anyhow::Result<()> {
    let entry = registry::find(scene)?;
    println!("{}", serde_json::to_string_pretty(&(entry.default_state)())?);
    Ok(())
}

/// The scene's default state, then the state file, then each `--set`.
fn build_state(entry: &SceneEntry, args: &RenderArgs) -> anyhow::Result<serde_json::Value> {
    let mut state = (entry.default_state)();
    if let Some(path) = &args.state {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading the state file {}", path.display()))?;
        let file: serde_json::Value =
            serde_json::from_str(&text).with_context(|| format!("{} is not valid JSON", path.display()))?;
        texel_core::state::merge(&mut state, file);
    }
    let seed = args.seed.map(|seed| format!("seed={seed}"));
    let from_lesson =
        lesson(args.lesson.as_deref())?.map_or(&[][..], |lesson| lesson.set).iter().map(|set| (*set).to_owned());
    for assignment in from_lesson.collect::<Vec<_>>().iter().chain(seed.iter()).chain(&args.assignments) {
        texel_core::state::assign(&mut state, assignment).with_context(|| format!("`--set {assignment}`"))?;
    }
    Ok(state)
}

/// The lesson `--lesson` names (for `render` and `code`), if any.
fn lesson(id: Option<&str>) -> anyhow::Result<Option<&'static texel_topics::Lesson>> {
    let Some(id) = id else { return Ok(None) };
    match texel_topics::lesson::find(id) {
        Some((_, lesson)) => Ok(Some(lesson)),
        None => bail!("no lesson is called `{id}`; `texel lessons` lists them"),
    }
}

/// The scene a frame's arguments name (or their lesson's, or their link's) and its state.
pub(crate) fn frame_state(args: &RenderArgs) -> anyhow::Result<(&'static SceneEntry, serde_json::Value)> {
    let linked;
    let args = match &args.link {
        Some(address) => {
            linked = with_link(args, address)?;
            &linked
        }
        None => args,
    };
    let entry = registry::find(lesson(args.lesson.as_deref())?.map_or(args.scene.as_str(), |lesson| lesson.scene))?;
    Ok((entry, build_state(entry, args)?))
}

/// `args` with a link's scene, lesson and settings (its `set=` before the `--set`s).
fn with_link(args: &RenderArgs, address: &str) -> anyhow::Result<RenderArgs> {
    let fragment = address.split_once('#').map_or(address, |(_, fragment)| fragment);
    let link = Link::parse(fragment);
    if !link.ignored.is_empty() {
        bail!("the link's parts `{}` are not Texel Lab's", link.ignored.join("&"));
    }
    let mut linked = RenderArgs { link: None, ..args.clone() };
    if let Some(scene) = link.scene {
        linked.scene = scene;
    }
    if link.lesson.is_some() {
        linked.lesson = link.lesson;
    }
    linked.assignments = link.set.into_iter().chain(args.assignments.iter().cloned()).collect();
    Ok(linked)
}

fn render(args: &RenderArgs) -> anyhow::Result<()> {
    let (entry, state) = frame_state(args)?;
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let mut scene = (entry.create)(&gpu)?;
    if let Some(path) = &args.open {
        let (name, bytes) = crate::file_open::read_path(path).map_err(anyhow::Error::msg)?;
        let done = scene.open_file(&gpu, &name, bytes)?;
        eprintln!("{done}");
    }
    scene.set_state_json(state).context("the state does not fit this scene")?;
    let image = render_to_image(
        &gpu,
        scene.as_mut(),
        args.width,
        args.height,
        FrameInfo { time: args.time, interactive: false },
    )?;
    let errors = gpu.errors.take();
    if !errors.is_empty() {
        bail!("the GPU reported errors while rendering: {}", errors.join("; "));
    }
    image::save_buffer(&args.out, &image.pixels, image.width, image.height, image::ExtendedColorType::Rgba8)
        .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "wrote {} ({} x {}, scene {}) on {} ({})",
        args.out.display(),
        image.width,
        image.height,
        entry.name,
        gpu.caps.adapter_name,
        gpu.caps.backend_label()
    );
    Ok(())
}

/// The desktop app. After a lost GPU device the app saves and closes its
/// window, and this loop opens a new one (a new device and egui renderer)
/// on the saved state.
fn run_app(link: Link) -> anyhow::Result<()> {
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
                let app = crate::TexelApp::new(cc, &opened)?;
                crate::fonts::ensure_language(&cc.egui_ctx, crate::i18n::language());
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
    use super::*;

    fn args(assignments: &[&str]) -> RenderArgs {
        let argv = ["texel", "render"].into_iter().chain(assignments.iter().flat_map(|a| ["--set", a]));
        match Cli::parse_from(argv).command {
            Some(Command::Render(args)) => args,
            other => panic!("parsed as {other:?}"),
        }
    }

    #[test]
    fn state_builds_from_defaults_and_assignments() {
        let entry = registry::find("crate").expect("crate");
        let state = build_state(entry, &args(&["camera.radius=4", "sampler.filter=MIN_MAG_MIP_POINT"])).expect("valid");
        assert_eq!(state["camera"]["radius"], 4.0);
        assert_eq!(state["sampler"]["filter"], "MIN_MAG_MIP_POINT");
        assert!(build_state(entry, &args(&["camera.radios=4"])).is_err());
        assert!(build_state(entry, &args(&["radius"])).is_err());
    }

    #[test]
    fn a_lesson_sets_its_scene_and_state_before_the_sets() {
        let argv = ["texel", "render", "--lesson", "minification", "--set", "sampler.max_lod=2"];
        let Some(Command::Render(args)) = Cli::parse_from(argv).command else { panic!("a render command") };
        let entry =
            registry::find(lesson(args.lesson.as_deref()).expect("known").expect("given").scene).expect("registered");
        assert_eq!(entry.name, "filtering");
        let state = build_state(entry, &args).expect("valid");
        assert_eq!(state["texture"], "coloured_mips");
        assert_eq!(state["sampler"]["max_lod"], 2.0);
        let argv = ["texel", "render", "--lesson", "no-such"];
        let Some(Command::Render(args)) = Cli::parse_from(argv).command else { panic!("a render command") };
        assert!(lesson(args.lesson.as_deref()).is_err());
    }

    #[test]
    fn times_outside_the_simulated_range_are_refused() {
        assert_eq!(parse_time("2.5"), Ok(2.5));
        assert!(parse_time("-1").is_err());
        assert!(parse_time("1e9").is_err());
        assert!(parse_time("NaN").is_err());
        assert!(parse_time("soon").is_err());
    }

    #[test]
    fn state_files_overlay_the_defaults() {
        let mut base = serde_json::json!({"camera": {"radius": 2.5, "theta": 1.0}, "sampler": {"filter": "linear"}});
        texel_core::state::merge(&mut base, serde_json::json!({"camera": {"radius": 7}}));
        assert_eq!(base, serde_json::json!({"camera": {"radius": 7, "theta": 1.0}, "sampler": {"filter": "linear"}}));
    }
}
