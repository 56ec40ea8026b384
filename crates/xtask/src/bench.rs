//! `cargo xtask bench`: runs the benchmarks, each beside its baseline in the
//! same run, and writes BENCHMARKS.md with the date, machine, adapter and
//! commit, each figure, its baseline, the ratio and the budget.
//!
//! - The native frame benchmark (`texel bench --json`, release build, 1080p
//!   on lavapipe): every scene's GPU time (timestamp queries) and CPU time
//!   (update + encode) beside the baseline quad's. `--nvidia FILE` adds a
//!   run captured on another machine (the device machine's NVIDIA GPU).
//! - The whole app's frame natively (`texel bench --ui --json`: side panel,
//!   viewport, egui layout) beside the bare shell's UI (`bench_ui.rs`).
//! - The CPU benchmarks (criterion, `cargo bench -p texel-core`), built with
//!   `release` and with the site's `web` profile side by side.
//! - The site's size: the first visit in each language, fonts included,
//!   beside the bare eframe + wgpu page's.
//! - The browser benchmark (`bench_browser.rs`): first frame, FPS and CPU
//!   per frame of every scene beside the bare page, on WebGPU and WebGL2.

use crate::install::{root, run};
use anyhow::Context;
use serde_json::Value;
use std::fmt::Write as _;
use std::process::Command;

/// Budgets from the project's goals (issue "speed and size"; issue 26 for
/// the four of the first table). A first visit downloads at most 1.2x the bare page.
const FIRST_VISIT_RATIO_BUDGET: f64 = 1.2;
const CPU_FRAME_BUDGET_MS: f64 = 1.0;
const GPU_RATIO_BUDGET: f64 = 2.0;
/// Frames per scene on lavapipe: a software rasteriser (Shapes takes ~0.4 s a
/// frame at 1080p), whose memory grows by ~2.6 MB a frame inside Mesa 22.3's
/// LLVM code whatever the target size (valgrind massif: no growth in wgpu's
/// or our allocations), so 300 frames of every scene would need ~17 GB.
const LAVAPIPE_FRAMES: &str = "60";

fn output(command: &mut Command) -> anyhow::Result<String> {
    let shown = format!("{command:?}");
    println!("xtask: running {shown}");
    let out = command.output().with_context(|| format!("could not start {shown}"))?;
    if !out.status.success() {
        anyhow::bail!("{shown} failed: {}", String::from_utf8_lossy(&out.stderr));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

fn first_line(command: &mut Command) -> String {
    command
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).lines().next().unwrap_or("").trim().to_owned())
        .unwrap_or_default()
}

/// Now (UTC), this machine's processor and its number of cores, for a report's first line.
pub(crate) fn when_and_where() -> (String, String, String) {
    let date = first_line(Command::new("date").arg("-u").arg("+%Y-%m-%d %H:%M UTC"));
    let cpu = first_line(Command::new("sh").args(["-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"]));
    (date, cpu, first_line(&mut Command::new("nproc")))
}

/// `texel bench --json` lines: the header, then one object per scene (and
/// `texel bench --open` lines, which have an "open" key, left out here).
fn parse_frame_bench(text: &str) -> (Value, Vec<Value>) {
    let mut lines = text.lines().filter_map(|line| serde_json::from_str::<Value>(line).ok());
    let header = lines.next().unwrap_or(Value::Null);
    (header, lines.filter(|line| line.get("scene").is_some()).collect())
}

/// The `texel bench --open` line of a run, if it has one.
fn parse_open(text: &str) -> Option<Value> {
    text.lines().filter_map(|line| serde_json::from_str::<Value>(line).ok()).find(|line| line.get("open").is_some())
}

/// Opening a 4096² BC7 file with its 13 levels, budget 50 ms where BC is native.
const OPEN_BUDGET_MS: f64 = 50.0;

/// The file `texel bench --open` measures: the Crate rendered at 4096²,
/// encoded by `texel dds encode` to BC7 sRGB with mips (made once, in target/).
fn bc7_4096_file(texel: &std::path::Path) -> anyhow::Result<std::path::PathBuf> {
    let dir = root().join("target/bench");
    let dds = dir.join("crate-4096-bc7.dds");
    if dds.exists() {
        return Ok(dds);
    }
    std::fs::create_dir_all(&dir)?;
    let png = dir.join("crate-4096.png");
    run(Command::new(texel)
        .args(["render", "--scene", "crate", "--width", "4096", "--height", "4096", "--adapter", "llvmpipe", "--out"])
        .arg(&png))?;
    run(Command::new(texel)
        .args(["dds", "encode"])
        .arg(&png)
        .args(["--format", "bc7", "--srgb", "--mips", "--quality", "fast", "--out"])
        .arg(&dds))?;
    Ok(dds)
}

