//! The D3D12 C++ and HLSL the code panel and `texel code` show, compiled as
//! a student would use them: the C++ in the book's framework against
//! Microsoft's DirectX-Headers (g++), the HLSL in the rest of the demo's
//! Default.hlsl (glslang's HLSL front end), for every scene's default, every
//! lesson's start and try step, each static sampler, a seventh static
//! sampler, a heap sampler, a comparison filter, values out of D3D12's
//! range, DDS files of every kind (legacy formats too), both colour spaces,
//! every texture-transform kind and the normal-map scene; and checked for
//! what a compiler cannot see (`texel_core::lecture::code_path::check`).
//! The scenes are the real ones, on the test GPU (lavapipe by default).

mod d3d12;

use texel_core::d3d12_sampler::StaticSamplerPreset;
use texel_core::lecture::code_path::{Demo, Listing, check::check, normal_map};
use texel_core::lecture::transform_code::{TransformKind, cpp, vertex_shader};
use texel_core::texture_transform::{Pivot, TextureTransform};
use texel_core::words::code_text;
use texel_render::code::{SceneCode, scene_code};
use texel_render::{GpuContext, Scene};
use texel_topics::lessons;
use texel_topics::registry;

/// One state to show the code of.
struct Case {
    label: String,
    scene: &'static str,
    sets: Vec<String>,
    /// A file the scene opens first.
    open: Option<(String, Vec<u8>)>,
}

fn case(label: impl Into<String>, scene: &'static str, sets: &[&str]) -> Case {
    Case { label: label.into(), scene, sets: sets.iter().map(|s| (*s).to_owned()).collect(), open: None }
}

/// A legacy DDS file of `width` x `height` with a luminance bit mask (no DXGI name).
fn legacy_luminance(bits: u32, l_mask: u32, a_mask: u32) -> Vec<u8> {
    let (width, height) = (8u32, 8u32);
    let mut bytes = b"DDS ".to_vec();
    let mut word = |v: u32| bytes.extend_from_slice(&v.to_le_bytes());
    word(124);
    word(0x1 | 0x2 | 0x4 | 0x1000 | 0x8); // CAPS | HEIGHT | WIDTH | PIXELFORMAT | PITCH
    word(height);
    word(width);
    word(width * bits / 8);
    word(0);
    word(1);
    for _ in 0..11 {
        word(0);
    }
    word(32);
    word(0x20000 | if a_mask != 0 { 0x1 } else { 0 }); // LUMINANCE (| ALPHAPIXELS)
    word(0);
    word(bits);
    for mask in [l_mask, 0, 0, a_mask] {
        word(mask);
    }
    word(0x1000);
    for _ in 0..4 {
        word(0);
    }
    bytes.extend((0..width * height * bits / 8).map(|i| (i * 37 % 251) as u8));
    bytes
}

fn cube_array() -> Vec<u8> {
    use texel_core::dds::{EncodeFormat, EncodeOptions, encode_dds};
    let faces: Vec<_> = (0..12).map(|i| texel_core::lab::checker(32, 4 + i).expect("face")).collect();
    encode_dds(&faces, &EncodeOptions { format: EncodeFormat::Rgba8, cube: true, ..EncodeOptions::default() })
        .expect("a cube map array")
}

