//! Installs the tools the site and the tests need, each only when it is
//! missing or at another version.

use anyhow::{Context, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

pub const TRUNK_VERSION: &str = "0.21.14";
/// Binaryen's wasm-opt, a native build: Debian's binaryen 108 (bookworm) emits
/// a module browsers reject, and npm's binaryen is compiled to JavaScript
/// and spends about 8 minutes on the app. Debian trixie's 120 is native
/// (see `wasm_opt`). Trunk.toml pins the same version.
pub const BINARYEN_VERSION: &str = "120";
/// The Debian release whose binaryen is used, and the packages it runs with.
const BINARYEN_SUITE: &str = "trixie";
const BINARYEN_PACKAGES: [&str; 4] = ["binaryen", "libc6", "libstdc++6", "libgcc-s1"];

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap_or_else(|_| PathBuf::from("."))
}

/// Runs a command, failing with its name when it fails.
pub fn run(command: &mut Command) -> anyhow::Result<()> {
    let shown = format!("{command:?}");
    println!("xtask: running {shown}");
    let status = command.status().with_context(|| format!("could not start {shown}"))?;
    if !status.success() {
        bail!("{shown} failed ({status})");
    }
    Ok(())
}

/// The first line a tool prints for `--version`, if it runs at all.
fn version_of(program: &str, arg: &str) -> Option<String> {
    let output = Command::new(program).arg(arg).output().ok()?;
    output.status.success().then(|| String::from_utf8_lossy(&output.stdout).lines().next().unwrap_or("").to_owned())
}

pub fn wasm_target() -> anyhow::Result<()> {
    let installed = Command::new("rustup").args(["target", "list", "--installed"]).output();
    if installed.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("wasm32-unknown-unknown")) {
        return Ok(());
    }
    run(Command::new("rustup").args(["target", "add", "wasm32-unknown-unknown"]))
}

pub fn trunk() -> anyhow::Result<()> {
    if version_of("trunk", "--version").is_some_and(|v| v.trim() == format!("trunk {TRUNK_VERSION}")) {
        return Ok(());
    }
    println!("xtask: installing Trunk {TRUNK_VERSION} (a long build: 8-30 minutes on 2 cores)");
    run(Command::new("cargo").args(["install", "trunk", "--version", TRUNK_VERSION, "--locked"]))
}

/// wasm-bindgen's version in Cargo.lock: the CLI must match it exactly.
pub fn locked_wasm_bindgen_version() -> anyhow::Result<String> {
    let lock = std::fs::read_to_string(root().join("Cargo.lock")).context("reading Cargo.lock")?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line == "name = \"wasm-bindgen\"" {
            if let Some(version) = lines.next().and_then(|l| l.strip_prefix("version = \"")) {
                return Ok(version.trim_end_matches('"').to_owned());
            }
        }
    }
    bail!("Cargo.lock has no wasm-bindgen package")
}

pub fn wasm_bindgen() -> anyhow::Result<()> {
    let version = locked_wasm_bindgen_version()?;
    let trunk_toml = std::fs::read_to_string(root().join("Trunk.toml")).context("reading Trunk.toml")?;
    if !trunk_toml.contains(&format!("wasm_bindgen = \"{version}\"")) {
        bail!(
            "Trunk.toml must pin `wasm_bindgen = \"{version}\"` (the version in Cargo.lock) so Trunk never downloads it"
        );
    }
    if version_of("wasm-bindgen", "--version").is_some_and(|v| v.trim() == format!("wasm-bindgen {version}")) {
        return Ok(());
    }
    // Without --locked: wasm-bindgen-cli's own lock file names a crate version that is gone.
    run(Command::new("cargo").args(["install", "wasm-bindgen-cli", "--version", &version]))
}

/// `~/.cargo/bin`, where `cargo install` puts Trunk and wasm-bindgen, and
/// where the wasm-opt wrapper goes.
fn cargo_home() -> anyhow::Result<PathBuf> {
    if let Some(home) = std::env::var_os("CARGO_HOME") {
        return Ok(PathBuf::from(home));
    }
    let home = std::env::var_os("HOME").context("HOME is not set")?;
    Ok(Path::new(&home).join(".cargo"))
}

