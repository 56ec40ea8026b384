//! The code path's text, checked without a compiler (the compile checks are
//! texel-app's `tests/d3d12_code.rs`): each defect the issue listed has a test.

use super::*;
use crate::d3d12_sampler::{AddressMode, ComparisonFunc, Filter, StaticSamplerPreset};
use crate::sampler_plan::{BackendSupport, PlanOptions, plan};
use crate::words::code_text::EN;
use crate::words::code_text_ko::KO;

const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };

pub(super) fn texture(name: &str, dimension: SrvDimension) -> TextureFacts {
    TextureFacts {
        name: name.into(),
        dxgi_format: "BC1_UNORM".into(),
        wgpu_format: "Bc1RgbaUnorm".into(),
        width: 512,
        height: 512,
        mip_levels: 10,
        heap_index: 0,
        heap_size: 1,
        dimension,
        shown_layer: 0,
        view: Default::default(),
    }
}

fn crate_facts() -> CodeFacts {
    CodeFacts {
        materials: vec!["woodCrate".into()],
        ..CodeFacts::crate_demo(texture("wood_crate.dds", SrvDimension::Texture2D))
    }
}

fn normal_map_facts() -> CodeFacts {
    let map = |name: &str, slot: u32| TextureFacts {
        heap_index: slot,
        heap_size: 7,
        ..texture(name, SrvDimension::Texture2D)
    };
    let textures =
        vec![map("bricksDiffuseMap", 0), map("bricksNormalMap", 1), map("tileDiffuseMap", 2), map("tileNormalMap", 3)];
    let sky = TextureFacts { heap_index: 4, ..texture("skyCubeMap", SrvDimension::TextureCube) };
    CodeFacts {
        demo: Demo::NormalMap,
        texture: textures[0].clone(),
        materials: vec!["bricks0".into(), "tile0".into()],
        normal_map: Some(NormalMapFacts {
            textures,
            sky,
            materials: vec![
                NormalMapMaterial { name: "bricks0".into(), diffuse: 0, normal: 1 },
                NormalMapMaterial { name: "tile0".into(), diffuse: 2, normal: 3 },
            ],
            shown: 0,
            shader: NormalMapShader::default(),
        }),
        first_pass: None,
    }
}

fn steps(facts: &CodeFacts, sampler: &SamplerDesc) -> Vec<CodeStep> {
    code_path(facts, sampler, &plan(sampler, WEB, PlanOptions::default()), Some(ColourSpace::Book), &EN)
}

fn step(steps: &[CodeStep], id: &str) -> String {
    steps.iter().find(|s| s.id == id).map(|s| s.d3d12.text()).unwrap_or_else(|| panic!("no step {id}"))
}

fn assert_checks(facts: &CodeFacts, sampler: &SamplerDesc) -> Vec<CodeStep> {
    let steps = steps(facts, sampler);
    let problems = check::check(&steps, facts, sampler);
    assert!(problems.is_empty(), "{problems:#?}\n{}", as_text(&steps));
    steps
}

fn samplers() -> Vec<SamplerDesc> {
    let mut all: Vec<SamplerDesc> = StaticSamplerPreset::all().iter().map(|p| p.desc).collect();
    all.push(SamplerDesc { filter: Filter::MinLinearMagMipPoint, ..SamplerDesc::default() });
    all.push(SamplerDesc {
        address_u: AddressMode::Border,
        border_color: [0.0, 0.0, 0.0, 1.0],
        ..SamplerDesc::default()
    });
    all.push(SamplerDesc {
        address_v: AddressMode::Border,
        border_color: [0.25, 0.5, 0.75, 1.0],
        ..SamplerDesc::default()
    });
    all.push(SamplerDesc {
        filter: Filter::ComparisonMinMagMipLinear,
        comparison_func: ComparisonFunc::Less,
        ..SamplerDesc::default()
    });
    all.push(SamplerDesc { mip_lod_bias: 20.0, min_lod: 3.0, max_lod: 1.0, ..SamplerDesc::default() });
    all
}

