//! The run-time checks against the code panel's earlier listings: each
//! defect those listings had, written here as they showed it, must be found
//! (a check that passes these would let the defect back in).

use super::run_checks::problems;
use texel_core::lecture::code_path::{CodeFacts, Demo, Language, Listing, Placement, SrvDimension, TextureFacts};

fn texture(name: &str, dimension: SrvDimension) -> TextureFacts {
    TextureFacts {
        name: name.to_owned(),
        dxgi_format: "R8G8B8A8_UNORM".to_owned(),
        wgpu_format: "Rgba8Unorm".to_owned(),
        width: 256,
        height: 256,
        mip_levels: 9,
        heap_index: 0,
        heap_size: 1,
        dimension,
        shown_layer: 0,
        view: Default::default(),
    }
}

fn facts(demo: Demo, t: TextureFacts) -> CodeFacts {
    CodeFacts { demo, texture: t, materials: Vec::new(), normal_map: None, first_pass: None }
}

fn cpp(demo: Demo, parts: &[(Placement, &str)]) -> Listing {
    parts.iter().fold(Listing::new(Language::Cpp, demo), |l, (p, code)| l.part(*p, *code))
}

fn found(problems: &[String], words: &str) -> bool {
    problems.iter().any(|p| p.contains(words))
}

fn assert_found(problems: &[String], words: &str) {
    assert!(found(problems, words), "no problem says {words:?}; found:\n{}", problems.join("\n"));
}

const CRATE: &str = "CrateApp";

/// Render to texture as it was: made in OnResize, its RTV and DSV one past the book's heaps.
const OFFSCREEN_IN_ON_RESIZE: &str = "D3D12_RESOURCE_DESC texDesc = {};
ThrowIfFailed(md3dDevice->CreateCommittedResource(&defaultHeap, D3D12_HEAP_FLAG_NONE, &texDesc,
    D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE, &optClear, IID_PPV_ARGS(&mOffscreen)));
CD3DX12_CPU_DESCRIPTOR_HANDLE offscreenRtv(mRtvHeap->GetCPUDescriptorHandleForHeapStart(),
    SwapChainBufferCount, mRtvDescriptorSize);
md3dDevice->CreateRenderTargetView(mOffscreen.Get(), nullptr, offscreenRtv);
CD3DX12_CPU_DESCRIPTOR_HANDLE offscreenSrv(mSrvDescriptorHeap->GetCPUDescriptorHandleForHeapStart(),
    1, mCbvSrvDescriptorSize);
md3dDevice->CreateShaderResourceView(mOffscreen.Get(), &srvDesc, offscreenSrv);
mOffscreenDsv = CD3DX12_CPU_DESCRIPTOR_HANDLE(mDsvHeap->GetCPUDescriptorHandleForHeapStart(), 1, mDsvDescriptorSize);
md3dDevice->CreateDepthStencilView(mOffscreenDepth.Get(), nullptr, mOffscreenDsv);
";

const MEMBERS: &str =
    "Microsoft::WRL::ComPtr<ID3D12Resource> mOffscreen;\nCD3DX12_CPU_DESCRIPTOR_HANDLE mOffscreenDsv;\n";

/// The earlier render-to-texture lines, in `function` of the Crate, and what the Crate's checks find in them.
fn offscreen_in(function: &'static str) -> Vec<String> {
    let program = cpp(
        Demo::Crate,
        &[
            (Placement::Member { class: CRATE }, MEMBERS),
            (Placement::In { class: CRATE, function }, OFFSCREEN_IN_ON_RESIZE),
        ],
    );
    let facts = facts(Demo::Crate, texture("wood_crate", SrvDimension::Texture2D));
    problems(Demo::Crate, &facts, &program, &[], &[], None, &[])
}

#[test]
fn render_to_texture_in_on_resize_is_used_before_the_heap_exists() {
    let found = offscreen_in("OnResize");
    assert_found(&found, "OnResize uses mSrvDescriptorHeap before the book's start-up makes it");
    assert_found(&found, "OnResize uses mCbvSrvDescriptorSize before");
}

