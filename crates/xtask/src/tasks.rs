//! The tasks themselves.

use crate::install::{self, root, run};
use crate::size;
use anyhow::{Context, bail};
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::Instant;

/// What a fresh machine needs for the native rendering tests, the D3D12 code
/// checks (g++ against Microsoft's DirectX-Headers, glslang's HLSL front end;
/// `crates/texel-app/tests/d3d12_code.rs`) and the browser tests.
const TEST_DEBIAN_PACKAGES: [&str; 6] =
    ["mesa-vulkan-drivers", "libvulkan1", "g++", "directx-headers-dev", "glslang-tools", "chromium"];

pub fn serve() -> anyhow::Result<()> {
    install::web_tools()?;
    assets_present()?;
    println!("xtask: serving Texel Lab on http://127.0.0.1:8080");
    run(Command::new("trunk").args(["serve", "--offline"]).current_dir(root()))
}

/// Counts from a test runner's output.
#[derive(Debug, Default, Clone, Copy)]
struct Counts {
    passed: u64,
    failed: u64,
}

/// Runs `command`, echoing its output, and adds up the result lines that
/// `parse` recognises. Returns the counts and whether the command succeeded.
fn run_counting(command: &mut Command, parse: fn(&str) -> Option<Counts>) -> anyhow::Result<(Counts, bool)> {
    let shown = format!("{command:?}");
    println!("xtask: running {shown}");
    let mut child = command.stdout(Stdio::piped()).spawn().with_context(|| format!("could not start {shown}"))?;
    let mut counts = Counts::default();
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines() {
            let line = line?;
            println!("{line}");
            if let Some(found) = parse(&line) {
                counts.passed += found.passed;
                counts.failed += found.failed;
            }
        }
    }
    let status = child.wait()?;
    Ok((counts, status.success()))
}

/// `test result: ok. 12 passed; 0 failed; ...`
fn parse_cargo_test(line: &str) -> Option<Counts> {
    let rest = line.strip_prefix("test result: ")?;
    let number_before = |word: &str| -> Option<u64> {
        let end = rest.find(word)?;
        rest[..end].trim_end().rsplit([' ', '.']).next()?.parse().ok()
    };
    Some(Counts { passed: number_before(" passed")?, failed: number_before(" failed")? })
}

/// `browser: 2 passed, 0 failed`
fn parse_browser_test(line: &str) -> Option<Counts> {
    let rest = line.strip_prefix("browser: ")?;
    let (passed, failed) = rest.split_once(" passed, ")?;
    Some(Counts {
        passed: passed.trim().parse().ok()?,
        failed: failed.trim_end_matches(" failed").trim().parse().ok()?,
    })
}

pub fn test() -> anyhow::Result<()> {
    let started = Instant::now();
    install::debian_packages(&TEST_DEBIAN_PACKAGES)?;
    assets_present()?;

    let (native, native_ok) =
        run_counting(Command::new("cargo").args(["test", "--workspace"]).current_dir(root()), parse_cargo_test)?;
    let native_seconds = started.elapsed().as_secs();

    size::build_release_site()?;
    let site = size::measure()?;
    size::print(&site);
    install::browser_test_packages()?;
    let (browser, browser_ok) = run_counting(
        Command::new("node")
            .args(["tests/browser/run.mjs", "dist", "crates/texel-topics/src/ch09/crate_box/goldens/default.png"])
            .current_dir(root()),
        parse_browser_test,
    )?;

    let passed = native.passed + browser.passed;
    let failed = native.failed + browser.failed;
    println!(
        "xtask test: native {} passed, {} failed ({native_seconds} s); browser {} passed, {} failed; site {:.2} MB gzip; {} s in all",
        native.passed,
        native.failed,
        browser.passed,
        browser.failed,
        site.app_gzip as f64 / 1e6,
        started.elapsed().as_secs()
    );
    println!("summary: {passed} passed, {failed} failed");
    if !native_ok || !browser_ok || failed > 0 || passed == 0 {
        bail!("tests failed");
    }
    Ok(())
}