fn cases() -> Vec<Case> {
    let mut all = Vec::new();
    for entry in registry::scenes() {
        all.push(case(format!("{} default", entry.name), entry.name, &[]));
    }
    for lesson in lessons() {
        let start: Vec<&str> = lesson.set.to_vec();
        all.push(case(format!("lesson {} start", lesson.id), lesson.scene, &start));
        for (index, tried) in lesson.tries.iter().enumerate() {
            let sets: Vec<&str> = start.iter().chain(tried.iter()).copied().collect();
            all.push(case(format!("lesson {} try {}", lesson.id, index + 1), lesson.scene, &sets));
        }
    }
    for preset in StaticSamplerPreset::all() {
        let desc = serde_json::to_string(&preset.desc).expect("json");
        let set = format!("sampler={desc}");
        all.push(case(format!("crate {}", preset.label()), "crate", &[&set]));
    }
    let more: &[(&str, &str, &[&str])] = &[
        ("seventh static sampler", "crate", &["sampler.filter=MIN_MAG_LINEAR_MIP_POINT", "sampler.mip_lod_bias=-1"]),
        ("clamp on u and v, w left wrapping", "crate", &["sampler.address_u=clamp", "sampler.address_v=clamp"]),
        ("a border on w alone", "crate", &["sampler.address_w=border", "sampler.border_color=[0.25,0.5,0.75,1]"]),
        (
            "a view of levels 2 to 4, clamped at 2.5",
            "filtering",
            &["srv.most_detailed_mip=2", "srv.mip_levels=3", "srv.resource_min_lod_clamp=2.5"],
        ),
        ("static black border", "address-modes", &["sampler.address_u=border", "sampler.border_color=[0,0,0,1]"]),
        (
            "heap border colour",
            "address-modes",
            &["sampler.address_u=border", "sampler.border_color=[0.25,0.5,0.75,1]"],
        ),
        ("heap border colour, lit", "crate", &["sampler.address_v=border", "sampler.border_color=[1,0,0,1]"]),
        (
            "comparison filter",
            "crate",
            &["sampler.filter=COMPARISON_MIN_MAG_MIP_LINEAR", "sampler.comparison_func=GREATER_EQUAL"],
        ),
        ("comparison anisotropic", "filtering", &["sampler.filter=COMPARISON_ANISOTROPIC"]),
        (
            "out of range",
            "filtering",
            &["sampler.mip_lod_bias=20", "sampler.min_lod=5", "sampler.max_lod=1", "sampler.filter=ANISOTROPIC"],
        ),
        ("border out of range", "address-modes", &["sampler.address_v=border", "sampler.border_color=[2,-1,0.5,1]"]),
        ("srgb-correct crate", "crate", &["colour_space=srgb_correct"]),
        ("srgb-correct shapes full mips", "shapes", &["colour_space=srgb_correct", "mip_levels.bricks0=full"]),
        ("normal map srgb-correct", "normal-map", &["colour_space=srgb_correct"]),
        (
            "normal map stand two-channel",
            "normal-map",
            &["normal_map.layout=stand", "normal_map.two_channel=true", "normal_map.flip_green=true"],
        ),
        (
            "normal map off, no reflections",
            "normal-map",
            &["normal_map.enabled=false", "normal_map.reflections=false", "normal_map.strength=1.5"],
        ),
        (
            "normal map heap sampler",
            "normal-map",
            &["sampler.address_u=border", "sampler.border_color=[0.5,0.5,0.5,1]"],
        ),
        ("normal map seventh sampler", "normal-map", &["sampler.filter=MIN_MAG_MIP_POINT", "sampler.address_u=mirror"]),
    ];
    for (label, scene, sets) in more {
        all.push(case(*label, scene, sets));
    }
    for (name, _) in texel_core::dds::samples::SAMPLES {
        let bytes = texel_core::dds::samples::generate(name).expect("a sample file");
        all.push(Case { open: Some((name.to_owned(), bytes)), ..case(format!("dds {name}"), "dds-viewer", &[]) });
    }
    let dds: [(&str, Vec<u8>); 4] = [
        ("cube_array.dds", cube_array()),
        ("a8l8.dds", legacy_luminance(16, 0xff, 0xff00)),
        ("a4l4.dds", legacy_luminance(8, 0x0f, 0xf0)),
        ("l8.dds", legacy_luminance(8, 0xff, 0)),
    ];
    for (name, bytes) in dds {
        all.push(Case { open: Some((name.to_owned(), bytes)), ..case(format!("dds {name}"), "dds-viewer", &[]) });
    }
    all.push(Case {
        open: Some((
            "sample_array.dds".to_owned(),
            texel_core::dds::samples::generate("sample_array.dds").expect("array"),
        )),
        ..case("dds array, layer 2", "dds-viewer", &["layer=2"])
    });
    all
}

/// The scene of `case` on `gpu`, in its state.
fn open(gpu: &GpuContext, case: &Case) -> Box<dyn Scene> {
    let entry = registry::find(case.scene).unwrap_or_else(|err| panic!("{}: {err}", case.label));
    let mut scene = (entry.create)(gpu).unwrap_or_else(|err| panic!("{}: {err}", case.label));
    if let Some((name, bytes)) = &case.open {
        scene.open_file(gpu, name, bytes.clone()).unwrap_or_else(|err| panic!("{}: {err}", case.label));
    }
    let sets: Vec<&str> = case.sets.iter().map(String::as_str).collect();
    texel_render::scene::assign(scene.as_mut(), &sets).unwrap_or_else(|err| panic!("{}: {err}", case.label));
    scene
}

