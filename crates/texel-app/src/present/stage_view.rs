//! The audience's picture: the scene above a caption band with the
//! lesson's title and formula in large type, high contrast, and the
//! presenter's marks (the inspected point, the laser pointer, a black
//! screen). One painter draws it for the audience window, for the
//! presenter's small copy and for `texel slides`, so all three show the same.

use crate::i18n::{fill, ui as words};
use texel_model::Model;

/// The caption band's share of the stage's height.
const CAPTION_SHARE: f32 = 0.16;
const TITLE_COLOUR: egui::Color32 = egui::Color32::WHITE;
const FORMULA_COLOUR: egui::Color32 = egui::Color32::from_rgb(255, 214, 90);
const STEP_COLOUR: egui::Color32 = egui::Color32::from_rgb(190, 190, 190);

/// What the caption says.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Caption {
    /// `3. Sampler objects and static samplers`, or the scene's title without a lesson.
    pub title: String,
    /// The slide's formula (code-like, in monospace), or the scene's summary.
    pub formula: String,
    pub formula_is_code: bool,
    /// `step 1 of 2`, after a try step.
    pub step: Option<String>,
}

impl Caption {
    /// The caption of where `model` is, in the current language.
    pub fn of(model: &Model) -> Self {
        let language = crate::i18n::language();
        if let Some((index, lesson)) = model.lesson_index().zip(model.lesson())
            && let Some(text) = texel_topics::lesson::text(lesson.id, language)
        {
            let step = model.step();
            return Self {
                title: fill(words().caption_lesson, &[&(index + 1), &text.title]),
                formula: text.formula.to_owned(),
                formula_is_code: true,
                step: (step > 0).then(|| fill(words().caption_step, &[&step, &lesson.tries.len()])),
            };
        }
        let topic = model.topic().words(language);
        Self { title: topic.title.to_owned(), formula: topic.summary.to_owned(), formula_is_code: false, step: None }
    }
}

/// The presenter's marks on the picture.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Marks {
    /// The inspected point (fractions of the picture).
    pub inspect: Option<[f32; 2]>,
    pub laser: Option<[f32; 2]>,
    pub blank: bool,
}

/// The stage split into the picture (top) and the caption band (bottom).
pub fn layout(stage: egui::Rect) -> (egui::Rect, egui::Rect) {
    let band = (stage.height() * CAPTION_SHARE).round().max(1.0);
    let picture = egui::Rect::from_min_max(stage.min, egui::pos2(stage.max.x, stage.max.y - band));
    let caption = egui::Rect::from_min_max(egui::pos2(stage.min.x, stage.max.y - band), stage.max);
    (picture, caption)
}

/// The picture's size in pixels on a stage of `width` x `height` pixels.
pub fn picture_size(width: u32, height: u32) -> (u32, u32) {
    let (picture, _) = layout(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32)));
    (picture.width().max(1.0) as u32, picture.height().max(1.0) as u32)
}

/// Paints the stage in `stage`: `picture` is the scene's texture (none when
/// the viewport has drawn it already), then the marks and the caption.
pub fn paint(
    painter: &egui::Painter,
    stage: egui::Rect,
    picture: Option<egui::TextureId>,
    caption: &Caption,
    marks: &Marks,
) {
    // Nothing of the stage (a long formula at its smallest) reaches past it.
    let painter = &painter.with_clip_rect(painter.clip_rect().intersect(stage));
    if marks.blank {
        painter.rect_filled(stage, 0.0, egui::Color32::BLACK);
        return;
    }
    let (picture_rect, band) = layout(stage);
    if let Some(texture) = picture {
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        painter.image(texture, picture_rect, uv, egui::Color32::WHITE);
    }
    let at = |[x, y]: [f32; 2]| picture_rect.min + egui::vec2(x * picture_rect.width(), y * picture_rect.height());
    let scale = stage.height() / 1080.0;
    if let Some(point) = marks.inspect {
        let centre = at(point);
        let stroke = egui::Stroke::new((4.0 * scale).max(1.5), egui::Color32::from_rgb(255, 220, 0));
        let arm = (28.0 * scale).max(8.0);
        painter.circle_stroke(centre, arm * 0.6, stroke);
        painter.line_segment([centre - egui::vec2(arm, 0.0), centre + egui::vec2(arm, 0.0)], stroke);
        painter.line_segment([centre - egui::vec2(0.0, arm), centre + egui::vec2(0.0, arm)], stroke);
    }
    if let Some(point) = marks.laser {
        let centre = at(point);
        let radius = (14.0 * scale).max(3.0);
        painter.circle_filled(centre, radius * 2.2, egui::Color32::from_rgba_unmultiplied(255, 40, 40, 70));
        painter.circle_filled(centre, radius, egui::Color32::from_rgb(255, 30, 30));
        painter.circle_stroke(centre, radius, egui::Stroke::new((2.0 * scale).max(1.0), egui::Color32::WHITE));
    }
    paint_caption(painter, band, caption);
}

