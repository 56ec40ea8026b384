//! The DDS viewer's panel: the header table of the open file, which surface
//! to show (mip, layer, face, slice) and how (zoom, channels, exposure, grid).
//! The scene's descriptions (the sample files, what the picture shows, the
//! upload, why a file was refused) are worded here in the UI language's
//! catalogue.

use super::scene::{DdsViewerFacet, DdsViewerOptions};
use crate::ch09::dds_viewer::MAX_ZOOM;
use texel_core::dds::CUBE_FACE_NAMES;

/// Zoom steps offered as buttons (pixels per texel); 0 is "fit".
const ZOOM_STEPS: [f32; 7] = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0];

fn bytes(n: u64) -> String {
    match n {
        0..1024 => format!("{n} B"),
        1024..1_048_576 => format!("{:.1} KiB", n as f64 / 1024.0),
        _ => format!("{:.2} MiB", n as f64 / 1_048_576.0),
    }
}

/// The file section (open a file, the header table) and the view section.
pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, files| {
        let words = texel_ui::lecture_text().dds;
        // The scene hands its options (with the facts worded here); a test may hand a bare facet.
        let (facet, name, upload, error) = if let Some(options) = options.downcast_mut::<DdsViewerOptions>() {
            let (name, upload) = (options.name_in(words), options.upload.text(words));
            let error = options.trouble.as_ref().map(|trouble| trouble.message(texel_ui::lecture_text()));
            (&mut options.facet, name, upload, error)
        } else if let Some(facet) = options.downcast_mut::<DdsViewerFacet>() {
            let (name, upload, error) = (facet.name.clone(), facet.upload.clone(), facet.error.clone());
            (facet, name, upload, error)
        } else {
            return false;
        };
        texel_ui::widgets::section(ui, super::words::ui().section_dds_file, |ui| {
            files.ui(ui, ".dds");
            ui.horizontal_wrapped(|ui| {
                ui.label(texel_ui::lecture_text().sample_files);
                for (name, what) in texel_core::dds::samples::SAMPLES {
                    let what = texel_core::dds::samples::description(name, words).unwrap_or(what);
                    if ui.small_button(name).on_hover_text(what).clicked() {
                        files.open_sample(name);
                    }
                }
            });
            header_ui(ui, facet, &name, &upload, error.as_deref());
        });
        texel_ui::widgets::section(ui, super::words::ui().section_dds_view, |ui| view_ui(ui, facet));
        true
    },
    opens_files: true,
};

/// The file's `name` and header table, with `upload` (how this device
/// uploads it) and `error` (why the last file was refused) in the UI's language.
pub fn header_ui(ui: &mut egui::Ui, facet: &DdsViewerFacet, name: &str, upload: &str, error: Option<&str>) {
    let words = texel_ui::lecture_text().dds;
    let info = &facet.info;
    ui.strong(name);
    if let Some(error) = error {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
    egui::Grid::new("dds_header").num_columns(2).striped(true).show(ui, |ui| {
        let mut row = |name: &str, value: String| {
            ui.label(name);
            ui.monospace(value);
            ui.end_row();
        };
        row(super::words::ui().dds_dxgi_format, format!("DXGI_FORMAT_{}", info.format));
        row(
            super::words::ui().dds_legacy_fourcc,
            info.legacy_fourcc.clone().unwrap_or_else(|| super::words::ui().dds_no_fourcc.to_owned()),
        );
        let header = if info.header == "legacy" { words.header_legacy } else { info.header };
        row(super::words::ui().dds_header, header.to_owned());
        row(super::words::ui().dds_size, format!("{} x {} x {}", info.width, info.height, info.depth));
        row(super::words::ui().dds_mip_levels, info.mip_levels.to_string());
        row(super::words::ui().dds_array_size, info.array_size.to_string());
        let dimension = if info.dimension == "cube" { words.dimension_cube } else { info.dimension };
        row(
            super::words::ui().dds_dimension,
            format!("{dimension}{}", if info.is_cube { super::words::ui().dds_cube_suffix } else { "" }),
        );
        row(super::words::ui().dds_total_bytes, bytes(info.total_bytes));
        row(super::words::ui().dds_vs_rgba8, format!("{:.2} : 1", info.compression_ratio));
        row(super::words::ui().dds_decoded_as, info.decodes_to.to_owned());
        row(super::words::ui().dds_gpu_upload, upload.to_owned());
    });
    texel_ui::formats::file_format_ui(ui, texel_ui::lecture_text(), &info.format.to_string());
    egui::CollapsingHeader::new(super::words::ui().dds_bytes_per_level).default_open(false).show(ui, |ui| {
        for (level, size) in info.bytes_per_level.iter().enumerate() {
            ui.monospace(texel_ui::i18n::fill(super::words::ui().dds_mip_bytes, &[&level, &bytes(*size)]));
        }
    });
}

pub fn view_ui(ui: &mut egui::Ui, facet: &mut DdsViewerFacet) {
    let showing = facet.showing_in(texel_ui::lecture_text().dds);
    let info = &facet.info;
    let state = &mut facet.state;
    ui.label(texel_ui::i18n::fill(super::words::ui().dds_showing, &[&showing]));
    let last_mip = info.mip_levels.saturating_sub(1);
    ui.add_enabled(
        last_mip > 0,
        egui::Slider::new(&mut state.mip, 0..=last_mip).text(super::words::ui().dds_mip_level),
    );
    if info.array_size > 1 {
        ui.add(egui::Slider::new(&mut state.layer, 0..=info.array_size - 1).text(super::words::ui().dds_array_layer));
    }
    if info.is_cube {
        ui.checkbox(&mut state.cube_cross, super::words::ui().dds_cube_cross);
        if !state.cube_cross {
            ui.horizontal(|ui| {
                for (index, name) in CUBE_FACE_NAMES.iter().enumerate().take(info.faces as usize) {
                    ui.radio_value(&mut state.face, index as u32, *name);
                }
            });
        }
    }
    if info.is_volume {
        let depth = (info.depth >> state.mip).max(1);
        ui.add(egui::Slider::new(&mut state.slice, 0..=depth - 1).text(super::words::ui().dds_depth_slice));
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(super::words::ui().dds_zoom);
        for step in ZOOM_STEPS {
            let label = if step == 0.0 { super::words::ui().dds_zoom_fit.to_owned() } else { format!("{step}x") };
            if ui.selectable_label(state.zoom == step, label).clicked() {
                state.zoom = step;
            }
        }
    });
    if state.zoom > 0.0 {
        ui.add(
            egui::Slider::new(&mut state.zoom, 1.0..=MAX_ZOOM)
                .logarithmic(true)
                .text(super::words::ui().dds_pixels_per_texel),
        );
        ui.add(egui::Slider::new(&mut state.centre[0], 0.0..=1.0).text(super::words::ui().dds_centre_u));
        ui.add(egui::Slider::new(&mut state.centre[1], 0.0..=1.0).text(super::words::ui().dds_centre_v));
    }
    ui.horizontal(|ui| {
        ui.label(super::words::ui().dds_channels);
        for (index, name) in ["R", "G", "B", "A"].iter().enumerate() {
            ui.toggle_value(&mut state.channels[index], *name);
        }
    });
    if info.is_float {
        ui.add(egui::Slider::new(&mut state.exposure, -10.0..=10.0).text(super::words::ui().dds_exposure));
    }
    ui.checkbox(&mut state.texel_grid, super::words::ui().dds_texel_grid);
    ui.weak(super::words::ui().dds_point_sampled);
}
