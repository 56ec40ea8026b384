//! Chapter 19's NormalMap layout: a `TextureCube gCubeMap` at t0 (root
//! parameter 3), an array of texture maps `gTextureMaps[n]` from t1 (root
//! parameter 4, the whole heap from its start), the materials' data in a
//! structured buffer (t0 in space1, root parameter 2), cbPerObject b0 with
//! the material's index (0) and cbPass b1 (1): five root parameters. Each
//! material names its diffuse and normal map by heap index.

use super::chapter9::{draw_head, load_listing, root_signature_listing, sampler_table_binding, srv_heap_lines};
use super::common::{code_format, srv_dimension_lines, variable, wgpu_texture};
use super::sampler::{self, SAMPLER_HEAP_MEMBER};
use super::{CodeStep, Demo, Language, Listing, NormalMapFacts, Placement, StepInput};
use crate::d3d12_sampler::{SamplerBinding, StaticSamplerPreset};
use std::fmt::Write as _;

const CLASS: &str = "NormalMapApp";
/// The root parameter of the sampler table a heap sampler needs (after the book's five).
pub const SAMPLER_TABLE_PARAMETER: u32 = 5;

pub(super) fn steps(input: &StepInput<'_>, nm: &NormalMapFacts) -> Vec<CodeStep> {
    let mut all = nm.textures.clone();
    all.push(nm.sky.clone());
    vec![
        CodeStep {
            id: "load",
            title: input.text.load,
            d3d12: load_listing(Demo::NormalMap, &all),
            wgpu: wgpu_texture(&input.facts.texture),
        },
        CodeStep {
            id: "srv",
            title: input.text.srv,
            d3d12: descriptor_heaps(nm, input),
            wgpu: "// WebGPU has no descriptor heaps or texture tables: each material's bind group holds its\n\
                   // diffuse and normal map views, and group 3 the sky's cube view.\n"
                .to_owned(),
        },
        CodeStep {
            id: "materials",
            title: input.text.materials,
            d3d12: materials(nm),
            wgpu: "// Each material's bind group takes its own two texture views; no indices are needed.\n".to_owned(),
        },
        CodeStep {
            id: "root-signature",
            title: input.text.root_signature,
            d3d12: root_signature(nm, input),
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
            wgpu: crate::lecture::code_path::sampler_code::wgsl(input.sampler, input.plan),
        },
    ]
}

