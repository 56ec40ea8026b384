//! The side panel's sections, driven as a user would (egui_kittest), without a GPU.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::panels;
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::{AddressMode, Filter, SamplerDesc, StaticSamplerPreset};
use texel_core::sampler_plan::BackendSupport;
use texel_core::state::book_default_sampler;
use texel_core::texture_transform::TextureTransform;

const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };

fn sampler_harness(support: BackendSupport) -> Harness<'static, SamplerDesc> {
    Harness::new_ui_state(
        move |ui, desc: &mut SamplerDesc| panels::sampler::ui(ui, desc, support),
        book_default_sampler(),
    )
}

#[test]
fn sampler_panel_picks_the_books_static_samplers() {
    let mut harness = sampler_harness(WEB);
    harness.run();
    harness.get_by_label("s1 pointClamp").click();
    harness.run();
    assert_eq!(*harness.state(), StaticSamplerPreset::all()[1].desc);
    harness.get_by_label("A plain WebGPU sampler does all of this.");
}

#[test]
fn sampler_panel_says_what_the_web_emulates() {
    let mut harness = sampler_harness(WEB);
    harness.state_mut().address_u = AddressMode::Border;
    harness.state_mut().mip_lod_bias = 1.0;
    harness.run();
    // s4 with a BORDER axis: its opaque white border is a static border colour, so a seventh static sampler holds it.
    harness.get_by_label_contains("a seventh static sampler at s6 (border D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE)");
    harness.get_by_label_contains("AddressU = BORDER");
    harness.get_by_label_contains("MipLODBias = 1");
}

#[test]
fn sampler_panel_explains_the_anisotropy_rule_and_missing_support() {
    let mut harness = sampler_harness(BackendSupport { anisotropic_filtering: false, ..WEB });
    harness.run();
    harness.get_by_label_contains("no anisotropic filtering");
    let mut harness = sampler_harness(WEB);
    harness.state_mut().filter = Filter::MinMagMipLinear;
    harness.run();
    harness.get_by_label_contains("has no effect: D3D12 uses it only with ANISOTROPIC");
    harness.get_by_label("ANISOTROPIC").click();
    harness.run();
    assert_eq!(harness.state().filter, Filter::Anisotropic);
}

#[test]
fn camera_panel_resets_to_the_scenes_default() {
    let default = OrbitCamera::default();
    let moved = OrbitCamera { radius: 9.0, theta: 0.5, ..default };
    let mut harness =
        Harness::new_ui_state(move |ui, camera: &mut OrbitCamera| panels::camera::ui(ui, camera, &default), moved);
    harness.run();
    assert_eq!(harness.state().radius, 9.0);
    harness.get_by_label("Reset camera").click();
    harness.run();
    assert_eq!(*harness.state(), default);
}

#[test]
fn transform_editor_keeps_the_scale_positive_and_shows_the_hlsl_matrix() {
    let start = TextureTransform { scale: [-3.0, 2.0], translation: [0.25, 0.5], ..TextureTransform::default() };
    let mut harness =
        Harness::new_ui_state(|ui, t: &mut TextureTransform| panels::texture::transform_ui(ui, t, 0.0, "test"), start);
    harness.run();
    // A zero or negative scale would collapse or mirror the texture: the editor clamps it.
    assert_eq!(harness.state().scale, [0.01, 2.0]);
    // Row 3 of the HLSL matrix holds the translation.
    harness.get_by_label("  0.250");
    harness.get_by_label("  0.500");
}

