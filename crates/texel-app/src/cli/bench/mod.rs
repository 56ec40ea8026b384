//! `texel bench`: each scene rendered offscreen frame after frame, beside
//! the baseline quad (`texel_render::baseline`) on the same target in the
//! same run. Per frame it times the CPU's update and encoding, the GPU's
//! work from timestamp queries (where the adapter has them) and the whole
//! frame submitted and waited for; it reports medians, the ratio of each
//! scene to the baseline, and with `--json` one object per scene for
//! `cargo xtask bench`.

mod ui;

use serde::Serialize;
use texel_render::gpu_timer::GpuTimer;
use texel_render::{FrameInfo, GpuContext, RenderTarget, SceneEntry};
use texel_topics::registry;

#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Scenes to measure (default: all).
    #[arg(long)]
    pub(crate) scene: Vec<String>,
    #[arg(long, default_value_t = 1920)]
    pub(crate) width: u32,
    #[arg(long, default_value_t = 1080)]
    pub(crate) height: u32,
    /// Frames measured per scene, after a warm-up of a tenth as many.
    #[arg(long, default_value_t = 300)]
    pub(crate) frames: u32,
    #[arg(long)]
    pub(crate) adapter: Option<String>,
    /// Also measure each scene with the texel inspector reading a pixel back
    /// every frame (its worst case: the app inspects only on a click), beside
    /// the same scene without, in the same run.
    #[arg(long)]
    pub(crate) inspect: bool,
    /// Instead of the scenes' render passes: the whole app's frame (its
    /// `ui`: the side panel, the viewport's update, encode and picture) in a
    /// window of --width x --height points, beside the bare shell's UI.
    #[arg(long)]
    pub(crate) ui: bool,
    /// One JSON object per line (the adapter, then each scene) instead of text.
    #[arg(long)]
    pub(crate) json: bool,
    /// Instead of the scenes: open this DDS file as the viewer does (read it,
    /// validate it, upload it natively where the device has its format, else
    /// decode on the CPU), waiting for the GPU each time; the median of 10.
    #[arg(long, value_name = "DDS")]
    pub(crate) open: Option<std::path::PathBuf>,
}

/// Medians over the measured frames, in ms.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Timings {
    /// The CPU's update and encoding of one frame.
    pub cpu_ms: f64,
    /// The GPU's work for one frame, from timestamps (none without them).
    pub gpu_ms: Option<f64>,
    /// One frame submitted and waited for (CPU + driver + GPU).
    pub frame_ms: f64,
    pub frame_p95_ms: f64,
    pub frames: usize,
}

#[derive(Debug, Serialize)]
struct SceneReport<'a> {
    scene: &'a str,
    what: &'a str,
    timings: Timings,
    baseline: Timings,
    /// scene / baseline.
    cpu_ratio: f64,
    gpu_ratio: Option<f64>,
}

pub(crate) fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(0.0)
}