fn descriptor_heaps(nm: &NormalMapFacts, input: &StepInput<'_>) -> Listing {
    let n = nm.textures.len();
    let heap_size = n + 1;
    let mut body = srv_heap_lines(
        &format!("the {n} 2D maps, then the sky's cube map (the book makes room for 10)"),
        heap_size as u32,
    );
    body.push_str("\n    std::vector<Microsoft::WRL::ComPtr<ID3D12Resource>> tex2DList =\n    {\n");
    for (i, t) in nm.textures.iter().enumerate() {
        let comma = if i + 1 < n { "," } else { "" };
        let (format, _) = code_format(&t.dxgi_format);
        let _ = writeln!(
            body,
            "        mTextures[\"{}\"]->Resource{comma} // slot {i}: DXGI_FORMAT_{format}, {} mips",
            variable(&t.name),
            t.mip_levels
        );
    }
    let sky = variable(&nm.sky.name);
    let _ = write!(
        body,
        "    }};\n\
         \x20   auto {sky} = mTextures[\"{sky}\"]->Resource;\n\n\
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
         \x20   // The sky at slot {n}: a cube view, which samples with a direction.\n\
         \x20   srvDesc.Format = DXGI_FORMAT_{sky_format};\n\
         {sky_lines}\
         \x20   md3dDevice->CreateShaderResourceView({sky}.Get(), &srvDesc, hDescriptor);\n\
         \x20   mSkyTexHeapIndex = (UINT)tex2DList.size();\n",
        sky_format = code_format(&nm.sky.dxgi_format).0,
        sky_lines = srv_dimension_lines(&nm.sky, "    "),
    );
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

/// `BuildMaterials`' lines for the material on screen: its heap indices.
fn materials(nm: &NormalMapFacts) -> Listing {
    let mut code = String::from(
        "// Each material names its maps by their slot in the SRV heap (the shader's gTextureMaps index).\n",
    );
    for (index, m) in nm.materials.iter().enumerate() {
        let shown = if index == nm.shown { " // <- on screen" } else { "" };
        let _ = write!(
            code,
            "auto {name} = std::make_unique<Material>();{shown}\n\
             {name}->Name = \"{name}\";\n\
             {name}->MatCBIndex = {index};\n\
             {name}->DiffuseSrvHeapIndex = {d};\n\
             {name}->NormalSrvHeapIndex = {n};\n\
             mMaterials[\"{name}\"] = std::move({name});\n",
            name = m.name,
            d = m.diffuse,
            n = m.normal,
        );
    }
    code.push_str(
        "// UpdateMaterialBuffer copies DiffuseSrvHeapIndex and NormalSrvHeapIndex into the structured buffer's\n\
         // MaterialData.DiffuseMapIndex and .NormalMapIndex, and each item's cbPerObject gets gMaterialIndex.\n",
    );
    Listing::new(Language::Cpp, Demo::NormalMap).part(Placement::In { class: CLASS, function: "BuildMaterials" }, code)
}

fn root_signature(nm: &NormalMapFacts, input: &StepInput<'_>) -> Listing {
    let n = nm.textures.len();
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

/// The normal-map panel's HLSL: the vertex input with TangentU, the normal
/// map's decoding and the pixel shader's lines that bump the normal.
pub fn lecture_listing(options: &super::NormalMapShader) -> Listing {
    let declarations = format!(
        "// The NormalMap demo's Default.hlsl (with Common.hlsl):\n\
         struct VertexIn\n\
         {{\n\
         \x20   float3 PosL     : POSITION;\n\
         \x20   float3 NormalL  : NORMAL;\n\
         \x20   float2 TexC     : TEXCOORD;\n\
         \x20   float3 TangentU : TANGENT;\n\
         }};\n\n\
         // The book's array of 10 texture maps (the SRV step says how many this scene uses).\n\
         Texture2D gTextureMaps[10] : register(t1);\n\
         SamplerState gsamAnisotropicWrap : register(s4);\n\
         {}",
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
        .part(Placement::File, declarations)
        .part(Placement::PixelShader, lines)
}

/// The NormalMap demo's Default.hlsl (with Common.hlsl's declarations): the
/// texture maps, the sampler, `NormalSampleToWorldSpace` and the pixel shader,
/// with the options on screen.
pub fn shader_text(n: usize, desc: &crate::d3d12_sampler::SamplerDesc, options: &super::NormalMapShader) -> String {
    let binding = desc.binding();
    let name = sampler::hlsl_name(binding);
    let linear_wrap = StaticSamplerPreset::all()[2];
    let mut text = format!(
        "struct MaterialData\n\
         {{\n\
         \x20   float4   DiffuseAlbedo;\n\
         \x20   float3   FresnelR0;\n\
         \x20   float    Roughness;\n\
         \x20   float4x4 MatTransform;\n\
         \x20   uint     DiffuseMapIndex;\n\
         \x20   uint     NormalMapIndex;\n\
         \x20   uint     MatPad1;\n\
         \x20   uint     MatPad2;\n\
         }};\n\n\
         TextureCube gCubeMap : register(t0);\n\
         // An array of {n} textures (shader model 5.1): unlike a Texture2DArray, each may have its own size and format.\n\
         Texture2D gTextureMaps[{n}] : register(t1);\n\
         StructuredBuffer<MaterialData> gMaterialData : register(t0, space1);\n\n"
    );
    text.push_str(&sampler::hlsl_declaration(desc));
    if binding != SamplerBinding::Book(linear_wrap) {
        text.push_str("SamplerState gsamLinearWrap : register(s2); // the sky's reflection\n");
    }
    let anisotropic_wrap = StaticSamplerPreset::all()[4];
    if desc.compares().is_some() && binding != SamplerBinding::Book(anisotropic_wrap) {
        text.push_str("SamplerState gsamAnisotropicWrap : register(s4); // the normal map's\n");
    }
    text.push_str(&normal_sample_to_world_space(options));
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
    let _ = write!(
        text,
        "\nfloat4 PS(VertexOut pin) : SV_Target\n\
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
    text
}

fn shader(nm: &NormalMapFacts, input: &StepInput<'_>) -> Listing {
    Listing::new(Language::Hlsl, Demo::NormalMap)
        .part(Placement::File, shader_text(nm.textures.len(), input.sampler, &nm.shader))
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
    let hlsl = "// The NormalMap demo's Default.hlsl: the vertex shader's input, TangentU beside the normal.\n\
struct VertexIn\n{\n    float3 PosL     : POSITION;\n    float3 NormalL  : NORMAL;\n    float2 TexC     : TEXCOORD;\n    float3 TangentU : TANGENT;\n};\n";
    let vs = "// The tangent goes to world space as the normal does.\n\
vout.TangentW = mul(vin.TangentU, (float3x3)gWorld);\n";
    (
        Listing::new(Language::Cpp, Demo::NormalMap)
            .part(Placement::File, cpp)
            .part(Placement::In { class: CLASS, function: "BuildShadersAndInputLayout" }, layout),
        Listing::new(Language::Hlsl, Demo::NormalMap).part(Placement::File, hlsl).part(Placement::VertexShader, vs),
    )
}
