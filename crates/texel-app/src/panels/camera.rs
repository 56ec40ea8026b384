//! The orbit camera: angles, distance, and how the mouse drives them.

use texel_core::camera::{Feel, MAX_RADIUS, MIN_RADIUS, OrbitCamera};

pub fn ui(ui: &mut egui::Ui, camera: &mut OrbitCamera, default: &OrbitCamera) {
    let text = crate::i18n::ui();
    let mut theta = camera.theta.to_degrees();
    let mut phi = camera.phi.to_degrees();
    ui.add(egui::Slider::new(&mut theta, 0.0..=360.0).text(text.camera_theta).suffix("°"));
    ui.add(egui::Slider::new(&mut phi, 1.0..=179.0).text(text.camera_phi).suffix("°"));
    ui.add(egui::Slider::new(&mut camera.radius, MIN_RADIUS..=MAX_RADIUS).logarithmic(true).text(text.camera_radius));
    camera.theta = theta.to_radians();
    camera.phi = phi.to_radians();
    camera.clamp();
    if ui.button(text.camera_reset).clicked() {
        *camera = *default;
    }
    let mut book = camera.feel == Feel::Book;
    let label = crate::i18n::fill(text.camera_book_feel, &[&camera.book_zoom]);
    if ui.checkbox(&mut book, label).on_hover_text(text.camera_feel_why).changed() {
        camera.feel = if book { Feel::Book } else { Feel::Smooth };
    }
    ui.weak(text.camera_feel_why);
    ui.weak(text.camera_help);
}
