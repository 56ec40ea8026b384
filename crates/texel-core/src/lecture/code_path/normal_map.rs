//! Chapter 19's NormalMap layout: a `TextureCube gCubeMap` at t0 (root
//! parameter 3), an array of texture maps `gTextureMaps[n]` from t1 (root
//! parameter 4, the whole heap from its start), the materials' data in a
//! structured buffer (t0 in space1, root parameter 2), cbPerObject b0 with
//! the material's index (0) and cbPass b1 (1): five root parameters. Each
//! material names its diffuse and normal map by heap index.

use super::book_files::{book_textures, stand_in_for};
use super::chapter9::{Loaded, draw_head, load_listing, root_signature_listing, sampler_table_binding, srv_heap_lines};
use super::common::{code_format, srv_lines, wgpu_texture};
use super::sampler::{self, SAMPLER_HEAP_MEMBER};
use super::{CodeStep, Demo, Language, Listing, NormalMapFacts, Placement, StepInput};
use crate::d3d12_sampler::SamplerBinding;
use std::fmt::Write as _;

const CLASS: &str = "NormalMapApp";
/// The root parameter of the sampler table a heap sampler needs (after the book's five).
pub const SAMPLER_TABLE_PARAMETER: u32 = 5;

pub(super) fn steps(input: &StepInput<'_>, nm: &NormalMapFacts) -> Vec<CodeStep> {
    let layout = BookLayout::of(nm);
    vec![
        CodeStep {
            id: "load",
            title: input.text.load,
            d3d12: load_listing(Demo::NormalMap, &layout.slots),
            wgpu: wgpu_texture(&input.facts.texture),
        },
        CodeStep {
            id: "srv",
            title: input.text.srv,
            d3d12: descriptor_heaps(&layout, input),
            wgpu: "// WebGPU has no descriptor heaps or texture tables: each material's bind group holds its\n\
                   // diffuse and normal map views, and group 3 the sky's cube view.\n"
                .to_owned(),
        },
        CodeStep {
            id: "materials",
            title: input.text.materials,
            d3d12: materials(nm, &layout),
            wgpu: "// Each material's bind group takes its own two texture views; no indices are needed.\n".to_owned(),
        },
        CodeStep {
            id: "root-signature",
            title: input.text.root_signature,
            d3d12: root_signature(input),
            wgpu: "// Group 0: pass constants, group 1: object + material constants, group 2: the material's\n\
                   // diffuse map, sampler and normal map, group 3: the sky's cube map.\n"
                .to_owned(),
        },
        CodeStep {
            id: "draw",
            title: input.text.draw,
            d3d12: draw(input),
            wgpu: "pass.set_bind_group(3, &sky_bind_group, &[]); // the cube map, once\n\
                   for item in &items {\n\
                   \x20   pass.set_bind_group(2, &item.material, &[]); // its diffuse and normal maps\n\
                   \x20   item.mesh.draw(&mut pass);\n\
                   }\n"
            .to_owned(),
        },
        CodeStep {
            id: "shader",
            title: input.text.shader,
            d3d12: shader(nm, input),
            wgpu: crate::lecture::code_path::sampler_code::wgsl(
                input.sampler,
                input.plan,
                super::SrvDimension::Texture2D,
                0,
            ),
        },
    ]
}

/// The number of descriptors in the book's SRV heap and its gTextureMaps
/// table (`Texture2D gTextureMaps[10]`, `texTable1.Init(SRV, 10, 1, 0)`):
/// six 2D maps, the sky's cube map at slot 6, three slots free.
pub const TEXTURE_MAPS: u32 = 10;
/// The sky's cube map's slot (`mSkyTexHeapIndex`), after the book's six 2D maps.
const SKY_SLOT: u32 = 6;
/// The book's materials: name, MatCBIndex, diffuse and normal map slots.
/// The book gives the sky MatCBIndex 4, one past the end of its material
/// buffer of mMaterials.size() = 4 elements; here it takes 1, which the book
/// leaves unused (its 6 and 7 are the cube map and a free slot).
const BOOK_MATERIALS: [(&str, u32, u32, u32); 4] =
    [("bricks0", 0, 0, 1), ("tile0", 2, 2, 3), ("mirror0", 3, 4, 5), ("sky", 1, 6, 7)];

