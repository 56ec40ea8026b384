//! The native command line: render any scene and state to PNG, list the
//! scenes, print a scene's state; with no arguments, the desktop app.

use anyhow::{Context, bail};
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use texel_core::link::Link;
use texel_model::{Command, Model};
use texel_render::{FrameInfo, GpuContext, scene::render_to_image};
use texel_topics::registry;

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
    /// A JSON state file (as `texel state` prints) laid over the lesson's or the scene's start
    /// (missing fields keep it), before any `--set`.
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
        Some(Action::App { scene, lesson }) => run_app(Link { scene, lesson, ..Link::default() }),
        Some(Action::Render(args)) => render(&args),
        Some(Action::Bench(args)) => crate::cli_bench::bench(&args),
        Some(Action::Sample(args)) => crate::cli_sample::run(&args),
        Some(Action::Dds(args)) => crate::cli_dds::run(&args),
        Some(Action::Code(args)) => crate::cli_code::code(&args),
        Some(Action::Inspect(args)) => crate::cli_inspect::run(&args),
        Some(Action::Lessons) => {
            let language = crate::i18n::language();
            for lesson in texel_topics::lessons() {
                let title = texel_topics::lesson::text(lesson.id, language).map_or("", |t| t.title);
                println!("{:<28} {:<14} {title}", lesson.id, lesson.scene);
            }
            Ok(())
        }
        Some(Action::Scenes) => {
            for entry in registry::scenes() {
                println!("{:<16} {}", entry.name, crate::scene_words(entry).1);
            }
            Ok(())
        }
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

fn print_state(scene: &str) -> anyhow::Result<()> {
    let entry = registry::find(scene)?;
    println!("{}", serde_json::to_string_pretty(&(entry.default_state)())?);
    Ok(())
}

/// Applies `commands` to `model`, stopping at the first refusal (the CLI
/// does not fall back: what it was asked must be what it renders).
pub(crate) fn apply_or_bail(model: &mut Model, commands: Vec<Command>, what: &str) -> anyhow::Result<()> {
    for command in commands {
        if let Some(refusal) = texel_model::refusals(&model.apply(command)).next() {
            let hint = match refusal {
                texel_model::Refusal::UnknownLesson(_) => "; `texel lessons` lists them",
                _ => "",
            };
            bail!("{what}: {refusal}{hint}");
        }
    }
    Ok(())
}

/// Where a frame's arguments put the model: the link's topic, lesson and
/// settings, or the lesson's (or the `--scene`'s) start; then the state
/// file, the seed and each `--set`, in that order.
pub(crate) fn frame_model(args: &RenderArgs) -> anyhow::Result<Model> {
    let mut model = Model::default();
    match &args.link {
        Some(address) => {
            let fragment = address.split_once('#').map_or(address.as_str(), |(_, fragment)| fragment);
            let link = Link::parse(fragment);
            if !link.ignored.is_empty() {
                bail!("the link's parts `{}` are not Texel Lab's", link.ignored.join("&"));
            }
            // `--lesson` and `--scene` where the link names neither.
            let link = Link {
                lesson: link.lesson.clone().or_else(|| args.lesson.clone()),
                scene: link.scene.clone().or_else(|| Some(args.scene.clone())),
                ..link
            };
            let opens = texel_model::link_commands(&link);
            apply_or_bail(&mut model, opens, "the link")?;
        }
        None => {
            let open = match &args.lesson {
                Some(lesson) => Command::OpenLesson(lesson.clone()),
                None => Command::SwitchTopic(args.scene.clone()),
            };
            apply_or_bail(&mut model, vec![open], "`--scene` / `--lesson`")?;
        }
    }
    if let Some(path) = &args.state {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading the state file {}", path.display()))?;
        let file: serde_json::Value =
            serde_json::from_str(&text).with_context(|| format!("{} is not valid JSON", path.display()))?;
        apply_or_bail(&mut model, vec![Command::SetState(file)], &format!("the state file {}", path.display()))?;
    }
    if let Some(seed) = args.seed {
        apply_or_bail(&mut model, vec![Command::Assign(vec![format!("seed={seed}")])], "`--seed`")?;
    }
    for assignment in &args.assignments {
        apply_or_bail(&mut model, vec![Command::Assign(vec![assignment.clone()])], &format!("`--set {assignment}`"))?;
    }
    apply_or_bail(&mut model, vec![Command::Clock(texel_model::ClockCommand::SetTime(args.time))], "`--time`")?;
    Ok(model)
}

/// The model's topic's scene on `gpu`, with `open` opened first (the DDS
/// viewer fits its state to the file) and then the model's state.
pub(crate) fn scene_for(
    gpu: &GpuContext,
    model: &Model,
    open: Option<&std::path::Path>,
) -> anyhow::Result<Box<dyn texel_render::Scene>> {
    let mut scene = (model.topic().scene().create)(gpu)?;
    if let Some(path) = open {
        let (name, bytes) = crate::file_open::read_path(path).map_err(anyhow::Error::msg)?;
        eprintln!("{}", scene.open_file(gpu, &name, bytes)?);
    }
    scene.set_state(model.state());
    Ok(scene)
}

fn render(args: &RenderArgs) -> anyhow::Result<()> {
    let model = frame_model(args)?;
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let mut scene = scene_for(&gpu, &model, args.open.as_deref())?;
    let image = render_to_image(
        &gpu,
        scene.as_mut(),
        args.width,
        args.height,
        FrameInfo { time: model.clock().time, interactive: false },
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
        model.topic().id(),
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