#[test]
fn every_sampler_in_every_layout_passes_the_checks() {
    for sampler in samplers() {
        assert_checks(&crate_facts(), &sampler);
        assert_checks(&normal_map_facts(), &sampler);
    }
}

#[test]
fn defect_1_the_shader_declares_the_diffuse_map_once() {
    let steps = assert_checks(&crate_facts(), &StaticSamplerPreset::all()[0].desc);
    assert_eq!(step(&steps, "shader").matches("gDiffuseMap : register(t0)").count(), 1);
}

#[test]
fn defect_2_a_heap_sampler_gets_s6_a_table_and_both_heaps() {
    let sampler =
        SamplerDesc { address_u: AddressMode::Border, border_color: [0.25, 0.5, 0.75, 1.0], ..SamplerDesc::default() };
    let steps = assert_checks(&crate_facts(), &sampler);
    assert!(step(&steps, "shader").contains("SamplerState gsamCustom : register(s6);"));
    let root = step(&steps, "root-signature");
    assert!(root.contains("samplerTable.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SAMPLER, 1, 6);"), "{root}");
    assert!(root.contains("CD3DX12_ROOT_PARAMETER slotRootParameter[5];"));
    assert!(root.contains("CD3DX12_ROOT_SIGNATURE_DESC rootSigDesc(5, slotRootParameter,"));
    let draw = step(&steps, "draw");
    assert!(
        draw.contains("{ mSrvDescriptorHeap.Get(), mSamplerHeap.Get() /* the member the SRV step adds */ }"),
        "{draw}"
    );
    assert!(draw.contains("SetGraphicsRootDescriptorTable(4, mSamplerHeap->GetGPUDescriptorHandleForHeapStart())"));
    // The check catches the old text: a custom sampler at s0 and no table.
    let mut broken = steps.clone();
    for s in &mut broken {
        for part in &mut s.d3d12.parts {
            part.code =
                part.code.replace("register(s6)", "register(s0)").replace("SetGraphicsRootDescriptorTable(4,", "// (");
        }
    }
    let problems = check::check(&broken, &crate_facts(), &sampler);
    assert!(problems.iter().any(|p| p.contains("gsamCustom at s0")), "{problems:?}");
    assert!(problems.iter().any(|p| p.contains("never binds")), "{problems:?}");
}

#[test]
fn defect_3_the_lessons_linear_sampler_is_s2() {
    let unticked = SamplerDesc { filter: Filter::MinMagMipLinear, ..StaticSamplerPreset::all()[4].desc };
    let steps = assert_checks(&crate_facts(), &unticked);
    assert!(step(&steps, "shader").contains("SamplerState gsamLinearWrap : register(s2);"));
    assert!(
        step(&steps, "root-signature")
            .contains("D3D12_TEXTURE_ADDRESS_MODE_WRAP); // addressW <- the sampler on screen")
    );
}

#[test]
fn defect_4_a_sampler_that_is_none_of_the_six_is_a_seventh_static_sampler() {
    let sampler = SamplerDesc { filter: Filter::MinMagLinearMipPoint, mip_lod_bias: -1.0, ..SamplerDesc::default() };
    let steps = assert_checks(&crate_facts(), &sampler);
    let root = step(&steps, "root-signature");
    assert!(root.contains("const CD3DX12_STATIC_SAMPLER_DESC custom(\n        6,"), "{root}");
    assert!(!root.contains("needs a sampler heap") && !root.contains("mSamplerHeap"));
    assert!(!step(&steps, "srv").contains("CreateSampler"));
    assert!(sampler::binding_note(&sampler, &EN).contains("seventh static sampler"));
    assert!(sampler::binding_note(&sampler, &KO).contains("일곱 번째"));
}

