//! Checks by picture in the app: when the model asks for a check's
//! pictures (`Event::PicturesWanted`), they are drawn on this GPU by a
//! scene of their own (the viewport's is left alone), read back over the
//! next frames without stalling them, compared, and the findings go back to
//! the model (`Command::PicturesJudged`), which gives the verdict.

use super::TexelApp;
use super::commands::Source;
use texel_core::exercise::Finding;
use texel_model::{Command, Event};
use texel_topics::judge::PictureJudge;

impl TexelApp {
    /// Starts drawing the pictures any of `events` asks for, and an
    /// exercise's target when it opens or its problem changes.
    pub(super) fn start_judging(&mut self, events: &[Event]) {
        let new_problem = events.iter().any(|e| matches!(e, Event::ExerciseOpened(_) | Event::WorkChanged));
        if new_problem && let Some(work) = self.model.exercise() {
            let exercise = work.exercise();
            let frames = if exercise.check.shows_target() {
                exercise.pictures(&work.work, self.model.state())
            } else {
                Vec::new()
            };
            self.target = frames
                .into_iter()
                .next()
                .and_then(|frame| PictureJudge::start(&self.gpu, work.exercise().topic, vec![frame]).ok());
            if self.target.is_none() {
                self.exercises.code.clear_target();
            }
        }
        for event in events {
            let Event::PicturesWanted { topic, frames } = event else { continue };
            match PictureJudge::start(&self.gpu, topic, frames.clone()) {
                Ok(judge) => {
                    self.judge = Some(judge);
                    self.exercises.checking = true;
                }
                Err(err) => self.judged(Err(err.to_string()), None),
            }
        }
    }

    /// After a device loss: a shader exercise's code goes back to the
    /// editor, not to the GPU (it may be what lost the device); the student
    /// runs it again by hand.
    pub(super) fn hold_student_code(&mut self) {
        let Some(path) = self.model.exercise().and_then(|work| work.exercise().check.shader_path()) else { return };
        let code = self.model.state().to_json().get(path).and_then(|code| code.as_str()).map(str::to_owned);
        let Some(code) = code.filter(|code| !code.trim().is_empty()) else { return };
        let held = format!("{}={}", crate::panels::exercise_code::HELD, serde_json::Value::String(code));
        self.send(vec![Command::Work(vec![held]), Command::Assign(vec![format!("{path}=\"\"")])], Source::Saved);
    }

    /// Keeps an exercise's picture size (9.2 measures λ for it) the viewport's.
    pub(super) fn follow_picture_size(&mut self) {
        let Some(work) = self.model.exercise() else { return };
        let (Some(width), Some(height)) = (work.work.get("width"), work.work.get("height")) else { return };
        let (w, h) = self.stats.target_size;
        if w == 0 || h == 0 || (width.as_u64(), height.as_u64()) == (Some(u64::from(w)), Some(u64::from(h))) {
            return;
        }
        self.send(vec![Command::Work(vec![format!("width={w}"), format!("height={h}")])], Source::Panel);
    }

    /// Hands the findings to the model once the pictures are back; keeps
    /// the app drawing until then.
    pub(super) fn poll_judge(&mut self, ctx: &egui::Context) {
        if let Some(target) = &mut self.target {
            match target.try_take(&self.gpu) {
                Some(judged) => {
                    self.exercises.code.set_target(ctx, judged.ok().and_then(|j| j.reference).as_ref());
                    self.target = None;
                }
                None => ctx.request_repaint(),
            }
        }
        let Some(judge) = &mut self.judge else { return };
        let Some(result) = judge.try_take(&self.gpu) else {
            ctx.request_repaint();
            return;
        };
        self.judge = None;
        match result {
            Ok(judged) => {
                self.exercises.code.set_difference(ctx, judged.difference.as_ref());
                self.judged(Ok(judged.findings), Some(ctx));
            }
            Err(err) => self.judged(Err(err.to_string()), Some(ctx)),
        }
    }

    fn judged(&mut self, findings: Result<Vec<Finding>, String>, ctx: Option<&egui::Context>) {
        self.exercises.checking = false;
        let findings = findings.unwrap_or_else(|err| {
            if let Some(ctx) = ctx {
                self.exercises.code.set_difference(ctx, None);
            }
            let what = texel_topics::exercise::PICTURE.to_owned();
            vec![Finding { what, expected: String::new(), given: err, off_by: None, region: None }]
        });
        self.send(vec![Command::PicturesJudged(findings)], Source::Panel);
    }
}
