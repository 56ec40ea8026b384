//! The texel inspector: for a grid of pixels in each inspectable scene's
//! default state, the CPU reference sampler fed with what the inspection
//! pass wrote (texC and its derivatives) returns what the GPU sampled, and
//! the book's lighting recomputed on the CPU gives the GPU's lit colour.

use texel_core::d3d12_sampler::FilterMode;
use texel_render::scene::{FrameInfo, render_to_image};
use texel_topics::registry;

const SIZE: (u32, u32) = (320, 180);

/// The inspectable scenes, lit (chapter 9's and the normal-map shader, whose
/// lighting the report recomputes) or not (the sampler labs), from the
/// topics' list: a new topic with an inspector is checked without a line here.
fn inspectable(gpu: &texel_render::GpuContext, lit: bool) -> Vec<&'static str> {
    let names: Vec<&'static str> = registry::scenes()
        .filter(|entry| {
            let mut scene = (entry.create)(gpu).expect("scene");
            scene.can_inspect() && scene.caps().lit().is_some() == lit
        })
        .map(|entry| entry.name)
        .collect();
    assert!(names.len() >= 3, "inspectable scenes (lit: {lit}): {names:?}");
    names
}

/// What the sampler tolerances allow for this report: point sampling picks
/// the same texel, its value within 1/255 (the GPU's own sRGB decoding table:
/// lavapipe's is 0.24/255 off the exact curve at some bytes), except within the 8 bits of sub-texel precision D3D asks of the
/// hardware from a texel edge, where the neighbour is as right; linear
/// within 2/255 (8-bit weights); anisotropic footprints are the vendor's own
/// (docs/ARCHITECTURE.md, sampler semantics).
fn tolerance(report: &texel_core::inspect::Report) -> f32 {
    let r = &report.reference.report;
    let [u, v] = report.data.tex_c;
    let on_an_edge = r.levels.iter().any(|level| {
        let edge = |c: f32, n: u32| {
            let t = c * n as f32;
            (t - t.round()).abs() < 1.0 / 256.0
        };
        edge(u, level.width) || edge(v, level.height)
    });
    if r.anisotropic_steps > 1 {
        0.12
    } else if r.texel_filter == FilterMode::Point && r.mip_filter == FilterMode::Point {
        if on_an_edge { 1.0 } else { 1.0 / 255.0 }
    } else {
        2.5 / 255.0
    }
}

#[test]
fn the_cpu_reference_gives_what_the_gpu_sampled_across_each_scene() {
    let gpu = texel_render::testing::gpu("the texel inspector test");
    for name in inspectable(&gpu, true) {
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
                // the NormalMap demo's bumped, reflected lighting is not recomputed on the CPU.
                let lit_difference = report.lit_difference.unwrap_or(0.0);
                assert_eq!(report.lighting.is_some(), name != "normal-map", "{name}");
                worst_lit = worst_lit.max(lit_difference);
                assert!(lit_difference < 2e-3, "{name} ({x}, {y}): lit {:?}", report.lighting);
                assert!(!report.rows().is_empty());
            }
        }
        println!("{name}: {inspected} pixels inspected; worst |GPU - CPU| sample {worst:.5}, lit {worst_lit:.5}");
        assert!(inspected >= 20, "{name}: only {inspected} pixels showed an item");
    }
}

