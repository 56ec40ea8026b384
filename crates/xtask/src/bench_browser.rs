//! The browser half of `cargo xtask bench`: builds the bare eframe + wgpu
//! page (`crates/bare-shell`, `web/bare/index.html`) with the same profile
//! as the site, runs `tests/browser/bench.mjs` on both, and writes the
//! tables: time to first frame, frames per second and CPU ms per frame for
//! every scene beside the bare page's, with the ratios and the budgets.

use crate::install::{self, root, run};
use serde_json::Value;
use std::fmt::Write as _;
use std::process::Command;

/// First frame within 1.2x of the bare shell on each backend (the scene a
/// first visit opens; median of five fresh visits).
pub const FIRST_FRAME_RATIO_BUDGET: f64 = 1.2;
/// The app's CPU per frame in the 640 x 360 window within 3x of the bare shell's there.
pub const CPU_RATIO_BUDGET: f64 = 3.0;
/// Where the bare page is built (inside target/: never committed).
const BARE_DIST: &str = "target/dist-bare";
/// The site built again with its function names kept, for Chrome's profiler.
const PROFILE_DIST: &str = "target/dist-profile";
/// Its page: web/index.html with the names kept (written by [`build_profiling_site`]).
const PROFILE_PAGE: &str = "target/web-profile/index.html";

