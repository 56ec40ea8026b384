//! `texel check`: the instructor grades the links students submitted,
//! offline, with the same check the browser runs: a verdict a link (pass or
//! fail with the reason, a score, the hints used and whether the solution
//! was shown) as text, JSON Lines, Gradescope's `results.json` or CSV; the
//! exit status is 0 when all pass (what GitHub Classroom reads). A check by
//! picture draws the student's scene and the solution's on this machine's
//! GPU (`--adapter` picks one), as the browser does on the student's.
//! Each link runs in a worker process with a time limit (`pool.rs`).

mod bundle;
pub mod grade;
mod pool;
pub mod report;

use anyhow::{Context, bail};
use grade::{Graded, Rules};
use std::io::Read;
use std::path::PathBuf;
use std::time::Duration;

pub use grade::{Pictures, grade};

/// Longest links file read (a class's links are a few KB).
const MAX_LINKS_BYTES: u64 = 16 << 20;

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The exercise the links must be for (`texel exercises` lists them); without it, each link's own.
    #[arg(long)]
    pub exercise: Option<String>,
    /// One student's link (the whole address or its `#...` part).
    #[arg(long, conflicts_with = "links", required_unless_present_any = ["links", "gradescope_bundle", "worker"])]
    pub link: Option<String>,
    /// A file with one student's link a line (blank lines and comments, `# ` and a space, are skipped).
    #[arg(long)]
    pub links: Option<PathBuf>,
    /// The GPU that draws the pictures of a check by picture: part of its name or backend.
    #[arg(long)]
    pub adapter: Option<String>,
    /// How the verdicts are written.
    #[arg(long, value_enum, default_value_t = report::Format::Text)]
    pub format: report::Format,
    /// A link whose solution was shown fails (score 0).
    #[arg(long)]
    pub reject_shown: bool,
    /// The student the links must be from (`student=` in each link).
    #[arg(long, conflicts_with = "student_from")]
    pub student: Option<String>,
    /// Like `--student`, the id read from Gradescope's submission_metadata.json (`users[0].sid`).
    #[arg(long)]
    pub student_from: Option<PathBuf>,
    /// Seconds a link may take before its check is stopped and fails (0: no limit, in this process).
    #[arg(long, default_value_t = 30)]
    pub timeout: u64,
    /// How many links are graded at once (a worker process each).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Write each failing check's difference picture (what the browser shows) into this folder.
    #[arg(long)]
    pub diff: Option<PathBuf>,
    /// The verdicts' language, `en` or `ko` (default: the system's, from `LANG`).
    #[arg(long)]
    pub lang: Option<String>,
    /// Write a Gradescope autograder (setup.sh, run_autograder, this binary) into this folder and stop.
    #[arg(long)]
    pub gradescope_bundle: Option<PathBuf>,
    /// With `--gradescope-bundle`: each link's student id must be the submitter's (Gradescope's `sid`).
    #[arg(long, requires = "gradescope_bundle")]
    pub require_submitter: bool,
    /// Read links on stdin and answer each with a line of JSON (what `--jobs` and `--timeout` start).
    #[arg(long, hide = true)]
    pub worker: bool,
}

/// Exercise `id`'s start and its solution as links (the solution's as the
/// exercise's own reference, not marked as shown to anyone).
pub fn reference_links(id: &str) -> Vec<(&'static str, String)> {
    use texel_model::{Command, Model};
    let mut model = Model::default();
    model.apply(Command::OpenExercise(id.to_owned()));
    let start = model.link().to_fragment();
    model.apply(Command::ShowSolution);
    let solution = texel_core::link::Link { solution_shown: false, ..model.link() }.to_fragment();
    vec![("start", start), ("solution", solution)]
}

fn read_links(path: &PathBuf) -> anyhow::Result<Vec<(usize, String)>> {
    let file = std::fs::File::open(path).with_context(|| format!("opening {}", path.display()))?;
    let mut text = String::new();
    file.take(MAX_LINKS_BYTES + 1)
        .read_to_string(&mut text)
        .with_context(|| format!("{} is not a text file", path.display()))?;
    if text.len() as u64 > MAX_LINKS_BYTES {
        bail!("{} is larger than {} MiB", path.display(), MAX_LINKS_BYTES >> 20);
    }
    let links: Vec<(usize, String)> = text
        .lines()
        .enumerate()
        .map(|(n, line)| (n + 1, line.trim()))
        .filter(|(_, l)| !l.is_empty() && *l != "#" && !l.starts_with("# "))
        .map(|(n, l)| (n, l.to_owned()))
        .collect();
    if links.is_empty() {
        bail!("{} has no links: every line is blank or a comment (`# ...`)", path.display());
    }
    Ok(links)
}

pub fn run(args: &CheckArgs) -> anyhow::Result<()> {
    let language = match &args.lang {
        Some(tag) => super::language_arg(tag)?,
        None => crate::i18n::preferred_language(),
    };
    crate::i18n::set_language(language);
    if let Some(id) = &args.exercise
        && texel_topics::exercise::find(id).is_none()
    {
        let known: Vec<&str> = texel_topics::exercises().iter().map(|e| e.id).collect();
        bail!("no exercise is called `{id}`; exercises are: {}", known.join(", "));
    }
    if args.worker {
        return pool::serve(args.adapter.clone());
    }
    if let Some(dir) = &args.gradescope_bundle {
        let options = bundle::BundleOptions {
            exercise: args.exercise.as_deref(),
            reject_shown: args.reject_shown,
            student_from_metadata: args.require_submitter,
            timeout: args.timeout,
        };
        bundle::write(dir, &options)?;
        println!(
            "wrote a Gradescope autograder to {}: zip setup.sh, run_autograder and texel and upload it",
            dir.display()
        );
        return Ok(());
    }
    let links = match (&args.link, &args.links) {
        (Some(link), _) => vec![(1, link.clone())],
        (None, Some(path)) => read_links(path)?,
        (None, None) => bail!("give `--link URL` or `--links FILE`"),
    };
    let student = match &args.student_from {
        Some(path) => Some(bundle::student_from_metadata(path)?),
        None => args.student.clone(),
    };
    let rules =
        Rules { exercise: args.exercise.clone(), student, reject_shown: args.reject_shown, diff: args.diff.clone() };
    let graded: Vec<Graded> = if args.timeout == 0 && args.jobs <= 1 {
        let mut pictures = Pictures::new(args.adapter.clone());
        links.iter().map(|(line, link)| grade(*line, link, &rules, &mut pictures)).collect()
    } else {
        let timeout = Duration::from_secs(if args.timeout == 0 { u64::MAX / 4 } else { args.timeout });
        pool::grade_all(
            links,
            &pool::Workers { adapter: args.adapter.clone(), rules, timeout, jobs: args.jobs, language },
        )
    };
    print!("{}", report::write(args.format, &graded));
    let failed = graded.iter().filter(|g| !g.passed).count();
    if failed > 0 {
        bail!("{failed} of {} links do not pass", graded.len());
    }
    Ok(())
}
