//! The orbit camera: angles, distance, and how the mouse drives them.

use texel_core::camera::{MAX_RADIUS, MIN_RADIUS, OrbitCamera};

pub fn ui(ui: &mut egui::Ui, camera: &mut OrbitCamera, default: &OrbitCamera) {
    let mut theta = camera.theta.to_degrees();
    let mut phi = camera.phi.to_degrees();
    ui.add(egui::Slider::new(&mut theta, 0.0..=360.0).text("θ (around y)").suffix("°"));
    ui.add(egui::Slider::new(&mut phi, 1.0..=179.0).text("φ (from +y)").suffix("°"));
    ui.add(egui::Slider::new(&mut camera.radius, MIN_RADIUS..=MAX_RADIUS).logarithmic(true).text("radius"));
    camera.theta = theta.to_radians();
    camera.phi = phi.to_radians();
    camera.clamp();
    if ui.button("Reset camera").clicked() {
        *camera = *default;
    }
    ui.weak("Drag to rotate; wheel, right-drag or pinch to zoom; double-click to reset.");
}
