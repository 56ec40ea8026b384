//! The D3D12 resource path of the lecture, step by step, filled with the
//! live values of the texture on screen: loading the DDS, the SRV heap, the
//! SRV description, the root signature with the six static samplers, the
//! draw, the HLSL, and the texconv line that makes such a file. Beside each
//! step, the wgpu Rust / WGSL that does the same here.
//!
//! The C++ follows the book's code (its member names, d3dx12.h helpers,
//! ThrowIfFailed), so a student can paste it into the book's project.

use crate::d3d12_sampler::{AddressMode, MAX_MAX_ANISOTROPY, SamplerDesc, StaticSamplerPreset};
use crate::sampler_code::sampler_code;
use crate::sampler_plan::SamplerPlan;
use std::fmt::Write as _;

/// What the code needs to know of the texture on screen.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextureFacts {
    /// The texture's name (a file's name, or the generated texture's): `wood_crate`.
    pub name: String,
    /// The DXGI format without `DXGI_FORMAT_`: `BC1_UNORM_SRGB`.
    pub dxgi_format: String,
    /// The wgpu format that holds it here: `Bc1RgbaUnormSrgb`.
    pub wgpu_format: String,
    pub width: u32,
    pub height: u32,
    pub mip_levels: u32,
    /// The texture's slot in the SRV heap, and how many SRVs the heap has (one per material).
    pub heap_index: u32,
    pub heap_size: u32,
}

/// One step: its title, the D3D12 C++ (or HLSL, or a command line) and what runs here.
#[derive(Clone, Debug, PartialEq)]
pub struct CodeStep {
    pub id: &'static str,
    pub title: &'static str,
    pub d3d12: String,
    pub wgpu: String,
}

/// `wood_crate.dds` -> `woodCrateTex` (the book's naming).
fn variable(name: &str) -> String {
    let stem = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let stem = stem.split('.').next().unwrap_or(stem);
    let mut out = String::new();
    let mut upper = false;
    for c in stem.chars() {
        if c.is_ascii_alphanumeric() {
            if out.is_empty() && c.is_ascii_digit() {
                out.push('t');
            }
            out.push(if upper {
                c.to_ascii_uppercase()
            } else if out.is_empty() {
                c.to_ascii_lowercase()
            } else {
                c
            });
            upper = false;
        } else {
            upper = !out.is_empty();
        }
    }
    if out.is_empty() { "diffuseTex".to_owned() } else { format!("{out}Tex") }
}

fn file_stem(name: &str) -> String {
    let stem = name.rsplit(['/', '\\']).next().unwrap_or(name);
    stem.split('.').next().filter(|s| !s.is_empty()).unwrap_or("texture").to_owned()
}

fn load_step(t: &TextureFacts) -> CodeStep {
    let var = variable(&t.name);
    let stem = file_stem(&t.name);
    CodeStep {
        id: "load",
        title: "Load the DDS (CreateDDSTextureFromFile12)",
        d3d12: format!(
            "// d3dUtil.h: struct Texture {{ std::string Name; std::wstring Filename;\n\
             //   Microsoft::WRL::ComPtr<ID3D12Resource> Resource, UploadHeap; }};\n\
             auto {var} = std::make_unique<Texture>();\n\
             {var}->Name = \"{var}\";\n\
             {var}->Filename = L\"../../Textures/{stem}.dds\"; // DXGI_FORMAT_{fmt}, {w} x {h}, {m} mips\n\
             ThrowIfFailed(DirectX::CreateDDSTextureFromFile12(md3dDevice.Get(),\n\
             \x20   mCommandList.Get(), {var}->Filename.c_str(),\n\
             \x20   {var}->Resource, {var}->UploadHeap));\n\
             mTextures[{var}->Name] = std::move({var});\n",
            fmt = t.dxgi_format,
            w = t.width,
            h = t.height,
            m = t.mip_levels,
        ),
        wgpu: format!(
            "let texture = device.create_texture(&wgpu::TextureDescriptor {{\n\
             \x20   label: Some(\"{stem}\"),\n\
             \x20   size: wgpu::Extent3d {{ width: {w}, height: {h}, depth_or_array_layers: 1 }},\n\
             \x20   mip_level_count: {m},\n\
             \x20   sample_count: 1,\n\
             \x20   dimension: wgpu::TextureDimension::D2,\n\
             \x20   format: wgpu::TextureFormat::{wf},\n\
             \x20   usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,\n\
             \x20   view_formats: &[],\n\
             }});\n\
             // then queue.write_texture(...) once per mip level: there is no upload heap to manage.\n",
            w = t.width,
            h = t.height,
            m = t.mip_levels,
            wf = t.wgpu_format,
        ),
    }
}