#[test]
fn an_rtv_and_a_dsv_past_the_books_heaps_are_found() {
    let found = offscreen_in("BuildDescriptorHeaps");
    assert_found(&found, "an RTV is written at slot 2 of mRtvHeap, which holds 2 descriptors");
    assert_found(&found, "a DSV is written at slot 1 of mDsvHeap, which holds 1 descriptors");
    assert_found(&found, "an SRV is written at slot 1 of mSrvDescriptorHeap, which holds 1 descriptors");
}

fn load(key: &str, file: &str) -> String {
    format!(
        "void CrateApp::LoadTextures()\n{{\n    auto {key} = std::make_unique<Texture>();\n    {key}->Name = \"{key}\";\n    {key}->Filename = L\"../../Textures/{file}.dds\";\n}}\n"
    )
}

fn command(text: &str) -> Listing {
    Listing::new(Language::Command, Demo::Crate).part(Placement::File, text)
}

#[test]
fn texconv_writes_the_inputs_name_into_its_folder() {
    let cube = texture("sky", SrvDimension::TextureCube);
    let program = Listing::new(Language::Cpp, Demo::Crate).part(Placement::File, load("skyTex", "sky"));
    let texconv = command(
        "texassemble cube -o sky_rgba.dds posx.png negx.png posy.png negy.png posz.png negz.png\n\
         texconv -f R8G8B8A8_UNORM -m 0 -o Textures sky_rgba.dds\n",
    );
    let found = problems(Demo::Crate, &facts(Demo::Crate, cube), &program, &[], &[], Some(&texconv), &[]);
    assert_found(
        &found,
        "LoadTextures loads sky.dds (skyTex), which the book does not ship and the texconv step does not write",
    );
    assert_found(&found, "the texconv step writes Textures\\sky_rgba.dds, which LoadTextures never loads");
}

#[test]
fn an_array_assembled_from_four_of_its_six_images_is_found() {
    let array = texture("layers", SrvDimension::Texture2DArray { array_size: 6 });
    let program = Listing::new(Language::Cpp, Demo::Crate).part(Placement::File, load("layersTex", "layers"));
    let texconv = command(
        "texassemble array -o layers.dds layer0.png layer1.png layer2.png layer3.png\n\
         texconv -f R8G8B8A8_UNORM -m 0 -o Textures layers.dds\n",
    );
    let found = problems(Demo::Crate, &facts(Demo::Crate, array), &program, &[], &[], Some(&texconv), &[]);
    assert_found(
        &found,
        "layers.dds is assembled as a array of 4 images; its SRV (Texture2DArray { array_size: 6 }) needs a array of 6",
    );
    let volume = texture("slices", SrvDimension::Texture3D { depth: 8 });
    let program = Listing::new(Language::Cpp, Demo::Crate).part(Placement::File, load("slicesTex", "slices"));
    let texconv = command(
        "texassemble volume -o slices.dds slice0.png slice1.png slice2.png slice3.png\n\
         texconv -f R8G8B8A8_UNORM -m 0 -o Textures slices.dds\n",
    );
    let found = problems(Demo::Crate, &facts(Demo::Crate, volume), &program, &[], &[], Some(&texconv), &[]);
    assert_found(&found, "slices.dds is assembled as a volume of 4 images");
}

fn hlsl(demo: Demo, placement: Placement, code: &str) -> Listing {
    Listing::new(Language::Hlsl, demo).part(placement, code)
}

fn nm_facts() -> CodeFacts {
    facts(Demo::NormalMap, texture("bricks", SrvDimension::Texture2D))
}

