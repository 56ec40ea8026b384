//! `texel slides`: every lesson's start and each of its try steps as the
//! audience view shows it (the scene above the caption band, drawn by the
//! same painter, `present::stage_view`), as PNG files, with an index naming
//! each, for an instructor who lectures from their own slides.

use anyhow::{Context, bail};
use std::fmt::Write as _;
use std::path::PathBuf;
use texel_model::{Command, Model, Refusal, SlideMove};
use texel_render::{FrameInfo, GpuContext, RenderTarget};

use crate::present::stage_view::{self, Caption, Marks};

/// The format the slides are drawn in: UNORM, so the scene's displayed
/// bytes (its sRGB target read as UNORM) are copied unchanged.
const SLIDE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const MAX_SIDE: u32 = 8192;

#[derive(Clone, Debug, clap::Args)]
pub struct SlidesArgs {
    /// The folder the PNG files and `index.md` go into (made if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// The caption's language: `en` or `ko`.
    #[arg(long, default_value = "en")]
    pub lang: String,
    #[arg(long, default_value_t = 1920)]
    pub width: u32,
    #[arg(long, default_value_t = 1080)]
    pub height: u32,
    /// Only this lesson (`texel lessons` lists them).
    #[arg(long)]
    pub lesson: Option<String>,
    /// Adapter to render on: part of its name or backend (`llvmpipe`, `nvidia`, `vulkan`, `gl`).
    #[arg(long)]
    pub adapter: Option<String>,
}

/// One slide: where it is in the lecture and its file.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Slide {
    pub file: String,
    pub lesson_number: usize,
    pub lesson: &'static str,
    pub step: usize,
    pub title: String,
    /// The link to the same state (`texel render --link` renders its picture).
    pub link: String,
}

/// The file name of a lesson's step: `03-static-samplers-1.png`.
pub fn file_name(number: usize, lesson: &str, step: usize) -> String {
    format!("{number:02}-{lesson}-{step}.png")
}

pub fn run(args: &SlidesArgs) -> anyhow::Result<()> {
    let language = super::language_arg(&args.lang)?;
    if !(16..=MAX_SIDE).contains(&args.width) || !(16..=MAX_SIDE).contains(&args.height) {
        bail!("`--width` and `--height` must be between 16 and {MAX_SIDE} pixels");
    }
    let lessons = texel_topics::lessons();
    let only = match &args.lesson {
        Some(id) => Some(
            texel_topics::lesson::find(id)
                .with_context(|| format!("no lesson is called `{id}`; `texel lessons` lists them"))?
                .0,
        ),
        None => None,
    };
    crate::i18n::set_language(language);
    std::fs::create_dir_all(&args.out).with_context(|| format!("making {}", args.out.display()))?;
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let mut painter = SlidePainter::new(&gpu, language == crate::i18n::Language::Ko);
    let mut model = Model::default();
    let first = only.map_or(1, |index| index + 1);
    apply(&mut model, Command::Slide(SlideMove::Lesson(first)))?;
    let mut scene: Option<(&str, Box<dyn texel_render::Scene>)> = None;
    let mut slides = Vec::new();
    loop {
        let index = model.lesson_index().context("the lecture left its lessons")?;
        let topic = model.topic().id();
        if scene.as_ref().is_none_or(|(open, _)| *open != topic) {
            scene = Some((topic, (model.topic().scene().create)(&gpu)?));
        }
        let (_, scene) = scene.as_mut().context("no scene")?;
        scene.set_state(model.state());
        let image = painter.slide(&gpu, scene.as_mut(), &model, (args.width, args.height))?;
        let lesson = lessons[index];
        let slide = Slide {
            file: file_name(index + 1, lesson.id, model.step()),
            lesson_number: index + 1,
            lesson: lesson.id,
            step: model.step(),
            title: Caption::of(&model).title,
            link: model.link().to_fragment(),
        };
        let path = args.out.join(&slide.file);
        image::save_buffer(&path, &image, args.width, args.height, image::ExtendedColorType::Rgba8)
            .with_context(|| format!("writing {}", path.display()))?;
        slides.push(slide);
        let events = model.apply(Command::Slide(SlideMove::Next));
        match texel_model::refusals(&events).next() {
            Some(Refusal::LectureEnd) => break,
            Some(refusal) => bail!("the lecture's next step: {refusal}"),
            None if only.is_some() && model.lesson_index() != only => break,
            None => {}
        }
    }
    let errors = gpu.errors.take();
    if !errors.is_empty() {
        bail!("the GPU reported errors while rendering: {}", errors.join("; "));
    }
    let index = args.out.join("index.md");
    std::fs::write(&index, index_text(&slides, args)).with_context(|| format!("writing {}", index.display()))?;
    println!(
        "wrote {} slides ({} x {}, {}) and {} on {} ({})",
        slides.len(),
        args.width,
        args.height,
        language.code(),
        index.display(),
        gpu.caps.adapter_name,
        gpu.caps.backend_label()
    );
    Ok(())
}

