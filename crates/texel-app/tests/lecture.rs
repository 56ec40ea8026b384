//! The lecture track end to end, natively: every lesson opens its scene in
//! its state and every "try this" step changes that state (on a real
//! device: lavapipe by default), every lesson link round-trips, and
//! `texel sample` gives the 1D example's numbers the panel shows.

use std::process::Command;
use texel_core::lecture::magnification::StripExample;
use texel_core::link::Link;
use texel_render::scene::assign;
use texel_topics::lesson::find;
use texel_topics::lessons;
use texel_topics::registry;

#[test]
fn every_lesson_opens_its_scene_and_every_try_changes_it() {
    let gpu = texel_render::testing::gpu("the lesson test");
    for lesson in lessons() {
        let entry = registry::find(lesson.scene).unwrap_or_else(|err| panic!("lesson {}: {err}", lesson.id));
        let mut scene = (entry.create)(&gpu).expect("the scene starts");
        assign(scene.as_mut(), lesson.set).unwrap_or_else(|err| panic!("lesson {}: {err}", lesson.id));
        let start = scene.state_json();
        if !lesson.set.is_empty() {
            assert_ne!(start, (entry.default_state)(), "lesson {}'s state is the default", lesson.id);
        }
        for (step, set) in lesson.tries.iter().enumerate() {
            scene.set_state_json(start.clone()).expect("back to the lesson's state");
            assign(scene.as_mut(), set).unwrap_or_else(|err| panic!("lesson {} try {step}: {err}", lesson.id));
            assert_ne!(scene.state_json(), start, "lesson {} try {step} changes nothing", lesson.id);
        }
    }
}

#[test]
fn every_lesson_link_round_trips() {
    for (index, lesson) in lessons().iter().enumerate() {
        let link = Link { scene: Some(lesson.scene.to_owned()), lesson: Some(lesson.id.to_owned()), ..Link::default() };
        let parsed = Link::parse(&link.to_fragment());
        assert_eq!(parsed, link);
        assert_eq!(parsed.lesson.as_deref().and_then(find).map(|(i, _)| i), Some(index));
    }
}

#[test]
fn texel_sample_gives_the_1d_examples_numbers() {
    let example = StripExample::slide().expect("the slide's example");
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["sample", "--texture", "strip", "--filter", "MIN_MAG_MIP_LINEAR", "--address-u", "clamp"])
        .args(["--address-v", "clamp", "--uv", "0.126484375,0.5", "--lod", "0", "--json"])
        .output()
        .expect("texel runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let mut weights = std::collections::BTreeMap::<u64, f64>::new();
    for tap in report["taps"].as_array().expect("taps") {
        let x = tap["texel"][0].as_u64().expect("an addressed texel");
        *weights.entry(x).or_default() += tap["weight"].as_f64().expect("weight");
    }
    weights.retain(|_, w| *w > 0.0);
    let expected: Vec<(u64, f64)> =
        example.linear.iter().map(|tap| (u64::from(tap.texel), f64::from(tap.weight))).collect();
    let got: Vec<(u64, f64)> = weights.into_iter().collect();
    assert_eq!(got.len(), 2, "{got:?}");
    for ((x, w), (ex, ew)) in got.iter().zip(&expected) {
        assert_eq!(x, ex);
        assert!((w - ew).abs() < 1e-4, "texel {x}: {w} vs {ew}");
    }
    assert_eq!((got[0].0, got[1].0), (31, 32));
}

