//! `texel bench --json`: a header (adapter, timestamps), the baseline quad,
//! then each scene with its CPU and GPU time and the ratios to the baseline
//! measured in the same run (what `cargo xtask bench` writes to BENCHMARKS.md).

use std::process::Command;

#[test]
fn the_bench_reports_each_scene_beside_the_baseline_quad() {
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["bench", "--json", "--frames", "3", "--width", "96", "--height", "64", "--scene", "crate"])
        .args(["--adapter", &texel_render::testing::adapter_name()])
        .output()
        .expect("texel runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| serde_json::from_str(line).expect("one JSON object a line"))
        .collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    let timestamps = lines[0]["timestamps"].as_bool().expect("the header says whether timestamps exist");
    assert_eq!((lines[0]["width"].as_u64(), lines[0]["height"].as_u64()), (Some(96), Some(64)));
    assert_eq!(lines[1]["scene"], "baseline-quad");
    let crate_line = &lines[2];
    assert_eq!(crate_line["scene"], "crate");
    assert_eq!(crate_line["timings"]["frames"], 3);
    assert!(crate_line["timings"]["cpu_ms"].as_f64().is_some_and(|ms| ms > 0.0));
    assert!(crate_line["cpu_ratio"].as_f64().is_some_and(|ratio| ratio > 0.0));
    // GPU time exactly where the adapter has timestamp queries.
    assert_eq!(crate_line["timings"]["gpu_ms"].as_f64().is_some(), timestamps);
    assert_eq!(crate_line["gpu_ratio"].as_f64().is_some(), timestamps);
}

/// `texel bench --open FILE --json`: one line with the file's size, the
/// upload path the device takes (native BC where it has the format) and
/// the median time of opening it.
#[test]
fn the_bench_times_opening_a_dds_file() {
    use texel_core::dds::{EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds};
    let image = texel_core::procedural::wood_crate(64).expect("texture");
    let options = EncodeOptions {
        format: EncodeFormat::Bc7,
        srgb: true,
        mips: true,
        header: HeaderKind::Dx10,
        cube: false,
        quality: EncodeQuality::Fast,
    };
    let bytes = encode_dds(&[image], &options).expect("encodes");
    let path = std::env::temp_dir().join(format!("texel-bench-open-{}.dds", std::process::id()));
    std::fs::write(&path, bytes).expect("writes");
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["bench", "--json", "--open"])
        .arg(&path)
        .args(["--adapter", &texel_render::testing::adapter_name()])
        .output()
        .expect("texel runs");
    let _ = std::fs::remove_file(&path);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let line: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    assert_eq!((line["width"].as_u64(), line["height"].as_u64(), line["mips"].as_u64()), (Some(64), Some(64), Some(7)));
    assert_eq!(line["runs"], 10);
    assert!(line["median_ms"].as_f64().is_some_and(|ms| ms > 0.0), "{line}");
    let upload = line["path"].as_str().expect("the upload path");
    assert!(
        upload.starts_with("BC7_UNORM_SRGB ") && (upload.contains("natively") || upload.contains("decoded")),
        "{upload}"
    );

    // A file that is not DDS: a clear error, no panic.
    let bad = std::env::temp_dir().join(format!("texel-bench-open-bad-{}.dds", std::process::id()));
    std::fs::write(&bad, b"not a DDS file").expect("writes");
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["bench", "--open"])
        .arg(&bad)
        .args(["--adapter", &texel_render::testing::adapter_name()])
        .output()
        .expect("texel runs");
    let _ = std::fs::remove_file(&bad);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("error") && !message.contains("panicked"), "{message}");
}

/// `texel bench --ui --json`: the bare shell's UI, then each scene's whole
/// app frame (side panel, viewport, egui layout) with its sections and
/// widget count, and the ratio to the bare shell measured in the same run.
#[test]
fn the_ui_bench_times_the_whole_app_frame_beside_the_bare_shell() {
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["bench", "--ui", "--json", "--frames", "3", "--width", "800", "--height", "500"])
        .args(["--scene", "shapes", "--scene", "dds-viewer"])
        .args(["--adapter", &texel_render::testing::adapter_name()])
        .output()
        .expect("texel runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| serde_json::from_str(line).expect("one JSON object a line"))
        .collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    assert_eq!((lines[0]["width"].as_u64(), lines[0]["height"].as_u64()), (Some(800), Some(500)));
    let bare = &lines[1]["baseline"];
    assert!(bare["ui_ms"].as_f64().is_some_and(|ms| ms > 0.0), "{bare}");
    let bare_widgets = bare["widgets"].as_u64().expect("the bare shell's widgets");
    for (line, scene, section) in [(&lines[1], "shapes", "materials"), (&lines[2], "dds-viewer", "options")] {
        assert_eq!(line["ui_scene"], scene);
        let timings = &line["timings"];
        assert_eq!(timings["frames"], 3);
        let (all, panels, viewport) =
            (timings["ui_ms"].as_f64(), timings["panels_ms"].as_f64(), timings["viewport_ms"].as_f64());
        let (all, panels, viewport) = (all.expect("ui"), panels.expect("panels"), viewport.expect("viewport"));
        // Medians of each part (they need not add up to the median frame).
        assert!(all > 0.0 && panels > 0.0 && viewport > 0.0, "{timings}");
        // The side panel's sections, each named once (ids from app/settings.rs).
        let ids: Vec<&str> =
            timings["sections"].as_array().expect("sections").iter().filter_map(|pair| pair[0].as_str()).collect();
        for id in ["site", "lecture", "scene", section, "reset"] {
            assert_eq!(ids.iter().filter(|seen| **seen == id).count(), 1, "{scene}: {ids:?}");
        }
        assert!(timings["widgets"].as_u64().is_some_and(|n| n > bare_widgets * 3), "{scene}: {timings}");
        assert!(line["ui_ratio"].as_f64().is_some_and(|ratio| ratio > 1.0), "{line}");
    }
}