/// The scene's textures in the book's NormalMap layout: each in the slot of
/// the book's texture it stands in for (an opened file in the slot of the
/// map it replaces), others in the free slots after the sky; the book's
/// textures the scene does not show loaded as the book loads them.
struct BookLayout<'a> {
    /// Slot 0 ..: the texture (a book one where `None` facts).
    slots: Vec<Loaded<'a>>,
    /// Each scene material's diffuse and normal map slots.
    materials: Vec<(String, u32, u32)>,
}

impl<'a> BookLayout<'a> {
    fn of(nm: &'a NormalMapFacts) -> Self {
        let book = book_textures(Demo::NormalMap);
        let mut slots: Vec<Loaded<'a>> = book.iter().copied().map(Loaded::book).collect();
        let sky_book = book[SKY_SLOT as usize];
        slots[SKY_SLOT as usize] = if stand_in_for(Demo::NormalMap, &nm.sky.name) == Some(sky_book) {
            Loaded { shown: Some(&nm.sky), ..Loaded::book(sky_book) }
        } else {
            Loaded::own(&nm.sky, Some(sky_book))
        };
        let mut placed: Vec<(usize, u32)> = Vec::new(); // (facts texture index, slot)
        let mut place = |slots: &mut Vec<Loaded<'a>>, index: u32, book_slot: Option<u32>| -> u32 {
            let index = index as usize;
            if let Some((_, slot)) = placed.iter().find(|(i, _)| *i == index) {
                return *slot;
            }
            let Some(t) = nm.textures.get(index) else { return 0 };
            let slot = match stand_in_for(Demo::NormalMap, &t.name)
                .and_then(|b| book.iter().position(|x| x.key == b.key))
                .map(|s| s as u32)
                .filter(|s| *s != SKY_SLOT && slots[*s as usize].shown.is_none())
            {
                Some(own) => {
                    slots[own as usize].shown = Some(t);
                    own
                }
                None => match book_slot.filter(|s| slots[*s as usize].shown.is_none()) {
                    Some(s) => {
                        slots[s as usize] = Loaded::own(t, Some(book[s as usize]));
                        s
                    }
                    None => {
                        slots.push(Loaded::own(t, None));
                        slots.len() as u32 - 1
                    }
                },
            };
            placed.push((index, slot));
            slot
        };
        let mut materials = Vec::new();
        for m in &nm.materials {
            let book_material = BOOK_MATERIALS.iter().find(|(name, ..)| *name == m.name);
            let diffuse = place(&mut slots, m.diffuse, book_material.map(|b| b.2));
            let normal = place(&mut slots, m.normal, book_material.map(|b| b.3));
            materials.push((m.name.clone(), diffuse, normal));
        }
        BookLayout { slots, materials }
    }
}

