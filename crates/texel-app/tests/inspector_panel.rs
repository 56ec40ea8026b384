//! The texel inspector's panel driven as a user would (egui_kittest),
//! without a GPU: a report made on the CPU fills it with the lecture's
//! numbers and the magnifier's caption.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::panels::inspector::Inspector;
use texel_core::d3d12_sampler::{StaticSamplerPreset, Texture2d};
use texel_core::inspect::{Context, PixelData, report};

fn a_report() -> texel_core::inspect::Report {
    let bytes: Vec<u8> = (0..16u8).flat_map(|i| [i * 16, 255 - i * 16, 128, 255]).collect();
    let texture = Texture2d::from_srgb_rgba8(4, 4, &bytes).expect("texture");
    let sampler = StaticSamplerPreset::all()[2].desc;
    let data = PixelData { tex_c: [0.3, 0.6], ddx: [0.1, 0.0], ddy: [0.0, 0.1], ..PixelData::default() };
    let context = Context {
        object: "quad",
        material_name: "tiles",
        texture: &texture,
        srgb: true,
        sampler: &sampler,
        lighting: None,
    };
    report([12, 34], data, &context).expect("a report")
}

#[test]
fn a_report_fills_the_panel_and_the_magnifier() {
    let mut inspector = Inspector::default();
    inspector.show(Ok(a_report()));
    let mut harness = Harness::new_ui_state(|ui, inspector: &mut Inspector| inspector.ui(ui), inspector);
    harness.run();
    for row in ["texC (after gTexTransform, gMatTransform):", "d(texC)/dx:", "LOD:", "CPU reference:", "GPU sample:"] {
        harness.get_by_label(row);
    }
    harness.get_by_label_contains("yellow: the taps and their weights");
    harness.get_by_label_contains("Inspect: click a pixel").click();
    harness.run();
    assert!(harness.state().on);
    assert_eq!(harness.state().pixel, Some([12, 34]));
}

#[test]
fn no_item_under_the_pixel_is_said_plainly() {
    let mut inspector = Inspector::default();
    inspector.show(Err("pixel (1, 2) shows no textured item".to_owned()));
    let mut harness = Harness::new_ui_state(|ui, inspector: &mut Inspector| inspector.ui(ui), inspector);
    harness.run();
    harness.get_by_label("pixel (1, 2) shows no textured item");
}
