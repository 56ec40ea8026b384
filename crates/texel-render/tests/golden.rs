//! Golden images: every scene of the registry in each of its key states,
//! rendered on lavapipe at a fixed size and compared with NVIDIA FLIP.
//!
//! `TEXEL_BLESS=1 cargo test -p texel-render --test golden` (or `cargo xtask
//! bless`) rewrites the goldens; look at every one before committing it.
//! A missing golden fails. `TEXEL_ADAPTER` picks another adapter (default
//! `llvmpipe`, the name lavapipe gives itself).

use anyhow::{bail, Context};
use std::path::{Path, PathBuf};
use texel_render::{registry::SCENES, scene::render_to_image, FrameInfo, GpuContext};

/// Small enough for lavapipe to render every state in well under a second,
/// large enough for the crate's texels and edges to matter.
const GOLDEN_WIDTH: u32 = 480;
const GOLDEN_HEIGHT: u32 = 270;

/// FLIP thresholds. Set on lavapipe (Mesa 22.3, llvmpipe 256 bits), where
/// re-renders are bit-identical (mean 0): the headroom is for other drivers
/// (an NVIDIA H100 renders these within mean 0.004, 99th percentile 0.06)
/// while a changed texture, light or camera moves the mean past 0.02.
const MAX_MEAN_FLIP: f32 = 0.012;
/// 99th percentile of per-pixel FLIP: catches a local change (a missing
/// corner plate, a shifted edge) that the mean would average away.
const MAX_P99_FLIP: f32 = 0.25;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden")
}

fn gpu() -> GpuContext {
    let adapter = std::env::var("TEXEL_ADAPTER").unwrap_or_else(|_| "llvmpipe".to_owned());
    match pollster::block_on(GpuContext::headless(Some(&adapter))) {
        Ok(gpu) => gpu,
        Err(err) => panic!(
            "the golden tests need the `{adapter}` wgpu adapter: {err}\n\
             Install lavapipe with `apt-get install mesa-vulkan-drivers libvulkan1` (or run `cargo xtask test`), \
             or set TEXEL_ADAPTER to another adapter's name"
        ),
    }
}

fn rgb(image: &texel_core::RgbaImage) -> Vec<u8> {
    image.pixels.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect()
}

fn save(path: &Path, image: &texel_core::RgbaImage) -> anyhow::Result<()> {
    image::save_buffer(path, &image.pixels, image.width, image.height, image::ExtendedColorType::Rgba8)
        .with_context(|| format!("writing {}", path.display()))
}

fn check(name: &str, actual: &texel_core::RgbaImage, bless: bool) -> anyhow::Result<()> {
    let path = golden_dir().join(format!("{name}.png"));
    if bless {
        save(&path, actual)?;
        println!("blessed {} (look at it before committing)", path.display());
        return Ok(());
    }
    if !path.exists() {
        bail!("{name}: golden {} is missing; render it with `cargo xtask bless` and look at it", path.display());
    }
    let golden = image::open(&path).with_context(|| format!("reading {}", path.display()))?.to_rgba8();
    if golden.dimensions() != (actual.width, actual.height) {
        bail!("{name}: golden is {:?}, the render is {}x{}", golden.dimensions(), actual.width, actual.height);
    }
    let golden = texel_core::RgbaImage::from_pixels(golden.width(), golden.height(), golden.into_raw())?;
    let error = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(golden.width, golden.height, &rgb(&golden)),
        nv_flip::FlipImageRgb8::with_data(actual.width, actual.height, &rgb(actual)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let (mean, p99) = (pool.mean(), pool.get_percentile(0.99, false));
    println!("{name}: FLIP mean {mean:.5}, 99th percentile {p99:.5}");
    if mean > MAX_MEAN_FLIP || p99 > MAX_P99_FLIP {
        let stem = golden_dir().join(name);
        save(&stem.with_file_name(format!("{name}-actual.png")), actual)?;
        let difference = error.apply_color_lut(&nv_flip::magma_lut());
        let difference = texel_core::RgbaImage::from_pixels(
            difference.width(),
            difference.height(),
            difference.to_vec().chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect(),
        )?;
        save(&stem.with_file_name(format!("{name}-difference.png")), &difference)?;
        bail!(
            "{name}: FLIP mean {mean:.5} (max {MAX_MEAN_FLIP}), 99th percentile {p99:.5} (max {MAX_P99_FLIP}); \
             see {name}-actual.png and {name}-difference.png in {}",
            golden_dir().display()
        );
    }
    Ok(())
}

#[test]
fn every_scene_matches_its_goldens() {
    let bless = std::env::var("TEXEL_BLESS").is_ok_and(|v| v == "1");
    let gpu = gpu();
    println!("adapter: {} ({})", gpu.caps.adapter_name, gpu.caps.backend_label());
    let mut failures = Vec::new();
    let mut checked = 0;
    for entry in SCENES {
        assert!(!entry.golden_states.is_empty(), "scene {} lists no golden states", entry.name);
        for (state_name, assignments) in entry.golden_states {
            let name = format!("{}-{state_name}", entry.name);
            let result = (|| -> anyhow::Result<()> {
                let mut scene = (entry.create)(&gpu)?;
                let assignments: Vec<String> = assignments.iter().map(|a| a.to_string()).collect();
                let mut state = (entry.default_state)();
                for assignment in &assignments {
                    let (path, value) = assignment.split_once('=').context("golden states are path=value")?;
                    texel_core::state::set_path(&mut state, path, value)?;
                }
                scene.set_state_json(state)?;
                let image = render_to_image(&gpu, scene.as_mut(), GOLDEN_WIDTH, GOLDEN_HEIGHT, FrameInfo::default())?;
                let errors = gpu.errors.take();
                if !errors.is_empty() {
                    bail!("{name}: the GPU reported errors: {}", errors.join("; "));
                }
                check(&name, &image, bless)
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
    let entry = texel_render::registry::find("crate").expect("the crate scene is registered");
    let mut scene = (entry.create)(&gpu).expect("scene");
    let first = render_to_image(&gpu, scene.as_mut(), 64, 36, FrameInfo::default()).expect("render");
    let second = render_to_image(&gpu, scene.as_mut(), 64, 36, FrameInfo::default()).expect("render");
    assert_eq!(first, second);
    // The crate covers the centre; the corner shows the LightSteelBlue clear colour.
    assert_eq!(&first.pixels[0..4], &[176, 196, 222, 255]);
    assert_ne!(first.get(32, 18), first.get(0, 0));
}
