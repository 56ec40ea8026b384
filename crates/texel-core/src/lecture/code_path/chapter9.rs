//! Chapter 9's layout (Crate, TexColumns, TexWaves): one SRV table at t0
//! (root parameter 0), cbPerObject b0, cbPass b1, cbMaterial b2, a
//! material's `DiffuseSrvHeapIndex`, the six static samplers; and what the
//! sampler on screen adds (a seventh static sampler, or a sampler heap with
//! its table as root parameter 4).

use super::book_files::{BookTexture, book_textures, stand_in_for};
use super::common::{code_format, file_stem, legacy_load_comment, srv_lines, variable, wgpu_texture};
use super::sampler::{self, SAMPLER_HEAP_MEMBER, book_preset_declaration, indent_lines, seventh_static_declaration};
use super::{CodeFacts, CodeStep, Demo, Language, Listing, Placement, StepInput, TextureFacts};
use crate::d3d12_sampler::{SamplerBinding, SamplerDesc, StaticSamplerPreset};
use std::fmt::Write as _;

/// The root parameter of the sampler table a heap sampler needs (after the book's four).
pub const SAMPLER_TABLE_PARAMETER: u32 = 4;

pub(super) fn steps(input: &StepInput<'_>) -> Vec<CodeStep> {
    let facts = input.facts;
    let Some(loaded) = &facts.first_pass else {
        return book_steps(input);
    };
    // Render to texture: the book's steps for the file the first pass samples
    // (its SRV at slot 0 of a heap of 2), then the texture drawn into with its
    // two views, and Draw's two passes.
    let book = CodeFacts { texture: loaded.clone(), ..facts.clone() };
    let mut steps = book_steps(&StepInput { facts: &book, ..*input });
    {
        let t = &facts.texture;
        let at = steps.iter().position(|step| step.id == "srv").map_or(steps.len(), |i| i + 1);
        steps.insert(
            at,
            CodeStep {
                id: "render-target",
                title: input.text.render_target,
                d3d12: super::render_target::creation(facts.demo, t),
                wgpu: super::render_target::wgpu(t),
            },
        );
        if let Some(draw) = steps.iter_mut().find(|step| step.id == "draw") {
            // Draw's one DrawRenderItems becomes the two passes.
            for part in &mut draw.d3d12.parts {
                if matches!(part.placement, Placement::In { function: "Draw", .. }) {
                    part.code = part.code.replace(
                        &format!("DrawRenderItems(mCommandList.Get(), {});\n", facts.demo.opaque_items()),
                        &super::render_target::passes(t),
                    );
                }
            }
            draw.wgpu = "// Two render passes in one encoder: pass 1's colour attachment is target_view,\n\
                         // pass 2 binds sampled_view in the box's bind group.\n\
                         rendered.draw(gpu, &mut encoder, &view, time);\n\
                         world.render(gpu, &mut encoder, &screen, &frame);\n"
                .to_owned();
        }
    }
    steps
}