/// The Filtering scene's receding plane: uv, its derivatives and the LOD the
/// inspector reports equal a closed-form computation (the camera ray through
/// the pixel centre meets the plane y = 0, whose uv is linear in x and z).
#[test]
fn the_receding_plane_matches_the_closed_form() {
    use texel_topics::ch09::filtering::FilteringState;
    let gpu = texel_render::testing::gpu("the texel inspector test");
    let entry = registry::find("filtering").expect("scene");
    let mut scene = (entry.create)(&gpu).expect("scene");
    render_to_image(&gpu, scene.as_mut(), SIZE.0, SIZE.1, FrameInfo::default()).expect("render");
    let state = FilteringState::default();
    let clip_from_world = state.camera.clip_from_world(SIZE.0 as f32 / SIZE.1 as f32);
    // The shader's plane: half side 200, texture copies `tiling` across it, v towards -z.
    let (half, tiling) = (200.0f64, f64::from(state.tiling));
    let uv_at = |px: f64, py: f64| {
        let at = glam::Vec2::new(((px + 0.5) / f64::from(SIZE.0)) as f32, ((py + 0.5) / f64::from(SIZE.1)) as f32);
        let (origin, direction) = texel_core::pick::ray_through(clip_from_world, at).expect("a ray");
        let t = -f64::from(origin.y) / f64::from(direction.y);
        let (x, z) =
            (f64::from(origin.x) + t * f64::from(direction.x), f64::from(origin.z) + t * f64::from(direction.z));
        [(x / half + 1.0) / 2.0 * tiling, (1.0 - z / half) / 2.0 * tiling]
    };
    let mut checked = 0;
    for (x, y) in [(40, 120), (160, 100), (60, 160), (200, 150), (100, 95)] {
        let pending = scene.inspect_pixel(&gpu, SIZE, [x, y], 0.0).expect("inspectable");
        let words = pending.wait(&gpu).expect("read back");
        let report = scene.inspection_report(&pending, &words).expect("a report").expect("the plane is there");
        assert_eq!(report.object, "ground plane");
        let (fx, fy) = (f64::from(x), f64::from(y));
        let uv = uv_at(fx, fy);
        let (right, below) = (uv_at(fx + 1.0, fy), uv_at(fx, fy + 1.0));
        let ddx = [right[0] - uv[0], right[1] - uv[1]];
        let ddy = [below[0] - uv[0], below[1] - uv[1]];
        // In texels of the 256 x 256 level 0. uv reaches 12,800 texels with the
        // plane tiled 100 times, where one f32 step is 0.001 texel: the GPU's
        // interpolated uv, and its differences, are that coarse.
        let close = |gpu: f32, exact: f64| (f64::from(gpu) - exact).abs() * 256.0 <= 4e-3;
        for i in 0..2 {
            assert!(close(report.data.tex_c[i], uv[i]), "({x}, {y}) uv {:?} vs {uv:?}", report.data.tex_c);
            assert!(close(report.data.ddx[i], ddx[i]), "({x}, {y}) ddx {:?} vs {ddx:?}", report.data.ddx);
            assert!(close(report.data.ddy[i], ddy[i]), "({x}, {y}) ddy {:?} vs {ddy:?}", report.data.ddy);
        }
        // LOD = log2(max |d/dx|, |d/dy|) in texels of the 256 x 256 level 0 (trilinear: isotropic).
        let texels = |d: [f64; 2]| (d[0] * 256.0).hypot(d[1] * 256.0);
        let lod = texels(ddx).max(texels(ddy)).log2();
        let reported = f64::from(report.reference.report.computed_lod);
        assert!((reported - lod).abs() < 1e-2, "({x}, {y}) LOD {reported} vs {lod}");
        assert!(report.difference <= 2.5 / 255.0, "({x}, {y}) |GPU - CPU| {}", report.difference);
        checked += 1;
    }
    assert_eq!(checked, 5);
}

#[test]
fn the_sampler_lab_scenes_match_across_the_picture() {
    let gpu = texel_render::testing::gpu("the texel inspector test");
    for name in inspectable(&gpu, false) {
        let mut scene = (registry::find(name).expect("scene").create)(&gpu).expect("scene");
        render_to_image(&gpu, scene.as_mut(), SIZE.0, SIZE.1, FrameInfo::default()).expect("render");
        assert!(scene.can_inspect(), "{name}");
        let (mut inspected, mut worst) = (0, 0.0f32);
        for y in (5..SIZE.1).step_by(13) {
            for x in (3..SIZE.0).step_by(19) {
                let pending = scene.inspect_pixel(&gpu, SIZE, [x, y], 0.0).expect("inspectable");
                let words = pending.wait(&gpu).expect("read back");
                let Some(report) = scene.inspection_report(&pending, &words).expect("a report") else { continue };
                assert!(
                    report.difference <= tolerance(&report),
                    "{name} ({x}, {y}) on the {}: GPU {:?} vs CPU {:?}",
                    report.object,
                    report.data.gpu_sample,
                    report.reference.color
                );
                assert!(report.lighting.is_none(), "{name} is unlit");
                worst = worst.max(report.difference);
                inspected += 1;
            }
        }
        println!("{name}: {inspected} pixels inspected; worst |GPU - CPU| {worst:.5}");
        assert!(inspected >= 20, "{name}: only {inspected} pixels showed a textured item");
    }
}