/// Every listing the panels show for this scene: the sampler tab, the
/// resource path (its C++ steps together, as one project holds them, since
/// a step may use a member another adds; its HLSL), the texture transforms
/// of its objects and materials, and the normal-map panel's.
fn listings(scene: &mut dyn Scene, code: &SceneCode, demo: Demo) -> Vec<Listing> {
    use texel_core::lecture::code_path::Language;
    let mut all = vec![code.sampler_code.d3d12_cpp.clone(), code.sampler_code.hlsl.clone()];
    let mut program = Listing::new(Language::Cpp, demo);
    for step in &code.steps {
        match step.d3d12.language {
            Language::Cpp => program.parts.extend(step.d3d12.parts.iter().cloned()),
            Language::Hlsl | Language::Command => all.push(step.d3d12.clone()),
        }
    }
    all.push(program);
    if let Some(facet) = scene.texture_transforms() {
        for (object, material) in facet.links {
            let t = facet.transforms.objects.get(*object).copied().unwrap_or_default();
            all.push(cpp(TransformKind::Object, object, &t, demo));
            let t = facet.transforms.materials.get(*material).copied().unwrap_or_default();
            all.push(cpp(TransformKind::Material, material, &t, demo));
        }
        all.push(vertex_shader(demo));
    }
    if let Some(nm) = &code.facts.normal_map {
        all.push(normal_map::lecture_listing(&nm.shader));
    }
    all
}

/// What the listings of a case do in the book's project (`d3d12::run_checks`):
/// the C++ steps together and each alone, every HLSL listing, the texconv step,
/// and the panels' C++ beside them.
fn run_in_the_book(demo: Demo, code: &SceneCode, all: &[Listing]) -> Vec<String> {
    use texel_core::lecture::code_path::Language;
    let program = all
        .iter()
        .rfind(|l| {
            l.language == Language::Cpp
                && l.parts.len() > 1
                && code
                    .steps
                    .iter()
                    .all(|s| s.d3d12.language != Language::Cpp || s.d3d12.parts.iter().all(|p| l.parts.contains(p)))
        })
        .expect("the case's C++ steps together");
    let steps: Vec<&Listing> = code.steps.iter().map(|s| &s.d3d12).filter(|l| l.language == Language::Cpp).collect();
    let hlsl: Vec<&Listing> = all.iter().filter(|l| l.language == Language::Hlsl).collect();
    let command = code.steps.iter().find(|s| s.id == "texconv").map(|s| &s.d3d12);
    // The panels' C++ beside the steps (the program itself is checked as the program).
    let others: Vec<&Listing> =
        all.iter().filter(|l| l.language == Language::Cpp && !std::ptr::eq(*l, program)).collect();
    d3d12::run_checks::problems(demo, &code.facts, program, &steps, &hlsl, command, &others)
}

