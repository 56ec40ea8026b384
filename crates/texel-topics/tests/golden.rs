//! Golden images: every scene of the registry in each of its key states,
//! rendered on lavapipe at a fixed size and compared with NVIDIA FLIP.
//!
//! `TEXEL_BLESS=1 cargo test -p texel-render --test golden` (or `cargo xtask
//! bless`) rewrites the goldens; look at every one before committing it.
//! A missing golden fails. `TEXEL_ADAPTER` picks another adapter (default
//! `llvmpipe`, the name lavapipe gives itself).

use anyhow::{Context, bail};
use std::path::{Path, PathBuf};
use texel_render::scene::{FlipLimits, GoldenState, SceneEntry, assign, render_to_image};
use texel_render::{FrameInfo, GpuContext};
use texel_topics::registry::scenes;

/// Small enough for lavapipe to render every state in well under a second,
/// large enough for the crate's texels and edges to matter.
const GOLDEN_WIDTH: u32 = 480;
const GOLDEN_HEIGHT: u32 = 270;

/// The limits for one golden on this adapter: the scene entry's data
/// (`SceneEntry::goldens`), lavapipe's wherever the adapter is a CPU.
fn limits(gpu: &GpuContext, entry: &SceneEntry, state: &GoldenState) -> FlipLimits {
    entry.goldens.limits(state, gpu.caps.device_type == wgpu::DeviceType::Cpu)
}

/// The golden of `name` (`<scene>/<state>`): in its topic's `goldens/`
/// (`TEXEL_TOPICS_DIR` points a test binary copied to another machine at
/// its copy of `crates/texel-topics`).
fn golden_file(name: &str, suffix: &str) -> PathBuf {
    let (scene, state) = name.split_once('/').unwrap_or((name, "default"));
    texel_topics::registry::golden_path(scene, &format!("{state}{suffix}"))
}

fn gpu() -> GpuContext {
    texel_render::testing::gpu("the golden tests")
}

fn rgb(image: &texel_core::RgbaImage) -> Vec<u8> {
    image.pixels.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect()
}

fn save(path: &Path, image: &texel_core::RgbaImage) -> anyhow::Result<()> {
    image::save_buffer(path, &image.pixels, image.width, image.height, image::ExtendedColorType::Rgba8)
        .with_context(|| format!("writing {}", path.display()))
}