fn heap_step(t: &TextureFacts) -> CodeStep {
    CodeStep {
        id: "heap",
        title: "The SRV descriptor heap",
        d3d12: format!(
            "D3D12_DESCRIPTOR_HEAP_DESC srvHeapDesc = {{}};\n\
             srvHeapDesc.NumDescriptors = {n}; // one SRV per material's texture\n\
             srvHeapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;\n\
             srvHeapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;\n\
             ThrowIfFailed(md3dDevice->CreateDescriptorHeap(&srvHeapDesc, IID_PPV_ARGS(&mSrvDescriptorHeap)));\n",
            n = t.heap_size.max(1),
        ),
        wgpu: "// WebGPU has no descriptor heaps: a bind group layout says what a group holds,\n\
               // and each texture gets its own bind group (texture view, sampler, params).\n\
               let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {\n\
               \x20   label: Some(\"texture_layout\"),\n\
               \x20   entries: &texel_render::sampling::layout_entries(0),\n\
               });\n"
            .to_owned(),
    }
}

fn srv_step(t: &TextureFacts) -> CodeStep {
    let var = variable(&t.name);
    CodeStep {
        id: "srv",
        title: "The SRV (D3D12_SHADER_RESOURCE_VIEW_DESC)",
        d3d12: format!(
            "CD3DX12_CPU_DESCRIPTOR_HANDLE hDescriptor(mSrvDescriptorHeap->GetCPUDescriptorHandleForHeapStart());\n\
             hDescriptor.Offset({i}, mCbvSrvDescriptorSize); // heap slot {i}\n\
             auto {var} = mTextures[\"{var}\"]->Resource;\n\n\
             D3D12_SHADER_RESOURCE_VIEW_DESC srvDesc = {{}};\n\
             srvDesc.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;\n\
             srvDesc.Format = DXGI_FORMAT_{fmt}; // {var}->GetDesc().Format\n\
             srvDesc.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;\n\
             srvDesc.Texture2D.MostDetailedMip = 0;\n\
             srvDesc.Texture2D.MipLevels = {m}; // {var}->GetDesc().MipLevels\n\
             srvDesc.Texture2D.ResourceMinLODClamp = 0.0f;\n\
             md3dDevice->CreateShaderResourceView({var}.Get(), &srvDesc, hDescriptor);\n",
            i = t.heap_index,
            fmt = t.dxgi_format,
            m = t.mip_levels,
        ),
        wgpu: format!(
            "let view = texture.create_view(&wgpu::TextureViewDescriptor {{\n\
             \x20   format: Some(wgpu::TextureFormat::{wf}),\n\
             \x20   dimension: Some(wgpu::TextureViewDimension::D2),\n\
             \x20   base_mip_level: 0,             // MostDetailedMip\n\
             \x20   mip_level_count: Some({m}),     // MipLevels\n\
             \x20   ..Default::default()\n\
             }});\n",
            wf = t.wgpu_format,
            m = t.mip_levels,
        ),
    }
}

fn cpp_address(mode: AddressMode) -> &'static str {
    mode.d3d12_name()
}

/// The book's GetStaticSamplers, the six samplers in full, `current` marked.
fn static_samplers(current: Option<u32>) -> String {
    let mut text = String::from(
        "std::array<const CD3DX12_STATIC_SAMPLER_DESC, 6> GetStaticSamplers()\n{\n\
         \x20   // Static samplers live in the root signature: no sampler heap, at most 2032 of them,\n\
         \x20   // and only three border colours (TRANSPARENT_BLACK, OPAQUE_BLACK, OPAQUE_WHITE).\n",
    );
    for preset in StaticSamplerPreset::all() {
        let d = preset.desc;
        let mark = if current == Some(preset.register) { " // <- the sampler on screen" } else { "" };
        let _ = write!(
            text,
            "    const CD3DX12_STATIC_SAMPLER_DESC {name}(\n        {reg}, // shaderRegister\n        {filter}, // filter\n        {u}, // addressU\n        {v}, // addressV\n        {w}",
            name = preset.name,
            reg = preset.register,
            filter = d.filter.d3d12_name(),
            u = cpp_address(d.address_u),
            v = cpp_address(d.address_v),
            w = cpp_address(d.address_w),
        );
        if d.max_anisotropy == MAX_MAX_ANISOTROPY {
            let _ = writeln!(text, ");{mark}");
        } else {
            let _ = writeln!(text, ", // addressW\n        0.0f, // mipLODBias\n        {});{mark}", d.max_anisotropy);
        }
    }
    text.push_str(
        "\n    return { pointWrap, pointClamp, linearWrap, linearClamp, anisotropicWrap, anisotropicClamp };\n}\n",
    );
    text
}