fn descriptor_heaps(layout: &BookLayout<'_>, input: &StepInput<'_>) -> Listing {
    let mut body = srv_heap_lines(
        "the book's six 2D maps (slots 0-5), the sky's cube map (6), three slots free; the root\n\
         \x20   // signature's gTextureMaps table covers all 10",
        TEXTURE_MAPS,
    );
    body.push_str("\n    std::vector<Microsoft::WRL::ComPtr<ID3D12Resource>> tex2DList =\n    {\n");
    for (i, l) in layout.slots.iter().take(SKY_SLOT as usize).enumerate() {
        let comma = if i + 1 < SKY_SLOT as usize { "," } else { "" };
        let here = match l.shown {
            Some(t) => {
                format!(" // slot {i}, on screen: DXGI_FORMAT_{}, {} mips", code_format(&t.dxgi_format).0, t.mip_levels)
            }
            None => format!(" // slot {i}"),
        };
        let _ = writeln!(body, "        mTextures[\"{}\"]->Resource{comma}{here}", l.key);
    }
    let sky = &layout.slots[SKY_SLOT as usize];
    let sky_facts = sky.shown.map(|t| srv_lines(t, &sky.key, "    ")).unwrap_or_default();
    let _ = write!(
        body,
        "    }};\n\
         \x20   auto {key} = mTextures[\"{key}\"]->Resource;\n\n\
         \x20   D3D12_SHADER_RESOURCE_VIEW_DESC srvDesc = {{}};\n\
         \x20   srvDesc.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;\n\
         \x20   srvDesc.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;\n\
         \x20   srvDesc.Texture2D.MostDetailedMip = 0;\n\
         \x20   srvDesc.Texture2D.ResourceMinLODClamp = 0.0f;\n\
         \x20   for (UINT i = 0; i < (UINT)tex2DList.size(); ++i)\n\
         \x20   {{\n\
         \x20       srvDesc.Format = tex2DList[i]->GetDesc().Format;\n\
         \x20       srvDesc.Texture2D.MipLevels = tex2DList[i]->GetDesc().MipLevels;\n\
         \x20       md3dDevice->CreateShaderResourceView(tex2DList[i].Get(), &srvDesc, hDescriptor);\n\
         \x20       hDescriptor.Offset(1, mCbvSrvDescriptorSize); // the next slot\n\
         \x20   }}\n\n\
         \x20   // The sky at slot {SKY_SLOT}: a cube view, which samples with a direction.\n\
         {sky_facts}\
         \x20   md3dDevice->CreateShaderResourceView({key}.Get(), &srvDesc, hDescriptor);\n\
         \x20   mSkyTexHeapIndex = (UINT)tex2DList.size();\n",
        key = sky.key,
    );
    for (slot, extra) in layout.slots.iter().enumerate().skip(SKY_SLOT as usize + 1) {
        let Some(t) = extra.shown else { continue };
        let _ = write!(
            body,
            "\n    // Slot {slot}, free in the book's heap: the scene's {name}.\n\
             \x20   auto {key} = mTextures[\"{key}\"]->Resource;\n\
             \x20   hDescriptor.Offset(1, mCbvSrvDescriptorSize);\n\
             {lines}\
             \x20   md3dDevice->CreateShaderResourceView({key}.Get(), &srvDesc, hDescriptor);\n",
            name = extra.file,
            key = extra.key,
            lines = srv_lines(t, &extra.key, "    "),
        );
    }
    let heap = input.sampler.binding() == SamplerBinding::Heap;
    if heap {
        body.push('\n');
        body.push_str(&sampler::sampler_heap_lines(input.sampler, "    "));
    }
    let mut listing = Listing::new(Language::Cpp, Demo::NormalMap);
    if heap {
        listing = listing
            .part(Placement::Member { class: CLASS }, format!("// Beside mSrvDescriptorHeap:\n{SAMPLER_HEAP_MEMBER}"));
    }
    listing.part(Placement::File, format!("void {CLASS}::BuildDescriptorHeaps()\n{{\n{body}}}\n"))
}