/// `cargo xtask bench`: every benchmark, written to BENCHMARKS.md (see `bench.rs`).
pub fn bench(extra: &[String]) -> anyhow::Result<()> {
    crate::bench::run_all(extra)
}

pub fn bless() -> anyhow::Result<()> {
    install::debian_packages(&TEST_DEBIAN_PACKAGES[..2])?;
    run(Command::new("cargo")
        .args(["test", "-p", "texel-topics", "--test", "golden", "--", "--nocapture"])
        .env("TEXEL_BLESS", "1")
        .current_dir(root()))?;
    // The Korean panel's golden (egui_kittest on the same GPU).
    run(Command::new("cargo")
        .args(["test", "-p", "texel-app", "--test", "korean_ui", "--", "--nocapture"])
        .env("TEXEL_BLESS", "1")
        .current_dir(root()))?;
    println!("xtask: goldens rewritten; look at each changed one before committing:");
    run(Command::new("git")
        .args(["status", "--short", "crates/texel-topics/src", "crates/texel-app/tests/goldens"])
        .current_dir(root()))
}

/// The UI fonts egui ships with, which the web build fetches from
/// `assets/fonts/` instead of embedding (see texel-app's fonts.rs), the two
/// text fonts without their hinting (`crates/xtask/ui_fonts_unhinted.py`).
const FONT_FILES: [&str; 7] = [
    "Ubuntu-Light.ttf",
    "UFL.txt",
    "Hack-Regular.ttf",
    "Hack-Regular.txt",
    "egui-icons.ttf",
    "egui-icons.txt",
    "OFL.txt",
];

fn assets_present() -> anyhow::Result<()> {
    let fonts = root().join("assets/fonts");
    let korean = [crate::korean_font::FONT_FILE, crate::korean_font::LICENCE_FILE, crate::korean_font::NAME_FONT_FILE];
    if let Some(missing) = FONT_FILES.iter().chain(&korean).find(|f| !fonts.join(f).exists()) {
        bail!("assets/fonts/{missing} is missing; run `cargo xtask assets`");
    }
    Ok(())
}

pub fn assets() -> anyhow::Result<()> {
    let output = Command::new("cargo")
        .args(["metadata", "--format-version", "1"])
        .current_dir(root())
        .output()
        .context("running cargo metadata")?;
    if !output.status.success() {
        bail!("cargo metadata failed: {}", String::from_utf8_lossy(&output.stderr));
    }
    let metadata: serde_json::Value = serde_json::from_slice(&output.stdout)?;
    let manifest = metadata["packages"]
        .as_array()
        .and_then(|packages| packages.iter().find(|p| p["name"] == "epaint_default_fonts"))
        .and_then(|p| p["manifest_path"].as_str())
        .context("egui's font crate (epaint_default_fonts) is not among the dependencies")?;
    let source = std::path::Path::new(manifest).parent().context("font crate folder")?.join("fonts");
    let target = root().join("assets/fonts");
    std::fs::create_dir_all(&target)?;
    for file in FONT_FILES {
        std::fs::copy(source.join(file), target.join(file)).with_context(|| format!("copying {file}"))?;
        println!("xtask: assets/fonts/{file}");
    }
    // Ubuntu-Light and Hack without their hinting programs (half their size; see the script).
    crate::korean_font::font_tools()?;
    run(Command::new("python3").arg(root().join("crates/xtask/ui_fonts_unhinted.py")).arg(&target))?;
    crate::korean_font::korean_font()?;
    crate::textures::write_all(&root().join("assets/textures"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_test_result_lines() {
        let counts =
            parse_cargo_test("test result: ok. 12 passed; 1 failed; 0 ignored; 0 measured").expect("a result line");
        assert_eq!((counts.passed, counts.failed), (12, 1));
        assert!(parse_cargo_test("running 3 tests").is_none());
        let counts = parse_browser_test("browser: 2 passed, 0 failed").expect("a browser line");
        assert_eq!((counts.passed, counts.failed), (2, 0));
    }
}