#[test]
fn defect_5_the_srv_fits_the_texture() {
    for dimension in [
        SrvDimension::Texture2DArray { array_size: 4 },
        SrvDimension::TextureCube,
        SrvDimension::TextureCubeArray { cubes: 2 },
        SrvDimension::Texture3D { depth: 8 },
        SrvDimension::Texture1D,
    ] {
        let facts = CodeFacts::crate_demo(texture("sample.dds", dimension));
        let steps = assert_checks(&facts, &StaticSamplerPreset::all()[2].desc);
        assert!(step(&steps, "srv").contains(dimension.d3d12_name()));
        assert!(step(&steps, "shader").contains(&format!("{}    gDiffuseMap", dimension.hlsl_type())));
    }
    let array = step(
        &steps(
            &CodeFacts::crate_demo(texture("a.dds", SrvDimension::Texture2DArray { array_size: 4 })),
            &SamplerDesc::default(),
        ),
        "srv",
    );
    assert!(
        array.contains("srvDesc.Texture2DArray.ArraySize = aTex->GetDesc().DepthOrArraySize; // here 4")
            && array.contains("FirstArraySlice = 0;"),
        "{array}"
    );
    let legacy = CodeFacts::crate_demo(TextureFacts {
        dxgi_format: "A8L8 (legacy)".into(),
        ..texture("lum.dds", SrvDimension::Texture2D)
    });
    let all = as_text(&steps(&legacy, &SamplerDesc::default()));
    assert!(!all.contains("DXGI_FORMAT_A8L8"), "{all}");
    assert!(all.contains("DXGI_FORMAT_R8G8_UNORM") && all.contains("D3DFMT_A8L8"));
}

#[test]
fn defect_6_the_normal_map_scene_has_the_books_layout() {
    let steps = assert_checks(&normal_map_facts(), &StaticSamplerPreset::all()[4].desc);
    let shader = step(&steps, "shader");
    // Common.hlsl keeps gCubeMap (t0) and gTextureMaps[10]: the listing declares neither again.
    assert!(!shader.contains("gCubeMap : register(") && !shader.contains(" : register(t1)"), "{shader}");
    assert!(shader.contains("In Shaders/Common.hlsl") && shader.contains("In Shaders/Default.hlsl"));
    assert!(step(&steps, "root-signature").contains("texTable1.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 10, 1, 0);"));
    let normalize = shader.find("pin.NormalW = normalize(pin.NormalW);").expect("normalize");
    assert!(normalize < shader.find("NormalSampleToWorldSpace(normalMapSample.rgb, pin.NormalW").expect("call"));
    assert!(step(&steps, "root-signature").contains("CD3DX12_ROOT_PARAMETER slotRootParameter[5];"));
    assert!(step(&steps, "materials").contains("bricks0->NormalSrvHeapIndex = 1;"));
    let two = NormalMapShader { two_channel: true, flip_green: true, ..NormalMapShader::default() };
    let text = normal_map::shader_listing(&SamplerDesc::default(), &two).text();
    assert!(text.contains("sqrt(saturate(1.0f - dot(xy, xy)))") && text.contains("normalT.y = -normalT.y;"));
}

#[test]
fn defect_8_comparison_filters_compare() {
    let sampler = SamplerDesc {
        filter: Filter::ComparisonAnisotropic,
        comparison_func: ComparisonFunc::Greater,
        ..SamplerDesc::default()
    };
    let steps = assert_checks(&crate_facts(), &sampler);
    let shader = step(&steps, "shader");
    assert!(shader.contains("SamplerComparisonState gsamCustom : register(s6);"), "{shader}");
    assert!(shader.contains(".SampleCmp(gsamCustom, pin.TexC, reference)"));
    assert!(step(&steps, "root-signature").contains("D3D12_COMPARISON_FUNC_GREATER, // comparisonFunc\n"));
}

#[test]
fn defect_9_out_of_range_values_are_clamped_or_marked() {
    let sampler = SamplerDesc {
        filter: Filter::Anisotropic,
        max_anisotropy: 40,
        mip_lod_bias: -30.0,
        min_lod: 4.0,
        max_lod: 2.0,
        ..SamplerDesc::default()
    };
    let root = step(&assert_checks(&crate_facts(), &sampler), "root-signature");
    assert!(root.contains("-16.0f, // mipLODBias") && root.contains("16, // maxAnisotropy"), "{root}");
    assert!(root.contains("MinLOD 4 > MaxLOD 2"));
    let border =
        SamplerDesc { address_u: AddressMode::Border, border_color: [2.0, 0.5, 0.5, 1.0], ..SamplerDesc::default() };
    let heap = step(&assert_checks(&crate_facts(), &border), "srv");
    assert!(
        heap.contains("samplerDesc.BorderColor[0] = 1.0f;") && heap.contains("BorderColor[0] = 2 is outside [0, 1]")
    );
}

