//! `texel state --scene <s>` lists every book parameter of the lit scenes
//! (materials, ambient light, lens, colour space, mip levels, the waves'
//! constants), and `texel render --set` takes each of them.

use std::process::{Command, Output};

fn texel(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_texel")).args(args).output().expect("the texel binary runs")
}

fn state(scene: &str) -> serde_json::Value {
    let output = texel(&["state", "--scene", scene]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("JSON")
}

fn at<'a>(value: &'a serde_json::Value, path: &str) -> &'a serde_json::Value {
    path.split('.').fold(value, |node, part| &node[part])
}

#[test]
fn every_book_parameter_is_in_the_state() {
    let lit = [
        "ambient_light",
        "light_strengths",
        "camera.lens.fov_y",
        "camera.lens.near",
        "camera.lens.far",
        "colour_space",
        "split_view",
        "mip_levels",
    ];
    let materials: [(&str, &[&str]); 4] = [
        ("crate", &["wood_crate"]),
        ("shapes", &["bricks0", "stone0", "tile0"]),
        ("hills-waves", &["grass", "water", "wood_crate"]),
        ("normal-map", &["bricks0", "tile0", "mirror0", "stone0"]),
    ];
    for (scene, names) in materials {
        let state = state(scene);
        for path in lit {
            assert!(!at(&state, path).is_null(), "{scene}: {path} missing");
        }
        assert_eq!(at(&state, "colour_space"), "book", "{scene}");
        assert!((at(&state, "camera.lens.fov_y").as_f64().unwrap_or(0.0) - 0.25 * std::f64::consts::PI).abs() < 1e-6);
        for name in names {
            for field in ["diffuse_albedo", "fresnel_r0", "roughness"] {
                assert!(!at(&state, &format!("materials.{name}.{field}")).is_null(), "{scene}: {name}.{field}");
            }
        }
    }
    let waves = state("hills-waves");
    for (path, book) in [
        ("waves.speed", 4.0),
        ("waves.damping", 0.2),
        ("waves.time_step", 0.03),
        ("waves.disturbance_interval", 0.25),
        ("waves.disturbance_magnitude.0", 0.2),
        ("waves.disturbance_magnitude.1", 0.5),
    ] {
        let value = path.split('.').fold(&waves, |node, part| match part.parse::<usize>() {
            Ok(i) => &node[i],
            Err(_) => &node[part],
        });
        assert!((value.as_f64().unwrap_or(f64::NAN) - book).abs() < 1e-6, "{path}: {value}");
    }
    assert_eq!(at(&waves, "box_position"), &serde_json::json!([3.0, 5.0, -9.0]), "the slide's box");
    let shapes = state("shapes");
    assert_eq!(at(&shapes, "materials.tile0.diffuse_albedo"), &serde_json::json!([1.0, 1.0, 1.0, 1.0]));
    assert_eq!(at(&shapes, "mip_levels.tile0"), "one", "the book's tile.dds has one level");
    let normal_map = state("normal-map");
    assert_eq!(at(&normal_map, "first_person.position"), &serde_json::json!([0.0, 2.0, -15.0]));
    assert_eq!(at(&normal_map, "normal_map.layout"), "book");
    assert_eq!(at(&state("crate"), "sampler.filter"), "MIN_MAG_MIP_POINT", "s0 is pointWrap");
}

#[test]
fn render_takes_the_book_parameters_and_refuses_typos() {
    let out = std::env::temp_dir().join("texel-cli-state-waves.png");
    let out_text = out.to_string_lossy().into_owned();
    let output = texel(&[
        "render",
        "--scene",
        "hills-waves",
        "--width",
        "64",
        "--height",
        "36",
        "--time",
        "3600",
        "--set",
        "waves.speed=2",
        "--set",
        "materials.water.roughness=0.5",
        "--set",
        "camera.lens.fov_y=1.2",
        "--set",
        "colour_space=srgb_correct",
        "--out",
        &out_text,
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(out.exists());
    let output =
        texel(&["render", "--scene", "crate", "--set", "materials.wood_crate.roughnes=0.5", "--out", &out_text]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("roughness"), "the error names the fields");
}