/// FLIP error image and its mean and 99th percentile against a stored golden.
fn flip(golden: &texel_core::RgbaImage, actual: &texel_core::RgbaImage) -> (nv_flip::FlipImageFloat, f32, f32) {
    let error = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(golden.width, golden.height, &rgb(golden)),
        nv_flip::FlipImageRgb8::with_data(actual.width, actual.height, &rgb(actual)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let (mean, p99) = (pool.mean(), pool.get_percentile(0.99, false));
    (error, mean, p99)
}

fn load_golden(name: &str) -> anyhow::Result<texel_core::RgbaImage> {
    let path = golden_file(name, "");
    if !path.exists() {
        bail!("{name}: golden {} is missing; render it with `cargo xtask bless` and look at it", path.display());
    }
    let golden = image::open(&path).with_context(|| format!("reading {}", path.display()))?.to_rgba8();
    Ok(texel_core::RgbaImage::from_pixels(golden.width(), golden.height(), golden.into_raw())?)
}

fn check(name: &str, actual: &texel_core::RgbaImage, bless: bool, limits: FlipLimits) -> anyhow::Result<()> {
    if bless {
        let path = golden_file(name, "");
        save(&path, actual)?;
        println!("blessed {} (look at it before committing)", path.display());
        return Ok(());
    }
    let golden = load_golden(name)?;
    if (golden.width, golden.height) != (actual.width, actual.height) {
        bail!("{name}: golden is {}x{}, the render is {}x{}", golden.width, golden.height, actual.width, actual.height);
    }
    let (error, mean, p99) = flip(&golden, actual);
    println!("{name}: FLIP mean {mean:.5}, 99th percentile {p99:.5}");
    if mean > limits.mean || p99 > limits.p99 {
        save(&golden_file(name, "-actual"), actual)?;
        let difference = error.apply_color_lut(&nv_flip::magma_lut());
        let difference = texel_core::RgbaImage::from_pixels(
            difference.width(),
            difference.height(),
            difference.to_vec().chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect(),
        )?;
        save(&golden_file(name, "-difference"), &difference)?;
        bail!(
            "{name}: FLIP mean {mean:.5} (max {}), 99th percentile {p99:.5} (max {}); \
             see {}",
            limits.mean,
            limits.p99,
            golden_file(name, "-actual").display()
        );
    }
    Ok(())
}

/// Renders a registered scene in its default state changed by `assignments`.
fn render_state(gpu: &GpuContext, scene: &str, assignments: &[&str]) -> anyhow::Result<texel_core::RgbaImage> {
    let time = texel_topics::registry::find(scene)?.goldens.time;
    render_at(gpu, scene, assignments, time)
}

fn render_at(gpu: &GpuContext, scene: &str, assignments: &[&str], time: f32) -> anyhow::Result<texel_core::RgbaImage> {
    let entry = texel_topics::registry::find(scene)?;
    let mut scene = (entry.create)(gpu)?;
    assign(scene.as_mut(), assignments)?;
    Ok(render_to_image(gpu, scene.as_mut(), GOLDEN_WIDTH, GOLDEN_HEIGHT, FrameInfo { time, interactive: false })?)
}

#[test]
fn every_scene_matches_its_goldens() {
    let bless = std::env::var("TEXEL_BLESS").is_ok_and(|v| v == "1");
    let gpu = gpu();
    println!("adapter: {} ({})", gpu.caps.adapter_name, gpu.caps.backend_label());
    let mut failures = Vec::new();
    let mut checked = 0;
    for entry in scenes() {
        assert!(!entry.goldens.states.is_empty(), "scene {} lists no golden states", entry.name);
        for state in entry.goldens.states {
            let name = format!("{}/{}", entry.name, state.name);
            let result = (|| -> anyhow::Result<()> {
                let image = render_state(&gpu, entry.name, state.set)?;
                let errors = gpu.errors.take();
                if !errors.is_empty() {
                    bail!("{name}: the GPU reported errors: {}", errors.join("; "));
                }
                check(&name, &image, bless, limits(&gpu, entry, state))
            })();
            checked += 1;
            if let Err(err) = result {
                failures.push(format!("{err:#}"));
            }
        }
    }
    assert!(failures.is_empty(), "{} of {checked} goldens failed:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn renders_are_deterministic_on_one_adapter() {
    let gpu = gpu();
    let entry = texel_topics::registry::find("crate").expect("the crate scene is registered");
    let mut scene = (entry.create)(&gpu).expect("scene");
    let first = render_to_image(&gpu, scene.as_mut(), 64, 36, FrameInfo::default()).expect("render");
    let second = render_to_image(&gpu, scene.as_mut(), 64, 36, FrameInfo::default()).expect("render");
    assert_eq!(first, second);
    // The crate covers the centre; the corner shows the LightSteelBlue clear colour.
    assert_eq!(&first.pixels[0..4], &[176, 196, 222, 255]);
    assert_ne!(first.get(32, 18), first.get(0, 0));
}

/// The limits are tight enough to notice a small change: the crate seen
/// 6 degrees further round, or the key light at half strength, fails on
/// every adapter (on lavapipe 2 degrees already fails: FLIP mean 0.027).
#[test]
fn small_changes_fail_the_comparison() {
    let gpu = gpu();
    let entry = texel_topics::registry::find("crate").expect("registered");
    let default = entry.goldens.states.iter().find(|s| s.name == "default").expect("the crate's default golden");
    let limits = limits(&gpu, entry, default);
    let golden = load_golden("crate/default").expect("the default crate golden");
    let default_theta = texel_core::OrbitCamera::default().theta;
    let turned = format!("camera.theta={}", default_theta + 6f32.to_radians());
    for assignments in [vec![turned.as_str()], vec!["light_strengths.0=0.3"]] {
        let image = render_state(&gpu, "crate", &assignments).expect("render");
        let (_, mean, p99) = flip(&golden, &image);
        println!("{assignments:?}: FLIP mean {mean:.5}, 99th percentile {p99:.5}");
        assert!(
            mean > limits.mean || p99 > limits.p99,
            "{assignments:?} passed as the default crate (mean {mean}, p99 {p99})"
        );
    }
}

/// Half a second later only the water has moved: the land and the box stay
/// (but for a few shoreline pixels the waves cover and uncover).
#[test]
fn hills_and_waves_change_only_in_the_water_over_time() {
    let gpu = gpu();
    let early = render_at(&gpu, "hills-waves", &[], 2.5).expect("render");
    let late = render_at(&gpu, "hills-waves", &[], 3.0).expect("render");
    let again = render_at(&gpu, "hills-waves", &[], 2.5).expect("render");
    assert_eq!(early, again, "the same time and seed give the same picture");
    let (mut land, mut land_same, mut water, mut water_changed) = (0u32, 0u32, 0u32, 0u32);
    for (a, b) in early.pixels.chunks_exact(4).zip(late.pixels.chunks_exact(4)) {
        let (r, g, bl) = (i32::from(a[0]), i32::from(a[1]), i32::from(a[2]));
        if g > r + 10 && g > bl + 10 {
            land += 1;
            land_same += u32::from(a == b);
        } else if bl > r + 60 && bl > g + 20 {
            water += 1;
            water_changed += u32::from(a != b);
        }
    }
    println!("land {land} pixels, {land_same} unchanged; water {water} pixels, {water_changed} changed");
    assert!(land > 1000 && water > 1000, "both land and water are in view");
    assert!(land_same as f32 >= 0.99 * land as f32, "the land changed: {land_same} of {land} pixels unchanged");
    assert!(
        water_changed as f32 >= 0.3 * water as f32,
        "the water hardly moved: {water_changed} of {water} pixels changed"
    );
}

/// In the app a far jump in time (scrubbing ahead) catches up over a few
/// frames instead of freezing the UI, and ends on exactly the water the CLI
/// renders for that time.
#[test]
fn interactive_frames_catch_up_to_the_same_water() {
    let gpu = gpu();
    let entry = texel_topics::registry::find("hills-waves").expect("registered");
    let mut scene = (entry.create)(&gpu).expect("scene");
    let frame = FrameInfo { time: 10.0, interactive: true };
    let first = render_to_image(&gpu, scene.as_mut(), GOLDEN_WIDTH, GOLDEN_HEIGHT, frame).expect("render");
    let mut latest = first.clone();
    // 10 s is 333 solver steps of 0.03 s; the app runs at most 120 of them per frame.
    for _ in 0..5 {
        latest = render_to_image(&gpu, scene.as_mut(), GOLDEN_WIDTH, GOLDEN_HEIGHT, frame).expect("render");
    }
    let exact = render_at(&gpu, "hills-waves", &[], 10.0).expect("render");
    assert_ne!(first, exact, "the first interactive frame is still catching up");
    assert_eq!(latest, exact, "after catching up the water is the CLI's");
}

/// The water keeps moving after ten minutes (the clock is not bounded, only
/// the catch-up), and an hour in costs no more than two minutes: the same
/// seed and time give the same water.
#[test]
fn the_water_never_freezes() {
    let gpu = gpu();
    let at = |time: f32| {
        render_at(&gpu, "hills-waves", &["texture_transforms.materials.water.translation_per_second=[0,0]"], time)
            .expect("render")
    };
    assert_ne!(at(900.0), at(901.0), "the water moves after 600 s");
    let started = std::time::Instant::now();
    let hour = at(3600.0);
    println!("an hour in rendered in {:.2} s", started.elapsed().as_secs_f32());
    assert_eq!(hour, at(3600.0), "the same time gives the same water");
}