/// What one frame encodes: a scene (optionally inspected) or the baseline.
enum Work<'a> {
    Scene { scene: &'a mut dyn texel_render::Scene, inspect: bool },
    Baseline(&'a texel_render::baseline::BaselineQuad),
}

fn measure(
    gpu: &GpuContext,
    target: &RenderTarget,
    timer: &mut Option<GpuTimer>,
    mut work: Work<'_>,
    frames: u32,
) -> anyhow::Result<Timings> {
    let (mut cpu, mut gpu_times, mut whole) = (Vec::new(), Vec::new(), Vec::new());
    let warm_up = (frames / 10).max(1);
    let size = target.size();
    for frame in 0..warm_up + frames {
        let started = std::time::Instant::now();
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_app::bench::encoder") });
        let span = timer.as_mut().and_then(|timer| timer.begin(&mut encoder));
        let time = frame as f32 / 60.0;
        match &mut work {
            Work::Scene { scene, .. } => {
                scene.render(gpu, &mut encoder, target, FrameInfo { time, interactive: false })
            }
            Work::Baseline(quad) => quad.render(&mut encoder, target),
        }
        if let (Some(timer), Some(span)) = (timer.as_mut(), span.as_ref()) {
            timer.end(&mut encoder, span);
        }
        let command_buffer = encoder.finish();
        let cpu_ms = started.elapsed().as_secs_f64() * 1000.0;
        gpu.queue.submit([command_buffer]);
        if let (Some(timer), Some(span)) = (timer.as_mut(), span) {
            timer.submitted(span);
        }
        if let Work::Scene { scene, inspect: true } = &mut work
            && let Some(pending) = scene.inspect_pixel(gpu, size, [size.0 / 2, size.1 / 2], time)
        {
            pending.wait(gpu)?;
        }
        gpu.device
            .poll(wgpu::PollType::Wait { submission_index: None, timeout: None })
            .map_err(|e| anyhow::anyhow!("waiting for the GPU: {e}"))?;
        let gpu_ms = timer.as_mut().and_then(|timer| timer.poll(gpu));
        if frame >= warm_up {
            whole.push(started.elapsed().as_secs_f64() * 1000.0);
            cpu.push(cpu_ms);
            gpu_times.extend(gpu_ms);
        }
    }
    let frame_ms = median(&mut whole);
    let frame_p95_ms = whole.get(((whole.len().max(1) - 1) as f64 * 0.95) as usize).copied().unwrap_or(0.0);
    Ok(Timings {
        cpu_ms: median(&mut cpu),
        gpu_ms: (!gpu_times.is_empty()).then(|| median(&mut gpu_times)),
        frame_ms,
        frame_p95_ms,
        frames: whole.len(),
    })
}

pub fn bench(args: &BenchArgs) -> anyhow::Result<()> {
    let entries: Vec<&SceneEntry> = if args.scene.is_empty() {
        registry::scenes().collect()
    } else {
        args.scene.iter().map(|name| registry::find(name)).collect::<Result<_, _>>()?
    };
    if args.ui {
        return ui::bench_ui(args, &entries);
    }
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    if let Some(path) = &args.open {
        return open_file(&gpu, path, args.json);
    }
    let target = RenderTarget::new(&gpu, args.width, args.height, None)?;
    let mut timer = GpuTimer::new(&gpu, "texel_app::bench");
    let quad = texel_render::baseline::BaselineQuad::new(&gpu)?;
    let timestamps = if timer.is_some() {
        "GPU time from timestamp queries"
    } else {
        "no timestamp queries: GPU time not available"
    };
    if args.json {
        let header = serde_json::json!({
            "adapter": gpu.caps.adapter_label(), "backend": gpu.caps.backend_label(),
            "width": args.width, "height": args.height, "timestamps": timer.is_some(),
            "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
        });
        println!("{header}");
    } else {
        println!(
            "bench: {} x {} on {} ({}); {timestamps}; medians of {} frames",
            args.width,
            args.height,
            gpu.caps.adapter_label(),
            gpu.caps.backend_label(),
            args.frames
        );
    }
    let baseline = measure(&gpu, &target, &mut timer, Work::Baseline(&quad), args.frames)?;
    report(args, "baseline-quad", "", baseline, baseline);
    for entry in entries {
        let mut scene = (entry.create)(&gpu)?;
        let plain =
            measure(&gpu, &target, &mut timer, Work::Scene { scene: scene.as_mut(), inspect: false }, args.frames)?;
        report(args, entry.name, "", plain, baseline);
        if args.inspect && scene.can_inspect() {
            let inspected =
                measure(&gpu, &target, &mut timer, Work::Scene { scene: scene.as_mut(), inspect: true }, args.frames)?;
            report(args, entry.name, "+inspect", inspected, baseline);
            if !args.json {
                println!(
                    "bench: {:<14} inspecting every frame costs {:+.1} % of the frame",
                    entry.name,
                    (inspected.frame_ms / plain.frame_ms - 1.0) * 100.0
                );
            }
        }
    }
    let errors = gpu.errors.take();
    if !errors.is_empty() {
        anyhow::bail!("the GPU reported errors while benchmarking: {}", errors.join("; "));
    }
    Ok(())
}

/// `texel bench --open FILE`: read + validate + upload (or decode), median of 10.
fn open_file(gpu: &GpuContext, path: &std::path::Path, json: bool) -> anyhow::Result<()> {
    const RUNS: usize = 10;
    let limits = texel_core::dds::DdsLimits::default();
    let mut times = Vec::with_capacity(RUNS);
    let mut upload_path = String::new();
    let mut size = (0, 0, 0);
    for _ in 0..RUNS {
        let start = std::time::Instant::now();
        let bytes = std::fs::read(path).map_err(|err| anyhow::anyhow!("{}: {err}", path.display()))?;
        let file = texel_core::dds::DdsFile::parse_owned(bytes, &limits)?;
        let uploaded = texel_render::dds_upload::upload_dds(gpu, "texel_app::bench::open", &file)?;
        gpu.queue.submit([]);
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        times.push(start.elapsed().as_secs_f64() * 1000.0);
        upload_path = uploaded.path.describe(file.format_name());
        size = (file.width(), file.height(), file.mip_levels());
    }
    let median_ms = median(&mut times);
    let (width, height, mips) = size;
    if json {
        let line = serde_json::json!({
            "open": path.display().to_string(), "width": width, "height": height, "mips": mips,
            "path": upload_path, "median_ms": median_ms, "runs": RUNS,
            "adapter": gpu.caps.adapter_label(), "backend": gpu.caps.backend_label(),
        });
        println!("{line}");
    } else {
        println!(
            "bench: opening {} ({width} x {height}, {mips} levels) takes {median_ms:.1} ms (median of {RUNS}): {upload_path}",
            path.display()
        );
    }
    let errors = gpu.errors.take();
    if !errors.is_empty() {
        anyhow::bail!("the GPU reported errors while opening the file: {}", errors.join("; "));
    }
    Ok(())
}

fn report(args: &BenchArgs, scene: &str, what: &str, timings: Timings, baseline: Timings) {
    let gpu_ratio = timings.gpu_ms.zip(baseline.gpu_ms).map(|(scene, base)| scene / base.max(1e-6));
    let cpu_ratio = timings.cpu_ms / baseline.cpu_ms.max(1e-6);
    if args.json {
        let line = SceneReport { scene, what, timings, baseline, cpu_ratio, gpu_ratio };
        println!("{}", serde_json::to_string(&line).unwrap_or_default());
        return;
    }
    let gpu = match (timings.gpu_ms, gpu_ratio) {
        (Some(ms), Some(ratio)) => format!("GPU {ms:.3} ms ({ratio:.2}x the baseline)"),
        _ => "GPU not available".to_owned(),
    };
    println!(
        "bench: {:<14} {gpu}; CPU (update + encode) {:.3} ms ({cpu_ratio:.2}x); frame {:.3} ms, p95 {:.3} ms ({:.0} FPS); {} frames",
        format!("{scene}{}", if what.is_empty() { String::new() } else { format!(" {what}") }),
        timings.cpu_ms,
        timings.frame_ms,
        timings.frame_p95_ms,
        1000.0 / timings.frame_ms.max(1e-6),
        timings.frames
    );
}