fn open_row(out: &mut String, where_: &str, open: &Value) {
    let ms = open["median_ms"].as_f64().unwrap_or(f64::NAN);
    let path = open["path"].as_str().unwrap_or("?");
    let native = path.to_lowercase().contains("native");
    let mark = if !native {
        format!("{ms:.1} ms (BC not native here: the budget does not apply)")
    } else if ms <= OPEN_BUDGET_MS {
        format!("{ms:.1} ms")
    } else {
        format!("**{ms:.1} ms** (over)")
    };
    let _ = writeln!(
        out,
        "| {where_}: {} x {}, {} levels | {mark} | {path} | ≤ {OPEN_BUDGET_MS} ms where BC is native |",
        open["width"], open["height"], open["mips"]
    );
}

fn ms(value: &Value) -> String {
    value.as_f64().map_or_else(|| "n/a".to_owned(), |v| format!("{v:.3}"))
}

fn frame_table(out: &mut String, title: &str, header: &Value, scenes: &[Value]) {
    let _ = writeln!(
        out,
        "### {title}\n\n{} ({}), {} x {}, {}; medians per frame. Baseline: one full-screen textured quad (1024² mip-mapped texture, trilinear) on the same target in the same run. \
         Per pass: every scene draws its frame in one render pass (`RenderTarget::begin_clear_pass`; the display copy \
         WebGL2 needs and the inspector's pass are not part of a frame here), so a scene's GPU time is its pass's.\n",
        header["adapter"].as_str().unwrap_or("?"),
        header["backend"].as_str().unwrap_or("?"),
        header["width"],
        header["height"],
        if header["timestamps"].as_bool() == Some(true) {
            "GPU time from timestamp queries"
        } else {
            "no timestamp queries on this adapter: GPU time not available"
        },
    );
    let _ = writeln!(
        out,
        "| scene | GPU ms | baseline GPU ms | GPU ratio (budget ≤ {GPU_RATIO_BUDGET}x) | CPU ms (update + encode; budget ≤ {CPU_FRAME_BUDGET_MS} ms) | baseline CPU ms | frame ms (submit + wait) |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|");
    for scene in scenes.iter().filter(|s| s["scene"] != "baseline-quad") {
        let t = &scene["timings"];
        let b = &scene["baseline"];
        let gpu_ratio = scene["gpu_ratio"].as_f64();
        let gpu_mark = match gpu_ratio {
            Some(r) if r <= GPU_RATIO_BUDGET => format!("{r:.2}x"),
            Some(r) => format!("**{r:.2}x** (over)"),
            None => "n/a".to_owned(),
        };
        let cpu = t["cpu_ms"].as_f64().unwrap_or(f64::NAN);
        let cpu_mark = if cpu <= CPU_FRAME_BUDGET_MS { format!("{cpu:.3}") } else { format!("**{cpu:.3}** (over)") };
        let name = format!(
            "{}{}",
            scene["scene"].as_str().unwrap_or("?"),
            scene["what"].as_str().filter(|w| !w.is_empty()).map(|w| format!(" {w}")).unwrap_or_default()
        );
        let _ = writeln!(
            out,
            "| {name} | {} | {} | {gpu_mark} | {cpu_mark} | {} | {} |",
            ms(&t["gpu_ms"]),
            ms(&b["gpu_ms"]),
            ms(&b["cpu_ms"]),
            ms(&t["frame_ms"])
        );
    }
    out.push('\n');
}