#[test]
fn the_d3d12_code_compiles_and_means_what_the_state_says() {
    let toolchain = d3d12::Toolchain::new();
    let gpu = texel_render::testing::gpu("the D3D12 code test");
    let mut units = Vec::new();
    let mut problems = Vec::new();
    let cases = cases();
    for case in &cases {
        let mut scene = open(&gpu, case);
        let Some(code) = scene_code(scene.as_mut(), &gpu, &code_text::EN) else {
            // A scene without a texture shows no code path: none of ours.
            panic!("{}: the scene shows no code", case.label);
        };
        let korean = scene_code(scene.as_mut(), &gpu, &texel_core::words::code_text_ko::KO).expect("the same scene");
        let pairs = code.steps.iter().zip(&korean.steps);
        for (en, ko) in pairs {
            assert_eq!(en.d3d12, ko.d3d12, "{}: step {} differs between the languages", case.label, en.id);
        }
        for problem in check(&code.steps, &code.facts, &code.sampler) {
            problems.push(format!("{}: {problem}", case.label));
        }
        let demo = registry::find(case.scene).expect("scene").demo;
        assert_eq!(code.facts.demo, demo, "{}: the code's demo is the scene's", case.label);
        let all = listings(scene.as_mut(), &code, demo);
        for problem in run_in_the_book(demo, &code, &all) {
            problems.push(format!("{}: {problem}", case.label));
        }
        for listing in all {
            for unit in d3d12::units(&listing) {
                units.push((case.label.clone(), unit));
            }
        }
    }
    // Every kind of texture transform, in every demo, built, uploaded and animated.
    let kinds = [
        TextureTransform { scale: [2.0, 3.0], ..TextureTransform::default() },
        TextureTransform { translation_per_second: [-0.25, 0.1], ..TextureTransform::default() },
        TextureTransform {
            rotation_degrees: 30.0,
            rotation_degrees_per_second: 45.0,
            pivot: Pivot::Center,
            ..TextureTransform::default()
        },
        TextureTransform {
            rotation_degrees: 10.0,
            translation: [0.5, 0.25],
            wrap_translation: false,
            ..TextureTransform::default()
        },
    ];
    for demo in Demo::ALL {
        for (index, t) in kinds.iter().enumerate() {
            for kind in [TransformKind::Object, TransformKind::Material] {
                for unit in d3d12::units(&cpp(kind, "box", t, demo)) {
                    units.push((format!("{demo:?} {kind:?} transform {index}"), unit));
                }
            }
        }
    }
    let (cpp_layout, hlsl_layout) = normal_map::input_layout();
    for listing in [cpp_layout, hlsl_layout] {
        for unit in d3d12::units(&listing) {
            units.push(("the vertex with TangentU".to_owned(), unit));
        }
    }
    // Chapter 9's vertex: its static_asserts check TexC's offset (24) and the stride (32) when it compiles.
    let (cpp_layout, hlsl_layout) = texel_core::lecture::code_path::texcoord_input_layout();
    assert!(cpp_layout.text().contains("DXGI_FORMAT_R32G32_FLOAT, 0, 24,"), "{}", cpp_layout.text());
    for listing in [cpp_layout, hlsl_layout] {
        for unit in d3d12::units(&listing) {
            units.push(("the vertex with TexC".to_owned(), unit));
        }
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
    let (counts, failures) = toolchain.compile(units);
    eprintln!(
        "d3d12 code: {} cases, {} distinct C++ units (g++ against DirectX-Headers) and {} HLSL units (glslang) compiled",
        cases.len(),
        counts.cpp,
        counts.hlsl
    );
    if !failures.is_empty() {
        let shown: Vec<String> = failures
            .iter()
            .take(3)
            .map(|f| {
                format!(
                    "== {} (and {} more cases)\n{}\n-- the unit:\n{}",
                    f.cases[0],
                    f.cases.len() - 1,
                    f.output,
                    f.text
                )
            })
            .collect();
        panic!("{} units do not compile:\n{}", failures.len(), shown.join("\n\n"));
    }
}

/// The `D3D12_<enum>_` values `enum` has in the header the checks compile against.
fn header_enum(header: &str, name: &str) -> Vec<(String, String)> {
    let end = header.find(&format!("}} \t{name};")).unwrap_or_else(|| panic!("{name} is not in d3d12.h"));
    let start = header[..end].rfind("typedef").expect("the enum's typedef");
    header[start..end]
        .lines()
        .filter_map(|line| {
            let (key, value) = line.trim().trim_end_matches(',').split_once('=')?;
            Some((key.trim().to_owned(), value.trim().to_owned()))
        })
        .collect()
}

/// The filters, address modes, comparison functions, static border colours
/// and the static sampler limit the app names are the header's.
#[test]
fn the_apps_d3d12_names_are_the_headers() {
    use texel_core::d3d12_sampler::{AddressMode, ComparisonFunc, Filter, StaticBorderColor};
    let header = std::fs::read_to_string("/usr/include/directx/d3d12.h")
        .unwrap_or_else(|err| panic!("/usr/include/directx/d3d12.h: {err}; `apt-get install directx-headers-dev`"));
    let filters = header_enum(&header, "D3D12_FILTER");
    let ours: Vec<(String, String)> = Filter::ALL
        .iter()
        .map(|f| {
            let value = f.d3d12_value();
            (f.d3d12_name().to_owned(), if value == 0 { "0".to_owned() } else { format!("{value:#x}") })
        })
        .collect();
    assert_eq!(ours, filters, "the app's D3D12_FILTER list is the header's");
    let modes: Vec<String> = header_enum(&header, "D3D12_TEXTURE_ADDRESS_MODE").into_iter().map(|(k, _)| k).collect();
    assert_eq!(AddressMode::ALL.map(|m| m.d3d12_name().to_owned()).to_vec(), modes);
    let borders: Vec<String> = header_enum(&header, "D3D12_STATIC_BORDER_COLOR").into_iter().map(|(k, _)| k).collect();
    assert_eq!(StaticBorderColor::ALL.map(|b| b.d3d12_name().to_owned()).to_vec(), borders);
    let funcs: Vec<String> = header_enum(&header, "D3D12_COMPARISON_FUNC").into_iter().map(|(k, _)| k).collect();
    let ours: Vec<String> = ComparisonFunc::ALL.iter().map(|f| f.d3d12_name()).collect();
    // Newer headers add D3D12_COMPARISON_FUNC_NONE, which the Windows SDK the book builds with lacks.
    assert_eq!(funcs.iter().filter(|f| *f != "D3D12_COMPARISON_FUNC_NONE").cloned().collect::<Vec<_>>(), ours);
    assert!(header.contains("#define\tD3D12_MAX_LIVE_STATIC_SAMPLERS\t( 2032 )"), "the 2032 the code's comment names");
}

/// What the code panel shows in each tab is what `texel code` prints, in
/// English and in Korean: the same code, the titles in the language.
#[test]
fn the_panel_and_texel_code_show_the_same_text_in_both_languages() {
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable;
    use texel_core::words::language::Language;
    let gpu = texel_render::testing::gpu("the code panel test");
    let lesson = lessons().iter().find(|l| l.id == "address-modes").expect("the address-modes lesson");
    for language in [Language::En, Language::Ko] {
        let catalogue = language.catalogue();
        let sets: Vec<&str> = lesson.set.iter().chain(lesson.tries[1]).copied().collect();
        let entry = registry::find(lesson.scene).expect("scene");
        let mut scene = (entry.create)(&gpu).expect("scene");
        texel_render::scene::assign(scene.as_mut(), &sets).expect("the try step");
        let code = scene_code(scene.as_mut(), &gpu, catalogue.code).expect("code");
        let printed = std::process::Command::new(env!("CARGO_BIN_EXE_texel"))
            .args(["code", "--lesson", lesson.id, "--try", "2", "--lang", language.code()])
            .args(["--adapter", &texel_render::testing::adapter_name()])
            .output()
            .expect("texel runs");
        assert!(printed.status.success(), "{}", String::from_utf8_lossy(&printed.stderr));
        let printed = String::from_utf8(printed.stdout).expect("UTF-8");
        let expected = format!(
            "{}{}",
            code.sampler_text(catalogue.code_sampler_tab, catalogue.code),
            texel_core::lecture::code_path::as_text(&code.steps)
        );
        assert_eq!(printed, expected, "texel code --lang {}", language.code());
        assert!(printed.contains(catalogue.code.root_signature) && printed.contains("samplerTable.Init("));

        texel_app::i18n::set_language(language);
        let (desc, plan) = (code.sampler, code.plan.clone());
        let shown = code.clone();
        let mut harness = Harness::builder().with_size(egui::vec2(900.0, 4000.0)).build_ui_state(
            move |ui, (selected, fonts): &mut (usize, bool)| {
                if !*fonts {
                    // The app's fonts for the language (they take effect from the next frame).
                    texel_app::fonts::ensure_language(ui.ctx(), language);
                    *fonts = true;
                    return;
                }
                texel_app::panels::code::path_ui(ui, selected, Some(&shown), &desc, &plan);
            },
            (0usize, false),
        );
        harness.run();
        harness.run();
        harness.get_by_value(&code.sampler_code.d3d12_cpp.text());
        harness.get_by_value(&code.sampler_code.hlsl.text());
        for step in &code.steps {
            harness.get_by_label(step.title).click();
            harness.run();
            harness.get_by_value(&step.d3d12.text());
            assert!(printed.contains(&step.d3d12.text()), "texel code prints the {} step the panel shows", step.id);
        }
    }
}

/// The HLSL the shader exercises show beside the student's WGSL (their
/// first code and their solution, and right answers written another way)
/// compiles with glslang's HLSL front end, in a pixel shader that declares
/// the exercise's textures and sampler as the book's Default.hlsl would.
#[test]
fn the_shader_exercises_hlsl_compiles() {
    use texel_topics::ch09::crate_box::exercises::{FIRE_ONLY, FIREBALL, TURNING};
    use texel_topics::ch09::hills_waves::exercises::{ONE_MAP, TWO_MAPS};
    use texel_topics::ch19::normal_map::exercises::{REBUILT_Z, THREE_CHANNELS};
    let crate_globals = "Texture2D flare_map : register(t0);\nTexture2D flare_alpha_map : register(t1);\nSamplerState layer_sampler : register(s0);\n";
    let water_globals = "Texture2D water_normal_map_0 : register(t0);\nTexture2D water_normal_map_1 : register(t1);\nSamplerState layer_sampler : register(s0);\n";
    let crate_ps = "float4 PS(float2 uv : TEXCOORD) : SV_Target { return exercise_colour(uv, 1.5); }";
    let normal_ps = "float4 PS(float4 stored : TEXCOORD) : SV_Target { return float4(exercise_normal(stored), 1.0); }";
    let water_ps =
        "float4 PS(float2 uv : TEXCOORD) : SV_Target { return float4(exercise_water_normal(uv, 1.5), 1.0); }";
    // A student id's own problem: the solution's code with its tint, speed or velocities.
    let variant = |id: &str| -> &'static str {
        let exercise = texel_topics::exercise::find(id).expect("the exercise").1;
        let set = exercise.check.solution(&exercise.check.start(1)).1;
        let json = set[0].strip_prefix("shader=").expect("the code");
        let code: String = serde_json::from_str(json).expect("a JSON string");
        Box::leak(code.into_boxed_str())
    };
    let cases: Vec<(String, String, &str, &str)> = vec![
        (
            "9.3 tinted".into(),
            texel_topics::ch09::crate_box::scene::fireball::prelude(),
            variant("fireball"),
            crate_globals,
        ),
        (
            "9.4 ω".into(),
            texel_topics::ch09::crate_box::scene::fireball::prelude(),
            variant("fireball-turning"),
            crate_globals,
        ),
        (
            "water v0, v1".into(),
            texel_topics::ch09::hills_waves::scene::water::prelude(),
            variant("water-normal-maps"),
            water_globals,
        ),
        ("9.3 start".into(), texel_topics::ch09::crate_box::scene::fireball::prelude(), FIRE_ONLY, crate_globals),
        ("9.3 solution".into(), texel_topics::ch09::crate_box::scene::fireball::prelude(), FIREBALL, crate_globals),
        ("9.4 solution".into(), texel_topics::ch09::crate_box::scene::fireball::prelude(), TURNING, crate_globals),
        (
            "9.4 by a matrix".into(),
            texel_topics::ch09::crate_box::scene::fireball::prelude(),
            "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {\n    let turn = mat2x2<f32>(cos(time), sin(time), -sin(time), cos(time));\n    var p = turn * (uv - 0.5) + 0.5;\n    if p.x > 2.0 {\n        p = fract(p);\n    }\n    return textureSample(flare_map, layer_sampler, p) * textureSample(flare_alpha_map, layer_sampler, p);\n}",
            crate_globals,
        ),
        ("two-channel start".into(), texel_topics::ch19::normal_map::scene::student_prelude(), THREE_CHANNELS, ""),
        ("two-channel solution".into(), texel_topics::ch19::normal_map::scene::student_prelude(), REBUILT_Z, ""),
        ("water start".into(), texel_topics::ch09::hills_waves::scene::water::prelude(), ONE_MAP, water_globals),
        ("water solution".into(), texel_topics::ch09::hills_waves::scene::water::prelude(), TWO_MAPS, water_globals),
    ];
    let units: Vec<(String, d3d12::Unit)> = cases
        .into_iter()
        .map(|(label, prelude, code, globals)| {
            let hlsl =
                texel_render::student_shader::check(&prelude, code).unwrap_or_else(|err| panic!("{label}: {err}")).hlsl;
            let ps = if label.starts_with("9.") {
                crate_ps
            } else if label.starts_with("two") {
                normal_ps
            } else {
                water_ps
            };
            let text = format!("{globals}\n{hlsl}\n\n{ps}\n");
            (label, d3d12::Unit { language: texel_core::lecture::code_path::Language::Hlsl, text, stage: None })
        })
        .collect();
    let toolchain = d3d12::Toolchain::new();
    let (counts, failures) = toolchain.compile(units);
    assert_eq!(counts.hlsl, 11);
    for failure in &failures {
        eprintln!("{:?}:\n{}\n{}", failure.cases, failure.output, failure.text);
    }
    assert!(failures.is_empty(), "{} of the exercises' HLSL do not compile", failures.len());
}