/// The caption band: the title and the step on the first line, the formula on the second.
fn paint_caption(painter: &egui::Painter, band: egui::Rect, caption: &Caption) {
    painter.rect_filled(band, 0.0, egui::Color32::BLACK);
    let margin = band.height() * 0.12;
    let inner = band.shrink2(egui::vec2(margin * 1.5, margin));
    let title_size = band.height() * 0.36;
    let step = caption
        .step
        .as_ref()
        .map(|step| painter.layout_no_wrap(step.clone(), egui::FontId::proportional(title_size * 0.6), STEP_COLOUR));
    let step_width = step.as_ref().map_or(0.0, |galley| galley.size().x + margin);
    let title = fitted(
        painter,
        &caption.title,
        egui::FontFamily::Proportional,
        title_size,
        inner.width() - step_width,
        TITLE_COLOUR,
    );
    painter.galley(inner.left_top(), title.clone(), TITLE_COLOUR);
    if let Some(step) = step {
        let top = inner.top() + (title.size().y - step.size().y) * 0.5;
        painter.galley(egui::pos2(inner.right() - step.size().x, top), step, STEP_COLOUR);
    }
    let family = if caption.formula_is_code { egui::FontFamily::Monospace } else { egui::FontFamily::Proportional };
    let formula = fitted(painter, &caption.formula, family, band.height() * 0.25, inner.width(), FORMULA_COLOUR);
    let top = (inner.bottom() - formula.size().y).max(inner.top() + title.size().y);
    painter.galley(egui::pos2(inner.left(), top), formula, FORMULA_COLOUR);
}

/// `text` on one line at `size`, smaller where it would be wider than `width`.
fn fitted(
    painter: &egui::Painter,
    text: &str,
    family: egui::FontFamily,
    size: f32,
    width: f32,
    colour: egui::Color32,
) -> std::sync::Arc<egui::Galley> {
    let galley = painter.layout_no_wrap(text.to_owned(), egui::FontId::new(size, family.clone()), colour);
    if galley.size().x <= width || galley.size().x <= 0.0 {
        return galley;
    }
    let smaller = (size * width / galley.size().x).floor().max(6.0);
    painter.layout_no_wrap(text.to_owned(), egui::FontId::new(smaller, family), colour)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_caption_band_is_under_the_picture_and_fills_the_stage() {
        let stage = egui::Rect::from_min_size(egui::pos2(10.0, 20.0), egui::vec2(1920.0, 1080.0));
        let (picture, band) = layout(stage);
        assert_eq!((picture.min, band.max), (stage.min, stage.max));
        assert_eq!(picture.max.y, band.min.y);
        assert_eq!(picture_size(1920, 1080), (1920, 907));
    }

    #[test]
    fn the_caption_names_the_lesson_and_its_step() {
        crate::i18n::set_language(crate::i18n::Language::En);
        let mut model = Model::default();
        assert_eq!(Caption::of(&model).step, None);
        model.apply(texel_model::Command::Slide(texel_model::SlideMove::Lesson(1)));
        let first = texel_topics::lessons()[0];
        let caption = Caption::of(&model);
        assert!(caption.title.starts_with("1. "), "{caption:?}");
        assert!(caption.formula_is_code && caption.step.is_none());
        if !first.tries.is_empty() {
            model.apply(texel_model::Command::Slide(texel_model::SlideMove::Next));
            assert_eq!(Caption::of(&model).step, Some(format!("step 1 of {}", first.tries.len())));
        }
    }
}
