//! `cargo xtask <task>`: the project's set-up and checks, installing what
//! is missing (and only that) on a fresh Debian machine.
//!
//! - `serve`: the site on http://127.0.0.1:8080 (Trunk).
//! - `test`: every native test on lavapipe, the release site, the browser tests.
//! - `bless`: rewrite the golden images (look at each before committing).
//! - `size`: the release wasm's size, raw, gzip and brotli.
//! - `bench`: every benchmark beside its baseline, written to BENCHMARKS.md
//!   (`--nvidia FILE` adds a `texel bench --json` run from another GPU).
//! - `bench-grading`: how many links a minute `texel check` grades, and its
//!   memory, in process, in one worker and in two (BENCHMARKS.md's section).
//! - `assets`: regenerate `assets/`: the UI fonts the web build fetches, the
//!   Korean font subset, and `assets/textures/*.dds`, the lecture's
//!   textures made by our own code.
//! - `korean-font`: only `assets/fonts/TexelHangul.ttf` (after the
//!   Korean catalogues change).

mod bench;
mod bench_browser;
mod bench_grading;
mod bench_ui;
mod install;
mod korean_font;
mod size;
mod tasks;
mod textures;

use anyhow::bail;

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => tasks::serve(),
        Some("test") => tasks::test(),
        Some("bless") => tasks::bless(),
        Some("size") => size::report().map(|_| ()),
        Some("bench") => tasks::bench(&args[1..]),
        Some("bench-grading") => bench_grading::run_alone(),
        Some("assets") => tasks::assets(),
        Some("korean-font") => korean_font::korean_font(),
        other => usage(other),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("xtask: {err:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn usage(task: Option<&str>) -> anyhow::Result<()> {
    eprintln!("usage: cargo xtask serve | test | bless | size | bench | bench-grading | assets | korean-font");
    match task {
        Some(task) => bail!("unknown task `{task}`"),
        None => bail!("no task given"),
    }
}