/// A member the framework has (D3DApp.h's mBackBufferFormat) declared again
/// does not compile, as in the book's project; the back-buffer step uses it
/// where BuildPSOs does instead.
#[test]
fn the_back_buffer_format_is_d3dapps_own_member() {
    use texel_core::lecture::code_path::{Language, Placement, back_buffer_step};
    use texel_core::state::ColourSpace;
    let again = Listing::new(Language::Cpp, Demo::Crate)
        .part(Placement::Member { class: "D3DApp" }, "DXGI_FORMAT mBackBufferFormat = DXGI_FORMAT_R8G8B8A8_UNORM;\n");
    let step = back_buffer_step(ColourSpace::Book, Demo::Crate, &code_text::EN);
    assert!(step.d3d12.parts.iter().all(|p| !matches!(p.placement, Placement::Member { .. })), "{}", step.d3d12.text());
    assert!(step.d3d12.text().contains("opaquePsoDesc.RTVFormats[0] = mBackBufferFormat;"));
    let toolchain = d3d12::Toolchain::new();
    let units = [("declared again", &again), ("the step", &step.d3d12)]
        .into_iter()
        .flat_map(|(label, l)| d3d12::units(l).into_iter().map(move |u| (label.to_owned(), u)))
        .collect();
    let (_, failures) = toolchain.compile(units);
    assert_eq!(failures.len(), 1, "only the member declared again fails: {failures:?}");
    assert_eq!(failures[0].cases, ["declared again"]);
}