/// Criterion's results (`target/criterion/<group>/<bench>/new/estimates.json`): median per iteration.
fn criterion_table(out: &mut String) {
    let base = root().join("target/criterion");
    let mut rows = Vec::new();
    let mut stack = vec![base.clone()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() && path.file_name().is_some_and(|n| n != "report" && n != "base" && n != "change") {
                stack.push(path);
            } else if path.ends_with("new/estimates.json") {
                let Ok(text) = std::fs::read_to_string(&path) else { continue };
                let Ok(json) = serde_json::from_str::<Value>(&text) else { continue };
                let name = path
                    .parent()
                    .and_then(|p| p.parent())
                    .and_then(|p| p.strip_prefix(&base).ok())
                    .map(|p| p.display().to_string())
                    .unwrap_or_default();
                let median_ns = json["median"]["point_estimate"].as_f64().unwrap_or(f64::NAN);
                let benchmark = path.parent().and_then(|p| p.parent()).map(|p| p.join("new/benchmark.json"));
                let throughput = benchmark
                    .and_then(|b| std::fs::read_to_string(b).ok())
                    .and_then(|t| serde_json::from_str::<Value>(&t).ok())
                    .map(|b| b["throughput"].clone())
                    .unwrap_or(Value::Null);
                // The same benchmark built with the site's `web` profile (saved as that baseline).
                let web_ns = path
                    .parent()
                    .and_then(|p| p.parent())
                    .and_then(|p| std::fs::read_to_string(p.join("web/estimates.json")).ok())
                    .and_then(|t| serde_json::from_str::<Value>(&t).ok())
                    .and_then(|json| json["median"]["point_estimate"].as_f64());
                rows.push((name, median_ns, throughput, web_ns));
            }
        }
    }
    rows.sort_by(|a, b| a.0.cmp(&b.0));
    let _ = writeln!(
        out,
        "### CPU (criterion, `cargo bench -p texel-core`)\n\n\
         Each benchmark built twice in this run: with `release` (opt-level 3, thin LTO: the CLI, `texel bench`, \
         the reference sampler, DDS decode) and with the site's `web` profile (opt-level z, fat LTO, one codegen unit; \
         criterion baseline `web`). The ratio is web / release: how much slower the size profile is natively.\n\n\
         | benchmark | median (release) | throughput (release) | median (web profile) | web / release |\n|---|---|---|---|---|"
    );
    let format_time = |ns: f64| {
        if ns >= 1e6 {
            format!("{:.3} ms", ns / 1e6)
        } else if ns >= 1e3 {
            format!("{:.3} µs", ns / 1e3)
        } else {
            format!("{ns:.1} ns")
        }
    };
    for (name, ns, throughput, web_ns) in rows {
        let web = web_ns.map_or_else(|| "n/a".to_owned(), format_time);
        let ratio = web_ns.map_or_else(|| "n/a".to_owned(), |w| format!("{:.2}x", w / ns));
        let median = format_time(ns);
        let rate = throughput
            .get("Elements")
            .and_then(Value::as_f64)
            .map(|n| format!("{:.1} M/s", n / ns * 1e3))
            .or_else(|| throughput.get("Bytes").and_then(Value::as_f64).map(|n| format!("{:.1} MB/s", n / ns * 1e3)))
            .unwrap_or_default();
        let _ = writeln!(out, "| {name} | {median} | {rate} | {web} | {ratio} |");
    }
    out.push('\n');
}