#[test]
fn defect_10_the_words_beside_the_code() {
    let steps = steps(&crate_facts(), &SamplerDesc::default());
    let root = step(&steps, "root-signature");
    assert!(
        root.contains("D3D12_MAX_LIVE_STATIC_SAMPLERS (2032)") && root.contains("across all its live root signatures")
    );
    assert!(root.contains("OPAQUE_BLACK_UINT / OPAQUE_WHITE_UINT"));
    let texconv = step(&steps, "texconv");
    assert!(!texconv.contains("-srgb"), "a UNORM file is made without -srgb: {texconv}");
    for flag in texconv.lines().next().unwrap_or("").split_whitespace().filter(|w| w.starts_with('-')) {
        assert!(texconv.lines().skip(1).any(|l| l.contains(&format!("{flag} "))), "{flag} is not explained: {texconv}");
    }
    let srgb = CodeFacts::crate_demo(TextureFacts {
        dxgi_format: "BC1_UNORM_SRGB".into(),
        ..texture("w.dds", SrvDimension::Texture2D)
    });
    assert!(step(&self::steps(&srgb, &SamplerDesc::default()), "texconv").contains("rem -srgb:"));
    let (cpp, hlsl) = normal_map::input_layout();
    assert!(cpp.text().contains("TangentU") && hlsl.text().contains("float3 TangentU : TANGENT;"));
    assert!(!cpp.text().contains("TangentL") && !hlsl.text().contains("TangentL"));
    assert!(hlsl.text().contains("In Shaders/Default.hlsl"));
}

#[test]
fn defect_11_titles_come_from_the_catalogue() {
    let en = steps(&crate_facts(), &SamplerDesc::default());
    let ko = code_path(
        &crate_facts(),
        &SamplerDesc::default(),
        &plan(&SamplerDesc::default(), WEB, PlanOptions::default()),
        Some(ColourSpace::Book),
        &KO,
    );
    assert_eq!(en.len(), ko.len());
    for (en, ko) in en.iter().zip(&ko) {
        assert_eq!(en.d3d12, ko.d3d12, "the code is the same in both languages");
        assert_ne!(en.title, ko.title);
    }
    assert_eq!(ko[0].title, KO.load);
}

/// The SRV's mip fields are the view's, in C++ and in wgpu; the book's view keeps the book's lines.
#[test]
fn the_srv_desc_shows_the_views_range_and_clamp() {
    let whole = steps(&crate_facts(), &SamplerDesc::default());
    let srv = step(&whole, "srv");
    assert!(srv.contains("MostDetailedMip = 0;") && srv.contains("ResourceMinLODClamp = 0.0f;"), "{srv}");
    let view = crate::srv_view::SrvView { most_detailed_mip: 2, mip_levels: 3, resource_min_lod_clamp: 2.5 };
    let facts = CodeFacts {
        texture: TextureFacts { view, ..texture("wood_crate.dds", SrvDimension::Texture2D) },
        ..crate_facts()
    };
    let steps = steps(&facts, &SamplerDesc::default());
    let srv = step(&steps, "srv");
    assert!(srv.contains("MostDetailedMip = 2;"), "{srv}");
    assert!(srv.contains("MipLevels = 3; // levels 2 to 4 of the 10 the resource has"), "{srv}");
    assert!(srv.contains("ResourceMinLODClamp = 2.5f;"), "{srv}");
    let load = steps.iter().find(|s| s.id == "load").map(|s| s.wgpu.clone()).unwrap_or_default();
    assert!(load.contains("base_mip_level: 2,") && load.contains("mip_level_count: Some(3),"), "{load}");
    assert!(load.contains("lod_min_clamp is raised to 0.5"), "{load}");
}

