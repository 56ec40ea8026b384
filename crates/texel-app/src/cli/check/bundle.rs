//! `texel check --gradescope-bundle DIR`: a Gradescope autograder, ready to
//! zip and upload: `setup.sh` (lavapipe, Mesa's software Vulkan, so the
//! pictures are drawn without a GPU), `run_autograder` (grades the links
//! file the student submitted and writes `results/results.json`) and this
//! `texel` binary.

use anyhow::Context;
use std::path::Path;

/// Gradescope's base image is Ubuntu; Debian's package names are the same.
const SETUP: &str = r#"#!/usr/bin/env bash
# Gradescope runs this once, as root, when the autograder image is built.
set -eu
export DEBIAN_FRONTEND=noninteractive
apt-get update
# lavapipe (Mesa's Vulkan on the CPU) draws the checks' pictures.
apt-get install -y --no-install-recommends mesa-vulkan-drivers libvulkan1 ca-certificates
chmod +x /autograder/source/texel /autograder/source/run_autograder
"#;

/// The grading script, `{ARGS}` replaced by the bundle's options.
const RUN: &str = r#"#!/usr/bin/env bash
# Gradescope runs this for each submission: the student's files are in
# $ROOT/submission, the results go to $ROOT/results/results.json.
# AUTOGRADER_ROOT and TEXEL override the paths (the tests run it so).
set -u
ROOT="${AUTOGRADER_ROOT:-/autograder}"
TEXEL="${TEXEL:-$ROOT/source/texel}"
RESULTS="$ROOT/results/results.json"
mkdir -p "$ROOT/results"
links="$(find "$ROOT/submission" -type f -name '*.txt' 2>/dev/null | sort | head -n 1)"
if [ -z "$links" ]; then
  echo '{"score": 0, "output": "No links file was submitted: submit a .txt file with your link from Texel Lab (Copy link), one a line.", "tests": []}' > "$RESULTS"
  exit 0
fi
"$TEXEL" check --links "$links" --format gradescope {ARGS} > "$RESULTS.part" 2> "$ROOT/results/stderr.txt"
if [ -s "$RESULTS.part" ]; then
  mv "$RESULTS.part" "$RESULTS"
else
  echo '{"score": 0, "output": "The grader could not read the links file: see the course staff.", "tests": []}' > "$RESULTS"
fi
exit 0
"#;

/// What the bundle's `run_autograder` passes to `texel check`.
pub struct BundleOptions<'a> {
    pub exercise: Option<&'a str>,
    pub reject_shown: bool,
    /// The link's student must be the submitter (`sid` of Gradescope's metadata).
    pub student_from_metadata: bool,
    pub timeout: u64,
}

/// Writes the bundle into `dir`.
pub fn write(dir: &Path, options: &BundleOptions) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("making {}", dir.display()))?;
    let mut args = vec![format!("--timeout {}", options.timeout)];
    if let Some(exercise) = options.exercise {
        args.push(format!("--exercise '{}'", exercise.replace('\'', "")));
    }
    if options.reject_shown {
        args.push("--reject-shown".to_owned());
    }
    if options.student_from_metadata {
        args.push("--student-from \"$ROOT/submission_metadata.json\"".to_owned());
    }
    let run = RUN.replace("{ARGS}", &args.join(" "));
    for (name, text) in [("setup.sh", SETUP), ("run_autograder", run.as_str())] {
        let path = dir.join(name);
        std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
        executable(&path)?;
    }
    let exe = std::env::current_exe().context("finding the texel binary")?;
    let target = dir.join("texel");
    std::fs::copy(&exe, &target).with_context(|| format!("copying {} to {}", exe.display(), target.display()))?;
    executable(&target)?;
    Ok(())
}

fn executable(path: &Path) -> anyhow::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755))
            .with_context(|| format!("making {} executable", path.display()))?;
    }
    #[cfg(not(unix))]
    let _ = path;
    Ok(())
}

/// The submitter's student id in Gradescope's `submission_metadata.json`
/// (`users[0].sid`, else the e-mail address).
pub fn student_from_metadata(path: &Path) -> anyhow::Result<String> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{} is not JSON", path.display()))?;
    let user = json.pointer("/users/0").with_context(|| format!("{} names no user", path.display()))?;
    ["sid", "email"]
        .iter()
        .find_map(|key| user.get(*key).and_then(serde_json::Value::as_str).filter(|id| !id.trim().is_empty()))
        .map(str::to_owned)
        .with_context(|| format!("{}'s user has no sid or email", path.display()))
}