/// `BuildMaterials`' lines that give each material its heap slots: the
/// book's four keep their MatCBIndex (the sky's too: its item needs it), a
/// material of the scene's own is made beside them.
fn materials(nm: &NormalMapFacts, layout: &BookLayout<'_>) -> Listing {
    let mut code = String::from(
        "// Each material names its maps by their slot in the SRV heap (the shader's gTextureMaps index);\n\
         // DiffuseAlbedo, FresnelR0 and Roughness stay as the book sets them.\n",
    );
    let mut free_cb = BOOK_MATERIALS.len() as u32; // after the book's four
    for (name, cb, d, n) in BOOK_MATERIALS {
        let shown = layout.materials.iter().position(|(m, ..)| m == name);
        let (d, n) = shown.map_or((d, n), |i| (layout.materials[i].1, layout.materials[i].2));
        let mark = match shown {
            Some(i) if i == nm.shown => " // <- on screen",
            Some(_) => "",
            None if name == "sky" => {
                " // the book's 4 is one past its material buffer of mMaterials.size() = 4; 1 is free"
            }
            None => " // as the book: the scene does not show it",
        };
        let _ = write!(
            code,
            "{name}->MatCBIndex = {cb};{mark}\n\
             {name}->DiffuseSrvHeapIndex = {d};\n\
             {name}->NormalSrvHeapIndex = {n};\n",
        );
    }
    for (index, (name, d, n)) in layout.materials.iter().enumerate() {
        if BOOK_MATERIALS.iter().any(|(b, ..)| b == name) {
            continue;
        }
        let shown = if index == nm.shown { " // <- on screen" } else { "" };
        let _ = write!(
            code,
            "// The scene's own material, beside the book's (point a render item's Mat at it):\n\
             auto {name} = std::make_unique<Material>();{shown}\n\
             {name}->Name = \"{name}\";\n\
             {name}->MatCBIndex = {free_cb};\n\
             {name}->DiffuseSrvHeapIndex = {d};\n\
             {name}->NormalSrvHeapIndex = {n};\n\
             mMaterials[\"{name}\"] = std::move({name});\n",
        );
        free_cb += 1;
    }
    code.push_str(
        "// UpdateMaterialBuffer copies DiffuseSrvHeapIndex and NormalSrvHeapIndex into the structured buffer's\n\
         // MaterialData.DiffuseMapIndex and .NormalMapIndex, and each item's cbPerObject gets gMaterialIndex.\n",
    );
    Listing::new(Language::Cpp, Demo::NormalMap).part(Placement::In { class: CLASS, function: "BuildMaterials" }, code)
}

fn root_signature(input: &StepInput<'_>) -> Listing {
    let n = TEXTURE_MAPS;
    let ranges = format!(
        "    CD3DX12_DESCRIPTOR_RANGE texTable0;\n\
         \x20   texTable0.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 1, 0, 0); // the cube map at t0\n\
         \x20   CD3DX12_DESCRIPTOR_RANGE texTable1;\n\
         \x20   texTable1.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, {n}, 1, 0); // gTextureMaps[{n}] at t1-t{n}\n"
    );
    root_signature_listing(
        Demo::NormalMap,
        &ranges,
        &[
            "InitAsConstantBufferView(0); // cbPerObject (b0)",
            "InitAsConstantBufferView(1); // cbPass (b1)",
            "InitAsShaderResourceView(0, 1); // gMaterialData (t0, space1)",
            "InitAsDescriptorTable(1, &texTable0, D3D12_SHADER_VISIBILITY_PIXEL);",
            "InitAsDescriptorTable(1, &texTable1, D3D12_SHADER_VISIBILITY_PIXEL);",
        ],
        input.sampler,
    )
}