/// Every SetGraphicsRootDescriptorTable a lesson's words show (both
/// languages) passes a GPU descriptor handle, as the call takes.
#[test]
fn the_lessons_bind_tables_with_gpu_handles() {
    use texel_core::words::language::Language;
    let mut checked = 0;
    for topic in texel_topics::ids().into_iter().filter_map(texel_topics::find) {
        for language in [Language::En, Language::Ko] {
            for words in topic.lesson_words(language) {
                for text in [words.explanation, words.formula].into_iter().chain(words.tries.iter().copied()) {
                    for call in text.split("SetGraphicsRootDescriptorTable(").skip(1) {
                        let argument = call.split_once(',').map(|(_, rest)| rest.trim()).unwrap_or("");
                        if argument.is_empty() || !argument.contains(')') {
                            continue; // the name in prose, not a call
                        }
                        checked += 1;
                        let gpu = argument.starts_with("CD3DX12_GPU_DESCRIPTOR_HANDLE(")
                            || argument.contains("GetGPUDescriptorHandleForHeapStart()")
                            || argument.starts_with("tex)")
                            || argument.starts_with("skyTexDescriptor)");
                        assert!(
                            gpu,
                            "lesson {} ({language:?}) binds a table with {argument:?}, not a GPU handle",
                            words.id
                        );
                    }
                }
            }
        }
    }
    assert!(checked >= 2, "the lessons show {checked} table bindings");
}

