//! "As the book": the lit scenes' colour space (with the split view), each
//! material's constants and mip levels, the ambient light and the lens,
//! every value beside the book's with a reset. The book's values are the
//! scene's default state.

use texel_core::lighting::{Material, shininess_exponent};
use texel_core::state::{ColourSpace, LitView, MipLevels};
use texel_core::words::book_text::BookText;
use texel_ui::widgets::reset_button;

/// The notes of the scene (which source it follows, what is easy to miss), then the colour space.
pub fn colour_ui(ui: &mut egui::Ui, view: &mut LitView, notes: &[&str], text: &BookText) {
    for note in notes {
        ui.weak(*note);
    }
    ui.horizontal_wrapped(|ui| {
        ui.radio_value(&mut view.colour_space, ColourSpace::Book, text.colour_book);
        ui.radio_value(&mut view.colour_space, ColourSpace::SrgbCorrect, text.colour_srgb);
    });
    ui.checkbox(&mut view.split_view, text.split_view);
    super::value_row(ui, "DXGI", view.colour_space.dxgi_format().to_owned());
    ui.weak(text.colour_book_note);
    ui.label(text.colour_why);
}

/// Every material: DiffuseAlbedo, FresnelR0, Roughness and its texture's mip levels.
pub fn materials_ui(ui: &mut egui::Ui, view: &mut LitView, book: &LitView, text: &BookText) {
    let names: Vec<String> = view.materials.keys().cloned().collect();
    for name in names {
        let book_material = book.material(&name);
        let book_mips = book.mip_levels(&name);
        let mut mips = view.mip_levels(&name);
        let Some(material) = view.materials.get_mut(&name) else { continue };
        egui::CollapsingHeader::new(&name).id_salt(("material", &name)).default_open(false).show(ui, |ui| {
            material_ui(ui, material, &book_material, text);
            ui.horizontal_wrapped(|ui| {
                ui.label(format!("{}:", text.mips_title));
                ui.radio_value(&mut mips, MipLevels::Full, text.mips_full);
                ui.radio_value(&mut mips, MipLevels::One, text.mips_one);
                reset_button(ui, &mut mips, book_mips, text);
            });
        });
        // Only a change is written: a link carries what differs from the book.
        if mips != view.mip_levels(&name) {
            view.mip_levels.insert(name, mips);
        }
    }
    ui.weak(text.mips_why);
}

fn material_ui(ui: &mut egui::Ui, material: &mut Material, book: &Material, text: &BookText) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("DiffuseAlbedo");
        ui.color_edit_button_rgba_unmultiplied(&mut material.diffuse_albedo).labelled_by(label.id);
        ui.weak(format!("{}: {:?}", text.book_value, book.diffuse_albedo));
        reset_button(ui, &mut material.diffuse_albedo, book.diffuse_albedo, text);
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("FresnelR0");
        for channel in &mut material.fresnel_r0 {
            ui.add(egui::DragValue::new(channel).speed(0.005).range(0.0..=1.0)).labelled_by(label.id);
        }
        ui.weak(format!("{}: {:?}", text.book_value, book.fresnel_r0));
        reset_button(ui, &mut material.fresnel_r0, book.fresnel_r0, text);
    });
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("Roughness");
        ui.add(egui::DragValue::new(&mut material.roughness).speed(0.005).range(0.0..=1.0)).labelled_by(label.id);
        ui.weak(format!("{}: {}", text.book_value, book.roughness));
        reset_button(ui, &mut material.roughness, book.roughness, text);
    });
    let exponent = format!("{:.1}", shininess_exponent(material.roughness));
    ui.weak(crate::i18n::fill(crate::i18n::ui().book_shininess, &[&exponent]));
}

/// gAmbientLight, beside the book's.
pub fn ambient_ui(ui: &mut egui::Ui, ambient: &mut [f32; 4], book: [f32; 4], text: &BookText) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(text.ambient);
        for channel in ambient.iter_mut().take(3) {
            ui.add(egui::DragValue::new(channel).speed(0.005).range(0.0..=2.0)).labelled_by(label.id);
        }
        ui.weak(format!("{}: ({}, {}, {})", text.book_value, book[0], book[1], book[2]));
        reset_button(ui, ambient, book, text);
    });
}

/// The book's values of a scene: its default state's [`LitView`].
pub fn book_view(default_state: &serde_json::Value) -> LitView {
    serde_json::from_value(default_state.clone()).unwrap_or_default()
}

/// [`book_view`] of the open scene, made when the scene changes, not every
/// frame (the JSON round trip cost 0.09-0.15 ms a frame natively, `texel bench --ui`).
#[derive(Debug, Default)]
pub struct BookValues {
    scene: &'static str,
    view: LitView,
}

impl BookValues {
    pub fn of(&mut self, entry: &texel_render::SceneEntry) -> &LitView {
        if self.scene != entry.name {
            self.view = book_view(&(entry.default_state)());
            self.scene = entry.name;
        }
        &self.view
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn book_values_follow_the_open_scene() {
        let mut values = super::BookValues::default();
        for name in ["shapes", "crate", "shapes"] {
            let entry = texel_topics::registry::find(name).expect("a scene");
            let expected = super::book_view(&(entry.default_state)());
            assert_eq!(values.of(entry), &expected, "{name}");
        }
    }
}
