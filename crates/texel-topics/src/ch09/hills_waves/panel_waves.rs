//! Hills and Waves' own constants: the wave solver's (speed, damping, dt),
//! the disturbances', and where the box stands (the slide's or the book's).

use crate::ch09::hills_waves::{BOOK_BOX, HillsWavesState};
use texel_core::waves::WaveParams;
use texel_core::words::book_text::BookText;

pub fn ui(ui: &mut egui::Ui, state: &mut HillsWavesState, text: &BookText) {
    let book = WaveParams::default();
    let waves = &mut state.waves;
    let max_speed = waves.max_speed();
    let row = |ui: &mut egui::Ui, name: &str, value: &mut f32, book: f32, range: std::ops::RangeInclusive<f32>| {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(name);
            ui.add(egui::DragValue::new(value).speed(0.005).range(range)).labelled_by(label.id);
            ui.weak(format!("{}: {book}", text.book_value));
            if *value != book && ui.small_button(text.reset).clicked() {
                *value = book;
            }
        });
    };
    row(ui, text.waves_speed, &mut waves.speed, book.speed, 0.0..=max_speed);
    row(ui, text.waves_damping, &mut waves.damping, book.damping, 0.0..=10.0);
    row(ui, text.waves_dt, &mut waves.time_step, book.time_step, 0.005..=0.1);
    row(ui, text.waves_interval, &mut waves.disturbance_interval, book.disturbance_interval, 0.01..=60.0);
    let [low, high] = &mut waves.disturbance_magnitude;
    row(ui, text.waves_magnitude, low, book.disturbance_magnitude[0], 0.0..=2.0);
    row(ui, text.waves_magnitude, high, book.disturbance_magnitude[1], 0.0..=2.0);
    let mut book_stepping = waves.stepping == texel_core::waves::Stepping::Book;
    if ui.checkbox(&mut book_stepping, text.waves_book_stepping).changed() {
        waves.stepping =
            if book_stepping { texel_core::waves::Stepping::Book } else { texel_core::waves::Stepping::Fixed };
    }
    waves.sanitize();
    ui.weak(text.waves_note);
    ui.separator();
    let slide = HillsWavesState::default();
    let is_book = state.box_position == [3.0, 2.0, -9.0];
    if ui.radio(!is_book, text.box_slide).clicked() {
        state.box_position = slide.box_position;
        state.view.texture_transforms.objects.insert("box".into(), slide.view.texture_transforms.object("box"));
        state.view.materials.insert("wood_crate".into(), slide.view.material("wood_crate"));
    }
    if ui.radio(is_book, text.box_book).clicked()
        && let Ok(book) = texel_core::state::apply_assignments(&*state, &BOOK_BOX)
    {
        *state = book;
    }
}