#[test]
fn transform_panel_edits_the_selected_objects_and_its_materials_transforms() {
    use texel_topics::ch09::hills_waves::HillsWavesState;
    const LINKS: &[(&str, &str)] = &[("land", "grass"), ("water", "water")];
    let state = HillsWavesState::default().view.texture_transforms;
    let mut panel = panels::texture::TransformPanel::default();
    let mut harness = Harness::new_ui_state(
        move |ui, transforms: &mut texel_core::state::TextureTransforms| {
            panel.ui(
                ui,
                texel_render::scene::TransformsFacet { transforms, links: LINKS },
                0.0,
                texel_core::lecture::code_path::Demo::TexWaves,
            )
        },
        state,
    );
    harness.get_by_label("water").click();
    harness.run();
    harness.get_by_label("gMatTransform of water (per material)");
    harness.get_by_label("gTexTransform of water (per object)");
}

#[test]
fn address_modes_panel_switches_to_five_up_and_back_to_the_books_range() {
    use texel_topics::ch09::address_modes::{AddressLayout, AddressModesState};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut AddressModesState| texel_topics::ch09::address_modes::panel::ui(ui, state),
        AddressModesState::default(),
    );
    harness.state_mut().uv_min = [0.0, 0.0];
    harness.run();
    harness.get_by_label("All five side by side").click();
    harness.run();
    harness.get_by_label("Book's range: -1 to 2").click();
    harness.run();
    assert_eq!(harness.state().layout, AddressLayout::FiveUp);
    assert_eq!(harness.state().uv_min, [-1.0, -1.0]);
}

#[test]
fn filtering_panel_turns_on_coloured_mips_and_the_heat_map() {
    use texel_topics::ch09::filtering::{FilteringState, FilteringTexture};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut FilteringState| texel_topics::ch09::filtering::panel::ui(ui, state),
        FilteringState::default(),
    );
    harness.run();
    harness.get_by_label("Coloured mips").click();
    harness.run();
    harness.get_by_label("LOD heat map").click();
    harness.run();
    assert_eq!(harness.state().texture, FilteringTexture::ColouredMips);
    assert!(harness.state().lod_heat_map);
    harness.get_by_label_contains("Level 0 red");
}

#[test]
fn code_panel_shows_the_static_sampler_and_the_emulation_notes() {
    use texel_core::sampler_plan::{PlanOptions, plan};
    let s4 = StaticSamplerPreset::all()[4].desc;
    let plan_s4 = plan(&s4, WEB, PlanOptions::default());
    let mut harness = Harness::new_ui(move |ui| panels::code::ui(ui, &s4, &plan_s4));
    harness.run();
    harness.get_by_label("Nothing emulated: the WebGPU sampler matches the D3D12 one.");
    harness.get_by_label_contains("s4 anisotropicWrap: one of the book's six static samplers");
    let border = SamplerDesc { address_u: AddressMode::Border, border_color: [0.2, 0.4, 0.6, 1.0], ..s4 };
    let plan_border = plan(&border, WEB, PlanOptions::default());
    let mut harness = Harness::new_ui(move |ui| panels::code::ui(ui, &border, &plan_border));
    harness.run();
    harness.get_by_label("What the web emulates:");
    harness.get_by_label_contains("AddressU = BORDER");
    harness.get_by_label_contains("only a sampler heap holds it");
}

