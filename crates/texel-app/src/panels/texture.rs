//! How often the diffuse texture repeats across a face (a texture-transform scale).

pub fn tiling_ui(ui: &mut egui::Ui, tiling: &mut [f32; 2]) {
    ui.horizontal(|ui| {
        ui.label("Tiling");
        ui.add(egui::DragValue::new(&mut tiling[0]).speed(0.05).range(0.01..=64.0).prefix("u × "));
        ui.add(egui::DragValue::new(&mut tiling[1]).speed(0.05).range(0.01..=64.0).prefix("v × "));
    });
    ui.weak("Above 1 the texture coordinates leave [0, 1]: Wrap repeats the texture, Clamp stretches its edge texels.");
}