/// wasm-opt from Debian trixie's binaryen package, with trixie's C and C++
/// runtimes beside it (it needs glibc 2.38; bookworm has 2.36), unpacked
/// into `~/.cargo/binaryen-<version>/` and started through trixie's own
/// dynamic loader by a two-line script at `~/.cargo/bin/wasm-opt`, where
/// Trunk finds it. Nothing is installed into the system. Only on x86_64.
pub fn wasm_opt() -> anyhow::Result<()> {
    if version_of("wasm-opt", "--version").is_some_and(|v| v.trim() == format!("wasm-opt version {BINARYEN_VERSION}")) {
        return Ok(());
    }
    if std::env::consts::ARCH != "x86_64" {
        bail!(
            "install binaryen {BINARYEN_VERSION} (wasm-opt) yourself on {}: this task unpacks Debian's amd64 build",
            std::env::consts::ARCH
        );
    }
    let cargo = cargo_home()?;
    let tree = cargo.join(format!("binaryen-{BINARYEN_VERSION}"));
    let lists = tree.join("apt/lists");
    std::fs::create_dir_all(lists.join("partial"))?;
    // Its own package cache too: the system's apt never sees trixie.
    let cache = tree.join("apt/cache");
    std::fs::create_dir_all(cache.join("archives/partial"))?;
    let sources = tree.join("apt/sources.list");
    std::fs::write(&sources, format!("deb http://deb.debian.org/debian {BINARYEN_SUITE} main\n"))?;
    let apt_options = [
        format!("-oDir::Etc::SourceList={}", sources.display()),
        "-oDir::Etc::SourceParts=-".to_owned(),
        format!("-oDir::State::Lists={}", lists.display()),
        format!("-oDir::Cache={}", cache.display()),
        "-oAPT::Sandbox::User=root".to_owned(),
    ];
    println!("xtask: fetching binaryen {BINARYEN_VERSION} from Debian {BINARYEN_SUITE} into {}", tree.display());
    run(Command::new("apt-get").args(&apt_options).arg("update"))?;
    let debs = tree.join("debs");
    if debs.exists() {
        std::fs::remove_dir_all(&debs)?;
    }
    std::fs::create_dir_all(&debs)?;
    run(Command::new("apt-get").args(&apt_options).arg("download").args(BINARYEN_PACKAGES).current_dir(&debs))?;
    let root_dir = tree.join("root");
    for deb in std::fs::read_dir(&debs)?.filter_map(|e| e.ok().map(|e| e.path())) {
        run(Command::new("dpkg-deb").arg("-x").arg(&deb).arg(&root_dir))?;
    }
    let binary = root_dir.join("usr/bin/wasm-opt");
    let libs = root_dir.join("usr/lib/x86_64-linux-gnu");
    if !binary.exists() || !libs.join("ld-linux-x86-64.so.2").exists() {
        bail!("the unpacked packages lack usr/bin/wasm-opt or the loader (in {})", root_dir.display());
    }
    let bin = cargo.join("bin");
    std::fs::create_dir_all(&bin)?;
    let wrapper = bin.join("wasm-opt");
    std::fs::write(
        &wrapper,
        format!(
            "#!/bin/sh\n# binaryen {BINARYEN_VERSION} from Debian {BINARYEN_SUITE}, with its own C runtime (cargo xtask installed it).\n\
             exec '{libs}/ld-linux-x86-64.so.2' --library-path '{libs}' '{binary}' \"$@\"\n",
            libs = libs.display(),
            binary = binary.display()
        ),
    )?;
    run(Command::new("chmod").arg("+x").arg(&wrapper))?;
    match version_of("wasm-opt", "--version") {
        Some(v) if v.trim() == format!("wasm-opt version {BINARYEN_VERSION}") => Ok(()),
        found => bail!(
            "{} works, but `wasm-opt` on PATH is {found:?}: put {} first on PATH (or remove the other wasm-opt)",
            wrapper.display(),
            bin.display()
        ),
    }
}

/// Everything `trunk build` / `trunk serve` need.
pub fn web_tools() -> anyhow::Result<()> {
    wasm_target()?;
    wasm_bindgen()?;
    wasm_opt()?;
    trunk()
}

fn debian_package_installed(name: &str) -> bool {
    Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", name])
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
}

/// Debian packages, installed together (one `apt-get update`) if any is missing.
pub fn debian_packages(names: &[&str]) -> anyhow::Result<()> {
    let missing: Vec<&str> = names.iter().copied().filter(|n| !debian_package_installed(n)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    println!("xtask: installing Debian packages {}", missing.join(" "));
    run(Command::new("apt-get").arg("update"))?;
    run(Command::new("apt-get")
        .args(["install", "-y", "--no-install-recommends"])
        .args(&missing)
        .env("DEBIAN_FRONTEND", "noninteractive"))
}

/// The browser tests' npm packages (playwright-core, pngjs), from the lock file.
pub fn browser_test_packages() -> anyhow::Result<()> {
    let dir = root().join("tests/browser");
    if dir.join("node_modules/playwright-core").exists() && dir.join("node_modules/pngjs").exists() {
        return Ok(());
    }
    run(Command::new("npm").args(["ci", "--no-audit", "--no-fund"]).current_dir(&dir))
}
