//! The small widgets every panel uses: a collapsible section, a
//! `name: value` row, a reset-to-the-book button and the lens editor.

use texel_core::camera::Lens;
use texel_core::words::book_text::BookText;

/// `name: value`, the value in monospace, wrapping onto the next line in a
/// narrow panel (a grid of long names would widen the side panel instead).
pub fn value_row(ui: &mut egui::Ui, name: &str, value: String) {
    ui.horizontal_wrapped(|ui| {
        ui.label(format!("{name}:"));
        ui.monospace(value);
    });
}

/// A collapsible section of the side panel: the shell around a panel's `ui`.
pub fn section(ui: &mut egui::Ui, title: &str, add_contents: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(title).default_open(true).show(ui, add_contents);
}

/// A reset button when `value` is not the book's; shows the book's value on hover.
pub fn reset_button<T: PartialEq + Copy + std::fmt::Debug>(ui: &mut egui::Ui, value: &mut T, book: T, text: &BookText) {
    if *value != book && ui.small_button(text.reset).on_hover_text(format!("{}: {book:?}", text.book_value)).clicked() {
        *value = book;
    }
}

/// SetLens: field of view (shown in degrees, stored in radians as the book's 0.25π), near, far.
pub fn lens_ui(ui: &mut egui::Ui, lens: &mut Lens, book: &Lens, text: &BookText) {
    ui.label(text.lens_title);
    let mut degrees = lens.fov_y.to_degrees();
    ui.horizontal_wrapped(|ui| {
        ui.add(egui::Slider::new(&mut degrees, 10.0..=120.0).suffix("°").text(text.fov));
        ui.weak(format!("{}: 0.25π = {:.0}°", text.book_value, book.fov_y.to_degrees()));
    });
    lens.fov_y = degrees.to_radians();
    ui.horizontal_wrapped(|ui| {
        let near = ui.label(text.near);
        ui.add(egui::DragValue::new(&mut lens.near).speed(0.01).range(0.01..=100.0)).labelled_by(near.id);
        let far = ui.label(text.far);
        ui.add(egui::DragValue::new(&mut lens.far).speed(1.0).range(2.0..=100_000.0)).labelled_by(far.id);
        ui.weak(format!("{}: {}, {}", text.book_value, book.near, book.far));
        reset_button(ui, lens, *book, text);
    });
    lens.clamp();
}

/// A grid scene's uv rule drawn on its vertices (Shapes' floor, Hills and Waves' land).
pub fn grid_uv_ui(ui: &mut egui::Ui, show: &mut bool) {
    let text = crate::lecture_text();
    ui.checkbox(show, text.grid_show);
    ui.weak(text.grid_rule);
}