#[test]
fn the_normal_map_shader_may_not_declare_common_hlsl_again() {
    let shader = hlsl(
        Demo::NormalMap,
        Placement::File,
        "struct MaterialData\n{\n    float4 DiffuseAlbedo;\n};\n\nTextureCube gCubeMap : register(t0);\nTexture2D gTextureMaps[6] : register(t1);\nSamplerState gsamAnisotropicWrap : register(s4);\n",
    );
    let program = Listing::new(Language::Cpp, Demo::NormalMap);
    let found = problems(Demo::NormalMap, &nm_facts(), &program, &[], &[&shader], None, &[]);
    assert_found(&found, "an HLSL part does not say which of the book's shader files it goes in");
    assert_found(&found, "MaterialData is the book's Common.hlsl item; the listing puts it in Default.hlsl");
    assert_found(&found, "gCubeMap is the book's Common.hlsl item");
}

#[test]
fn one_size_of_gtexturemaps_everywhere() {
    let program = Listing::new(Language::Cpp, Demo::NormalMap).part(
        Placement::File,
        "void NormalMapApp::BuildRootSignature()\n{\n    CD3DX12_DESCRIPTOR_RANGE texTable1;\n    texTable1.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 6, 1, 0);\n}\n",
    );
    let step = hlsl(
        Demo::NormalMap,
        Placement::ShaderFile { file: "Common.hlsl" },
        "Texture2D gTextureMaps[6] : register(t1);\n",
    );
    let panel = hlsl(
        Demo::NormalMap,
        Placement::ShaderFile { file: "Common.hlsl" },
        "Texture2D gTextureMaps[10] : register(t1);\n",
    );
    let found = problems(Demo::NormalMap, &nm_facts(), &program, &[], &[&step, &panel], None, &[]);
    assert_found(&found, "gTextureMaps[10] is declared, but the root signature's table binds 6 descriptors");
}

#[test]
fn the_materials_as_they_were_overrun_the_material_buffer() {
    let program = cpp(
        Demo::NormalMap,
        &[(
            Placement::In { class: "NormalMapApp", function: "BuildMaterials" },
            "auto bricks0 = std::make_unique<Material>();\nbricks0->Name = \"bricks0\";\nbricks0->MatCBIndex = 0;\nbricks0->DiffuseSrvHeapIndex = 0;\nbricks0->NormalSrvHeapIndex = 1;\n\
             auto tile0 = std::make_unique<Material>();\ntile0->MatCBIndex = 1;\ntile0->DiffuseSrvHeapIndex = 2;\ntile0->NormalSrvHeapIndex = 3;\n\
             auto mirror0 = std::make_unique<Material>();\nmirror0->MatCBIndex = 2;\nmirror0->DiffuseSrvHeapIndex = 4;\nmirror0->NormalSrvHeapIndex = 5;\n",
        )],
    );
    let found = problems(Demo::NormalMap, &nm_facts(), &program, &[], &[], None, &[]);
    assert_found(&found, "sky's MatCBIndex 4 is outside the material buffer of mMaterials.size() = 4");
    // A material the render items use must still be there.
    let program = cpp(
        Demo::NormalMap,
        &[(Placement::In { class: "NormalMapApp", function: "BuildMaterials" }, "sky0->MatCBIndex = 1;\n")],
    );
    assert_found(&problems(Demo::NormalMap, &nm_facts(), &program, &[], &[], None, &[]), "sky0, which is no material");
}

#[test]
fn update_object_cbs_without_the_material_index_is_found() {
    let update = cpp(
        Demo::NormalMap,
        &[(
            Placement::In { class: "NormalMapApp", function: "UpdateObjectCBs" },
            "ObjectConstants objConstants;\nXMStoreFloat4x4(&objConstants.World, XMMatrixTranspose(world));\nXMStoreFloat4x4(&objConstants.TexTransform, XMMatrixTranspose(texTransform));\ncurrObjectCB->CopyData(e->ObjCBIndex, objConstants);\n",
        )],
    );
    let program = Listing::new(Language::Cpp, Demo::NormalMap);
    let found = problems(Demo::NormalMap, &nm_facts(), &program, &[], &[], None, &[&update]);
    assert_found(&found, "UpdateObjectCBs fills ObjectConstants without MaterialIndex");
}