/// The four goals of issue 26, each with its figure from this run and whether it is met.
fn goals(ui_scenes: &[Value], browser: &Value, first_visit: [usize; 2], bare_gzip: usize) -> String {
    use crate::bench_browser::{CPU_RATIO_BUDGET, FIRST_FRAME_RATIO_BUDGET};
    use crate::bench_ui::{APP_FRAME_BUDGET_MS, WIDGET_BUDGET_US};
    let verdict = |met: bool| if met { "met" } else { "**missed**" };
    let mut out = String::from("## The goals (issue 26), from this run\n\n| goal | measured | |\n|---|---|---|\n");
    if let Some((frame, slowest, per_widget, costliest)) = crate::bench_ui::worst(ui_scenes) {
        let _ = writeln!(
            out,
            "| the app's frame natively ≤ {APP_FRAME_BUDGET_MS} ms for every scene at 1280 x 800 (lavapipe's machine) | slowest: {slowest} {frame:.3} ms | {} |",
            verdict(frame <= APP_FRAME_BUDGET_MS)
        );
        let _ = writeln!(
            out,
            "| ≤ {WIDGET_BUDGET_US} µs per widget in the side panel | highest: {costliest} {per_widget:.1} µs | {} |",
            verdict(per_widget <= WIDGET_BUDGET_US)
        );
    }
    for config in browser["configs"].as_array().into_iter().flatten() {
        let name = config["name"].as_str().unwrap_or("?");
        let bare_small = config["bare"]["smallWindow"]["cpuMs"].as_f64().unwrap_or(f64::NAN);
        let worst = config["scenes"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|scene| {
                let ratio = scene["smallWindow"]["cpuMs"].as_f64().unwrap_or(f64::NAN) / bare_small;
                (ratio, scene["scene"].as_str().unwrap_or("?"))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((ratio, scene)) = worst {
            let _ = writeln!(
                out,
                "| browser CPU per frame in the 640 x 360 window ≤ {CPU_RATIO_BUDGET}x the bare shell's ({name}) | highest: {scene} {ratio:.2}x | {} |",
                verdict(ratio <= CPU_RATIO_BUDGET)
            );
        }
        let first = &config["scenes"][0];
        let ratio = first["firstFrameMs"].as_f64().unwrap_or(f64::NAN)
            / config["bare"]["firstFrameMs"].as_f64().unwrap_or(f64::NAN);
        let _ = writeln!(
            out,
            "| first frame ≤ {FIRST_FRAME_RATIO_BUDGET}x the bare shell's, median of five fresh visits ({name}) | {} {ratio:.2}x | {} |",
            first["scene"].as_str().unwrap_or("?"),
            verdict(ratio <= FIRST_FRAME_RATIO_BUDGET)
        );
    }
    for (language, bytes) in ["English", "Korean"].into_iter().zip(first_visit) {
        let ratio = bytes as f64 / bare_gzip.max(1) as f64;
        let _ = writeln!(
            out,
            "| first visit download ≤ {FIRST_VISIT_RATIO_BUDGET}x the bare shell's ({language}) | {ratio:.3}x | {} |",
            verdict(ratio <= FIRST_VISIT_RATIO_BUDGET)
        );
    }
    out.push_str("\nWhat a missed goal costs and why: `docs/benchmark-causes.md`, appended at the end.\n\n");
    out
}

pub fn run_all(extra: &[String]) -> anyhow::Result<()> {
    let mut nvidia = None;
    let mut pass_on = Vec::new();
    let mut args = extra.iter();
    while let Some(arg) = args.next() {
        if arg == "--nvidia" {
            // Read at the end: the run on the other machine may finish while this one goes on.
            nvidia = Some(args.next().context("--nvidia needs a file of `texel bench --json` lines")?.clone());
        } else {
            pass_on.push(arg.clone());
        }
    }
    crate::install::debian_packages(&["mesa-vulkan-drivers", "libvulkan1"])?;
    let frame = output(
        Command::new("cargo")
            .args([
                "run",
                "--release",
                "-p",
                "texel-app",
                "--bin",
                "texel",
                "--",
                "bench",
                "--json",
                "--adapter",
                "llvmpipe",
                "--frames",
                LAVAPIPE_FRAMES,
            ])
            .args(&pass_on)
            .current_dir(root()),
    )?;
    let texel = root().join("target/release/texel");
    let bc7 = bc7_4096_file(&texel)?;
    let open = output(Command::new(&texel).args(["bench", "--json", "--adapter", "llvmpipe", "--open"]).arg(&bc7))?;
    // The whole app's frame (side panel, viewport, egui layout) beside the bare shell's UI.
    let ui =
        output(Command::new(&texel).args(["bench", "--ui", "--json", "--adapter", "llvmpipe", "--frames"]).args([
            LAVAPIPE_FRAMES,
            "--width",
            "1280",
            "--height",
            "800",
        ]))?;
    // The size profile first (saved as criterion's `web` baseline), then release (criterion's `new`).
    run(Command::new("cargo")
        // Only the criterion targets: the lib's test harness knows no `--save-baseline`.
        .args(["bench", "-p", "texel-core", "--profile", "web", "--bench", "cpu", "--bench", "waves"])
        .args(["--", "--save-baseline", "web"])
        .current_dir(root()))?;
    run(Command::new("cargo").args(["bench", "-p", "texel-core"]).current_dir(root()))?;
    crate::size::build_release_site()?;
    let size = crate::size::measure()?;
    let browser = crate::bench_browser::run_bench()?;
    let bare_gzip = crate::bench_browser::bare_size_gzip()?;

    let nvidia = match nvidia {
        Some(path) => Some(std::fs::read_to_string(&path).with_context(|| format!("reading {path}"))?),
        None => None,
    };
    let mut out = String::new();
    let (date, cpu, cores) = when_and_where();
    let commit = first_line(Command::new("git").args(["rev-parse", "--short", "HEAD"]).current_dir(root()));
    let _ = writeln!(
        out,
        "# Benchmarks\n\nWritten by `cargo xtask bench` on {date}, commit {commit}, on {cpu} ({cores} cores). Every figure is beside its baseline from the same run; the budgets are the project's goals.\n"
    );
    let (_, ui_scenes) = crate::bench_ui::parse(&ui);
    out.push_str(&goals(
        &ui_scenes,
        &browser,
        [size.app_gzip + size.fonts_gzip, size.app_gzip + size.korean_fonts_gzip],
        bare_gzip,
    ));
    let _ = writeln!(out, "## Size (release site, `web` profile)\n\n| figure | value | budget |\n|---|---|---|");
    let mb = |b: usize| b as f64 / 1e6;
    let english = mb(size.app_gzip + size.fonts_gzip);
    let korean = mb(size.app_gzip + size.korean_fonts_gzip);
    let bare_mb = mb(bare_gzip);
    let mark = |v: f64| {
        let ratio = v / bare_mb;
        if ratio <= FIRST_VISIT_RATIO_BUDGET {
            format!("{v:.3} MB, {ratio:.3}x the bare page")
        } else {
            format!("**{v:.3} MB, {ratio:.3}x the bare page** (over)")
        }
    };
    let _ = writeln!(
        out,
        "| wasm | {:.2} MB raw, {:.2} MB gzip, {:.2} MB brotli | |",
        mb(size.wasm_raw),
        mb(size.wasm_gzip),
        mb(size.wasm_brotli)
    );
    let _ = writeln!(out, "| app (wasm + js + html), gzip | {:.2} MB | |", mb(size.app_gzip));
    let _ = writeln!(
        out,
        "| baseline: the bare eframe + wgpu page (wasm + js + html, fonts built in), gzip | {:.3} MB | |",
        mb(bare_gzip)
    );
    let _ = writeln!(
        out,
        "| UI fonts fetched before the first frame (Ubuntu-Light, egui-icons), gzip | {:.2} MB | |",
        mb(size.fonts_gzip)
    );
    let _ = writeln!(
        out,
        "| a Korean visit's fonts before the first frame (egui-icons, the Hangul UI cut `TexelHangul-UI`, which draws the Latin too until Ubuntu-Light arrives), gzip | {:.2} MB | |",
        mb(size.korean_fonts_gzip)
    );
    let _ = writeln!(
        out,
        "| fetched after the first frame: the monospace font (Hack); in Korean also Ubuntu-Light and the full Hangul subset (KS X 1001, for text a user brings), gzip | {:.2} MB; Korean + {:.2} MB | |",
        mb(size.later_fonts_gzip),
        mb(size.korean_font_gzip)
    );
    let _ = writeln!(
        out,
        "| first visit in English (app + fonts fetched before the first frame), gzip | {} | ≤ {FIRST_VISIT_RATIO_BUDGET}x |",
        mark(english)
    );
    let _ = writeln!(
        out,
        "| first visit in Korean (app + fonts fetched before the first frame), gzip | {} | ≤ {FIRST_VISIT_RATIO_BUDGET}x |\n",
        mark(korean)
    );
    let _ = writeln!(out, "## Frames (native)\n");
    let (header, scenes) = parse_frame_bench(&frame);
    frame_table(&mut out, "lavapipe", &header, &scenes);
    if let Some(text) = &nvidia {
        let (header, scenes) = parse_frame_bench(text);
        frame_table(&mut out, "NVIDIA (the device machine, `texel bench --json --adapter nvidia`)", &header, &scenes);
    }
    let _ = writeln!(
        out,
        "### Opening a large DDS file (`texel bench --open`: read + validate + upload, or decode where BC is not native; GPU waited for; median of 10)\n\n| where | time | path | budget |\n|---|---|---|---|"
    );
    if let Some(open) = parse_open(&open) {
        open_row(&mut out, "lavapipe", &open);
    }
    if let Some(open) = nvidia.as_deref().and_then(parse_open) {
        open_row(&mut out, "NVIDIA", &open);
    }
    out.push('\n');
    let _ = writeln!(out, "## The app's frame (native, `texel bench --ui`)\n");
    let (header, scenes) = crate::bench_ui::parse(&ui);
    crate::bench_ui::table(&mut out, "lavapipe's machine", &header, &scenes);
    if let Some(text) = &nvidia {
        let (header, scenes) = crate::bench_ui::parse(text);
        crate::bench_ui::table(&mut out, "the device machine (NVIDIA)", &header, &scenes);
    }
    crate::bench_browser::tables(&mut out, &browser);
    criterion_table(&mut out);
    // The grading benchmark (`cargo xtask bench-grading`), as it last ran.
    if let Ok(text) = std::fs::read_to_string(root().join("docs/benchmark-grading.md")) {
        out.push_str(&text);
    }
    // Why a budget is missed, with the measurement that shows it: written by
    // hand (profiling is not a table), kept beside the code, appended here.
    let causes = root().join("docs/benchmark-causes.md");
    match std::fs::read_to_string(&causes) {
        Ok(text) => out.push_str(&text),
        Err(err) => anyhow::bail!("{}: {err} (the misses' causes belong there)", causes.display()),
    }
    std::fs::write(root().join("BENCHMARKS.md"), &out)?;
    println!("{out}\nxtask: wrote BENCHMARKS.md");
    Ok(())
}