/// The book's steps for a texture loaded from a DDS file.
fn book_steps(input: &StepInput<'_>) -> Vec<CodeStep> {
    let facts = input.facts;
    vec![
        CodeStep {
            id: "load",
            title: input.text.load,
            d3d12: load_listing(facts.demo, &loaded(facts.demo, &facts.texture, &facts.materials)),
            wgpu: wgpu_texture(&facts.texture),
        },
        CodeStep {
            id: "srv",
            title: input.text.srv,
            d3d12: descriptor_heaps(facts.demo, &facts.texture, &facts.materials, input.sampler),
            wgpu: "// WebGPU has no descriptor heaps: a bind group layout says what a group holds,\n\
                   // and each texture gets its own bind group (texture view, sampler, params).\n\
                   let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {\n\
                   \x20   label: Some(\"texture_layout\"),\n\
                   \x20   entries: &texel_render::sampling::layout_entries(0),\n\
                   });\n"
                .to_owned(),
        },
        CodeStep {
            id: "root-signature",
            title: input.text.root_signature,
            d3d12: root_signature(facts.demo, input.sampler),
            wgpu: "// Group 0: pass constants, group 1: object + material constants,\n\
                   // group 2: the texture (binding 0), its sampler (1) and SamplingParams (2).\n\
                   let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {\n\
                   \x20   label: Some(\"lit\"),\n\
                   \x20   bind_group_layouts: &[Some(&pass_layout), Some(&object_layout), Some(&texture_layout)],\n\
                   \x20   immediate_size: 0,\n\
                   });\n\
                   // Samplers are objects of their own, made per setting (texel_render::sampling::SamplerCache).\n"
                .to_owned(),
        },
        CodeStep {
            id: "draw",
            title: input.text.draw,
            d3d12: draw(facts.demo, &facts.texture, &facts.materials, input.sampler),
            wgpu: "pass.set_bind_group(2, &texture_bind_group, &[]); // this material's texture and sampler\n\
                   mesh.draw(&mut pass);\n"
                .to_owned(),
        },
        CodeStep {
            id: "shader",
            title: input.text.shader,
            d3d12: shader(facts.demo, &facts.texture, input.sampler),
            wgpu: crate::lecture::code_path::sampler_code::wgsl(
                input.sampler,
                input.plan,
                facts.texture.dimension,
                facts.texture.shown_layer,
            ),
        },
    ]
}

/// One texture LoadTextures loads and BuildDescriptorHeaps views: the
/// texture on screen (its facts), or one of the book's the demo needs beside it.
pub(super) struct Loaded<'a> {
    /// The key in `mTextures` and the listing's variable: `woodCrateTex`.
    pub key: String,
    /// The file in `../../Textures/`, without `.dds`.
    pub file: String,
    /// The texture on screen, or `None` for a book texture loaded as the book does.
    pub shown: Option<&'a TextureFacts>,
    /// The book's texture this one takes the place of (for a texture on screen that is not the book's own).
    pub replaces: Option<BookTexture>,
}

impl<'a> Loaded<'a> {
    /// One of the book's textures, loaded as the book does.
    pub fn book(book: BookTexture) -> Self {
        Loaded { key: book.key.to_owned(), file: book.file.to_owned(), shown: None, replaces: None }
    }

    /// The texture on screen under its own name, in the place of `replaces`.
    pub fn own(shown: &'a TextureFacts, replaces: Option<BookTexture>) -> Self {
        Loaded { key: variable(&shown.name), file: file_stem(&shown.name), shown: Some(shown), replaces }
    }
}

/// What `demo`'s LoadTextures loads for `shown` (the texture on screen) in
/// heap order: the book's textures of `materials` (a lit scene's, in heap
/// order), with `shown` in its slot under the book's key and file where it
/// is the book's own texture, under its own name in the book's key's place
/// otherwise; only `shown` where the scene has no materials (the sampler
/// labs, the DDS viewer: the Crate's one texture).
pub(super) fn loaded<'a>(demo: Demo, shown: &'a TextureFacts, materials: &[String]) -> Vec<Loaded<'a>> {
    let own = |replaces: Option<BookTexture>| match stand_in_for(demo, &shown.name) {
        Some(book) => Loaded { shown: Some(shown), ..Loaded::book(book) },
        None => Loaded::own(shown, replaces),
    };
    if materials.is_empty() {
        return vec![own(book_textures(demo).first().copied())];
    }
    materials
        .iter()
        .enumerate()
        .map(|(slot, material)| {
            let book = stand_in_for(demo, material);
            if slot as u32 == shown.heap_index {
                own(book)
            } else {
                match book {
                    Some(book) => Loaded::book(book),
                    None => Loaded { key: variable(material), file: file_stem(material), shown: None, replaces: None },
                }
            }
        })
        .collect()
}

