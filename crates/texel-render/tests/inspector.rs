//! The texel inspector: for a grid of pixels in each inspectable scene's
//! default state, the CPU reference sampler fed with what the inspection
//! pass wrote (texC and its derivatives) returns what the GPU sampled, and
//! the book's lighting recomputed on the CPU gives the GPU's lit colour.

use texel_core::d3d12_sampler::FilterMode;
use texel_render::registry;
use texel_render::scene::{FrameInfo, render_to_image};

const SIZE: (u32, u32) = (320, 180);

/// What the sampler tolerances allow for this report: point sampling is
/// exact; linear within 2/255 (8-bit weights); anisotropic footprints are
/// the vendor's own (docs/ARCHITECTURE.md, sampler semantics).
fn tolerance(report: &texel_core::inspect::Report) -> f32 {
    let r = &report.reference.report;
    if r.anisotropic_steps > 1 {
        0.12
    } else if r.texel_filter == FilterMode::Point && r.mip_filter == FilterMode::Point {
        1e-5
    } else {
        2.5 / 255.0
    }
}

#[test]
fn the_cpu_reference_gives_what_the_gpu_sampled_across_each_scene() {
    let gpu = texel_render::testing::gpu("the texel inspector test");
    for name in ["crate", "shapes", "hills-waves"] {
        let entry = registry::find(name).expect("scene");
        let mut scene = (entry.create)(&gpu).expect("scene");
        let time = entry.goldens.time;
        render_to_image(&gpu, scene.as_mut(), SIZE.0, SIZE.1, FrameInfo { time, interactive: false }).expect("render");
        assert!(scene.can_inspect(), "{name}");
        let (mut inspected, mut worst, mut worst_lit) = (0, 0.0f32, 0.0f32);
        for y in (5..SIZE.1).step_by(17) {
            for x in (3..SIZE.0).step_by(23) {
                let pending = scene.inspect_pixel(&gpu, SIZE, [x, y], time).expect("inspectable");
                let words = pending.wait(&gpu).expect("read back");
                let Some(report) = scene.inspection_report(&pending, &words).expect("a report") else { continue };
                inspected += 1;
                assert!(
                    report.difference <= tolerance(&report),
                    "{name} pixel ({x}, {y}): GPU {:?} vs CPU {:?} ({} taps, LOD {})",
                    report.data.gpu_sample,
                    report.reference.color,
                    report.reference.report.taps.len(),
                    report.reference.report.clamped_lod
                );
                worst = worst.max(report.difference);
                worst_lit = worst_lit.max(report.lit_difference);
                assert!(report.lit_difference < 2e-3, "{name} ({x}, {y}): lit {:?}", report.lighting);
                assert!(!report.rows().is_empty());
            }
        }
        println!("{name}: {inspected} pixels inspected; worst |GPU - CPU| sample {worst:.5}, lit {worst_lit:.5}");
        assert!(inspected >= 20, "{name}: only {inspected} pixels showed an item");
    }
}