fn draw(input: &StepInput<'_>) -> Listing {
    let mut code = draw_head(input.sampler, 1);
    code.push_str(
        "\n// Every material's data at once: a root SRV needs no heap slot.\n\
         auto matBuffer = mCurrFrameResource->MaterialBuffer->Resource();\n\
         mCommandList->SetGraphicsRootShaderResourceView(2, matBuffer->GetGPUVirtualAddress());\n\n\
         // The sky's cube map (table 3) and every 2D map (table 4, from the heap's start).\n\
         CD3DX12_GPU_DESCRIPTOR_HANDLE skyTexDescriptor(mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart());\n\
         skyTexDescriptor.Offset(mSkyTexHeapIndex, mCbvSrvDescriptorSize);\n\
         mCommandList->SetGraphicsRootDescriptorTable(3, skyTexDescriptor);\n\
         mCommandList->SetGraphicsRootDescriptorTable(4, mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart());\n",
    );
    code.push_str(&sampler_table_binding(input.sampler, SAMPLER_TABLE_PARAMETER));
    code.push_str(
        "\nDrawRenderItems(mCommandList.Get(), mRitemLayer[(int)RenderLayer::Opaque]);\n\
         // DrawRenderItems sets only cbPerObject (root parameter 0) per item: its gMaterialIndex picks the material.\n",
    );
    Listing::new(Language::Cpp, Demo::NormalMap).part(Placement::In { class: CLASS, function: "Draw" }, code)
}

/// `NormalSampleToWorldSpace` for the options on screen: three channels or
/// two (z rebuilt), the green flipped, the bumps' strength.
pub fn normal_sample_to_world_space(options: &super::NormalMapShader) -> String {
    let mut text = String::new();
    let decode = if options.two_channel {
        "    // A two-channel map (BC5) stores x and y: z comes back from x^2 + y^2 + z^2 = 1.\n\
         \x20   float2 xy = 2.0f * normalMapSample.rg - 1.0f;\n\
         \x20   float3 normalT = float3(xy, sqrt(saturate(1.0f - dot(xy, xy))));\n"
            .to_owned()
    } else {
        "    // From [0, 1] back to [-1, 1]: the inverse of 255(0.5x + 0.5).\n\
         \x20   float3 normalT = 2.0f * normalMapSample - 1.0f;\n"
            .to_owned()
    };
    let mut adjust = String::new();
    if options.flip_green {
        adjust.push_str("    normalT.y = -normalT.y; // the map stores +y up the image (OpenGL), D3D's v runs down\n");
    }
    if options.strength != 1.0 {
        let _ = writeln!(
            adjust,
            "    normalT = normalize(float3(normalT.xy * {:?}f, normalT.z)); // the bumps' strength",
            options.strength
        );
    }
    let _ = write!(
        text,
        "\n// From the map's tangent space to world space.\n\
         float3 NormalSampleToWorldSpace(float3 normalMapSample, float3 unitNormalW, float3 tangentW)\n\
         {{\n\
         {decode}{adjust}\n\
         \x20   // Gram-Schmidt: interpolation left the tangent no longer perpendicular to N.\n\
         \x20   float3 N = unitNormalW;\n\
         \x20   float3 T = normalize(tangentW - dot(tangentW, N) * N);\n\
         \x20   float3 B = cross(N, T);\n\
         \x20   float3x3 TBN = float3x3(T, B, N);\n\
         \x20   return mul(normalT, TBN); // x T + y B + z N\n\
         }}\n"
    );
    text
}

/// The normal-map panel's HLSL: the vertex input with TangentU (Default.hlsl),
/// the normal map's decoding (Common.hlsl's `NormalSampleToWorldSpace`) and the
/// pixel shader's lines that bump the normal.
pub fn lecture_listing(options: &super::NormalMapShader) -> Listing {
    let vertex_in = "struct VertexIn\n\
         {\n\
         \x20   float3 PosL     : POSITION;\n\
         \x20   float3 NormalL  : NORMAL;\n\
         \x20   float2 TexC     : TEXCOORD;\n\
         \x20   float3 TangentU : TANGENT;\n\
         };\n";
    let common = format!(
        "// Common.hlsl also declares Texture2D gTextureMaps[{TEXTURE_MAPS}] : register(t1) and the six samplers\n\
         // (gsamAnisotropicWrap at s4); the SRV step says which slots this scene fills.\n{}",
        normal_sample_to_world_space(options)
    );
    let bumped = if options.enabled {
        "float3 bumpedNormalW = NormalSampleToWorldSpace(normalMapSample.rgb, pin.NormalW, pin.TangentW);\n"
    } else {
        "float3 bumpedNormalW = pin.NormalW; // normal mapping off: the interpolated normal\n"
    };
    let lines = format!(
        "MaterialData matData = gMaterialData[gMaterialIndex];\n\
         uint normalMapIndex = matData.NormalMapIndex;\n\
         // Unit length again after interpolation, before the TBN basis is built from it.\n\
         pin.NormalW = normalize(pin.NormalW);\n\
         float4 normalMapSample = gTextureMaps[normalMapIndex].Sample(gsamAnisotropicWrap, pin.TexC);\n\
         {bumped}\
         // The normal map's alpha is the gloss mask.\n\
         const float shininess = (1.0f - matData.Roughness) * normalMapSample.a;\n"
    );
    Listing::new(Language::Hlsl, Demo::NormalMap)
        .part(Placement::ShaderFile { file: "Common.hlsl" }, common)
        .part(Placement::ShaderFile { file: "Default.hlsl" }, vertex_in)
        .part(Placement::PixelShader, lines)
}