fn root_signature_step(sampler: &SamplerDesc) -> CodeStep {
    let current = StaticSamplerPreset::matching(sampler).map(|p| p.register);
    let mut d3d12 = String::from(
        "CD3DX12_DESCRIPTOR_RANGE texTable;\n\
         texTable.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 1, 0); // one SRV at register t0\n\n\
         CD3DX12_ROOT_PARAMETER slotRootParameter[4];\n\
         slotRootParameter[0].InitAsDescriptorTable(1, &texTable, D3D12_SHADER_VISIBILITY_PIXEL);\n\
         slotRootParameter[1].InitAsConstantBufferView(0); // cbPerObject (b0)\n\
         slotRootParameter[2].InitAsConstantBufferView(1); // cbPass (b1)\n\
         slotRootParameter[3].InitAsConstantBufferView(2); // cbMaterial (b2)\n\n\
         auto staticSamplers = GetStaticSamplers();\n\
         CD3DX12_ROOT_SIGNATURE_DESC rootSigDesc(4, slotRootParameter,\n\
         \x20   (UINT)staticSamplers.size(), staticSamplers.data(),\n\
         \x20   D3D12_ROOT_SIGNATURE_FLAG_ALLOW_INPUT_ASSEMBLER_INPUT_LAYOUT);\n\n",
    );
    d3d12.push_str(&static_samplers(current));
    if current.is_none() {
        d3d12.push_str(
            "\n// The sampler on screen is none of the six: it needs a sampler heap and\n\
             // CreateSampler (the sampler panel's code shows the filled-in D3D12_SAMPLER_DESC).\n",
        );
    }
    CodeStep {
        id: "root-signature",
        title: "The root signature and the static samplers",
        d3d12,
        wgpu: "// Group 0: pass constants, group 1: object + material constants,\n\
               // group 2: the texture (binding 0), its sampler (1) and SamplingParams (2).\n\
               let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {\n\
               \x20   label: Some(\"lit\"),\n\
               \x20   bind_group_layouts: &[Some(&pass_layout), Some(&object_layout), Some(&texture_layout)],\n\
               \x20   immediate_size: 0,\n\
               });\n\
               // Samplers are objects of their own, made per setting (texel_render::sampling::SamplerCache).\n"
            .to_owned(),
    }
}

fn draw_step(t: &TextureFacts) -> CodeStep {
    CodeStep {
        id: "draw",
        title: "Binding the texture when drawing (DrawRenderItems)",
        d3d12: format!(
            "ID3D12DescriptorHeap* descriptorHeaps[] = {{ mSrvDescriptorHeap.Get() }};\n\
             mCommandList->SetDescriptorHeaps(_countof(descriptorHeaps), descriptorHeaps);\n\
             mCommandList->SetGraphicsRootSignature(mRootSignature.Get());\n\n\
             // In DrawRenderItems, per render item:\n\
             CD3DX12_GPU_DESCRIPTOR_HANDLE tex(mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart());\n\
             tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize); // DiffuseSrvHeapIndex = {i}\n\
             cmdList->SetGraphicsRootDescriptorTable(0, tex);\n",
            i = t.heap_index,
        ),
        wgpu: "pass.set_bind_group(2, &texture_bind_group, &[]); // this material's texture and sampler\n\
               mesh.draw(&mut pass);\n"
            .to_owned(),
    }
}

fn shader_step(sampler: &SamplerDesc, plan: &SamplerPlan) -> CodeStep {
    let code = sampler_code(sampler, plan);
    CodeStep {
        id: "shader",
        title: "Sampling in the shader (HLSL)",
        d3d12: format!("Texture2D gDiffuseMap : register(t0);\n{}", code.hlsl),
        wgpu: code.wgsl,
    }
}