/// The comparison note names every comparing read, and the legacy
/// luminance notes say what the shader reads and how to get grey.
#[test]
fn the_notes_beside_the_code_say_what_d3d12_does() {
    use texel_core::d3d12_sampler::{ComparisonFunc, Filter, SamplerDesc};
    use texel_core::lecture::code_path::{SrvDimension, sampler};
    let compare = SamplerDesc {
        filter: Filter::ComparisonMinMagMipLinear,
        comparison_func: ComparisonFunc::Less,
        ..SamplerDesc::default()
    };
    let lines =
        sampler::sample_lines(Demo::Crate, "gDiffuseMap", SrvDimension::Texture2D, 0, &compare, "gDiffuseAlbedo");
    for words in ["SampleCmp (pixel shader only)", "SampleCmpLevelZero (any stage", "GatherCmp"] {
        assert!(lines.contains(words), "{lines}");
    }
    let gpu = texel_render::testing::gpu("the legacy notes test");
    for (name, bytes, reads) in [
        ("l8.dds", legacy_luminance(8, 0xff, 0), "(L, 0, 0, 1)"),
        ("a8l8.dds", legacy_luminance(16, 0xff, 0xff00), "(L, A, 0, 1)"),
    ] {
        let case = Case { open: Some((name.to_owned(), bytes)), ..case(name, "dds-viewer", &[]) };
        let mut scene = open(&gpu, &case);
        let code = scene_code(scene.as_mut(), &gpu, &code_text::EN).expect("code");
        let all = texel_core::lecture::code_path::as_text(&code.steps);
        assert!(
            all.contains(&format!("The shader then reads {reads}")) && all.contains("texconv -xlum -f R8G8B8A8_UNORM"),
            "{all}"
        );
    }
}

