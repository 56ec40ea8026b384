//! `texel code`: the code panel's text for a scene, a lesson (and one of its
//! try steps) or a link's state: the sampler tab, then every step of the
//! resource path, titled in the language asked for. The code is
//! `texel_render::code::scene_code`'s, the panel's own.

use anyhow::{Context, bail};
use std::path::PathBuf;
use texel_model::Command;
use texel_render::GpuContext;

#[derive(Debug, clap::Args)]
pub struct CodeArgs {
    #[arg(long, default_value = "crate")]
    scene: String,
    /// A file for the scene to open first (a PNG, JPEG or DDS texture).
    #[arg(long)]
    open: Option<PathBuf>,
    #[arg(long = "set", value_name = "PATH=VALUE")]
    assignments: Vec<String>,
    /// Start from a lesson (its scene and state).
    #[arg(long)]
    lesson: Option<String>,
    /// With --lesson: apply its try step N (1, 2, ...) after its start.
    #[arg(long = "try", value_name = "N")]
    try_step: Option<usize>,
    /// Only this step: sampler, load, srv, materials (normal-map), root-signature, back-buffer (lit scenes),
    /// draw, shader, texconv.
    #[arg(long)]
    step: Option<String>,
    /// The language of the titles and notes (the code is the same in both): en or ko.
    #[arg(long, default_value = "en")]
    lang: String,
    /// GPU adapter by part of its name or backend.
    #[arg(long)]
    adapter: Option<String>,
}

pub fn code(args: &CodeArgs) -> anyhow::Result<()> {
    let language = super::language_arg(&args.lang)?;
    let catalogue = language.catalogue();
    let mut model = texel_model::Model::default();
    let open = match &args.lesson {
        Some(lesson) => Command::OpenLesson(lesson.clone()),
        None => Command::SwitchTopic(args.scene.clone()),
    };
    super::frame::apply_or_bail(&mut model, vec![open], "`--scene` / `--lesson`")?;
    match (args.lesson.is_some(), args.try_step) {
        (true, Some(n)) => {
            super::frame::apply_or_bail(&mut model, vec![Command::TryStep(n.wrapping_sub(1))], "`--try`")?
        }
        (false, Some(_)) => bail!("--try needs --lesson"),
        (_, None) => {}
    }
    for assignment in &args.assignments {
        let assign = Command::Assign(vec![assignment.clone()]);
        super::frame::apply_or_bail(&mut model, vec![assign], &format!("`--set {assignment}`"))?;
    }
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let mut scene = super::frame::scene_for(&gpu, &model, args.open.as_deref())?;
    let code = texel_render::code::scene_code(scene.as_mut(), &gpu, catalogue.code)
        .with_context(|| format!("the {} scene shows no texture", model.topic().id()))?;
    let sampler = code.sampler_text(catalogue.code_sampler_tab, catalogue.code);
    match args.step.as_deref() {
        None => print!("{sampler}{}", texel_core::lecture::code_path::as_text(&code.steps)),
        Some("sampler") => print!("{sampler}"),
        Some(id) => {
            let steps: Vec<_> = code.steps.iter().filter(|s| s.id == id).cloned().collect();
            if steps.is_empty() {
                let known: Vec<&str> = std::iter::once("sampler").chain(code.steps.iter().map(|s| s.id)).collect();
                bail!("no step is called `{id}`; steps are: {}", known.join(", "));
            }
            print!("{}", texel_core::lecture::code_path::as_text(&steps));
        }
    }
    Ok(())
}
