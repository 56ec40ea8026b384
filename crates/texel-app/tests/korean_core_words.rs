//! The words texel-core and texel-render make for the panels (the sampler
//! plan's explanations, the code panel's notes, the inspector's rows, the
//! DDS viewer's descriptions) follow the thread's language, as the app's
//! own words do (egui_kittest, without a GPU). D3D12 identifiers and
//! numbers stay as they are.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use texel_app::i18n::{self, Language};
use texel_app::panels;
use texel_core::d3d12_sampler::{AddressMode, Filter, SamplerDesc, StaticSamplerPreset, Texture2d};
use texel_core::lecture::catalogue::{EN, KO};
use texel_core::sampler_plan::{BackendSupport, PlanOptions, plan};

const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };

/// A harness that draws tofu for Hangul: these tests are about the words;
/// that the shipped Korean font draws them is tests/korean_font.rs's.
fn words_harness<State>(state: State, app: impl FnMut(&mut egui::Ui, &mut State) + 'static) -> Harness<'static, State> {
    Harness::builder().with_size(egui::vec2(800.0, 1400.0)).allow_missing_glyphs().build_ui_state(app, state)
}

#[test]
fn the_sampler_and_code_panels_explain_in_korean() {
    i18n::set_language(Language::Ko);
    let desc = SamplerDesc {
        filter: Filter::MinMagMipLinear,
        address_u: AddressMode::Border,
        mip_lod_bias: 1.0,
        max_anisotropy: 4,
        ..SamplerDesc::default()
    };
    let plan = plan(&desc, WEB, PlanOptions::default());
    let mut harness = words_harness(desc, move |ui, desc: &mut SamplerDesc| {
        panels::sampler::ui(ui, desc, WEB);
        panels::code::ui(ui, desc, &plan);
    });
    harness.run();
    // The anisotropy rule, the emulations in the sampler panel and again as the code panel's notes.
    assert_eq!(harness.query_all_by_label_contains("MaxAnisotropy 4: 아무 효과가 없습니다").count(), 2);
    assert_eq!(
        harness
            .query_all_by_label_contains(
                "AddressU = BORDER, BorderColor [0.0, 0.0, 0.0, 0.0]: 셰이더가 직접 필터링합니다"
            )
            .count(),
        2
    );
    assert_eq!(
        harness.query_all_by_label_contains("MipLODBias = 1: WebGPU 샘플러에는 LOD 바이어스가 없으므로").count(),
        2
    );
    assert!(harness.query_by_label_contains("the shader filters by hand").is_none(), "no English left");
    assert!(harness.query_by_label_contains("has no effect").is_none());
    drop(harness);

    i18n::set_language(Language::En);
    let plan = texel_core::sampler_plan::plan(&desc, WEB, PlanOptions::default());
    let mut harness = words_harness(desc, move |ui, desc: &mut SamplerDesc| panels::code::ui(ui, desc, &plan));
    harness.run();
    harness.get_by_label_contains("AddressU = BORDER, BorderColor [0.0, 0.0, 0.0, 0.0]: the shader filters by hand");
}

fn a_report() -> texel_core::inspect::Report {
    use texel_core::inspect::{Context, PixelData, report};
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
fn the_inspectors_rows_are_korean_and_the_report_keeps_its_names() {
    i18n::set_language(Language::Ko);
    let mut inspector = panels::inspector::Inspector::default();
    let report = a_report();
    inspector.show(Ok(report.clone()));
    let mut harness = words_harness(inspector, |ui, inspector: &mut panels::inspector::Inspector| inspector.ui(ui));
    harness.run();
    for row in ["픽셀:", "물체:", "texC (gTexTransform, gMatTransform 적용 후):", "d(texC)/dx:", "LOD:", "CPU 기준값:"]
    {
        harness.get_by_label(row);
    }
    harness.get_by_label("quad (tiles)");
    harness.get_by_label_contains("uv = (0.40000, 0.00000) 텍셀");
    assert!(harness.query_by_label("CPU reference:").is_none(), "no English row left");
    // The JSON report (window.texelInspection, `texel inspect --json`) has no words to translate.
    let json = serde_json::to_value(&report).expect("JSON");
    assert_eq!((json["object"].as_str(), json["material"].as_str()), (Some("quad"), Some("tiles")));
    assert!(json["reference"]["report"]["taps"].is_array() && json["difference"].is_number());
    assert_eq!(report.rows(), report.rows_in(EN.inspect), "rows() stays English, as the CLI prints it");
    assert_ne!(report.rows_in(KO.inspect), report.rows());
}

#[test]
fn the_dds_viewers_descriptions_follow_the_language() {
    use texel_core::dds::{DdsError, DdsFile, DdsLimits, EncodeFormat, EncodeOptions, encode_dds};
    use texel_render::dds_upload::UploadPath;
    use texel_topics::ch09::dds_viewer::DdsViewState;
    use texel_topics::ch09::dds_viewer::scene::{DdsViewerFacet, DdsViewerOptions, UploadNote};
    let image = texel_core::lab::checker(64, 8).expect("image");
    let options = EncodeOptions { format: EncodeFormat::Bc1, srgb: true, mips: true, ..EncodeOptions::default() };
    let bytes = encode_dds(&[image], &options).expect("encode");
    let info = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parse").info();
    let viewer = DdsViewerOptions {
        facet: DdsViewerFacet {
            state: DdsViewState::default(),
            name: "wood_crate.dds".to_owned(),
            info,
            showing: "mip 0 (64 x 64)".to_owned(),
            error: Some("bad.dds could not be opened: the file is empty".to_owned()),
            upload: "BC1_UNORM_SRGB uploaded natively".to_owned(),
            gpu_format: wgpu::TextureFormat::Bc1RgbaUnormSrgb,
        },
        upload: UploadNote::Path {
            source_format: "BC1_UNORM_SRGB".to_owned(),
            path: UploadPath::NativeBc { format: wgpu::TextureFormat::Bc1RgbaUnormSrgb },
        },
        generated: true,
        trouble: Some(texel_render::RenderError::from(texel_render::error::FileError::NotOpened {
            name: "bad.dds".to_owned(),
            error: DdsError::Empty,
        })),
    };
    let show = |ui: &mut egui::Ui, viewer: &mut DdsViewerOptions| {
        let inbox = texel_app::file_open::Inbox::default();
        let mut path = String::new();
        let mut files = texel_app::file_open::FileOpener { inbox: &inbox, path: &mut path };
        let panel = texel_topics::find("dds-viewer").and_then(|topic| topic.panel()).expect("a panel");
        assert!((panel.show)(ui, viewer, &mut files), "the DDS viewer's panel takes the scene's options");
    };
    i18n::set_language(Language::Ko);
    let mut harness = words_harness(viewer, show);
    harness.run();
    harness.get_by_label("wood_crate.dds (코드로 생성: BC1 sRGB, 64 x 64, 밉 7개)");
    harness.get_by_label("BC1_UNORM_SRGB: 저장된 그대로 업로드합니다");
    harness.get_by_label("표시 중: 밉 0 (64 x 64)");
    harness.get_by_label("DXGI_FORMAT_BC1_UNORM_SRGB");
    harness.get_by_label("bad.dds 파일을 열 수 없습니다: 파일이 비어 있습니다");
    assert!(harness.query_by_label("BC1_UNORM_SRGB uploaded natively").is_none(), "no English left");
    assert!(harness.query_by_label_contains("could not be opened").is_none(), "no English refusal");
    harness.get_by_label("4x").click();
    harness.run();
    assert_eq!(harness.state().facet.state.zoom, 4.0, "the panel edits the scene's view state");
    i18n::set_language(Language::En);
    harness.run();
    harness.get_by_label("wood_crate.dds (generated: BC1 sRGB, 64 x 64, 7 mips)");
    harness.get_by_label("BC1_UNORM_SRGB uploaded natively");
    harness.get_by_label("Showing mip 0 (64 x 64)");
    harness.get_by_label("bad.dds could not be opened: the file is empty");
}
