//! The three directional lights and the material (the book's values by default).

use texel_core::lighting::{Material, shininess_exponent};

pub fn lights_ui(ui: &mut egui::Ui, strengths: &mut [f32; 3]) {
    for (strength, name) in strengths.iter_mut().zip(["Key light", "Fill light", "Back light"]) {
        ui.add(egui::Slider::new(strength, 0.0..=1.5).text(name));
    }
}

pub fn material_ui(ui: &mut egui::Ui, material: &mut Material) {
    ui.horizontal(|ui| {
        ui.label("Diffuse albedo");
        ui.color_edit_button_rgba_unmultiplied(&mut material.diffuse_albedo);
    });
    let mut r0 = material.fresnel_r0[0];
    if ui.add(egui::Slider::new(&mut r0, 0.0..=1.0).text("Fresnel R0")).changed() {
        material.fresnel_r0 = [r0; 3];
    }
    ui.add(egui::Slider::new(&mut material.roughness, 0.0..=1.0).text("roughness"));
    ui.weak(format!("shininess exponent (1 - roughness) × 256 = {:.1}", shininess_exponent(material.roughness)));
}