#[test]
fn dds_viewer_panel_shows_the_header_and_picks_a_mip() {
    use texel_core::dds::{DdsFile, DdsLimits, EncodeFormat, EncodeOptions, encode_dds};
    use texel_topics::ch09::dds_viewer::DdsViewState;
    use texel_topics::ch09::dds_viewer::scene::DdsViewerFacet;
    let image = texel_core::lab::checker(64, 8).expect("image");
    let options = EncodeOptions { format: EncodeFormat::Bc1, srgb: true, mips: true, ..EncodeOptions::default() };
    let bytes = encode_dds(&[image], &options).expect("encode");
    let info = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parse").info();
    let facet = DdsViewerFacet {
        state: DdsViewState::default(),
        name: "checker.dds".to_owned(),
        info,
        showing: String::new(),
        error: Some("bad.dds could not be opened: the file is empty".to_owned()),
        upload: "BC1_UNORM_SRGB uploaded natively".to_owned(),
        gpu_format: wgpu::TextureFormat::Bc1RgbaUnormSrgb,
    };
    let inbox = texel_app::file_open::Inbox::default();
    let opened = inbox.clone();
    let mut harness = Harness::builder().with_size(egui::vec2(800.0, 1000.0)).build_ui_state(
        move |ui, facet: &mut DdsViewerFacet| {
            let mut path = String::new();
            let mut files = texel_app::file_open::FileOpener { inbox: &inbox, path: &mut path };
            // The DDS viewer topic's panel, as the app finds it for the open topic.
            let panel = texel_topics::find("dds-viewer").and_then(|topic| topic.panel()).expect("a panel");
            assert!((panel.show)(ui, facet, &mut files), "the panel takes the viewer's facet");
            assert!(panel.opens_files, "the DDS viewer's panel has its own file section");
        },
        facet,
    );
    harness.run();
    harness.get_by_label("DXGI_FORMAT_BC1_UNORM_SRGB");
    harness.get_by_label_contains(" : 1");
    harness.get_by_label("7");
    harness.get_by_label_contains("the file is empty");
    harness.get_by_label("BC1_UNORM_SRGB uploaded natively");
    harness.get_by_label("8x").click();
    harness.run();
    assert_eq!(harness.state().state.zoom, 8.0);
    harness.get_by_label("A").click();
    harness.run();
    assert!(!harness.state().state.channels[3]);
    // A sample file of another kind (made in memory natively, fetched on the web) arrives like an opened file.
    harness.get_by_label("sample_cube.dds").click();
    harness.run();
    let files = opened.take();
    assert_eq!(files.len(), 1);
    let (name, bytes) = files.into_iter().next().expect("one file").expect("made");
    assert_eq!(name, "sample_cube.dds");
    assert!(bytes.starts_with(b"DDS "));
}

#[test]
fn lecture_panel_walks_the_lessons_and_works_the_1d_example() {
    use texel_app::panels::lecture::LecturePanel;
    use texel_model::Command;
    use texel_topics::lesson::find;
    use texel_topics::lessons;
    let text = texel_app::lecture_text();
    let mut harness = Harness::new_ui_state(
        move |ui, (panel, current, asked): &mut (LecturePanel, Option<usize>, Option<Command>)| {
            if let Some(new) = panel.ui(ui, text, *current) {
                *asked = Some(new);
            }
        },
        (LecturePanel::new(), None, None),
    );
    harness.run();
    harness.get_by_label(text.next).click();
    harness.run();
    assert_eq!(harness.state().2, Some(Command::OpenLesson(lessons()[0].id.to_owned())));

    let (magnification, _) = find("magnification").expect("the magnification lesson");
    harness.state_mut().1 = Some(magnification);
    harness.state_mut().2 = None;
    harness.run();
    harness.get_by_label_contains("= 32.3800");
    harness.get_by_label("texel 32");
    harness.get_by_label_contains("texel 31 × 0.1200 + texel 32 × 0.8800");
    harness.get_by_label_contains("1. Switch to point filtering").click();
    harness.run();
    assert_eq!(harness.state().2, Some(Command::TryStep(0)));
    harness.get_by_label(text.previous).click();
    harness.run();
    assert_eq!(harness.state().2, Some(Command::OpenLesson(lessons()[magnification - 1].id.to_owned())));
    assert!(magnification + 1 < lessons().len());
}

#[test]
fn format_lesson_reads_one_byte_pattern_every_way() {
    let text = texel_app::lecture_text();
    let mut harness = Harness::new_ui_state(
        move |ui, bytes: &mut [u8; 4]| panels::formats::bytes_ui(ui, text, bytes),
        [0, 0x80, 0xff, 0x40],
    );
    harness.run();
    // The bytes as stored, and the same numbers read as UINT.
    assert_eq!(harness.get_all_by_label("[0, 128, 255, 64]").count(), 2);
    harness.get_by_label("[0, -128, -1, 64]");
    harness.get_by_label("[0.0000, -1.0000, -0.0079, 0.5039]");
    harness.get_by_label_contains("R32_UINT 1090486272");
}