/// Address modes, five up: a pixel left of and above the [0, 1] square in
/// each quad lists taps whose addressed texels are what that quad's mode
/// gives for the unaddressed ones, and the GPU sampled what the CPU did.
#[test]
fn address_modes_outside_the_unit_square() {
    use texel_core::d3d12_sampler::AddressMode;
    use texel_topics::ch09::address_modes::FIVE_UP;
    let gpu = texel_render::testing::gpu("the texel inspector test");
    let mut scene = (registry::find("address-modes").expect("scene").create)(&gpu).expect("scene");
    texel_render::scene::assign(scene.as_mut(), &["layout=five_up", "sampler.filter=MIN_MAG_MIP_LINEAR"])
        .expect("state");
    let size = (1000, 300);
    render_to_image(&gpu, scene.as_mut(), size.0, size.1, FrameInfo::default()).expect("render");
    let mut quads_seen = Vec::new();
    // Scan for the first pixel of each quad where both u and v are below 0 (the quads span -1..2).
    for y in (60..size.1 / 2).step_by(12) {
        for x in (0..size.0).step_by(9) {
            let pending = scene.inspect_pixel(&gpu, size, [x, y], 0.0).expect("inspectable");
            let words = pending.wait(&gpu).expect("read back");
            let Some(report) = scene.inspection_report(&pending, &words).expect("a report") else { continue };
            let quad = report.data.object as usize;
            if quads_seen.contains(&quad) || report.data.tex_c[0] > -0.3 || report.data.tex_c[1] > -0.3 {
                continue;
            }
            let mode: AddressMode = FIVE_UP[quad];
            for tap in &report.reference.report.taps {
                let side = 64u32 >> tap.level;
                let addressed = [mode.resolve(tap.unaddressed[0], side), mode.resolve(tap.unaddressed[1], side)];
                let expected = match addressed {
                    [Some(u), Some(v)] => Some([u, v]),
                    _ => None,
                };
                assert_eq!(tap.texel, expected, "{mode:?}: tap {:?}", tap.unaddressed);
            }
            assert!(report.difference <= 2.5 / 255.0, "{mode:?}: |GPU - CPU| {}", report.difference);
            quads_seen.push(quad);
        }
    }
    quads_seen.sort_unstable();

    assert_eq!(quads_seen, [0, 1, 2, 3, 4], "each quad once");
}

/// A tap's stored bytes are the texture's bytes at the addressed texel, and
/// the magnifier shows the texels around the sample with its tap marked.
#[test]
fn taps_show_the_stored_bytes_and_the_magnifier_marks_them() {
    let gpu = texel_render::testing::gpu("the texel inspector test");
    let mut scene = (registry::find("crate").expect("scene").create)(&gpu).expect("scene");
    render_to_image(&gpu, scene.as_mut(), SIZE.0, SIZE.1, FrameInfo::default()).expect("render");
    let pending = scene.inspect_pixel(&gpu, SIZE, [160, 90], 0.0).expect("inspectable");
    let words = pending.wait(&gpu).expect("read back");
    let report = scene.inspection_report(&pending, &words).expect("a report").expect("the box");
    assert!(!report.srgb, "as the book the crate is R8G8B8A8_UNORM");
    let tap = report.reference.report.taps.first().expect("a tap");
    let [x, y] = tap.texel.expect("inside the texture");
    // The crate's texture as the book's UNORM upload has it: its chain filtered on the bytes.
    let wood = texel_core::procedural::wood_crate(512).expect("texture");
    let chain = texel_core::mip::MipChain::generate(wood, texel_core::mip::ColorSpace::Linear).expect("chain");
    let level = &chain.levels[tap.level as usize];
    assert_eq!(report.stored_bytes(tap.value), level.get(x, y), "texel ({x}, {y}) of level {}", tap.level);
    let magnifier = report.magnifier.as_ref().expect("a magnifier");
    assert_eq!(magnifier.texels.len(), (magnifier.side * magnifier.side) as usize);
    assert_eq!(magnifier.taps.len(), 1, "point sampling taps one texel");
    let ([column, row], weight) = magnifier.taps[0];
    assert_eq!(weight, 1.0);
    let shown = magnifier.texels[(row * magnifier.side + column) as usize];
    assert_eq!(shown, tap.value, "the marked texel is the tapped one");
    assert!(report.rows().iter().any(|(_, value)| value.contains("stored [")));
}