fn apply(model: &mut Model, command: Command) -> anyhow::Result<()> {
    match texel_model::refusals(&model.apply(command)).next() {
        Some(refusal) => bail!("{refusal}"),
        None => Ok(()),
    }
}

/// `index.md`: one row per file, in the lecture's order.
fn index_text(slides: &[Slide], args: &SlidesArgs) -> String {
    let mut text = format!(
        "# Texel Lab: the lecture's slides ({} x {}, {})\n\nEach file is the audience view of one step: a lesson's start (step 0) or the picture after its try step. `texel render --link LINK` renders the same state without the caption.\n\n| file | lesson | step | title | link |\n|---|---|---|---|---|\n",
        args.width, args.height, args.lang
    );
    for slide in slides {
        let _ = writeln!(
            text,
            "| [{0}]({0}) | {1} `{2}` | {3} | {4} | `{5}` |",
            slide.file,
            slide.lesson_number,
            slide.lesson,
            slide.step,
            slide.title.replace('|', "\\|"),
            slide.link
        );
    }
    text
}

/// Draws the audience view without a window: the scene into its target,
/// then egui (the stage painter) into a texture read back as RGBA.
struct SlidePainter {
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
    /// Only on devices that cannot view the sRGB target as UNORM (as the viewport's).
    blit: Option<texel_render::target::DisplayBlit>,
}

impl SlidePainter {
    fn new(gpu: &GpuContext, korean: bool) -> Self {
        let ctx = egui::Context::default();
        ctx.set_fonts(crate::fonts::native_definitions(korean));
        let options = egui_wgpu::RendererOptions { dithering: false, ..Default::default() };
        let renderer = egui_wgpu::Renderer::new(&gpu.device, SLIDE_FORMAT, options);
        let blit = (!gpu.caps.view_formats).then(|| texel_render::target::DisplayBlit::new(gpu));
        // One pixel a point: the stage is laid out in the slide's own pixels.
        ctx.set_pixels_per_point(1.0);
        Self { ctx, renderer, blit }
    }

    /// The stage of `model` at `width` x `height` pixels, as RGBA8 rows.
    fn slide(
        &mut self,
        gpu: &GpuContext,
        scene: &mut dyn texel_render::Scene,
        model: &Model,
        (width, height): (u32, u32),
    ) -> anyhow::Result<Vec<u8>> {
        let (picture_width, picture_height) = stage_view::picture_size(width, height);
        let target = RenderTarget::new(gpu, picture_width, picture_height, self.blit.as_ref())?;
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        scene.render(gpu, &mut encoder, &target, FrameInfo { time: model.clock().time, interactive: false });
        target.update_display(&mut encoder, self.blit.as_ref());
        gpu.queue.submit([encoder.finish()]);
        let picture =
            self.renderer.register_native_texture(&gpu.device, target.display_view(), wgpu::FilterMode::Nearest);
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32));
        let input = egui::RawInput { screen_rect: Some(screen), ..Default::default() };
        let caption = Caption::of(model);
        let marks = Marks { inspect: model.inspected(), ..Marks::default() };
        let mut output = self.ctx.run_ui(input, |ui| {
            stage_view::paint(ui.painter(), screen, Some(picture), &caption, &marks);
        });
        let jobs = self.ctx.tessellate(output.shapes, 1.0);
        for (id, deltas) in &output.textures_delta.set {
            for delta in deltas {
                self.renderer.update_texture(&gpu.device, &gpu.queue, *id, delta);
            }
        }
        let out = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("texel_app::slides::slide"),
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: SLIDE_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = out.create_view(&Default::default());
        let screen_descriptor = egui_wgpu::ScreenDescriptor { size_in_pixels: [width, height], pixels_per_point: 1.0 };
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let extra = self.renderer.update_buffers(&gpu.device, &gpu.queue, &mut encoder, &jobs, &screen_descriptor);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("texel_app::slides::egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            });
            self.renderer.render(&mut pass.forget_lifetime(), &jobs, &screen_descriptor);
        }
        gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        let pixels = texel_render::target::read_texture(gpu, &out, 4)?;
        for id in &output.textures_delta.free {
            self.renderer.free_texture(id);
        }
        self.renderer.free_texture(&picture);
        output.textures_delta.clear();
        Ok(pixels)
    }
}
