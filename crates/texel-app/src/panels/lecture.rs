//! The lecture track: the slides' topics in order; picking one opens its
//! scene and state, "try this" steps change one setting each, and lessons
//! with something of their own (the format table, the 1D example) show it.

use super::{formats, magnification_1d, normal_lesson};
use texel_core::lecture::catalogue::Catalogue;
use texel_model::Command;
use texel_topics::{LessonExtra, lessons};

/// What the lecture panel keeps between frames (the lesson followed is the model's).
#[derive(Clone, Debug, Default)]
pub struct LecturePanel {
    pub strip: magnification_1d::Strip,
    pub bytes: [u8; 4],
    /// The normal the compression example stores and decodes.
    pub normal: [f32; 3],
    /// The tangent-to-world example's wall turn and texel.
    pub tbn: normal_lesson::TbnInput,
}

impl LecturePanel {
    pub fn new() -> Self {
        Self {
            bytes: [0x00, 0x80, 0xff, 0x40],
            normal: [0.3, -0.2, 0.93],
            tbn: normal_lesson::TbnInput::default(),
            ..Self::default()
        }
    }

    /// The lecture panel for lesson `current` (an index into
    /// [`texel_topics::lessons`]); what the user asked this frame: open a
    /// lesson or take one of its try steps.
    pub fn ui(&mut self, ui: &mut egui::Ui, text: &Catalogue, current: Option<usize>) -> Option<Command> {
        let mut action = None;
        let open = |index: usize| lessons().get(index).map(|lesson| Command::OpenLesson(lesson.id.to_owned()));
        let language = crate::i18n::language();
        let title = |index: usize| {
            let id = lessons()[index].id;
            texel_topics::lesson::text(id, language).map_or(id, |t| t.title)
        };
        let shown = current.map_or_else(|| "—".to_owned(), |i| format!("{}. {}", i + 1, title(i)));
        ui.horizontal(|ui| {
            let previous = current.and_then(|i| i.checked_sub(1));
            if ui.add_enabled(previous.is_some(), egui::Button::new(text.previous)).clicked() {
                action = previous.and_then(open);
            }
            let next = current.map_or(0, |i| i + 1);
            if ui.add_enabled(next < lessons().len(), egui::Button::new(text.next)).clicked() {
                action = open(next);
            }
        });
        egui::ComboBox::new("texel_app::lesson", text.lesson_of)
            .selected_text(shown)
            .width((ui.available_width() - 70.0).clamp(120.0, 260.0))
            .show_ui(ui, |ui| {
                for index in 0..lessons().len() {
                    if ui.selectable_label(current == Some(index), format!("{}. {}", index + 1, title(index))).clicked()
                    {
                        action = open(index);
                    }
                }
            });
        let Some(index) = current else { return action };
        let lesson = lessons()[index];
        let Some(words) = texel_topics::lesson::text(lesson.id, language) else { return action };
        ui.heading(words.title);
        ui.label(words.explanation);
        ui.add(egui::Label::new(egui::RichText::new(words.formula).monospace()).wrap());
        ui.weak(format!("{}: {}", text.opens_scene, lesson.scene));
        ui.strong(text.try_this);
        for (step, sentence) in words.tries.iter().enumerate() {
            if ui.button(format!("{}. {sentence}", step + 1)).clicked() {
                action = Some(Command::TryStep(step));
            }
        }
        if ui.small_button(text.open_lesson).clicked() {
            action = open(index);
        }
        match lesson.extra {
            LessonExtra::None => {}
            LessonExtra::Formats => {
                ui.separator();
                formats::table_ui(ui, text);
                ui.separator();
                formats::bytes_ui(ui, text, &mut self.bytes);
            }
            LessonExtra::Magnification1d => {
                ui.separator();
                magnification_1d::ui(ui, text, &mut self.strip);
            }
            LessonExtra::NormalCompression => {
                ui.separator();
                normal_lesson::compression_ui(ui, text, &mut self.normal);
            }
            LessonExtra::TangentInputLayout => {
                ui.separator();
                normal_lesson::input_layout_ui(ui, text);
            }
            LessonExtra::TexCoordInputLayout => {
                ui.separator();
                normal_lesson::texcoord_layout_ui(ui, text);
            }
            LessonExtra::TangentToWorld => {
                ui.separator();
                normal_lesson::tbn_ui(ui, text, &mut self.tbn);
            }
        }
        action
    }
}