#[test]
fn the_crates_default_hlsl_has_one_sampler() {
    let shader = hlsl(
        Demo::Crate,
        Placement::ShaderFile { file: "Default.hlsl" },
        "Texture2D gDiffuseMap : register(t0);\n// The book's Default.hlsl declares all six static samplers (s0-s5); the one on screen:\nSamplerState gsamPointWrap : register(s0);\n",
    );
    let program = Listing::new(Language::Cpp, Demo::Crate);
    let found = problems(
        Demo::Crate,
        &facts(Demo::Crate, texture("wood_crate", SrvDimension::Texture2D)),
        &program,
        &[],
        &[&shader],
        None,
        &[],
    );
    assert_found(&found, "a comment says Default.hlsl declares all six static samplers; the book's Crate declares 1");
    assert_found(&found, "gsamPointWrap takes s0 (space0), which is the book's gsamLinear in Default.hlsl");
}

#[test]
fn chapter_9s_diffuse_map_is_not_the_normal_map_demos_t0() {
    let tab = hlsl(
        Demo::NormalMap,
        Placement::ShaderFile { file: "Default.hlsl" },
        "Texture2D gDiffuseMap : register(t0);\nSamplerState gsamAnisotropicWrap : register(s4);\n",
    );
    let program = Listing::new(Language::Cpp, Demo::NormalMap);
    let found = problems(Demo::NormalMap, &nm_facts(), &program, &[], &[&tab], None, &[]);
    assert_found(&found, "gDiffuseMap takes t0 (space0), which is the book's gCubeMap in Common.hlsl");
    assert_found(&found, "gsamAnisotropicWrap is the book's Common.hlsl item");
}

#[test]
fn a_literal_rgba8_view_of_the_books_bc3_crate_is_found() {
    let srv = cpp(
        Demo::Crate,
        &[(
            Placement::File,
            "void CrateApp::BuildDescriptorHeaps()\n{\n    auto woodCrateTex = mTextures[\"woodCrateTex\"]->Resource;\n    srvDesc.Format = DXGI_FORMAT_R8G8B8A8_UNORM; // woodCrateTex->GetDesc().Format\n    srvDesc.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;\n    srvDesc.Texture2D.MostDetailedMip = 0;\n    srvDesc.Texture2D.MipLevels = 9;\n    md3dDevice->CreateShaderResourceView(woodCrateTex.Get(), &srvDesc, hDescriptor);\n}\n",
        )],
    );
    let t = texture("wood_crate", SrvDimension::Texture2D);
    let found = problems(Demo::Crate, &facts(Demo::Crate, t), &srv, &[&srv], &[], None, &[]);
    assert_found(
        &found,
        "the SRV step alone: the SRV of woodCrateTex is R8G8B8A8_UNORM, but WoodCrate01.dds is BC3_UNORM",
    );
    assert_found(&found, "names 9 mip levels, but the book's WoodCrate01.dds has its own count");
}

#[test]
fn a_view_into_a_heap_of_another_kind_is_found() {
    let program = cpp(
        Demo::Crate,
        &[(
            Placement::In { class: CRATE, function: "BuildDescriptorHeaps" },
            "CD3DX12_CPU_DESCRIPTOR_HANDLE wrong(mSrvDescriptorHeap->GetCPUDescriptorHandleForHeapStart());\nmd3dDevice->CreateRenderTargetView(mOffscreen.Get(), nullptr, wrong);\n",
        )],
    );
    let found = problems(
        Demo::Crate,
        &facts(Demo::Crate, texture("wood_crate", SrvDimension::Texture2D)),
        &program,
        &[],
        &[],
        None,
        &[],
    );
    assert_found(&found, "BuildDescriptorHeaps writes an RTV into mSrvDescriptorHeap");
}
