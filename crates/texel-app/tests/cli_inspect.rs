//! `texel inspect`: the same report as the app's inspector, from the CLI.

use std::process::Command;

fn inspect(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_texel")).arg("inspect").args(args).output().expect("the texel binary runs")
}

#[test]
fn the_crates_centre_pixel_number_by_number() {
    let output = inspect(&["--scene", "crate", "--width", "320", "--height", "180", "--pixel", "160,90", "--json"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    assert_eq!(report["object"], "box");
    assert_eq!(report["material"], "wood_crate");
    // s0 pointWrap: one tap, and the CPU reference is exactly what the GPU sampled.
    assert_eq!(report["reference"]["report"]["taps"].as_array().map(Vec::len), Some(1));
    assert!(report["difference"].as_f64().unwrap_or(1.0) < 1e-5, "{}", report["difference"]);
    assert!(report["lit_difference"].as_f64().unwrap_or(1.0) < 2e-3);
    let rows = inspect(&["--scene", "crate", "--width", "320", "--height", "180", "--pixel", "160,90"]);
    let text = String::from_utf8_lossy(&rows.stdout);
    for row in
        ["texC (after gTexTransform, gMatTransform)", "d(texC)/dx", "LOD", "CPU reference", "GPU sample", "light 2"]
    {
        assert!(text.contains(row), "no `{row}` row in:\n{text}");
    }
}

#[test]
fn background_pixels_and_bad_pixels_are_said_plainly() {
    let output = inspect(&["--scene", "crate", "--width", "320", "--height", "180", "--pixel", "2,2"]);
    assert!(output.status.success());
    assert!(String::from_utf8_lossy(&output.stdout).contains("no textured item"));
    let output = inspect(&["--scene", "crate", "--width", "320", "--height", "180", "--pixel", "400,2"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("outside the 320 x 180 picture"));
    let output = inspect(&["--scene", "dds-viewer", "--pixel", "2,2"]);
    assert!(!output.status.success(), "the DDS viewer has no inspector yet");
}
