//! The lecture's DXGI format table, and one stored byte pattern the student
//! edits, read as UNORM, SNORM, UINT, SINT and sRGB side by side.

use texel_core::lecture::catalogue::Catalogue;
use texel_core::lecture::formats::{BytePattern, SLIDE_FORMATS, channel_type_of};

pub fn table_ui(ui: &mut egui::Ui, text: &Catalogue) {
    egui::Grid::new("texel_app::formats").num_columns(3).striped(true).show(ui, |ui| {
        ui.strong(text.format_name);
        ui.strong(text.format_bits);
        ui.strong(text.format_channels);
        ui.end_row();
        for row in SLIDE_FORMATS {
            ui.monospace(row.name);
            ui.label(format!("{}", row.bits_per_texel));
            ui.label(row.channels);
            ui.end_row();
        }
    });
    ui.strong(text.format_type);
    let mut shown = Vec::new();
    for row in SLIDE_FORMATS {
        if !shown.contains(&row.channel_type) {
            shown.push(row.channel_type);
            ui.label(text.channel_type(row.channel_type));
        }
    }
}

/// The byte editor and what each channel type makes of the bytes.
pub fn bytes_ui(ui: &mut egui::Ui, text: &Catalogue, bytes: &mut [u8; 4]) {
    ui.strong(text.bytes_title);
    ui.weak(text.bytes_hint);
    ui.horizontal(|ui| {
        for (byte, name) in bytes.iter_mut().zip(["R", "G", "B", "A"]) {
            let label = ui.label(name);
            ui.add(egui::DragValue::new(byte).range(0..=255).hexadecimal(2, false, true)).labelled_by(label.id);
        }
    });
    let p = BytePattern::new(*bytes);
    crate::widgets::value_row(ui, text.read_as, format!("{:?}", p.bytes));
    crate::widgets::value_row(ui, "R8G8B8A8_UNORM", format!("{:.4?}", p.unorm));
    crate::widgets::value_row(ui, "R8G8B8A8_SNORM", format!("{:.4?}", p.snorm));
    crate::widgets::value_row(ui, "R8G8B8A8_UINT", format!("{:?}", p.uint));
    crate::widgets::value_row(ui, "R8G8B8A8_SINT", format!("{:?}", p.sint));
    crate::widgets::value_row(ui, "R8G8B8A8_UNORM_SRGB", format!("{:.4?}", p.srgb));
    crate::widgets::value_row(ui, "B8G8R8A8_UNORM", format!("{:.4?}", p.bgra_unorm()));
    ui.weak(text.r32_note);
    ui.monospace(format!("R32_UINT {}   R32_FLOAT {:e}", p.r32_uint, p.r32_float));
}

/// One line on an opened file's format (the DDS viewer links its format here).
pub fn file_format_ui(ui: &mut egui::Ui, text: &Catalogue, dxgi_name: &str) {
    if let Some(channel_type) = channel_type_of(dxgi_name) {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("{}:", text.this_file));
            ui.weak(text.channel_type(channel_type));
        });
    }
    egui::CollapsingHeader::new(text.formats_title).default_open(false).show(ui, |ui| table_ui(ui, text));
}
