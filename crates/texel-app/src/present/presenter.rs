//! The presenter's panel: the clock and the elapsed time, the audience
//! window's state, a small copy of what the audience sees (the pointer over
//! it is the laser), the lesson's notes for this step (what is on screen,
//! what to point at) and what comes next, and the remote's keys.

use super::stage_view::{self, Caption, Marks};
use super::{Presenting, clock_text};
use crate::i18n::{fill, ui as words};
use texel_model::Model;

/// What the panel asks the app to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Stop,
    OpenAudience,
    Blank,
    FullScreen,
    RestartTimer,
}

/// The notes on where `model` is: (on screen, point at), in the current language.
pub fn notes(model: &Model) -> Option<(&'static str, &'static str)> {
    let lesson = model.lesson()?;
    let note = texel_topics::lesson::note(lesson.id, model.step(), crate::i18n::language())?;
    Some((note.shows, note.point_at))
}

/// What the next click shows.
pub fn next(model: &Model) -> String {
    let text = words();
    let language = crate::i18n::language();
    let lessons = texel_topics::lessons();
    let Some((index, lesson)) = model.lesson_index().zip(model.lesson()) else {
        return text.presenter_no_lesson.to_owned();
    };
    let step = model.step();
    if step < lesson.tries.len() {
        let words = texel_topics::lesson::text(lesson.id, language).and_then(|t| t.tries.get(step)).copied();
        return fill(text.presenter_next_step, &[&(step + 1), &words.unwrap_or_default()]);
    }
    match lessons.get(index + 1) {
        Some(next) => {
            let title = texel_topics::lesson::text(next.id, language).map_or(next.id, |t| t.title);
            fill(text.presenter_next_lesson, &[&(index + 2), &title])
        }
        None => text.presenter_lecture_end.to_owned(),
    }
}

/// The panel; `picture` is the texture the presenter's viewport drew (the audience's picture, framed the same).
pub fn ui(
    ui: &mut egui::Ui,
    model: &Model,
    presenting: &mut Presenting,
    picture: Option<egui::TextureId>,
    now_ms: f64,
) -> Vec<Action> {
    let text = words();
    let mut actions = Vec::new();
    ui.horizontal(|ui| {
        ui.heading(text.presenter_title);
        let stop = ui.button(text.present_stop);
        crate::panels::layout::mark(ui, "presentStop", &stop);
        if stop.clicked() {
            actions.push(Action::Stop);
        }
    });
    egui::Grid::new("texel_app::presenter::clock").num_columns(2).show(ui, |ui| {
        ui.label(text.presenter_clock);
        ui.monospace(super::time_of_day());
        ui.end_row();
        ui.label(text.presenter_elapsed);
        ui.horizontal(|ui| {
            ui.monospace(clock_text((now_ms - presenting.since_ms) / 1000.0));
            if ui.small_button(text.presenter_restart_timer).clicked() {
                actions.push(Action::RestartTimer);
            }
        });
        ui.end_row();
    });
    match presenting.audience_screen {
        Some((width, height)) => ui.weak(fill(text.presenter_audience_connected, &[&width, &height])),
        None => ui.weak(text.presenter_audience_waiting),
    };
    ui.horizontal_wrapped(|ui| {
        if ui.button(text.presenter_open_again).clicked() {
            actions.push(Action::OpenAudience);
        }
        let mut blank = presenting.blank;
        if ui.toggle_value(&mut blank, text.presenter_blank).clicked() {
            actions.push(Action::Blank);
        }
        if ui.button(text.presenter_full_screen).clicked() {
            actions.push(Action::FullScreen);
        }
    });
    ui.separator();
    ui.label(text.presenter_audience_sees);
    let (width, height) = presenting.audience_screen.unwrap_or((1920, 1080));
    let copy_width = ui.available_width().min(420.0);
    let size = egui::vec2(copy_width, copy_width * height as f32 / width.max(1) as f32);
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    crate::panels::layout::mark(ui, "presenterCopy", &response);
    let marks = Marks { inspect: model.inspected(), laser: presenting.laser, blank: presenting.blank };
    ui.painter().rect_filled(rect, 0.0, egui::Color32::BLACK);
    stage_view::paint(ui.painter(), rect, picture, &Caption::of(model), &marks);
    presenting.copy_rect = Some(rect);
    ui.separator();
    if let Some((shows, point_at)) = notes(model) {
        ui.strong(text.presenter_shows);
        ui.label(shows);
        ui.strong(text.presenter_point_at);
        ui.label(point_at);
    }
    ui.strong(text.presenter_next);
    ui.label(next(model));
    if !presenting.digits.is_empty() {
        ui.strong(fill(text.presenter_jump, &[&presenting.digits]));
    }
    ui.separator();
    ui.weak(text.presenter_keys);
    actions
}
