//! One link graded: opened in a model as the browser opens it, checked
//! (its pictures drawn on this machine's GPU), and the verdict written as
//! a [`Graded`]: pass or fail, the score, the findings in the UI's words,
//! the student, the hints used and whether the solution was shown.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;
use texel_core::RgbaImage;
use texel_core::exercise::Finding;
use texel_model::{Command, Event, Model, refusals};

/// What a grader asks of every link.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Rules {
    /// The exercise the links must be for (none: each link's own).
    pub exercise: Option<String>,
    /// The student the links must be from (Gradescope's submitter).
    pub student: Option<String>,
    /// A link whose solution was shown fails.
    pub reject_shown: bool,
    /// Where a failing check's difference picture is written.
    pub diff: Option<PathBuf>,
}

/// One finding, its numbers and its words.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GradedFinding {
    pub what: String,
    pub expected: String,
    pub given: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub off_by: Option<f64>,
    pub text: String,
}

/// The verdict on one link.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Graded {
    /// Its place in the links file (from 1).
    pub line: usize,
    pub link: String,
    pub exercise: Option<String>,
    /// The book's number (`9.3`).
    pub book: Option<String>,
    pub student: Option<String>,
    pub passed: bool,
    /// Out of 1 (see `Check::parts`).
    pub score: f64,
    pub findings: Vec<GradedFinding>,
    /// Why it fails, in one line (empty when it passes).
    pub reason: String,
    pub hints: u32,
    pub solution_shown: bool,
    /// How long the check took, seconds.
    pub seconds: f64,
    /// The grading process's peak memory so far, MiB (Linux).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_memory_mib: Option<f64>,
    /// The difference picture written (`--diff`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub difference: Option<PathBuf>,
}

impl Graded {
    /// A link that could not be checked at all.
    pub fn failed(line: usize, link: &str, reason: String) -> Self {
        Self {
            line,
            link: link.to_owned(),
            exercise: None,
            book: None,
            student: None,
            passed: false,
            score: 0.0,
            findings: Vec::new(),
            reason,
            hints: 0,
            solution_shown: false,
            seconds: 0.0,
            // The grading process's, where it was graded (`grade`); none for a
            // link a worker never answered (its memory is not this process's).
            peak_memory_mib: None,
            difference: None,
        }
    }
}

/// The GPU, made when a check first needs pictures.
pub struct Pictures {
    adapter: Option<String>,
    gpu: Option<texel_render::GpuContext>,
}

impl Pictures {
    pub fn new(adapter: Option<String>) -> Self {
        Self { adapter, gpu: None }
    }

    /// Draws and compares `frames` of `topic`: the findings and the first difference.
    fn judge(
        &mut self,
        topic: &str,
        frames: Vec<texel_topics::exercise::PictureFrame>,
    ) -> Result<(Vec<Finding>, Option<RgbaImage>), String> {
        if self.gpu.is_none() {
            let gpu = pollster::block_on(texel_render::GpuContext::headless(self.adapter.as_deref()))
                .map_err(|err| format!("the pictures need a GPU: {err}"))?;
            self.gpu = Some(gpu);
        }
        let gpu = self.gpu.as_ref().ok_or("no GPU")?;
        let judge = texel_topics::judge::PictureJudge::start(gpu, topic, frames).map_err(|err| err.to_string())?;
        let judged = judge.wait(gpu).map_err(|err| err.to_string())?;
        Ok((judged.findings, judged.difference))
    }
}

/// The verdict on the link at `line` of the file.
pub fn grade(line: usize, address: &str, rules: &Rules, pictures: &mut Pictures) -> Graded {
    let started = Instant::now();
    let mut graded = match checked(line, address, rules, pictures) {
        Ok(graded) => graded,
        Err(reason) => Graded::failed(line, address, reason),
    };
    graded.seconds = started.elapsed().as_secs_f64();
    graded.peak_memory_mib = peak_memory_mib();
    graded
}

fn checked(line: usize, address: &str, rules: &Rules, pictures: &mut Pictures) -> Result<Graded, String> {
    let link = super::super::frame::read_link(address)?;
    let Some(id) = link.exercise.as_deref() else { return Err("the link names no exercise".to_owned()) };
    if let Some(wanted) = rules.exercise.as_deref().filter(|wanted| *wanted != id) {
        return Err(format!("the link is for exercise `{id}`, not `{wanted}`"));
    }
    match (rules.student.as_deref(), link.student.as_deref()) {
        (Some(wanted), None) => return Err(format!("the link names no student (it should be {wanted}'s)")),
        (Some(wanted), Some(theirs)) if wanted.trim() != theirs.trim() => {
            return Err(format!("the link is student {theirs}'s, not {wanted}'s"));
        }
        _ => {}
    }
    let mut model = Model::default();
    let opened = model.apply_all(texel_model::link_commands(&link));
    if let Some(refusal) = refusals(&opened).next() {
        return Err(refusal.to_string());
    }
    let mut checked = model.apply(Command::Check);
    let mut difference = None;
    if let Some(Event::PicturesWanted { topic, frames }) = checked.first() {
        let (findings, picture) = pictures.judge(topic, frames.clone())?;
        difference = picture;
        checked = model.apply(Command::PicturesJudged(findings));
    }
    let verdict = checked.iter().find_map(|event| match event {
        Event::Checked(verdict) => Some(verdict),
        _ => None,
    });
    let (Some(verdict), Some(work)) = (verdict, model.exercise()) else {
        return Err("the exercise could not be checked".to_owned());
    };
    let exercise = work.exercise();
    let text = texel_topics::exercise::text(exercise.id, crate::i18n::language());
    let words = |finding: &Finding| match text {
        Some(text) => crate::panels::exercises::finding_text(finding, work, text),
        None => finding.what.clone(),
    };
    let findings: Vec<GradedFinding> = verdict
        .findings
        .iter()
        .map(|f| GradedFinding {
            what: f.what.clone(),
            expected: f.expected.clone(),
            given: f.given.clone(),
            off_by: f.off_by,
            text: words(f),
        })
        .collect();
    let mut reasons: Vec<String> = findings.iter().map(|f| f.text.clone()).collect();
    let mut passed = verdict.passed;
    let mut score = work.score(verdict);
    if rules.reject_shown && work.solution_shown {
        passed = false;
        score = 0.0;
        reasons.insert(0, "the solution was shown (--reject-shown)".to_owned());
    }
    let difference = match (&rules.diff, difference) {
        (Some(dir), Some(picture)) if !passed => Some(write_difference(dir, line, exercise.id, &picture)?),
        _ => None,
    };
    Ok(Graded {
        line,
        link: address.to_owned(),
        exercise: Some(exercise.id.to_owned()),
        book: Some(exercise.book.to_owned()),
        student: work.student.clone(),
        passed,
        score,
        findings,
        reason: reasons.join("; "),
        hints: work.hints as u32,
        solution_shown: work.solution_shown,
        seconds: 0.0,
        peak_memory_mib: None,
        difference,
    })
}

/// `DIR/<line>-<exercise>.png`: the reference in grey, differing pixels red.
fn write_difference(dir: &Path, line: usize, exercise: &str, picture: &RgbaImage) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|err| format!("making {}: {err}", dir.display()))?;
    let path = dir.join(format!("{line:03}-{exercise}.png"));
    image::save_buffer(&path, &picture.pixels, picture.width, picture.height, image::ExtendedColorType::Rgba8)
        .map_err(|err| format!("writing {}: {err}", path.display()))?;
    Ok(path)
}

/// This process's peak resident memory (`VmHWM`), where the system says.
pub fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|line| line.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}
