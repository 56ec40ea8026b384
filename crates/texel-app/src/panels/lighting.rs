//! The three directional lights (the book's strengths by default).

pub fn lights_ui(ui: &mut egui::Ui, strengths: &mut [f32; 3]) {
    let text = crate::i18n::ui();
    for (strength, name) in strengths.iter_mut().zip([text.lights_key, text.lights_fill, text.lights_back]) {
        ui.add(egui::Slider::new(strength, 0.0..=1.5).text(name));
    }
}