/// Every lesson's words draw with the fonts the site ships (egui's: a
/// missing glyph fails the harness), and every lesson's panel has its
/// widgets named for screen readers.
#[test]
fn every_lesson_draws_with_the_shipped_fonts() {
    use texel_app::panels::lecture::LecturePanel;
    let text = texel_app::lecture_text();
    for index in 0..texel_topics::lessons().len() {
        let mut harness = Harness::new_ui_state(
            move |ui, panel: &mut LecturePanel| {
                egui::ScrollArea::vertical().show(ui, |ui| panel.ui(ui, text, Some(index)));
            },
            LecturePanel::new(),
        );
        harness.run();
    }
}

#[test]
fn texture_coordinate_panel_shows_the_probes_numbers() {
    use texel_topics::ch09::texture_coordinates::TextureCoordinatesState;
    let mut state = TextureCoordinatesState::default();
    // The middle of the top edge, between p0 (w 1, uv (0, 0)) and p1 (w 3, uv (1, 0)).
    let [p0, p1] = [state.vertices[0].position, state.vertices[1].position];
    state.point = [(p0[0] + p1[0]) / 2.0, (p0[1] + p1[1]) / 2.0];
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut TextureCoordinatesState| texel_topics::ch09::texture_coordinates::panel::ui(ui, state),
        state,
    );
    harness.run();
    harness.get_by_label("0.500, 0.500, 0.000");
    harness.get_by_label("0.750, 0.250, 0.000");
    harness.get_by_label("0.2500, 0.0000");
    harness.get_by_label_contains("-> texel (16, 0)");
    harness.get_by_label(texel_app::lecture_text().texcoord_perspective).click();
    harness.run();
    assert!(!harness.state().perspective);
    harness.get_by_label("0.5000, 0.0000");
}

#[test]
fn normal_compression_round_trips_an_edited_normal() {
    let text = texel_app::lecture_text();
    let mut harness = Harness::new_ui_state(
        move |ui, normal: &mut [f32; 3]| panels::normal_lesson::compression_ui(ui, text, normal),
        [0.0, 0.0, 1.0],
    );
    harness.run();
    // (0, 0, 1): 127.5 rounds to 128 for x and y, 255 for z.
    harness.get_by_label("(127.50, 127.50, 255.00) -> (128, 128, 255)");
    harness.get_by_label_contains("(0.0039, 0.0039, 1.0000)");
}

/// The tangent-to-world example: the decoded texel, and the transpose of
/// TBN taking the world-space normal back to it, for any turn of the wall.
#[test]
fn tbn_example_takes_the_texel_to_world_space_and_back() {
    use texel_app::panels::normal_lesson::{TbnInput, tbn_ui};
    let text = texel_app::lecture_text();
    let mut harness = Harness::new_ui_state(
        move |ui, input: &mut TbnInput| tbn_ui(ui, text, input),
        TbnInput { yaw_degrees: 0.0, stored: [128, 128, 255] },
    );
    harness.run();
    // Unturned: TangentW = T = +x, B = cross(N, T) = -y, N = -z.
    assert_eq!(harness.query_all_by_label("(1.0000, 0.0000, 0.0000)").count(), 2);
    harness.get_by_label("(0.0000, -1.0000, 0.0000)");
    // normalT and mul(TBN, bumpedNormalW) are the same row.
    assert_eq!(harness.query_all_by_label("(0.0039, 0.0039, 1.0000)").count(), 2);
    *harness.state_mut() = TbnInput { yaw_degrees: 30.0, stored: [200, 128, 220] };
    harness.run();
    assert_eq!(harness.query_all_by_label("(0.5686, 0.0039, 0.7255)").count(), 2);
}
