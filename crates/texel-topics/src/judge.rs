//! Checks by picture on the student's own GPU (the shader exercises): each
//! [`PictureFrame`] of a check is drawn by the exercise's topic from the
//! student's state and from the reference's, read back and compared
//! (`texel_core::exercise::picture`). The app polls [`PictureJudge::try_take`]
//! from frame to frame (the web cannot wait for the GPU); `texel check` and
//! the tests wait. A student's code that does not compile is a finding of
//! its own (the scene drew the last code that worked).

use crate::exercise::{PictureFrame, SHADER};
use texel_core::RgbaImage;
use texel_core::exercise::Finding;
use texel_core::exercise::picture;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::readback::PendingImage;
use texel_render::scene::{FrameInfo, Scene};

/// The whole verdict on `work` and `state` for `exercise`: its check's
/// findings and its pictures', waited for (`texel check`, the tests).
#[cfg(not(target_arch = "wasm32"))]
pub fn verdict(
    gpu: &GpuContext,
    exercise: &crate::Exercise,
    work: &serde_json::Value,
    state: &dyn texel_core::scenes::AnyState,
) -> Result<(texel_core::exercise::Verdict, Option<RgbaImage>), RenderError> {
    let mut verdict = exercise.check.check(work, state);
    let frames = exercise.pictures(work, state);
    if frames.is_empty() {
        return Ok((verdict, None));
    }
    let judged = PictureJudge::start(gpu, exercise.topic, frames)?.wait(gpu)?;
    verdict.findings.extend(judged.findings);
    verdict.passed = verdict.findings.is_empty();
    Ok((verdict, judged.difference))
}

/// The pictures' size: enough pixels for a face's detail, few enough for a
/// software GPU in the browser.
pub const SIZE: (u32, u32) = (320, 240);

/// What the pictures showed.
#[derive(Clone, Debug)]
pub struct Judged {
    pub findings: Vec<Finding>,
    /// The first differing picture's difference (the reference in grey,
    /// differing pixels red), for the panel.
    pub difference: Option<RgbaImage>,
    /// The first frame's reference picture (a target the panel shows).
    pub reference: Option<RgbaImage>,
}

/// A picture on its way back, then back.
enum Picture {
    Pending(PendingImage),
    Back(Result<RgbaImage, RenderError>),
}

impl Picture {
    /// Whether it is back (polling the GPU once if not).
    fn poll(&mut self, gpu: &GpuContext) -> bool {
        if let Picture::Pending(pending) = self
            && let Some(back) = pending.try_take(gpu)
        {
            *self = Picture::Back(back);
        }
        matches!(self, Picture::Back(_))
    }

    fn take(self) -> Result<RgbaImage, RenderError> {
        match self {
            Picture::Back(back) => back,
            Picture::Pending(_) => Err(RenderError::Readback("the picture is not back yet".to_owned())),
        }
    }
}

/// The pictures of one check on their way back from the GPU.
pub struct PictureJudge {
    frames: Vec<(PictureFrame, Picture, Picture)>,
    /// Where the student's code fails, if it does.
    shader: Option<Finding>,
}

impl PictureJudge {
    /// Draws every frame of `topic` (student's states first, then the
    /// reference's: the scene compiles each code once) and starts reading them back.
    pub fn start(gpu: &GpuContext, topic: &str, frames: Vec<PictureFrame>) -> Result<Self, RenderError> {
        let entry = crate::registry::find(topic)?;
        let mut scene = (entry.create)(gpu)?;
        let draw = |scene: &mut Box<dyn Scene>, state: &serde_json::Value, time: f32| {
            scene.set_state_json(state.clone())?;
            PendingImage::render(gpu, scene.as_mut(), SIZE, FrameInfo { time, interactive: false })
        };
        let mut students = Vec::with_capacity(frames.len());
        let mut shader = None;
        for frame in &frames {
            students.push(draw(&mut scene, &frame.student, frame.time)?);
            if let Some(Err(err)) = scene.student_code() {
                shader = Some(Finding {
                    what: SHADER.to_owned(),
                    expected: String::new(),
                    given: err.to_string(),
                    off_by: None,
                    region: None,
                });
            }
        }
        let mut judged = Vec::with_capacity(frames.len());
        for (frame, student) in frames.into_iter().zip(students) {
            let reference = draw(&mut scene, &frame.reference, frame.time)?;
            judged.push((frame, Picture::Pending(student), Picture::Pending(reference)));
        }
        Ok(Self { frames: judged, shader })
    }

    /// The findings once every picture is back (`None` until then; then
    /// the judge is spent).
    pub fn try_take(&mut self, gpu: &GpuContext) -> Option<Result<Judged, RenderError>> {
        let mut all_back = true;
        for (_, student, reference) in &mut self.frames {
            // Polls every buffer, keeping what is back.
            all_back &= student.poll(gpu);
            all_back &= reference.poll(gpu);
        }
        all_back.then(|| self.judge())
    }

    /// Waits for the pictures (`texel check`, the tests).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(mut self, gpu: &GpuContext) -> Result<Judged, RenderError> {
        loop {
            if let Some(judged) = self.try_take(gpu) {
                return judged;
            }
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        }
    }

    /// The findings: code that does not compile is the only one (its
    /// pictures show the last code that did, not the student's).
    fn judge(&mut self) -> Result<Judged, RenderError> {
        let mut findings: Vec<Finding> = self.shader.take().into_iter().collect();
        let compiles = findings.is_empty();
        let (mut difference, mut first) = (None, None);
        for (frame, student, reference) in std::mem::take(&mut self.frames) {
            let reference = reference.take()?;
            let comparison = picture::compare(&student.take()?, &reference);
            first.get_or_insert(reference);
            if !compiles {
                continue;
            }
            if let Some(finding) = comparison.finding(&frame.what()) {
                findings.push(finding);
                difference.get_or_insert(comparison.difference);
            }
        }
        Ok(Judged { findings, difference, reference: first })
    }
}
