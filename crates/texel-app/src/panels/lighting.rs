//! The three directional lights (the book's strengths by default).

pub fn lights_ui(ui: &mut egui::Ui, strengths: &mut [f32; 3]) {
    for (strength, name) in strengths.iter_mut().zip(["Key light", "Fill light", "Back light"]) {
        ui.add(egui::Slider::new(strength, 0.0..=1.5).text(name));
    }
}