/// The NormalMap demo's shaders for the options on screen, split as the
/// book splits them: in Common.hlsl `NormalSampleToWorldSpace` (and a
/// sampler that is none of the six Common.hlsl declares), in Default.hlsl
/// the pixel shader. Common.hlsl's MaterialData, gCubeMap,
/// `gTextureMaps[10]`, gMaterialData and six samplers stay as they are.
pub fn shader_listing(desc: &crate::d3d12_sampler::SamplerDesc, options: &super::NormalMapShader) -> Listing {
    let binding = desc.binding();
    let name = sampler::hlsl_name(Demo::NormalMap, binding);
    let mut common = String::new();
    if !matches!(binding, SamplerBinding::Book(_)) {
        // Common.hlsl declares the book's six; a seventh or a heap sampler is new beside them.
        common.push_str(&sampler::hlsl_declaration(Demo::NormalMap, desc));
    }
    common.push_str(normal_sample_to_world_space(options).trim_start_matches('\n'));
    let bumped = if options.enabled {
        "    float3 bumpedNormalW = NormalSampleToWorldSpace(normalMapSample.rgb, pin.NormalW, pin.TangentW);\n"
    } else {
        "    float3 bumpedNormalW = pin.NormalW; // normal mapping off: the interpolated normal\n"
    };
    let reflection = if options.reflections {
        "\n    // The sky reflected in the bumped surface.\n\
         \x20   float3 r = reflect(-toEyeW, bumpedNormalW);\n\
         \x20   float4 reflectionColor = gCubeMap.Sample(gsamLinearWrap, r);\n\
         \x20   float3 fresnelFactor = SchlickFresnel(fresnelR0, bumpedNormalW, r);\n\
         \x20   litColor.rgb += shininess * fresnelFactor * reflectionColor.rgb;\n"
    } else {
        ""
    };
    let diffuse = if desc.compares().is_some() {
        format!(
            "    diffuseAlbedo *= gTextureMaps[diffuseMapIndex].SampleCmp({name}, pin.TexC, pin.PosH.z); // a COMPARISON_ filter compares\n"
        )
    } else {
        format!("    diffuseAlbedo *= gTextureMaps[diffuseMapIndex].Sample({name}, pin.TexC);\n")
    };
    let normal_sample = if desc.compares().is_some() {
        "    // A COMPARISON_ sampler only compares: the normal map is read through s4, as the book does.\n\
         \x20   float4 normalMapSample = gTextureMaps[normalMapIndex].Sample(gsamAnisotropicWrap, pin.TexC);\n"
            .to_owned()
    } else {
        format!("    float4 normalMapSample = gTextureMaps[normalMapIndex].Sample({name}, pin.TexC);\n")
    };
    let ps = format!(
        "float4 PS(VertexOut pin) : SV_Target\n\
         {{\n\
         \x20   MaterialData matData = gMaterialData[gMaterialIndex];\n\
         \x20   float4 diffuseAlbedo = matData.DiffuseAlbedo;\n\
         \x20   float3 fresnelR0 = matData.FresnelR0;\n\
         \x20   float  roughness = matData.Roughness;\n\
         \x20   uint diffuseMapIndex = matData.DiffuseMapIndex;\n\
         \x20   uint normalMapIndex = matData.NormalMapIndex;\n\n\
         \x20   // Unit length again after interpolation, before the TBN basis is built from it.\n\
         \x20   pin.NormalW = normalize(pin.NormalW);\n\n\
         {normal_sample}{bumped}\n\
         {diffuse}\n\
         \x20   float3 toEyeW = normalize(gEyePosW - pin.PosW);\n\
         \x20   float4 ambient = gAmbientLight * diffuseAlbedo;\n\
         \x20   // The normal map's alpha is the gloss mask.\n\
         \x20   const float shininess = (1.0f - roughness) * normalMapSample.a;\n\
         \x20   Material mat = {{ diffuseAlbedo, fresnelR0, shininess }};\n\
         \x20   float3 shadowFactor = 1.0f;\n\
         \x20   float4 directLight = ComputeLighting(gLights, mat, pin.PosW, bumpedNormalW, toEyeW, shadowFactor);\n\
         \x20   float4 litColor = ambient + directLight;\n\
         {reflection}\n\
         \x20   litColor.a = diffuseAlbedo.a;\n\
         \x20   return litColor;\n\
         }}\n"
    );
    Listing::new(Language::Hlsl, Demo::NormalMap)
        .part(Placement::ShaderFile { file: "Common.hlsl" }, common)
        .part(Placement::ShaderFile { file: "Default.hlsl" }, ps)
}

