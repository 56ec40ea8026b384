//! The Normal-map scene's own options: normal mapping on/off (the lecture's
//! "Without / With"), strength, flip green, two-channel maps, the views, the
//! T, B, N lines and the orbiting key light. (Sampler, lights and texture
//! transforms are in the shared panels.)

use texel_core::scenes::normal_map::{NormalMapOptions, NormalMapView, STRENGTH_RANGE, TBN_LENGTH_RANGE};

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
        let Some(options) = options.downcast_mut::<NormalMapOptions>() else { return false };
        super::section(ui, "Normal mapping", |ui| self::ui(ui, options));
        egui::CollapsingHeader::new("Code: HLSL and WGSL").default_open(false).show(ui, super::normal_map_code::ui);
        true
    },
    opens_files: false,
};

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
