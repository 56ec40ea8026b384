//! One frame of a topic from the command line: the arguments every frame
//! command shares (`texel render`, `texel inspect`), where they put the
//! model (every way in goes through `Model::apply`), the scene they make,
//! and `texel render` itself.

use anyhow::{Context, bail};
use std::path::PathBuf;
use texel_core::link::Link;
use texel_model::{Command, Model};
use texel_render::{FrameInfo, GpuContext, scene::render_to_image};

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

pub(super) fn parse_time(text: &str) -> Result<f32, String> {
    let max = MAX_TIME_SECONDS;
    match text.parse::<f32>() {
        Ok(time) if (0.0..=max).contains(&time) => Ok(time),
        Ok(_) => Err(format!("the time must be between 0 and {max} seconds")),
        Err(_) => Err(format!("`{text}` is not a number of seconds")),
    }
}

/// Applies `commands` to `model`, stopping at the first refusal (the CLI
/// does not fall back: what it was asked must be what it renders).
pub fn apply_or_bail(model: &mut Model, commands: Vec<Command>, what: &str) -> anyhow::Result<()> {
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
/// A link from the site (the whole address or its `#...` part), refused
/// when it has parts that are not Texel Lab's: the command line does not
/// fall back.
pub fn read_link(address: &str) -> Result<Link, String> {
    let fragment = address.split_once('#').map_or(address, |(_, fragment)| fragment);
    let link = Link::parse(fragment);
    if !link.ignored.is_empty() {
        return Err(format!("the link's parts `{}` are not Texel Lab's", link.ignored.join("&")));
    }
    Ok(link)
}

/// file, the seed and each `--set`, in that order.
pub fn frame_model(args: &RenderArgs) -> anyhow::Result<Model> {
    let mut model = Model::default();
    match &args.link {
        Some(address) => {
            let link = read_link(address).map_err(anyhow::Error::msg)?;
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
pub fn scene_for(
    gpu: &GpuContext,
    model: &Model,
    open: Option<&std::path::Path>,
) -> anyhow::Result<Box<dyn texel_render::Scene>> {
    let mut scene = (model.topic().scene().create)(gpu)?;
    let Some(path) = open else {
        scene.set_state(model.state());
        return Ok(scene);
    };
    // As in the app: what opening the file changes in the scene's state (the
    // filtering plane's `texture=opened`) is taken up, on top of the model's state.
    let (name, bytes) = crate::file_open::read_path(path).map_err(anyhow::Error::msg)?;
    let before = scene.state().to_json();
    eprintln!("{}", scene.open_file(gpu, &name, bytes)?);
    let opened = texel_core::state::diff_assignments(&before, &scene.state().to_json());
    scene.set_state(model.state());
    let opened: Vec<&str> = opened.iter().map(String::as_str).collect();
    texel_render::scene::assign(scene.as_mut(), &opened)?;
    Ok(scene)
}

pub fn render(args: &RenderArgs) -> anyhow::Result<()> {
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
