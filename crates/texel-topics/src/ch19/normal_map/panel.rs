//! The Normal-map scene's own options: normal mapping on/off (the lecture's
//! "Without / With"), strength, flip green, two-channel maps, the views, the
//! T, B, N lines and the orbiting key light. (Sampler, lights and texture
//! transforms are in the shared panels.)

use crate::ch19::normal_map::{
    CameraMode, NormalMapFiles, NormalMapLayout, NormalMapOptions, NormalMapState, NormalMapView, STRENGTH_RANGE,
    TBN_LENGTH_RANGE,
};
use texel_core::camera::FirstPersonCamera;

/// The view's name in the panel, as the lecture says it.
pub fn view_label(view: NormalMapView) -> &'static str {
    match view {
        NormalMapView::Lit => super::words::ui().normal_view_lit,
        NormalMapView::Albedo => super::words::ui().normal_view_albedo,
        NormalMapView::NormalMap => super::words::ui().normal_view_normal_map,
        NormalMapView::TangentNormal => super::words::ui().normal_view_tangent,
        NormalMapView::WorldNormal => super::words::ui().normal_view_world,
    }
}

/// The options, then the lecture's HLSL beside the WGSL that runs.
pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<NormalMapState>() else { return false };
        let text = texel_ui::lecture_text().book;
        texel_ui::widgets::section(ui, text.layout_title, |ui| layout_ui(ui, state, text));
        texel_ui::widgets::section(ui, super::words::ui().section_normal_mapping, |ui| {
            self::ui(ui, &mut state.normal_map)
        });
        egui::CollapsingHeader::new(super::words::ui().section_normal_map_code)
            .default_open(false)
            .show(ui, |ui| super::panel_code::ui(ui, &state.normal_map));
        true
    },
    opens_files: false,
};

/// The book's layout or the stand (each with its camera), the camera, the reflections.
pub fn layout_ui(ui: &mut egui::Ui, state: &mut NormalMapState, text: &texel_core::words::book_text::BookText) {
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
        texel_ui::widgets::value_row(
            ui,
            super::words::ui().normal_camera_position,
            format!("({x:.2}, {y:.2}, {z:.2})"),
        );
        texel_ui::widgets::value_row(
            ui,
            super::words::ui().normal_camera_yaw_pitch,
            format!("{:.1}°, {:.1}°", camera.yaw.to_degrees(), camera.pitch.to_degrees()),
        );
        if ui.button(super::words::ui().normal_camera_reset).clicked() {
            *camera = FirstPersonCamera { lens: camera.lens, ..FirstPersonCamera::default() };
        }
        texel_ui::widgets::lens_ui(ui, &mut camera.lens, &FirstPersonCamera::default().lens, text);
    }
    ui.checkbox(&mut options.reflections, text.reflections);
    let words = super::words::ui();
    ui.radio_value(&mut options.maps, NormalMapFiles::Book, words.normal_maps_book);
    ui.radio_value(&mut options.maps, NormalMapFiles::Glazed, words.normal_maps_glazed);
    ui.weak(words.normal_maps_why);
}

pub fn ui(ui: &mut egui::Ui, options: &mut NormalMapOptions) {
    ui.horizontal(|ui| {
        ui.radio_value(&mut options.enabled, false, super::words::ui().normal_without);
        ui.radio_value(&mut options.enabled, true, super::words::ui().normal_with);
    });
    if !options.enabled {
        ui.weak(super::words::ui().normal_without_note);
    }
    ui.add(egui::Slider::new(&mut options.strength, STRENGTH_RANGE).text(super::words::ui().normal_strength))
        .on_hover_text(super::words::ui().normal_strength_hover);
    ui.checkbox(&mut options.flip_green, super::words::ui().normal_flip_green);
    ui.checkbox(&mut options.two_channel, super::words::ui().normal_two_channel)
        .on_hover_text(super::words::ui().normal_two_channel_hover);
    ui.weak(super::words::ui().normal_convention);
    ui.separator();
    ui.label(super::words::ui().normal_view_title);
    for view in NormalMapView::ALL {
        ui.radio_value(&mut options.view, view, view_label(view));
    }
    if matches!(options.view, NormalMapView::NormalMap | NormalMapView::TangentNormal | NormalMapView::WorldNormal) {
        ui.weak(super::words::ui().normal_view_colours);
    }
    ui.horizontal(|ui| {
        ui.checkbox(&mut options.show_tbn, super::words::ui().normal_show_tbn);
        ui.add_enabled(
            options.show_tbn,
            egui::Slider::new(&mut options.tbn_length, TBN_LENGTH_RANGE).text(super::words::ui().normal_tbn_length),
        );
    });
    if options.show_tbn {
        ui.weak(super::words::ui().normal_tbn_note);
    }
    ui.separator();
    ui.checkbox(&mut options.light_orbit, super::words::ui().normal_light_orbits);
    let angle_text = if options.light_orbit {
        super::words::ui().normal_light_angle_at_zero
    } else {
        super::words::ui().normal_light_angle
    };
    ui.add(egui::Slider::new(&mut options.light_angle, 0.0..=360.0).suffix("°").text(angle_text));
}