/// AddressW does not count for a 2D texture: CLAMP on u and v is pointClamp
/// (s1) whatever w says, and a border on w alone needs no sampler heap; a
/// volume's w counts.
#[test]
fn address_w_counts_only_where_the_texture_has_a_w() {
    use crate::d3d12_sampler::SamplerBinding;
    let clamp_uv = SamplerDesc {
        address_u: AddressMode::Clamp,
        address_v: AddressMode::Clamp,
        ..StaticSamplerPreset::all()[0].desc
    };
    assert_eq!(
        sampler::seen_by(&clamp_uv, SrvDimension::Texture2D).binding(),
        SamplerBinding::Book(StaticSamplerPreset::all()[1])
    );
    assert!(matches!(
        sampler::seen_by(&clamp_uv, SrvDimension::Texture3D { depth: 4 }).binding(),
        SamplerBinding::SeventhStatic { .. }
    ));
    let w_border =
        SamplerDesc { address_w: AddressMode::Border, border_color: [0.25, 0.5, 0.75, 1.0], ..SamplerDesc::default() };
    assert_eq!(w_border.binding(), SamplerBinding::Heap);
    assert_ne!(sampler::seen_by(&w_border, SrvDimension::Texture2D).binding(), SamplerBinding::Heap);
    assert_eq!(sampler::seen_by(&w_border, SrvDimension::Texture3D { depth: 4 }).binding(), SamplerBinding::Heap);
    let seen = sampler::seen_by(&clamp_uv, SrvDimension::Texture2D);
    let note = sampler::w_note(&clamp_uv, &seen, &EN).expect("a note");
    assert!(
        note.contains("D3D12_TEXTURE_ADDRESS_MODE_WRAP") && note.contains("D3D12_TEXTURE_ADDRESS_MODE_CLAMP"),
        "{note}"
    );
    assert!(sampler::w_note(&clamp_uv, &clamp_uv, &KO).is_none());
}

/// The Korean notes beside the code are Korean; the wgpu of an _SRGB view
/// says so; a cube map's WGSL samples a texture_cube and its encode line
/// makes a cube.
#[test]
fn the_notes_and_the_wgpu_say_what_is_shown() {
    let wild = SamplerDesc {
        filter: Filter::Anisotropic,
        max_anisotropy: 40,
        mip_lod_bias: -30.0,
        min_lod: 5.0,
        max_lod: 1.0,
        ..SamplerDesc::default()
    };
    let notes = sampler::range_notes(&wild, &KO);
    assert_eq!(notes.len(), 3, "{notes:?}");
    for note in &notes {
        for english in ["is outside", "debug layer", "written as", "the clamp"] {
            assert!(!note.contains(english), "a Korean note in English: {note}");
        }
    }
    assert!(sampler::range_notes(&wild, &EN).iter().any(|n| n.contains("MinLOD win")));
    let srgb = TextureFacts { wgpu_format: "Rgba8UnormSrgb".into(), ..texture("rendered", SrvDimension::Texture2D) };
    let wgpu = render_target::wgpu(&srgb);
    assert!(wgpu.contains("Rgba8UnormSrgb), // _SRGB") && !wgpu.contains("UNORM SRV"), "{wgpu}");
    let cube = CodeFacts::crate_demo(texture("sky.dds", SrvDimension::TextureCube));
    let steps = steps(&cube, &SamplerDesc::default());
    let shader = steps.iter().find(|s| s.id == "shader").map(|s| s.wgpu.clone()).unwrap_or_default();
    assert!(shader.contains("texture_cube<f32>") && shader.contains("normalize(pin.normal)"), "{shader}");
    let texconv = steps.iter().find(|s| s.id == "texconv").map(|s| s.wgpu.clone()).unwrap_or_default();
    assert!(texconv.contains("--cube") && texconv.contains("posx.png negx.png"), "{texconv}");
}
