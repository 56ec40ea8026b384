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

/// A collapsible section of the side panel: the shell around a panel's
/// `ui`, its body laid out only near the panel's view ([`in_view`]).
pub fn section(ui: &mut egui::Ui, title: &str, add_contents: impl FnOnce(&mut egui::Ui)) {
    section_dyn(ui, title, Box::new(add_contents));
}

/// One copy of the section's code for all its callers (the site's download).
fn section_dyn(ui: &mut egui::Ui, title: &str, add_contents: Box<dyn FnOnce(&mut egui::Ui) + '_>) {
    egui::CollapsingHeader::new(title).default_open(true).show(ui, |ui| in_view_dyn(ui, add_contents));
}

/// How far beyond the view (points) a body is still laid out: Tab moves
/// focus to a widget this far below, which scrolls it, and so the next one,
/// into view.
const CULL_MARGIN: f32 = 150.0;

/// What [`in_view`] knows of a body from the frame before: the size it took
/// when last laid out at this width.
#[derive(Clone, Copy, Debug)]
struct Laid {
    width: f32,
    size: egui::Vec2,
}

/// Lays out `add_contents` only when some of it is in view (or within
/// [`CULL_MARGIN`] of it); out of view, it takes the space it took the last
/// time it was laid out at this width, so the scroll bar, the panel's width
/// and everything below stay where they were. egui lays out every widget of
/// a scroll area each frame, seen or not: the side panel's sections below
/// the fold were most of its cost (docs/benchmark-causes.md, issue 26). A
/// body is laid out in its first frame wherever it is: its size is not known
/// before, and the panel would widen under the user's eyes a frame later.
pub fn in_view(ui: &mut egui::Ui, add_contents: impl FnOnce(&mut egui::Ui)) {
    in_view_dyn(ui, Box::new(add_contents));
}

fn in_view_dyn(ui: &mut egui::Ui, add_contents: Box<dyn FnOnce(&mut egui::Ui) + '_>) {
    let id = ui.scope_id().with("texel_ui::in_view");
    let width = ui.available_width();
    let top_left = ui.cursor().min;
    // A sizing pass (a panel's first frame) measures everything; nothing is seen in it.
    if let Some(Laid { width: laid, size }) = ui.data(|data| data.get_temp::<Laid>(id))
        && ui.is_visible()
        && (laid - width).abs() < 0.5
        && !ui.clip_rect().expand(CULL_MARGIN).intersects(egui::Rect::from_min_size(top_left, size))
    {
        ui.allocate_space(size);
        return;
    }
    let laid = ui.scope(add_contents).response.rect;
    ui.data_mut(|data| data.insert_temp(id, Laid { width, size: laid.size() }));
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

#[cfg(test)]
mod tests {
    /// Forty sections of ten labels in a scroll area; returns the widgets
    /// laid out in each of `frames` frames and the scroll area's content height.
    fn run(frames: usize, scroll_to: f32) -> (Vec<usize>, f32) {
        let ctx = egui::Context::default();
        let mut counts = Vec::new();
        let mut height = 0.0;
        for frame in 0..frames {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(300.0, 400.0))),
                ..Default::default()
            };
            let mut output = ctx.run_ui(input, |ui| {
                let mut area = egui::ScrollArea::vertical();
                if frame + 1 == frames {
                    area = area.vertical_scroll_offset(scroll_to);
                }
                let shown = area.show(ui, |ui| {
                    for n in 0..40 {
                        super::section(ui, &format!("section {n}"), |ui| {
                            for row in 0..10 {
                                ui.label(format!("row {row} of {n}"));
                            }
                        });
                    }
                });
                height = shown.content_size.y;
            });
            // Nothing is painted.
            output.textures_delta.clear();
            counts.push(ctx.viewport(|v| v.prev_pass.widgets.layers().map(|(_, w)| w.len()).sum()));
        }
        (counts, height)
    }

    #[test]
    fn sections_out_of_view_are_not_laid_out_but_keep_their_space() {
        let (counts, height) = run(4, 0.0);
        // Forty headers and 400 labels, with the scroll area's own.
        let all = counts[0];
        assert!(all > 440, "the first frame lays out every section, to learn its size: {counts:?}");
        assert!(counts[1] < all / 2 && counts[3] < all / 2, "then only what is seen: {counts:?}");
        assert!(height > 40.0 * 10.0 * 14.0, "the space of every section is kept: {height}");
        // Scrolled to the end, the last sections are laid out.
        let (end, end_height) = run(4, height - 400.0);
        assert!(end[3] < all / 2 && (end_height - height).abs() < 1.0, "{end:?} {end_height} {height}");
    }
}
