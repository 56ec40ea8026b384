//! `texel code`: the code panel's text for a scene, a lesson (and one of its
//! try steps) or a link's state: the sampler tab, then every step of the
//! resource path, titled in the language asked for. The code is
//! `texel_render::code::scene_code`'s, the panel's own.

use anyhow::{Context, bail};
use std::path::PathBuf;
use texel_core::lecture::language::Language;
use texel_render::GpuContext;
use texel_topics::registry;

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
    let language =
        Language::from_tag(&args.lang).with_context(|| format!("`{}` is not a language: en or ko", args.lang))?;
    let catalogue = language.catalogue();
    let lesson = match args.lesson.as_deref() {
        Some(id) => Some(
            texel_topics::lesson::find(id)
                .map(|(_, lesson)| lesson)
                .with_context(|| format!("no lesson is called `{id}`; `texel lessons` lists them"))?,
        ),
        None => None,
    };
    let entry = registry::find(lesson.map_or(args.scene.as_str(), |lesson| lesson.scene))?;
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let mut scene = (entry.create)(&gpu)?;
    if let Some(path) = &args.open {
        let (name, bytes) = crate::file_open::read_path(path).map_err(anyhow::Error::msg)?;
        eprintln!("{}", scene.open_file(&gpu, &name, bytes)?);
    }
    let tried: &[&str] = match (lesson, args.try_step) {
        (Some(lesson), Some(n)) => lesson
            .tries
            .get(n.wrapping_sub(1))
            .copied()
            .with_context(|| format!("lesson `{}` has try steps 1 to {}", lesson.id, lesson.tries.len()))?,
        (None, Some(_)) => bail!("--try needs --lesson"),
        (_, None) => &[],
    };
    let sets: Vec<&str> = lesson
        .map_or(&[][..], |lesson| lesson.set)
        .iter()
        .chain(tried)
        .copied()
        .chain(args.assignments.iter().map(String::as_str))
        .collect();
    texel_render::scene::apply_assignments(scene.as_mut(), &sets)?;
    let code = texel_render::code::scene_code(scene.as_mut(), &gpu.caps, catalogue.code)
        .with_context(|| format!("the {} scene shows no texture", entry.name))?;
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