/// `texel code` for a generated DDS with 10 mips opened in the Crate: the SRV
/// reads MipLevels and the format from the resource (10 and the file's DXGI
/// format here), and the root signature lists the six static samplers with
/// the one on screen marked.
#[test]
fn texel_code_fills_the_srv_with_the_opened_files_values() {
    use texel_core::dds::{EncodeFormat, EncodeOptions, encode_dds};
    let dir = std::env::temp_dir().join(format!("texel-code-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let image = texel_core::procedural::bricks(512).expect("bricks");
    let options = EncodeOptions { format: EncodeFormat::Bc1, srgb: true, mips: true, ..EncodeOptions::default() };
    let path = dir.join("bricks.dds");
    std::fs::write(&path, encode_dds(&[image], &options).expect("encode")).expect("write");
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["code", "--scene", "crate", "--open"])
        .arg(&path)
        .output()
        .expect("texel runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("srvDesc.Texture2D.MipLevels = bricksTex->GetDesc().MipLevels; // here 10"), "{text}");
    assert!(
        text.contains("srvDesc.Format = bricksTex->GetDesc().Format; // here DXGI_FORMAT_BC1_UNORM_SRGB"),
        "{text}"
    );
    assert!(text.contains("Filename = L\"../../Textures/bricks.dds\""), "{text}");
    assert!(text.contains("texconv -f BC1_UNORM_SRGB -m 0 -srgb"), "{text}");
    assert_eq!(text.matches("<- the sampler on screen").count(), 1, "{text}");
    let only = Command::new(env!("CARGO_BIN_EXE_texel")).args(["code", "--step", "nope"]).output().expect("runs");
    assert!(!only.status.success());
    assert!(String::from_utf8_lossy(&only.stderr).contains("steps are: sampler, load, srv, root-signature"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The texture-coordinate scene takes a drag that starts on a vertex (and
/// leaves the rest to the camera, which it does not have).
#[test]
fn dragging_a_vertex_moves_it() {
    let gpu = texel_render::testing::gpu("the drag test");
    let entry = registry::find("texture-coordinates").expect("registered");
    let mut scene = (entry.create)(&gpu).expect("scene");
    let before = scene.state_json();
    let p0 = [0.15, 0.15];
    assert!(scene.drag(p0, [0.3, 0.1], [800.0, 600.0], true), "a press on p0 grabs it");
    assert!(scene.drag([0.3, 0.1], [0.35, 0.12], [800.0, 600.0], false), "and keeps it while dragging");
    let after = scene.state_json();
    assert_eq!(after["vertices"][0]["position"], serde_json::json!([0.35f32, 0.12f32]));
    assert_ne!(before, after);
    assert!(!scene.drag([0.6, 0.6], [0.7, 0.7], [800.0, 600.0], true), "a press on nothing is not taken");
}

/// Each sample file (cube, array, volume, BC7) opens in the DDS viewer and draws.
#[test]
fn sample_files_of_every_kind_open_in_the_dds_viewer() {
    use texel_render::FrameInfo;
    let gpu = texel_render::testing::gpu("the sample-file test");
    let entry = registry::find("dds-viewer").expect("registered");
    for (name, _) in texel_core::dds::samples::SAMPLES {
        let mut scene = (entry.create)(&gpu).expect("scene");
        let bytes = texel_core::dds::samples::generate(name).expect("made");
        let done = scene.open_file(&gpu, name, bytes).unwrap_or_else(|err| panic!("{name}: {err}"));
        assert!(done.to_string().contains(name), "{done}");
        let image =
            texel_render::scene::render_to_image(&gpu, scene.as_mut(), 160, 120, FrameInfo::default()).expect("render");
        assert!(gpu.errors.take().is_empty(), "{name}: GPU errors");
        let colours: std::collections::HashSet<[u8; 4]> =
            image.pixels.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        // The background, the surface and its label at least.
        assert!(colours.len() >= 3, "{name} draws {} colours", colours.len());
    }
}

/// With the grid's uv rule shown, hovering the Shapes floor names the grid
/// vertex, its (u, v) = (j / (n - 1), i / (m - 1)) and its texC after the
/// floor's 8 x 8 tiling.
#[test]
fn hovering_the_grid_names_the_vertex_and_its_uv() {
    let gpu = texel_render::testing::gpu("the grid-uv test");
    let entry = registry::find("shapes").expect("registered");
    let mut scene = (entry.create)(&gpu).expect("scene");
    assert!(scene.hover([0.5, 0.9], 16.0 / 9.0, 0.0).is_empty(), "nothing while the rule is off");
    assign(scene.as_mut(), &["grid_uv=true"]).expect("valid");
    let rows = scene.hover([0.5, 0.9], 16.0 / 9.0, 0.0);
    let value = |name: &str| rows.iter().find(|(n, _)| n == name).map(|(_, v)| v.clone()).unwrap_or_default();
    assert!(value("grid vertex").ends_with("of 60 x 40"), "{rows:?}");
    let uv = value("(u, v)");
    let numbers: Vec<f32> = uv
        .rsplit_once("= (")
        .map(|(_, rest)| rest.trim_end_matches(')').split(", ").filter_map(|n| n.parse().ok()).collect())
        .unwrap_or_default();
    assert_eq!(numbers.len(), 2, "{uv}");
    let tex_c: Vec<f32> =
        value("texC after transforms").trim_matches(['(', ')']).split(", ").filter_map(|n| n.parse().ok()).collect();
    assert!((tex_c[0] - 8.0 * numbers[0]).abs() < 1e-3 && (tex_c[1] - 8.0 * numbers[1]).abs() < 1e-3, "{rows:?}");
}

/// The lessons on filtering and addressing open with the texel inspector on
/// a pixel: at the common window shapes that pixel shows a textured item, and
/// the report says what the lesson is about (minified, magnified, a tap
/// outside the texture).
#[test]
fn lessons_open_the_inspector_on_a_pixel_that_shows_their_point() {
    let gpu = texel_render::testing::gpu("the lesson test");
    let with_inspector: Vec<_> = lessons().iter().filter(|lesson| lesson.inspect.is_some()).collect();
    let ids: Vec<_> = with_inspector.iter().map(|lesson| lesson.id).collect();
    assert_eq!(
        ids,
        ["srv-mip-range", "magnification", "minification", "anisotropic-filtering", "address-modes", "sampler-heap"]
    );
    for lesson in with_inspector {
        let [fx, fy] = lesson.inspect.unwrap_or_default();
        for size in [(1280u32, 720u32), (960, 720), (800, 900)] {
            let entry = registry::find(lesson.scene).expect("scene");
            let mut scene = (entry.create)(&gpu).expect("the scene starts");
            assign(scene.as_mut(), lesson.set).expect("the lesson's state");
            let frame = texel_render::FrameInfo::default();
            texel_render::scene::render_to_image(&gpu, scene.as_mut(), size.0, size.1, frame).expect("render");
            let pixel = [(fx * size.0 as f32) as u32, (fy * size.1 as f32) as u32];
            let pending = scene.inspect_pixel(&gpu, size, pixel, 0.0).expect("the lesson's scene is inspectable");
            let words = pending.wait(&gpu).expect("read back");
            let report = scene
                .inspection_report(&pending, &words)
                .expect("a report")
                .unwrap_or_else(|| panic!("lesson {} at {size:?}: pixel {pixel:?} shows nothing", lesson.id));
            let r = &report.reference.report;
            match lesson.id {
                "magnification" => assert!(r.magnified, "{}: {report:?}", lesson.id),
                "minification" | "srv-mip-range" => {
                    assert!(r.clamped_lod > 1.0, "{} at {size:?}: LOD {}", lesson.id, r.clamped_lod)
                }
                "anisotropic-filtering" => assert!(r.anisotropic_steps > 1, "{}: {}", lesson.id, r.anisotropic_steps),
                _ => assert!(
                    r.taps.iter().any(|tap| tap.unaddressed[0] < 0 || tap.unaddressed[1] < 0),
                    "{}: no tap outside the texture",
                    lesson.id
                ),
            }
        }
    }
}

/// The SRV lesson's view, sampled on the GPU as the CPU reference samples
/// it: at each step, a near and a far pixel of the plane agree within the
/// point filter's exactness, and the inspector names the view's levels.
#[test]
fn the_srv_lesson_samples_through_the_view_as_the_reference_does() {
    let gpu = texel_render::testing::gpu("the SRV lesson test");
    let (_, lesson) = find("srv-mip-range").expect("the lesson");
    let entry = registry::find(lesson.scene).expect("scene");
    let mut scene = (entry.create)(&gpu).expect("the scene starts");
    assign(scene.as_mut(), lesson.set).expect("the lesson's state");
    let size = (640u32, 360u32);
    for step in 0..=lesson.tries.len() {
        if step > 0 {
            assign(scene.as_mut(), lesson.tries[step - 1]).expect("the try step");
        }
        texel_render::scene::render_to_image(&gpu, scene.as_mut(), size.0, size.1, texel_render::FrameInfo::default())
            .expect("render");
        for pixel in [[320u32, 340u32], [256, 169]] {
            let pending = scene.inspect_pixel(&gpu, size, pixel, 0.0).expect("inspectable");
            let words = pending.wait(&gpu).expect("read back");
            let report = scene.inspection_report(&pending, &words).expect("a report").expect("the plane");
            assert!(report.difference <= 1.0 / 255.0, "step {step} {pixel:?}: |GPU - CPU| {}", report.difference);
            let levels: Vec<u32> = report.reference.report.levels.iter().map(|l| l.level).collect();
            if step == 1 {
                assert!(report.object.contains("SRV levels 2 to 4 of 9"), "{}", report.object);
                assert!(levels.iter().all(|&l| l <= 2), "the view has three levels: {levels:?}");
            }
            if step >= 2 {
                // The clamp (the view's, then the sampler's) keeps L at 2 or more.
                assert!(
                    report.reference.report.clamped_lod >= 2.0,
                    "step {step}: L {}",
                    report.reference.report.clamped_lod
                );
            }
        }
    }
    assert!(gpu.errors.take().is_empty(), "GPU errors");
}
