//! The Texture-coordinate scene's panel: each vertex's position, w and
//! (u, v), the probe point, perspective vs affine, and the probe's numbers
//! (barycentric weights, interpolated (u, v), the texel, the nearest and
//! bilinear samples from the CPU reference sampler).

use crate::ch09::texture_coordinates::{MAX_DEPTH, TextureCoordinatesState, texture};
use std::sync::OnceLock;
use texel_core::d3d12_sampler::Texture2d;

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<TextureCoordinatesState>() else { return false };
        texel_ui::widgets::section(ui, texel_ui::lecture_text().texcoord_title, |ui| self::ui(ui, state));
        true
    },
    opens_files: false,
};

/// The scene's texture on the CPU, made once.
fn cpu_texture() -> Option<&'static Texture2d> {
    static TEXTURE: OnceLock<Option<Texture2d>> = OnceLock::new();
    TEXTURE.get_or_init(|| texture().ok()).as_ref()
}

fn swatch(ui: &mut egui::Ui, linear: [f32; 4]) {
    let [r, g, b, a] = linear;
    let colour = egui::Rgba::from_rgba_premultiplied(r * a, g * a, b * a, a);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(28.0, 14.0), egui::Sense::hover());
    ui.painter().rect_filled(rect, 2.0, colour);
}

fn drag(ui: &mut egui::Ui, value: &mut f32, range: std::ops::RangeInclusive<f32>, name: &str) {
    let label = ui.label(name);
    ui.add(egui::DragValue::new(value).range(range).speed(0.01).max_decimals(3)).labelled_by(label.id);
}

pub fn ui(ui: &mut egui::Ui, state: &mut TextureCoordinatesState) {
    let text = texel_ui::lecture_text();
    ui.weak(text.texcoord_drag);
    for (index, vertex) in state.vertices.iter_mut().enumerate() {
        ui.horizontal_wrapped(|ui| {
            ui.strong(format!("{} p{index}", text.texcoord_vertex));
            drag(ui, &mut vertex.uv[0], -4.0..=4.0, "u");
            drag(ui, &mut vertex.uv[1], -4.0..=4.0, "v");
            drag(ui, &mut vertex.depth, 1.0..=MAX_DEPTH, text.texcoord_depth);
        });
    }
    ui.checkbox(&mut state.perspective, text.texcoord_perspective);
    ui.checkbox(&mut state.show_axes, text.texcoord_axes);
    ui.weak(text.texcoord_perspective_why);
    ui.separator();
    ui.strong(text.texcoord_point);
    let Some(probe) = cpu_texture().and_then(|t| state.probe(1.0, 1.0, t)) else { return };
    if !probe.inside {
        ui.colored_label(ui.visuals().warn_fg_color, text.texcoord_outside);
    }
    let three = |w: [f32; 3]| format!("{:.3}, {:.3}, {:.3}", w[0], w[1], w[2]);
    use texel_ui::widgets::value_row;
    value_row(ui, text.texcoord_screen_weights, three(probe.screen_weights));
    value_row(ui, text.texcoord_weights, three(probe.weights));
    value_row(ui, text.texcoord_uv, format!("{:.4}, {:.4}", probe.uv[0], probe.uv[1]));
    value_row(
        ui,
        text.texcoord_texel,
        texel_ui::i18n::fill(
            super::words::ui().texel_at,
            &[
                &format!("{:.2}", probe.texel_coordinate[0]),
                &format!("{:.2}", probe.texel_coordinate[1]),
                &probe.texel[0],
                &probe.texel[1],
            ],
        ),
    );
    for (name, colour) in [(text.texcoord_nearest, probe.nearest), (text.texcoord_bilinear, probe.bilinear)] {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("{name}:"));
            swatch(ui, colour);
            ui.monospace(format!("{colour:.3?}"));
        });
    }
    ui.weak(text.texcoord_texel_is);
}