/// The release site again, with the same cargo profile (nothing is
/// compiled again), its function names kept through wasm-bindgen and
/// wasm-opt (`-g`), so the profiler names what runs. Never the site a
/// user gets: the names are about 1.7 MB.
fn build_profiling_site() -> anyhow::Result<()> {
    let page = std::fs::read_to_string(root().join("web/index.html"))?;
    let rust_link = r#"data-cargo-profile-release="web""#;
    anyhow::ensure!(page.contains(rust_link), "web/index.html has no `{rust_link}` to build the profiling site from");
    // One folder deeper than web/: its links go one more level up.
    let profiling = page
        .replace(r#"href="../"#, r#"href="../../"#)
        .replace(r#"href="favicon.svg""#, r#"href="../../web/favicon.svg""#)
        .replace(rust_link, &format!(r#"{rust_link} data-keep-debug data-wasm-opt-params="-g""#));
    let path = root().join(PROFILE_PAGE);
    std::fs::create_dir_all(path.parent().expect("a folder"))?;
    std::fs::write(&path, profiling)?;
    run(Command::new("trunk")
        .args(["build", PROFILE_PAGE, "--release", "--dist", PROFILE_DIST, "--offline"])
        .current_dir(root()))
}
const REPORT: &str = "target/browser-bench.json";
/// The scenes to measure, as `texel scenes --json` lists them.
const SCENES: &str = "target/browser-bench-scenes.json";

/// Builds the bare page and runs the benchmark against it and `dist/` (the
/// release site, built before). Returns the benchmark's report.
pub fn run_bench() -> anyhow::Result<Value> {
    install::web_tools()?;
    run(Command::new("trunk")
        // The page first: `--release` and `--offline` would take it for their value.
        .args(["build", "web/bare/index.html", "--release", "--dist", BARE_DIST, "--offline"])
        .current_dir(root()))?;
    install::debian_packages(&["chromium"])?;
    install::browser_test_packages()?;
    let scenes = Command::new("cargo")
        .args(["run", "--quiet", "--release", "-p", "texel-app", "--bin", "texel", "--", "scenes", "--json"])
        .current_dir(root())
        .output()?;
    anyhow::ensure!(
        scenes.status.success(),
        "`texel scenes --json` failed: {}",
        String::from_utf8_lossy(&scenes.stderr)
    );
    std::fs::write(root().join(SCENES), &scenes.stdout)?;
    build_profiling_site()?;
    run(Command::new("node")
        .args(["tests/browser/bench.mjs", "dist", BARE_DIST, REPORT, SCENES, PROFILE_DIST])
        .current_dir(root()))?;
    let text = std::fs::read_to_string(root().join(REPORT))?;
    Ok(serde_json::from_str(&text)?)
}

/// The bare page's size, gzip, for the size table (wasm + js + html).
pub fn bare_size_gzip() -> anyhow::Result<usize> {
    crate::size::app_gzip(&root().join(BARE_DIST))
}

fn ratio(value: Option<f64>, baseline: Option<f64>) -> Option<f64> {
    match (value, baseline) {
        (Some(v), Some(b)) if b > 0.0 => Some(v / b),
        _ => None,
    }
}

fn marked(ratio: Option<f64>, budget: Option<f64>) -> String {
    match (ratio, budget) {
        (Some(r), Some(b)) if r > b => format!("**{r:.2}x** (over {b}x)"),
        (Some(r), _) => format!("{r:.2}x"),
        (None, _) => "n/a".to_owned(),
    }
}

fn number(value: Option<f64>, digits: usize) -> String {
    value.map_or_else(|| "n/a".to_owned(), |v| format!("{v:.digits$}"))
}

/// The tables, one per backend.
pub fn tables(out: &mut String, report: &Value) {
    let _ = writeln!(
        out,
        "## Browser (headless Chromium, SwiftShader)\n\n\
         Baseline: the bare eframe + wgpu page (`crates/bare-shell`: one side panel and egui's default window, fonts built in), \
         built with the same `web` profile and wasm-opt in the same run. First frame: the end of the first frame's UI code \
         (`performance.now()`, from navigation start), written the same way by both pages, each run in a fresh profile \
         (a first visit), median of the runs shown. FPS and CPU ms per frame (time in the app's `ui`: update + encode + egui \
         layout) over 5 s with every frame redrawn (Texel Lab's overlay on). SwiftShader renders on the same 2 CPU cores, \
         so FPS is the machine's, not a GPU's; the ratios are the figures.\n"
    );
    for config in report["configs"].as_array().into_iter().flatten() {
        let bare = &config["bare"];
        let again = &config["bareAgain"];
        let bare_first = bare["firstFrameMs"].as_f64();
        let bare_cpu = bare["cpuMs"].as_f64();
        let bare_small = bare["smallWindow"]["cpuMs"].as_f64();
        let _ = writeln!(
            out,
            "### {} ({})\n\nBare shell: first frame {} ms (runs {}; again after the scenes: {} ms), {} FPS, {} ms CPU per frame; in the 640 x 360 window {} ms.\n",
            config["name"].as_str().unwrap_or("?"),
            config["adapter"].as_str().unwrap_or("?"),
            number(bare_first, 0),
            bare["firstFrameRunsMs"],
            number(again["firstFrameMs"].as_f64(), 0),
            number(bare["fps"].as_f64(), 1),
            number(bare_cpu, 3),
            number(bare_small, 3),
        );
        let _ = writeln!(
            out,
            "| scene | first frame ms (runs) | ratio to bare (budget ≤ {FIRST_FRAME_RATIO_BUDGET}x for the first visit's scene) | FPS | CPU ms per frame | ratio to bare | CPU ms per frame, 640 x 360 | ratio to bare there (budget ≤ {CPU_RATIO_BUDGET}x) |\n|---|---|---|---|---|---|---|---|"
        );
        // The first is the scene a first visit opens (the Crate).
        for (index, figures) in config["scenes"].as_array().into_iter().flatten().enumerate() {
            let scene = figures["scene"].as_str().unwrap_or("?");
            let first = figures["firstFrameMs"].as_f64();
            let cpu = figures["cpuMs"].as_f64();
            let small = figures["smallWindow"]["cpuMs"].as_f64();
            let first_budget = (index == 0).then_some(FIRST_FRAME_RATIO_BUDGET);
            let _ = writeln!(
                out,
                "| {scene} | {} ({}) | {} | {} | {} | {} | {} | {} |",
                number(first, 0),
                figures["firstFrameRunsMs"],
                marked(ratio(first, bare_first), first_budget),
                number(figures["fps"].as_f64(), 1),
                number(cpu, 3),
                marked(ratio(cpu, bare_cpu), None),
                number(small, 3),
                marked(ratio(small, bare_small), Some(CPU_RATIO_BUDGET)),
            );
        }
        let _ = writeln!(
            out,
            "\nWhere each scene's CPU per frame goes (ms): the panels (status line, side panel and what they poll), \
             the viewport (the scene's update, encode and submit, and its picture), the rest (the overlay).\n\n\
             | scene | panels | viewport | rest | the panel's slowest sections |\n|---|---|---|---|---|"
        );
        for figures in config["scenes"].as_array().into_iter().flatten() {
            let parts = &figures["cpuParts"];
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} |",
                figures["scene"].as_str().unwrap_or("?"),
                number(parts["panels"].as_f64(), 2),
                number(parts["viewport"].as_f64(), 2),
                number(parts["rest"].as_f64(), 2),
                slowest_sections(&parts["sections"]),
            );
        }
        small_window_table(out, config);
        profile_tables(out, config);
        out.push('\n');
        let first_scene = &config["scenes"][0];
        for (name, figures) in [("bare shell", bare), (first_scene["scene"].as_str().unwrap_or("?"), first_scene)] {
            let _ = writeln!(out, "Where {name}'s first frame went (its median run, ms since navigation):\n");
            let mut marks: Vec<(f64, &str)> = figures["startup"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|mark| (mark["ms"].as_f64().unwrap_or(f64::NAN), mark["phase"].as_str().unwrap_or("?")))
                .collect();
            if let Some(first) = figures["firstFrameMs"].as_f64() {
                marks.push((first, "the first frame's UI code done (the median first-frame figure)"));
            }
            marks.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (ms, phase) in marks {
                let _ = writeln!(out, "- {ms:.0} ms: {phase}");
            }
            out.push('\n');
        }
    }
}

/// The side panel's three slowest sections, "id ms, ...".
fn slowest_sections(sections: &Value) -> String {
    let mut all: Vec<(&str, f64)> =
        sections.as_object().into_iter().flatten().filter_map(|(id, ms)| Some((id.as_str(), ms.as_f64()?))).collect();
    all.sort_by(|a, b| b.1.total_cmp(&a.1));
    let shown: Vec<String> = all.iter().take(3).map(|(id, ms)| format!("{id} {ms:.2}")).collect();
    if shown.is_empty() { "n/a".to_owned() } else { shown.join(", ") }
}

/// The scenes measured again in a small window: the same panel, a smaller picture.
fn small_window_table(out: &mut String, config: &Value) {
    let scenes: Vec<&Value> = config["scenes"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|figures| figures["smallWindow"].is_object())
        .collect();
    let Some(first) = scenes.first() else { return };
    let small = &first["smallWindow"];
    let _ = writeln!(
        out,
        "\nThe same scenes in a {} x {} window (the side panel is the same, the picture has about a sixth of the pixels), \
         beside the 1280 x 720 figures: the panels' CPU ms per frame follow SwiftShader's rasterising on the same cores.\n\n\
         | scene | FPS 1280 x 720 / small | panels ms 1280 x 720 / small | viewport ms 1280 x 720 / small |\n|---|---|---|---|",
        small["width"], small["height"]
    );
    for figures in scenes {
        let small = &figures["smallWindow"];
        let pair = |key: &str, part: Option<&str>, digits: usize| {
            let read = |value: &Value| match part {
                Some(part) => value["cpuParts"][part].as_f64(),
                None => value[key].as_f64(),
            };
            format!("{} / {}", number(read(figures), digits), number(read(small), digits))
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} |",
            figures["scene"].as_str().unwrap_or("?"),
            pair("fps", None, 1),
            pair("", Some("panels"), 2),
            pair("", Some("viewport"), 2),
        );
    }
}

/// Chrome's CPU profile of each scene (the profiling build, the small
/// window): where the first visit's time goes until its first frame, and
/// where a frame's goes after.
fn profile_tables(out: &mut String, config: &Value) {
    let scenes: Vec<&Value> =
        config["scenes"].as_array().into_iter().flatten().filter(|figures| figures["profile"].is_object()).collect();
    if scenes.is_empty() {
        return;
    }
    let list = |spots: &Value, n: usize| -> String {
        let shown: Vec<String> = spots
            .as_array()
            .into_iter()
            .flatten()
            .take(n)
            .filter_map(|pair| Some(format!("`{}` {:.1}%", short_name(pair[0].as_str()?), pair[1].as_f64()?)))
            .collect();
        if shown.is_empty() { "n/a".to_owned() } else { shown.join(", ") }
    };
    for (phase, title) in
        [("steady", "after start-up, 5 s of frames"), ("startup", "from navigation to the first frame (a first visit)")]
    {
        let _ = writeln!(
            out,
            "\nChrome's CPU profiler (DevTools protocol, 200 µs sampling) on the site built with its function names kept, \
             in the 640 x 360 window, {title}: shares of the samples that were not idle (busy: of all samples).\n\n\
             | scene | busy | inside (the app's and egui's functions) | self (the hottest functions) |\n|---|---|---|---|"
        );
        for figures in &scenes {
            let profile = &figures["profile"][phase];
            let _ = writeln!(
                out,
                "| {} | {}% | {} | {} |",
                figures["scene"].as_str().unwrap_or("?"),
                number(profile["busyShare"].as_f64(), 0),
                list(&profile["inside"], 8),
                list(&profile["self"], 6),
            );
        }
    }
}

/// A Rust path as a reader names it: `<A as B>::f` is `A::f`,
/// `m::<impl A>::f` is `A::f`, and generic arguments are dropped.
fn short_name(name: &str) -> String {
    let name = name.replace("<impl ", "\u{1}");
    let mut out = String::new();
    // Per open `<`: whether its text is kept.
    let mut open: Vec<bool> = Vec::new();
    let mut rest = name.as_str();
    while let Some(c) = rest.chars().next() {
        let kept = open.iter().all(|&keep| keep);
        match c {
            '\u{1}' => {
                // The module an impl block is in says less than the type it is for.
                if open.is_empty() {
                    out.clear();
                }
                open.push(true);
            }
            // `<A as B>` at the start names A.
            '<' => open.push(out.is_empty() && open.is_empty()),
            '>' => {
                open.pop();
            }
            ' ' if rest.starts_with(" as ") && open.len() == 1 && kept => {
                if let Some(keep) = open.last_mut() {
                    *keep = false;
                }
            }
            _ if kept => out.push(c),
            _ => {}
        }
        rest = &rest[c.len_utf8()..];
    }
    out.replace('|', "/")
}

#[cfg(test)]
mod tests {
    use super::short_name;

    #[test]
    fn rust_paths_are_named_as_a_reader_names_them() {
        assert_eq!(short_name("<texel_app::app::TexelApp as eframe::epi::App>::ui"), "texel_app::app::TexelApp::ui");
        assert_eq!(
            short_name("texel_app::app::settings::<impl texel_app::app::TexelApp>::settings_ui"),
            "texel_app::app::TexelApp::settings_ui"
        );
        assert_eq!(
            short_name("vello_cpu::fine::Fine<S,T>::run_cmd::{{closure}}"),
            "vello_cpu::fine::Fine::run_cmd::{{closure}}"
        );
        assert_eq!(short_name("submit"), "submit");
    }
}