/// The code shows the state asked for before any frame is drawn: `texel
/// code` (which draws none), the panel before its first frame and after one
/// show the same text, for a view of part of the chain, the coloured chains,
/// render to texture and opened files.
#[test]
fn the_code_shows_the_state_without_a_frame_drawn() {
    let gpu = texel_render::testing::gpu("the state's code test");
    let png = {
        let image = texel_core::lab::checker(64, 8).expect("a checker");
        let mut bytes = Vec::new();
        image::write_buffer_with_format(
            &mut std::io::Cursor::new(&mut bytes),
            &image.pixels,
            image.width,
            image.height,
            image::ExtendedColorType::Rgba8,
            image::ImageFormat::Png,
        )
        .expect("a PNG");
        bytes
    };
    let cases = [
        case("an SRV range", "filtering", &["srv.most_detailed_mip=2", "srv.mip_levels=3"]),
        case("the coloured chain on the plane", "filtering", &["texture=coloured_mips"]),
        case("the coloured chain on the crate", "crate", &["coloured_mips=true"]),
        case("render to texture", "crate", &["render_to_texture=true"]),
        case("full chains on the columns", "shapes", &["mip_levels.bricks0=full"]),
        case("the stand's glazed maps", "normal-map", &["normal_map.layout=stand", "normal_map.maps=glazed"]),
        case("a DDS array's layer", "dds-viewer", &["layer=1"]),
        Case { open: Some(("opened.png".to_owned(), png.clone())), ..case("a PNG on the plane", "filtering", &[]) },
        Case { open: Some(("opened.png".to_owned(), png)), ..case("a PNG on the crate", "crate", &[]) },
    ];
    for case in &cases {
        let mut scene = open(&gpu, case);
        let before = scene_code(scene.as_mut(), &gpu, &code_text::EN).expect("code");
        texel_render::scene::render_to_image(&gpu, scene.as_mut(), 64, 64, Default::default()).expect("a frame");
        let after = scene_code(scene.as_mut(), &gpu, &code_text::EN).expect("code");
        let (before, after_text) = (
            texel_core::lecture::code_path::as_text(&before.steps),
            texel_core::lecture::code_path::as_text(&after.steps),
        );
        assert_eq!(before, after_text, "{}: the code before the first frame is not the code after it", case.label);
        // `texel code`, which draws no frame, prints the same.
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_texel"));
        command.args(["code", "--scene", case.scene, "--adapter", &texel_render::testing::adapter_name()]);
        for set in &case.sets {
            command.args(["--set", set]);
        }
        let file = case.open.as_ref().map(|(name, bytes)| {
            let folder = std::env::temp_dir().join(format!("texel-state-code-{}", std::process::id()));
            std::fs::create_dir_all(&folder).expect("a temporary folder");
            let path = folder.join(name);
            std::fs::write(&path, bytes).expect("the file to open");
            path
        });
        if let Some(path) = &file {
            command.arg("--open").arg(path);
        }
        let printed = command.output().expect("texel runs");
        if let Some(path) = &file {
            let _ = std::fs::remove_file(path);
        }
        assert!(printed.status.success(), "{}: {}", case.label, String::from_utf8_lossy(&printed.stderr));
        let printed = String::from_utf8(printed.stdout).expect("UTF-8");
        let catalogue = texel_core::words::language::Language::En.catalogue();
        let expected = format!("{}{after_text}", after.sampler_text(catalogue.code_sampler_tab, catalogue.code));
        assert_eq!(printed, expected, "{}: texel code prints what the panel shows after a frame", case.label);
    }
}
