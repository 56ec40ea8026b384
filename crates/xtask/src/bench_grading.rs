//! `cargo xtask bench-grading`: how fast `texel check` grades a class and
//! how much memory a check takes. For each exercise, a file of its start's
//! and its solution's links (`texel exercises --links`, repeated) is graded
//! three ways in the same run: in this process with no time limit (the
//! baseline, `--timeout 0`), in one worker process (the default), and in
//! two at once (`--jobs 2`, this machine's two cores). Links a minute from
//! the wall time; memory from each verdict's `peak_memory_mib` (the grading
//! process's peak, which Gradescope's 768 MB limit applies to).
//!
//! Writes `docs/benchmark-grading.md` (which `cargo xtask bench` puts into
//! BENCHMARKS.md) and that section of BENCHMARKS.md.

use crate::install::{root, run};
use anyhow::Context;
use serde_json::Value;
use std::fmt::Write as _;
use std::process::Command;
use std::time::Instant;

/// Each exercise's start and solution, this many times over.
const REPEATS: usize = 10;
/// The section's heading in BENCHMARKS.md.
const HEADING: &str = "## Grading (`texel check`, release build, lavapipe)";

/// The ways a links file is graded, each with its `texel check` options.
const MODES: [(&str, &[&str]); 3] = [
    ("in process (baseline, `--timeout 0`)", &["--timeout", "0"]),
    ("1 worker (the default)", &["--jobs", "1"]),
    ("2 workers (`--jobs 2`)", &["--jobs", "2"]),
];

struct Measured {
    links: usize,
    seconds: f64,
    peak_mib: f64,
    passed: usize,
}

fn grade(texel: &std::path::Path, file: &std::path::Path, options: &[&str]) -> anyhow::Result<Measured> {
    let started = Instant::now();
    let out = Command::new(texel)
        .args(["check", "--format", "json", "--adapter", "llvmpipe", "--links"])
        .arg(file)
        .args(options)
        .env("LANG", "C")
        .output()
        .context("running texel check")?;
    let seconds = started.elapsed().as_secs_f64();
    let rows: Vec<Value> =
        String::from_utf8_lossy(&out.stdout).lines().filter_map(|line| serde_json::from_str(line).ok()).collect();
    anyhow::ensure!(!rows.is_empty(), "texel check wrote no verdicts: {}", String::from_utf8_lossy(&out.stderr));
    let peak_mib = rows.iter().filter_map(|row| row["peak_memory_mib"].as_f64()).fold(0.0, f64::max);
    let passed = rows.iter().filter(|row| row["passed"].as_bool() == Some(true)).count();
    Ok(Measured { links: rows.len(), seconds, peak_mib, passed })
}

/// The section, measured now.
pub fn section() -> anyhow::Result<String> {
    run(Command::new("cargo").args(["build", "--release", "-p", "texel-app", "--bin", "texel"]).current_dir(root()))?;
    let texel = root().join("target/release/texel");
    let listed = Command::new(&texel).args(["exercises", "--links"]).output().context("texel exercises --links")?;
    let listed = String::from_utf8_lossy(&listed.stdout).into_owned();
    let mut by_exercise: Vec<(String, Vec<String>)> = Vec::new();
    for line in listed.lines() {
        let mut cells = line.split('\t');
        let (Some(id), Some(_), Some(link)) = (cells.next(), cells.next(), cells.next()) else { continue };
        match by_exercise.iter_mut().find(|(known, _)| known == id) {
            Some((_, links)) => links.push(link.to_owned()),
            None => by_exercise.push((id.to_owned(), vec![link.to_owned()])),
        }
    }
    anyhow::ensure!(!by_exercise.is_empty(), "texel exercises --links listed none");
    let dir = std::env::temp_dir().join(format!("texel-bench-grading-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let (date, cpu, cores) = crate::bench::when_and_where();
    let mut out = format!(
        "{HEADING}\n\nWritten by `cargo xtask bench-grading` on {date}, on {} ({cores} cores). Each exercise's start \
         and solution links, {REPEATS} times each ({} links, half of them passing), graded three ways in the same run; \
         links a minute from the wall time, memory the grading process's peak (`VmHWM`). Gradescope gives an \
         autograder 768 MB and half a CPU: at half a CPU, expect about half the one-worker rate.\n\n\
         | exercise | how | links / minute | vs. baseline | peak memory | verdicts |\n|---|---|---|---|---|---|\n",
        cpu.trim(),
        2 * REPEATS
    );
    for (id, links) in &by_exercise {
        let file = dir.join(format!("{id}.txt"));
        let lines: Vec<&str> = (0..REPEATS).flat_map(|_| links.iter().map(String::as_str)).collect();
        std::fs::write(&file, lines.join("\n"))?;
        let mut baseline = None;
        for (how, options) in MODES {
            let measured = grade(&texel, &file, options)?;
            let rate = measured.links as f64 / measured.seconds * 60.0;
            let base = *baseline.get_or_insert(rate);
            let _ = writeln!(
                out,
                "| {id} | {how} | {rate:.0} | {:.2}x | {:.0} MiB | {} of {} pass |",
                rate / base,
                measured.peak_mib,
                measured.passed,
                measured.links
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    out.push('\n');
    Ok(out)
}

/// `cargo xtask bench-grading`: measures, writes docs/benchmark-grading.md
/// and puts the section into BENCHMARKS.md (where it was, or before the misses' causes).
pub fn run_alone() -> anyhow::Result<()> {
    let section = section()?;
    std::fs::write(root().join("docs/benchmark-grading.md"), &section)?;
    let path = root().join("BENCHMARKS.md");
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let replaced = match text.find(HEADING) {
        Some(start) => {
            let rest = &text[start + HEADING.len()..];
            let end = rest.find("\n## ").map_or(text.len(), |i| start + HEADING.len() + i + 1);
            format!("{}{section}{}", &text[..start], &text[end..])
        }
        None => match text.find("## Where a budget is missed") {
            Some(at) => format!("{}{section}{}", &text[..at], &text[at..]),
            None => format!("{text}\n{section}"),
        },
    };
    std::fs::write(&path, replaced)?;
    println!("{section}\nxtask: wrote docs/benchmark-grading.md and its section of BENCHMARKS.md");
    Ok(())
}