fn texconv_step(t: &TextureFacts) -> CodeStep {
    let full = crate::mip::full_mip_count(t.width, t.height);
    let mips = if t.mip_levels == full { "0".to_owned() } else { t.mip_levels.to_string() };
    let srgb = if t.dxgi_format.ends_with("_SRGB") { " -srgb" } else { "" };
    let stem = file_stem(&t.name);
    CodeStep {
        id: "texconv",
        title: "Making the DDS (texconv)",
        d3d12: format!(
            "texconv -f {fmt} -m {mips}{srgb} -w {w} -h {h} -o Textures {stem}.png\n\
             rem -f: the DXGI format; -m {mips}: {levels}; -srgb: the PNG and the output are sRGB\n",
            fmt = t.dxgi_format,
            w = t.width,
            h = t.height,
            levels = if mips == "0" { "the full mip chain".to_owned() } else { format!("{mips} mip levels") },
        ),
        wgpu: format!(
            "texel dds encode {stem}.png --format {enc}{srgb_flag}{mips_flag} --out {stem}.dds\n",
            enc = encode_name(&t.dxgi_format),
            srgb_flag = if srgb.is_empty() { "" } else { " --srgb" },
            mips_flag = if t.mip_levels > 1 { " --mips" } else { "" },
        ),
    }
}

/// The `texel dds encode --format` name nearest to a DXGI format.
fn encode_name(dxgi: &str) -> &'static str {
    match dxgi.split('_').next().unwrap_or("") {
        "BC1" => "bc1",
        "BC3" => "bc3",
        "BC5" => "bc5",
        "BC7" => "bc7",
        "B8G8R8A8" => "bgra8",
        _ => "rgba8",
    }
}

/// The back buffer a lit scene renders to in its colour space: the book's
/// UNORM swap chain, or the same buffer viewed as `_SRGB` (a flip-model
/// swap chain refuses `_SRGB` buffer formats, so the view carries it).
pub fn back_buffer_step(colour_space: crate::state::ColourSpace) -> CodeStep {
    use crate::state::ColourSpace;
    let lines = |lines: &[&str]| lines.iter().map(|line| format!("{line}\n")).collect::<String>();
    let (d3d12, wgpu) = match colour_space {
        ColourSpace::Book => (
            lines(&[
                "// D3DApp.h: the book's swap chain and every PSO use one format, without _SRGB.",
                "DXGI_FORMAT mBackBufferFormat = DXGI_FORMAT_R8G8B8A8_UNORM;",
                "// D3DApp::CreateSwapChain: sd.BufferDesc.Format = mBackBufferFormat;",
                "// BuildPSOs: opaquePsoDesc.RTVFormats[0] = mBackBufferFormat;",
                "// The pixel shader's result is the stored byte: lighting ran on the texels' stored values.",
            ]),
            lines(&[
                "// The scene target is always TextureFormat::Rgba8UnormSrgb (what the viewport, the CLI and",
                "// the tests read). As the book, lighting.wgsl's to_target writes srgb_to_linear(result),",
                "// whose sRGB encoding is the result itself: the byte the book's UNORM back buffer holds.",
            ]),
        ),
        ColourSpace::SrgbCorrect => (
            lines(&[
                "// A flip-model swap chain keeps its buffers UNORM; view them as _SRGB so that the",
                "// output merger encodes the shader's linear result.",
                "D3D12_RENDER_TARGET_VIEW_DESC rtvDesc = {};",
                "rtvDesc.Format = DXGI_FORMAT_R8G8B8A8_UNORM_SRGB;",
                "rtvDesc.ViewDimension = D3D12_RTV_DIMENSION_TEXTURE2D;",
                "CD3DX12_CPU_DESCRIPTOR_HANDLE rtvHeapHandle(mRtvHeap->GetCPUDescriptorHandleForHeapStart());",
                "for (UINT i = 0; i < SwapChainBufferCount; i++)",
                "{",
                "    ThrowIfFailed(mSwapChain->GetBuffer(i, IID_PPV_ARGS(&mSwapChainBuffer[i])));",
                "    md3dDevice->CreateRenderTargetView(mSwapChainBuffer[i].Get(), &rtvDesc, rtvHeapHandle);",
                "    rtvHeapHandle.Offset(1, mRtvDescriptorSize);",
                "}",
                "// BuildPSOs: opaquePsoDesc.RTVFormats[0] = DXGI_FORMAT_R8G8B8A8_UNORM_SRGB;",
                "// and the colour textures' SRVs use the _SRGB formats (texconv -srgb).",
            ]),
            lines(&[
                "// The scene target is TextureFormat::Rgba8UnormSrgb: the hardware encodes what",
                "// fs_main returns (to_target passes the linear result through).",
            ]),
        ),
    };
    CodeStep { id: "back-buffer", title: "The back buffer's format", d3d12, wgpu }
}

