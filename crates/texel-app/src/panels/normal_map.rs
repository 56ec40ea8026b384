//! The Normal-map scene's own options: normal mapping on/off (the lecture's
//! "Without / With"), strength, flip green, two-channel maps, the views, the
//! T, B, N lines and the orbiting key light. (Sampler, lights and texture
//! transforms are in the shared panels.)

use texel_core::camera::FirstPersonCamera;
use texel_core::scenes::normal_map::{
    CameraMode, NormalMapLayout, NormalMapOptions, NormalMapState, NormalMapView, STRENGTH_RANGE, TBN_LENGTH_RANGE,
};

/// The view's name in the panel, as the lecture says it.
pub fn view_label(view: NormalMapView) -> &'static str {
    match view {
        NormalMapView::Lit => "Lit",
        NormalMapView::Albedo => "Albedo only",
        NormalMapView::NormalMap => "Normal map (stored rgb)",
        NormalMapView::TangentNormal => "Tangent-space normal",
        NormalMapView::WorldNormal => "World-space normal",
    }
}

/// The options, then the lecture's HLSL beside the WGSL that runs.
pub const PANEL: super::OptionsPanel = super::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<NormalMapState>() else { return false };
        let text = crate::lecture_text().book;
        super::section(ui, text.layout_title, |ui| layout_ui(ui, state, text));
        super::section(ui, "Normal mapping", |ui| self::ui(ui, &mut state.normal_map));
        egui::CollapsingHeader::new("Code: HLSL and WGSL").default_open(false).show(ui, super::normal_map_code::ui);
        true
    },
    opens_files: false,
};

/// The book's layout or the stand (each with its camera), the camera, the reflections.
pub fn layout_ui(ui: &mut egui::Ui, state: &mut NormalMapState, text: &texel_core::lecture::book_text::BookText) {
    let options = &mut state.normal_map;
    if ui.radio(options.layout == NormalMapLayout::Book, text.layout_book).clicked() {
        options.layout = NormalMapLayout::Book;
        options.camera = CameraMode::FirstPerson;
    }
    if ui.radio(options.layout == NormalMapLayout::Stand, text.layout_stand).clicked() {
        options.layout = NormalMapLayout::Stand;
        options.camera = CameraMode::Orbit;
    }
    ui.horizontal_wrapped(|ui| {
        ui.radio_value(&mut options.camera, CameraMode::FirstPerson, text.camera_first_person);
        ui.radio_value(&mut options.camera, CameraMode::Orbit, text.camera_orbit);
    });
    if options.camera == CameraMode::FirstPerson {
        ui.weak(text.first_person_help);
        let camera = &mut state.first_person;
        let [x, y, z] = camera.position;
        super::value_row(ui, "position", format!("({x:.2}, {y:.2}, {z:.2})"));
        super::value_row(
            ui,
            "yaw, pitch",
            format!("{:.1}°, {:.1}°", camera.yaw.to_degrees(), camera.pitch.to_degrees()),
        );
        if ui.button("Reset camera: (0, 2, -15)").clicked() {
            *camera = FirstPersonCamera { lens: camera.lens, ..FirstPersonCamera::default() };
        }
        super::book::lens_ui(ui, &mut camera.lens, &FirstPersonCamera::default().lens, text);
    }
    ui.checkbox(&mut options.reflections, text.reflections);
}

pub fn ui(ui: &mut egui::Ui, options: &mut NormalMapOptions) {
    ui.horizontal(|ui| {
        ui.radio_value(&mut options.enabled, false, "Without normal mapping");
        ui.radio_value(&mut options.enabled, true, "With normal mapping");
    });
    if !options.enabled {
        ui.weak("Lit with the interpolated vertex normal: bumpedNormalW = pin.NormalW.");
    }
    ui.add(egui::Slider::new(&mut options.strength, STRENGTH_RANGE).text("strength"))
        .on_hover_text("Scales the tangent-space x and y before renormalising: 0 is flat, 2 twice as steep");
    ui.checkbox(&mut options.flip_green, "Flip green (OpenGL-convention map)");
    ui.checkbox(&mut options.two_channel, "Two-channel map (BC5 / RG): z = √(1 − x² − y²)")
        .on_hover_text("Reads r and g only, as a BC5 texture stores them; no alpha, so no gloss mask");
    ui.weak(
        "Decode n = 2c − 1. Red is +x = T (+u, right), green is +y = B = N × T (+v, down the image: the DirectX \
         convention), blue is +z = N. An OpenGL map stores green up; flip green reads it as y = −y.",
    );
    ui.separator();
    ui.label("View");
    for view in NormalMapView::ALL {
        ui.radio_value(&mut options.view, view, view_label(view));
    }
    if matches!(options.view, NormalMapView::NormalMap | NormalMapView::TangentNormal | NormalMapView::WorldNormal) {
        ui.weak("Vectors are drawn as colour n × 0.5 + 0.5: flat (0, 0, 1) is the familiar lavender (128, 128, 255).");
    }
    ui.horizontal(|ui| {
        ui.checkbox(&mut options.show_tbn, "Show T, B, N");
        ui.add_enabled(options.show_tbn, egui::Slider::new(&mut options.tbn_length, TBN_LENGTH_RANGE).text("length"));
    });
    if options.show_tbn {
        ui.weak("At the wall's and sphere's vertices: T red, B green, N blue. T = normalize(T0 − (T0·N)N), B = N × T.");
    }
    ui.separator();
    ui.checkbox(&mut options.light_orbit, "Key light orbits");
    let angle_text = if options.light_orbit { "key light angle at time 0" } else { "key light angle" };
    ui.add(egui::Slider::new(&mut options.light_angle, 0.0..=360.0).suffix("°").text(angle_text));
}