/// `LoadTextures` of `textures`, each under its key and from its file.
pub(super) fn load_listing(demo: Demo, textures: &[Loaded<'_>]) -> Listing {
    let mut body = String::new();
    for (index, t) in textures.iter().enumerate() {
        let var = &t.key;
        if index > 0 {
            body.push('\n');
        }
        match t.shown {
            Some(shown) => {
                let (format, _) = code_format(&shown.dxgi_format);
                body.push_str(&indent_lines(&legacy_load_comment(shown), "    "));
                if let Some(book) = t.replaces {
                    let _ = writeln!(
                        body,
                        "    // The texture on screen, in the place of the book's {} ({}.dds): the texconv step makes {}.dds.",
                        book.key, book.file, t.file
                    );
                }
                let _ = writeln!(
                    body,
                    "    // On screen: DXGI_FORMAT_{format}, {w} x {h}{layers}, {m} mip level(s)",
                    w = shown.width,
                    h = shown.height,
                    layers = layers_note(shown),
                    m = shown.mip_levels,
                );
            }
            None => {
                let _ = writeln!(body, "    // As the book loads it: BuildDescriptorHeaps views it too.");
            }
        }
        let _ = write!(
            body,
            "    auto {var} = std::make_unique<Texture>();\n\
             \x20   {var}->Name = \"{var}\";\n\
             \x20   {var}->Filename = L\"../../Textures/{file}.dds\";\n\
             \x20   ThrowIfFailed(DirectX::CreateDDSTextureFromFile12(md3dDevice.Get(),\n\
             \x20       mCommandList.Get(), {var}->Filename.c_str(),\n\
             \x20       {var}->Resource, {var}->UploadHeap));\n\
             \x20   mTextures[{var}->Name] = std::move({var});\n",
            file = t.file,
        );
    }
    let code = format!(
        "// d3dUtil.h: struct Texture {{ std::string Name; std::wstring Filename;\n\
         //   Microsoft::WRL::ComPtr<ID3D12Resource> Resource, UploadHeap; }};\n\
         void {class}::LoadTextures()\n{{\n{body}}}\n",
        class = demo.class()
    );
    Listing::new(Language::Cpp, demo).part(Placement::File, code)
}

fn layers_note(t: &TextureFacts) -> String {
    use super::SrvDimension as D;
    match t.dimension {
        D::Texture2DArray { array_size } => format!(" x {array_size} slices"),
        D::TextureCube => " x 6 faces".to_owned(),
        D::TextureCubeArray { cubes } => format!(" x {cubes} cubes"),
        D::Texture3D { depth } => format!(" x {depth} (depth)"),
        D::Texture1D | D::Texture2D => String::new(),
    }
}

/// `BuildDescriptorHeaps`: the SRV heap, an SRV of every texture in its
/// slot (the texture on screen with its view, the others as the book makes
/// them), and a heap sampler where one is needed.
fn descriptor_heaps(demo: Demo, t: &TextureFacts, materials: &[String], desc: &SamplerDesc) -> Listing {
    let class = demo.class();
    let textures = loaded(demo, t, materials);
    let heap_size = t.heap_size.max(t.heap_index + 1).max(textures.len() as u32).max(1);
    let mut body = srv_heap_lines("one SRV per material's texture", heap_size);
    for l in &textures {
        let _ = writeln!(body, "    auto {key} = mTextures[\"{key}\"]->Resource;", key = l.key);
    }
    body.push_str(
        "\n    D3D12_SHADER_RESOURCE_VIEW_DESC srvDesc = {};\n\
         \x20   // The default mapping reads r, g, b and a as they are (D3D12_ENCODE_SHADER_4_COMPONENT_MAPPING(0, 1, 2, 3)).\n\
         \x20   srvDesc.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;\n",
    );
    let book_view = TextureFacts {
        dimension: super::SrvDimension::Texture2D,
        view: crate::srv_view::SrvView::default(),
        ..t.clone()
    };
    // The slot each texture goes to: the one on screen at its heap index, the others in order.
    let mut at = 0u32;
    for (index, l) in textures.iter().enumerate() {
        let slot = match l.shown {
            Some(shown) => shown.heap_index,
            None => index as u32,
        };
        if slot > at {
            let _ =
                writeln!(body, "\n    hDescriptor.Offset({}, mCbvSrvDescriptorSize); // heap slot {slot}", slot - at);
            at = slot;
        } else if index > 0 {
            body.push('\n');
        }
        let lines = match l.shown {
            Some(shown) => srv_lines(shown, &l.key, "    "),
            // The book's own texture: the whole resource, as the book views it.
            None => srv_lines(&book_view, &l.key, "    ")
                .lines()
                .map(|line| format!("{}\n", line.split(" // here").next().unwrap_or(line)))
                .collect(),
        };
        body.push_str(&lines);
        let _ = writeln!(
            body,
            "    md3dDevice->CreateShaderResourceView({key}.Get(), &srvDesc, hDescriptor);",
            key = l.key
        );
    }
    let heap = desc.binding() == SamplerBinding::Heap;
    if heap {
        body.push('\n');
        body.push_str(&sampler::sampler_heap_lines(desc, "    "));
    }
    let mut listing = Listing::new(Language::Cpp, demo);
    if heap {
        listing =
            listing.part(Placement::Member { class }, format!("// Beside mSrvDescriptorHeap:\n{SAMPLER_HEAP_MEMBER}"));
    }
    listing.part(Placement::File, format!("void {class}::BuildDescriptorHeaps()\n{{\n{body}}}\n"))
}

/// BuildDescriptorHeaps' first lines: the shader-visible SRV heap of `size`
/// descriptors (`what` says what they are) and the handle to its start.
pub(super) fn srv_heap_lines(what: &str, size: u32) -> String {
    format!(
        "    //\n\
         \x20   // The SRV heap: {what}.\n\
         \x20   //\n\
         \x20   D3D12_DESCRIPTOR_HEAP_DESC srvHeapDesc = {{}};\n\
         \x20   srvHeapDesc.NumDescriptors = {size};\n\
         \x20   srvHeapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;\n\
         \x20   srvHeapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;\n\
         \x20   ThrowIfFailed(md3dDevice->CreateDescriptorHeap(&srvHeapDesc, IID_PPV_ARGS(&mSrvDescriptorHeap)));\n\n\
         \x20   CD3DX12_CPU_DESCRIPTOR_HANDLE hDescriptor(mSrvDescriptorHeap->GetCPUDescriptorHandleForHeapStart());\n"
    )
}

/// The book's GetStaticSamplers, the six in full, the one on screen marked.
fn get_static_samplers(class: &str, current: Option<u32>) -> String {
    let mut text = format!(
        "std::array<const CD3DX12_STATIC_SAMPLER_DESC, 6> {class}::GetStaticSamplers()\n{{\n\
         \x20   // Static samplers live in the root signature: no sampler heap. A program may have at most\n\
         \x20   // D3D12_MAX_LIVE_STATIC_SAMPLERS (2032) unique ones across all its live root signatures,\n\
         \x20   // and each border is one of the five D3D12_STATIC_BORDER_COLORs (TRANSPARENT_BLACK,\n\
         \x20   // OPAQUE_BLACK, OPAQUE_WHITE, and OPAQUE_BLACK_UINT / OPAQUE_WHITE_UINT for integer textures).\n"
    );
    for preset in StaticSamplerPreset::all() {
        let mark = if current == Some(preset.register) { " <- the sampler on screen" } else { "" };
        text.push_str(&book_preset_declaration(preset, "    ", mark));
        text.push('\n');
    }
    text.push_str(
        "    return { pointWrap, pointClamp, linearWrap, linearClamp, anisotropicWrap, anisotropicClamp };\n}\n",
    );
    text
}

/// The lines of BuildRootSignature that gather the static samplers into
/// `samplers` (the book's six, and a seventh where the sampler needs one).
fn static_sampler_lines(desc: &SamplerDesc) -> String {
    match desc.binding() {
        SamplerBinding::SeventhStatic { .. } => format!(
            "    auto staticSamplers = GetStaticSamplers();\n\
             \x20   // The sampler on screen is none of the book's six, but a static sampler can hold it:\n\
             \x20   // a seventh at s6, passed with the six.\n\
             {}\
             \x20   std::array<CD3DX12_STATIC_SAMPLER_DESC, 7> samplers;\n\
             \x20   std::copy(staticSamplers.begin(), staticSamplers.end(), samplers.begin());\n\
             \x20   samplers[6] = custom;\n",
            seventh_static_declaration(desc, "    ")
        ),
        SamplerBinding::Book(_) | SamplerBinding::Heap => "    auto samplers = GetStaticSamplers();\n".to_owned(),
    }
}

/// The end of every BuildRootSignature: serialise and create.
const SERIALIZE_ROOT_SIGNATURE: &str = "\x20   Microsoft::WRL::ComPtr<ID3DBlob> serializedRootSig = nullptr;
    Microsoft::WRL::ComPtr<ID3DBlob> errorBlob = nullptr;
    HRESULT hr = D3D12SerializeRootSignature(&rootSigDesc, D3D_ROOT_SIGNATURE_VERSION_1,
        serializedRootSig.GetAddressOf(), errorBlob.GetAddressOf());
    if (errorBlob != nullptr)
        ::OutputDebugStringA((char*)errorBlob->GetBufferPointer());
    ThrowIfFailed(hr);

    ThrowIfFailed(md3dDevice->CreateRootSignature(0, serializedRootSig->GetBufferPointer(),
        serializedRootSig->GetBufferSize(), IID_PPV_ARGS(mRootSignature.GetAddressOf())));
";

/// `BuildRootSignature` of `demo`: the layout's descriptor ranges and root
/// parameters (`parameters[i]` initialises `slotRootParameter[i]`), then a
/// sampler table as one more parameter where a heap sampler needs it, the
/// static samplers, the description, and `GetStaticSamplers`.
pub(super) fn root_signature_listing(demo: Demo, ranges: &str, parameters: &[&str], desc: &SamplerDesc) -> Listing {
    let class = demo.class();
    let binding = desc.binding();
    let heap = binding == SamplerBinding::Heap;
    let count = parameters.len() + usize::from(heap);
    let mut body = ranges.to_owned();
    if heap {
        body.push_str(
            "    // The sampler on screen lives in a sampler heap: a table of one sampler at s6. (The slide's root\n\
             \x20   // signature puts its sampler table at index 1; here the book's parameters keep their indices and\n\
             \x20   // the table comes after them, so DrawRenderItems' SetGraphicsRoot* calls stay as the book has them.)\n\
             \x20   CD3DX12_DESCRIPTOR_RANGE samplerTable;\n\
             \x20   samplerTable.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SAMPLER, 1, 6); // one sampler at register s6\n",
        );
    }
    let _ = writeln!(body, "\n    CD3DX12_ROOT_PARAMETER slotRootParameter[{count}];");
    for (index, parameter) in parameters.iter().enumerate() {
        let _ = writeln!(body, "    slotRootParameter[{index}].{parameter}");
    }
    if heap {
        let _ = writeln!(
            body,
            "    slotRootParameter[{}].InitAsDescriptorTable(1, &samplerTable, D3D12_SHADER_VISIBILITY_PIXEL);",
            parameters.len()
        );
    }
    body.push('\n');
    body.push_str(&static_sampler_lines(desc));
    let _ = write!(
        body,
        "    CD3DX12_ROOT_SIGNATURE_DESC rootSigDesc({count}, slotRootParameter,\n\
         \x20       (UINT)samplers.size(), samplers.data(),\n\
         \x20       D3D12_ROOT_SIGNATURE_FLAG_ALLOW_INPUT_ASSEMBLER_INPUT_LAYOUT);\n\n\
         {SERIALIZE_ROOT_SIGNATURE}"
    );
    let current = match binding {
        SamplerBinding::Book(preset) => Some(preset.register),
        _ => None,
    };
    let code = format!("void {class}::BuildRootSignature()\n{{\n{body}}}\n\n{}", get_static_samplers(class, current));
    Listing::new(Language::Cpp, demo).part(Placement::File, code)
}

/// Chapter 9's root signature: the SRV table, cbPerObject, cbPass, cbMaterial.
fn root_signature(demo: Demo, desc: &SamplerDesc) -> Listing {
    root_signature_listing(
        demo,
        "    CD3DX12_DESCRIPTOR_RANGE texTable;\n\
         \x20   texTable.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 1, 0); // one SRV at register t0\n",
        &[
            "InitAsDescriptorTable(1, &texTable, D3D12_SHADER_VISIBILITY_PIXEL);",
            "InitAsConstantBufferView(0); // cbPerObject (b0)",
            "InitAsConstantBufferView(1); // cbPass (b1)",
            "InitAsConstantBufferView(2); // cbMaterial (b2)",
        ],
        desc,
    )
}

/// `Draw`'s first binding lines: the heaps (the sampler heap too where the
/// sampler needs one), the root signature and cbPass at root parameter `pass`.
pub(super) fn draw_head(desc: &SamplerDesc, pass: u32) -> String {
    let heaps = if desc.binding() == SamplerBinding::Heap {
        "mSrvDescriptorHeap.Get(), mSamplerHeap.Get() /* the member the SRV step adds */"
    } else {
        "mSrvDescriptorHeap.Get()"
    };
    format!(
        "// After OMSetRenderTargets:\n\
         ID3D12DescriptorHeap* descriptorHeaps[] = {{ {heaps} }};\n\
         mCommandList->SetDescriptorHeaps(_countof(descriptorHeaps), descriptorHeaps);\n\
         mCommandList->SetGraphicsRootSignature(mRootSignature.Get());\n\n\
         auto passCB = mCurrFrameResource->PassCB->Resource();\n\
         mCommandList->SetGraphicsRootConstantBufferView({pass}, passCB->GetGPUVirtualAddress()); // cbPass\n"
    )
}

/// The sampler table's binding at root parameter `parameter`, where a heap sampler needs one.
pub(super) fn sampler_table_binding(desc: &SamplerDesc, parameter: u32) -> String {
    if desc.binding() != SamplerBinding::Heap {
        return String::new();
    }
    format!(
        "// The sampler table: the one sampler at the start of the sampler heap.\n\
         mCommandList->SetGraphicsRootDescriptorTable({parameter}, mSamplerHeap->GetGPUDescriptorHandleForHeapStart());\n"
    )
}

/// `Draw`'s binding lines and `DrawRenderItems`.
fn draw(demo: Demo, t: &TextureFacts, materials: &[String], desc: &SamplerDesc) -> Listing {
    let class = demo.class();
    let mut draw = draw_head(desc, 2);
    draw.push_str(&sampler_table_binding(desc, SAMPLER_TABLE_PARAMETER));
    let _ = writeln!(draw, "\nDrawRenderItems(mCommandList.Get(), {});", demo.opaque_items());
    let material = materials.get(t.heap_index as usize).map_or("the material".to_owned(), |m| m.clone());
    let items = format!(
        "void {class}::DrawRenderItems(ID3D12GraphicsCommandList* cmdList, const std::vector<RenderItem*>& ritems)\n\
         {{\n\
         \x20   UINT objCBByteSize = d3dUtil::CalcConstantBufferByteSize(sizeof(ObjectConstants));\n\
         \x20   UINT matCBByteSize = d3dUtil::CalcConstantBufferByteSize(sizeof(MaterialConstants));\n\
         \x20   auto objectCB = mCurrFrameResource->ObjectCB->Resource();\n\
         \x20   auto matCB = mCurrFrameResource->MaterialCB->Resource();\n\n\
         \x20   for (size_t i = 0; i < ritems.size(); ++i)\n\
         \x20   {{\n\
         \x20       auto ri = ritems[i];\n\
         \x20       D3D12_VERTEX_BUFFER_VIEW vertexBufferView = ri->Geo->VertexBufferView();\n\
         \x20       D3D12_INDEX_BUFFER_VIEW indexBufferView = ri->Geo->IndexBufferView();\n\
         \x20       cmdList->IASetVertexBuffers(0, 1, &vertexBufferView);\n\
         \x20       cmdList->IASetIndexBuffer(&indexBufferView);\n\
         \x20       cmdList->IASetPrimitiveTopology(ri->PrimitiveType);\n\n\
         \x20       // The item's texture: its material's slot in the SRV heap ({material}: DiffuseSrvHeapIndex = {index}).\n\
         \x20       CD3DX12_GPU_DESCRIPTOR_HANDLE tex(mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart());\n\
         \x20       tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize);\n\n\
         \x20       D3D12_GPU_VIRTUAL_ADDRESS objCBAddress = objectCB->GetGPUVirtualAddress() + ri->ObjCBIndex*objCBByteSize;\n\
         \x20       D3D12_GPU_VIRTUAL_ADDRESS matCBAddress = matCB->GetGPUVirtualAddress() + ri->Mat->MatCBIndex*matCBByteSize;\n\n\
         \x20       cmdList->SetGraphicsRootDescriptorTable(0, tex);\n\
         \x20       cmdList->SetGraphicsRootConstantBufferView(1, objCBAddress); // cbPerObject\n\
         \x20       cmdList->SetGraphicsRootConstantBufferView(3, matCBAddress); // cbMaterial\n\n\
         \x20       cmdList->DrawIndexedInstanced(ri->IndexCount, 1, ri->StartIndexLocation, ri->BaseVertexLocation, 0);\n\
         \x20   }}\n\
         }}\n",
        index = t.heap_index,
    );
    Listing::new(Language::Cpp, demo).part(Placement::In { class, function: "Draw" }, draw).part(Placement::File, items)
}

/// Chapter 9's Default.hlsl: the texture and sampler declarations and the pixel shader.
fn shader(demo: Demo, t: &TextureFacts, desc: &SamplerDesc) -> Listing {
    let mut declarations = format!("{}    gDiffuseMap : register(t0);\n", t.dimension.hlsl_type());
    let binding = desc.binding();
    match (demo, binding) {
        (Demo::Crate, SamplerBinding::Book(preset)) if preset.register == 0 => declarations.push_str(
            "// The Crate's Default.hlsl declares one sampler, gsamLinear at s0; the root signature's s0 is\n\
             // pointWrap, so the book's crate is point-filtered:\n",
        ),
        (Demo::Crate, SamplerBinding::Book(_)) => declarations.push_str(
            "// The Crate's Default.hlsl declares only gsamLinear (s0); the sampler on screen is added beside it:\n",
        ),
        (_, SamplerBinding::Book(_)) => declarations
            .push_str("// The book's Default.hlsl declares all six static samplers (s0-s5); the one on screen:\n"),
        _ => {}
    }
    declarations.push_str(&sampler::hlsl_declaration(demo, desc));
    let sample = indent_lines(
        &sampler::sample_lines(demo, "gDiffuseMap", t.dimension, t.shown_layer, desc, "gDiffuseAlbedo"),
        "    ",
    );
    let ps = format!(
        "\nfloat4 PS(VertexOut pin) : SV_Target\n\
         {{\n\
         {sample}\n\
         \x20   // Interpolation shortens the normal: make it unit length again.\n\
         \x20   pin.NormalW = normalize(pin.NormalW);\n\
         \x20   float3 toEyeW = normalize(gEyePosW - pin.PosW);\n\n\
         \x20   float4 ambient = gAmbientLight * diffuseAlbedo;\n\
         \x20   const float shininess = 1.0f - gRoughness;\n\
         \x20   Material mat = {{ diffuseAlbedo, gFresnelR0, shininess }};\n\
         \x20   float3 shadowFactor = 1.0f;\n\
         \x20   float4 directLight = ComputeLighting(gLights, mat, pin.PosW, pin.NormalW, toEyeW, shadowFactor);\n\n\
         \x20   float4 litColor = ambient + directLight;\n\
         \x20   litColor.a = diffuseAlbedo.a; // alpha from the diffuse albedo\n\
         \x20   return litColor;\n\
         }}\n"
    );
    Listing::new(Language::Hlsl, demo)
        .part(Placement::ShaderFile { file: "Default.hlsl" }, format!("{declarations}{ps}"))
}