fn shader(nm: &NormalMapFacts, input: &StepInput<'_>) -> Listing {
    shader_listing(input.sampler, &nm.shader)
}

/// The lecture's input layout for a normal-mapped vertex (TangentU) in C++ and HLSL.
pub fn input_layout() -> (Listing, Listing) {
    let cpp = "// FrameResource.h: the vertex with its tangent.\n\
struct Vertex\n{\n    DirectX::XMFLOAT3 Pos;\n    DirectX::XMFLOAT3 Normal;\n    DirectX::XMFLOAT2 TexC;\n    DirectX::XMFLOAT3 TangentU;\n};\n";
    let layout = "mInputLayout =\n{\n\
\x20   { \"POSITION\", 0, DXGI_FORMAT_R32G32B32_FLOAT, 0, 0, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 },\n\
\x20   { \"NORMAL\", 0, DXGI_FORMAT_R32G32B32_FLOAT, 0, 12, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 },\n\
\x20   { \"TEXCOORD\", 0, DXGI_FORMAT_R32G32_FLOAT, 0, 24, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 },\n\
\x20   { \"TANGENT\", 0, DXGI_FORMAT_R32G32B32_FLOAT, 0, 32, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 },\n\
};\n";
    let hlsl = "// The vertex shader's input, TangentU beside the normal.\n\
struct VertexIn\n{\n    float3 PosL     : POSITION;\n    float3 NormalL  : NORMAL;\n    float2 TexC     : TEXCOORD;\n    float3 TangentU : TANGENT;\n};\n";
    let vs = "// The tangent goes to world space as the normal does.\n\
vout.TangentW = mul(vin.TangentU, (float3x3)gWorld);\n";
    (
        Listing::new(Language::Cpp, Demo::NormalMap)
            .part(Placement::File, cpp)
            .part(Placement::In { class: CLASS, function: "BuildShadersAndInputLayout" }, layout),
        Listing::new(Language::Hlsl, Demo::NormalMap)
            .part(Placement::ShaderFile { file: "Default.hlsl" }, hlsl)
            .part(Placement::VertexShader, vs),
    )
}