/// Every step, in the lecture's order; a lit scene adds its back buffer
/// in its colour space.
pub fn code_path(
    texture: &TextureFacts,
    sampler: &SamplerDesc,
    plan: &SamplerPlan,
    back_buffer: Option<crate::state::ColourSpace>,
) -> Vec<CodeStep> {
    let mut steps = vec![load_step(texture), heap_step(texture), srv_step(texture), root_signature_step(sampler)];
    steps.extend(back_buffer.map(back_buffer_step));
    steps.extend([draw_step(texture), shader_step(sampler, plan), texconv_step(texture)]);
    steps
}

/// The steps as one text (`texel code`), each under its title.
pub fn as_text(steps: &[CodeStep]) -> String {
    let mut text = String::new();
    for step in steps {
        let _ = write!(
            text,
            "// ===== {} =====\n// D3D12\n{}\n// wgpu / WGSL (what runs here)\n{}\n",
            step.title, step.d3d12, step.wgpu
        );
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler_plan::{BackendSupport, PlanOptions, plan};

    fn facts() -> TextureFacts {
        TextureFacts {
            name: "wood_crate.dds".into(),
            dxgi_format: "BC1_UNORM_SRGB".into(),
            wgpu_format: "Bc1RgbaUnormSrgb".into(),
            width: 512,
            height: 512,
            mip_levels: 10,
            heap_index: 0,
            heap_size: 1,
        }
    }

    #[test]
    fn the_srv_names_the_files_format_and_mips() {
        let s4 = StaticSamplerPreset::all()[4].desc;
        let web = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
        let steps = code_path(&facts(), &s4, &plan(&s4, web, PlanOptions::default()), None);
        assert!(steps.iter().all(|s| s.id != "back-buffer"), "an unlit scene has no back-buffer step");
        let srv = steps.iter().find(|s| s.id == "srv").expect("srv step");
        assert!(srv.d3d12.contains("srvDesc.Texture2D.MipLevels = 10;"), "{}", srv.d3d12);
        assert!(srv.d3d12.contains("srvDesc.Format = DXGI_FORMAT_BC1_UNORM_SRGB;"));
        assert!(srv.d3d12.contains("md3dDevice->CreateShaderResourceView(woodCrateTex.Get(), &srvDesc, hDescriptor);"));
        assert!(srv.wgpu.contains("mip_level_count: Some(10)"));
        let root = steps.iter().find(|s| s.id == "root-signature").expect("root signature");
        assert_eq!(root.d3d12.matches("    const CD3DX12_STATIC_SAMPLER_DESC ").count(), 6);
        assert!(root.d3d12.contains("anisotropicWrap(\n        4,"), "{}", root.d3d12);
        assert_eq!(root.d3d12.matches("<- the sampler on screen").count(), 1);
        assert!(root.d3d12.contains("2032"));
        let texconv = steps.iter().find(|s| s.id == "texconv").expect("texconv");
        assert!(texconv.d3d12.starts_with("texconv -f BC1_UNORM_SRGB -m 0 -srgb"), "{}", texconv.d3d12);
        let load = steps.iter().find(|s| s.id == "load").expect("load");
        assert!(load.d3d12.contains("CreateDDSTextureFromFile12"));
        assert!(as_text(&steps).contains("// ===== The SRV"));
    }

    #[test]
    fn the_back_buffer_follows_the_colour_space() {
        use crate::state::ColourSpace;
        let book = back_buffer_step(ColourSpace::Book);
        assert!(book.d3d12.contains("DXGI_FORMAT mBackBufferFormat = DXGI_FORMAT_R8G8B8A8_UNORM;"));
        assert!(!book.d3d12.contains("_SRGB;"));
        let srgb = back_buffer_step(ColourSpace::SrgbCorrect);
        assert!(srgb.d3d12.contains("rtvDesc.Format = DXGI_FORMAT_R8G8B8A8_UNORM_SRGB;"));
        assert!(srgb.d3d12.contains("CreateRenderTargetView(mSwapChainBuffer[i].Get(), &rtvDesc, rtvHeapHandle);"));
    }

    #[test]
    fn names_become_the_books_variables() {
        assert_eq!(variable("wood_crate.dds"), "woodCrateTex");
        assert_eq!(variable("C:\\t\\3d-bricks.png"), "t3dBricksTex");
        assert_eq!(variable(""), "diffuseTex");
    }
}
