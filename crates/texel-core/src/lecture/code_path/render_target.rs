//! Render to texture in the Crate demo (the lecture's "texture resources"
//! slide): one resource made with ALLOW_RENDER_TARGET and two descriptors
//! of it, a render-target view (OMSetRenderTargets draws into it) and a
//! shader resource view (SetGraphicsRootDescriptorTable samples it), with
//! the barriers between the two passes; and the wgpu that does the same.

use super::common::code_format;
use super::{Demo, Language, Listing, Placement, TextureFacts};

/// The SRV heap slot of the offscreen texture: after the wood (slot 0), which the first pass samples.
pub const OFFSCREEN_SLOT: u32 = 1;

/// Colors::LightSteelBlue, the first pass's clear colour, as the C++ writes it.
const CLEAR: &str = "const float clearColor[4] = { 0.690196f, 0.768627f, 0.870588f, 1.0f }; // Colors::LightSteelBlue";

const MEMBERS: &str = "// The offscreen texture, its depth buffer and the depth buffer's view.\n\
Microsoft::WRL::ComPtr<ID3D12Resource> mOffscreen;\n\
Microsoft::WRL::ComPtr<ID3D12Resource> mOffscreenDepth;\n\
CD3DX12_CPU_DESCRIPTOR_HANDLE mOffscreenDsv;\n";

/// The override of `D3DApp::CreateRtvAndDsvDescriptorHeaps`: one RTV and
/// one DSV more than the book's heaps hold (`SwapChainBufferCount` and 1).
fn heaps(class: &str) -> String {
    format!(
        "// D3DApp::InitDirect3D calls this virtual function, before OnResize. The book's makes an RTV\n\
         // heap of SwapChainBufferCount descriptors and a DSV heap of 1: one more of each here.\n\
         void {class}::CreateRtvAndDsvDescriptorHeaps()\n\
         {{\n\
         \x20   D3D12_DESCRIPTOR_HEAP_DESC rtvHeapDesc = {{}};\n\
         \x20   rtvHeapDesc.NumDescriptors = SwapChainBufferCount + 1; // the swap chain's buffers, then the offscreen texture\n\
         \x20   rtvHeapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_RTV;\n\
         \x20   rtvHeapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_NONE;\n\
         \x20   rtvHeapDesc.NodeMask = 0;\n\
         \x20   ThrowIfFailed(md3dDevice->CreateDescriptorHeap(&rtvHeapDesc, IID_PPV_ARGS(mRtvHeap.GetAddressOf())));\n\n\
         \x20   D3D12_DESCRIPTOR_HEAP_DESC dsvHeapDesc = {{}};\n\
         \x20   dsvHeapDesc.NumDescriptors = 2; // the screen's depth buffer, then the offscreen one\n\
         \x20   dsvHeapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_DSV;\n\
         \x20   dsvHeapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_NONE;\n\
         \x20   dsvHeapDesc.NodeMask = 0;\n\
         \x20   ThrowIfFailed(md3dDevice->CreateDescriptorHeap(&dsvHeapDesc, IID_PPV_ARGS(mDsvHeap.GetAddressOf())));\n\
         }}\n"
    )
}

/// The resource and its two views, at the end of BuildDescriptorHeaps (after
/// the SRV heap they are written into), and the heaps' override.
pub(super) fn creation(demo: Demo, t: &TextureFacts) -> Listing {
    let (format, _) = code_format(&t.dxgi_format);
    let (w, h) = (t.width, t.height);
    let code = format!(
        "// At the end of BuildDescriptorHeaps, after the wood's SRV, not in OnResize: D3DApp::Initialize\n\
         // calls OnResize before {class}::Initialize sets mCbvSrvDescriptorSize and makes the SRV heap,\n\
         // and this texture's {w} x {h} does not follow the window: nothing of it is made again on a resize.\n\
         // One texture, two descriptors. The resource may be drawn into (ALLOW_RENDER_TARGET)\n\
         // and is sampled like any texture; it has one mip level, as the book's RTT textures do.\n\
         D3D12_RESOURCE_DESC texDesc = {{}};\n\
         texDesc.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE2D;\n\
         texDesc.Width = {w};\n\
         texDesc.Height = {h};\n\
         texDesc.DepthOrArraySize = 1;\n\
         texDesc.MipLevels = 1;\n\
         texDesc.Format = DXGI_FORMAT_{format};\n\
         texDesc.SampleDesc.Count = 1;\n\
         texDesc.Layout = D3D12_TEXTURE_LAYOUT_UNKNOWN;\n\
         texDesc.Flags = D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET;\n\
         {CLEAR}\n\
         CD3DX12_CLEAR_VALUE optClear(DXGI_FORMAT_{format}, clearColor);\n\
         CD3DX12_HEAP_PROPERTIES defaultHeap(D3D12_HEAP_TYPE_DEFAULT);\n\
         ThrowIfFailed(md3dDevice->CreateCommittedResource(&defaultHeap, D3D12_HEAP_FLAG_NONE, &texDesc,\n\
         \x20   D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE, &optClear, IID_PPV_ARGS(&mOffscreen)));\n\n\
         // Descriptor 1, the render-target view: in the RTV heap after the swap chain's buffers\n\
         // (the CreateRtvAndDsvDescriptorHeaps override makes that heap SwapChainBufferCount + 1 large).\n\
         CD3DX12_CPU_DESCRIPTOR_HANDLE offscreenRtv(mRtvHeap->GetCPUDescriptorHandleForHeapStart(),\n\
         \x20   SwapChainBufferCount, mRtvDescriptorSize);\n\
         md3dDevice->CreateRenderTargetView(mOffscreen.Get(), nullptr, offscreenRtv);\n\n\
         // Descriptor 2, the shader resource view: in the shader-visible heap at slot {OFFSCREEN_SLOT},\n\
         // after the wood the first pass samples (the heap holds 2 SRVs).\n\
         D3D12_SHADER_RESOURCE_VIEW_DESC srvDesc = {{}};\n\
         srvDesc.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;\n\
         srvDesc.Format = DXGI_FORMAT_{format};\n\
         srvDesc.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;\n\
         srvDesc.Texture2D.MostDetailedMip = 0;\n\
         srvDesc.Texture2D.MipLevels = 1;\n\
         srvDesc.Texture2D.ResourceMinLODClamp = 0.0f;\n\
         CD3DX12_CPU_DESCRIPTOR_HANDLE offscreenSrv(mSrvDescriptorHeap->GetCPUDescriptorHandleForHeapStart(),\n\
         \x20   {OFFSCREEN_SLOT}, mCbvSrvDescriptorSize);\n\
         md3dDevice->CreateShaderResourceView(mOffscreen.Get(), &srvDesc, offscreenSrv);\n\n\
         // The first pass's own depth buffer ({w} x {h}) and its view, after the screen's in the DSV heap (of 2).\n\
         CD3DX12_RESOURCE_DESC depthDesc = CD3DX12_RESOURCE_DESC::Tex2D(DXGI_FORMAT_D24_UNORM_S8_UINT, {w}, {h}, 1, 1);\n\
         depthDesc.Flags = D3D12_RESOURCE_FLAG_ALLOW_DEPTH_STENCIL;\n\
         CD3DX12_CLEAR_VALUE depthClear(DXGI_FORMAT_D24_UNORM_S8_UINT, 1.0f, 0);\n\
         ThrowIfFailed(md3dDevice->CreateCommittedResource(&defaultHeap, D3D12_HEAP_FLAG_NONE, &depthDesc,\n\
         \x20   D3D12_RESOURCE_STATE_DEPTH_WRITE, &depthClear, IID_PPV_ARGS(&mOffscreenDepth)));\n\
         mOffscreenDsv = CD3DX12_CPU_DESCRIPTOR_HANDLE(mDsvHeap->GetCPUDescriptorHandleForHeapStart(), 1, mDsvDescriptorSize);\n\
         md3dDevice->CreateDepthStencilView(mOffscreenDepth.Get(), nullptr, mOffscreenDsv);\n",
        class = demo.class(),
    );
    Listing::new(Language::Cpp, demo)
        .part(
            Placement::Member { class: demo.class() },
            format!("{MEMBERS}void CreateRtvAndDsvDescriptorHeaps() override;\n"),
        )
        .part(Placement::File, heaps(demo.class()))
        .part(Placement::In { class: demo.class(), function: "BuildDescriptorHeaps" }, code)
        .part(Placement::In { class: demo.class(), function: "BuildMaterials" }, material())
}

/// The two passes in Draw, in place of its one DrawRenderItems: into the
/// texture through its RTV, then the screen, the box's material now the
/// one whose DiffuseSrvHeapIndex is the texture's SRV.
pub(super) fn passes(t: &TextureFacts) -> String {
    let (w, h) = (t.width, t.height);
    format!(
        "// Pass 1: the book's crate into the offscreen texture, through its RTV.\n\
         auto toRenderTarget = CD3DX12_RESOURCE_BARRIER::Transition(mOffscreen.Get(),\n\
         \x20   D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE, D3D12_RESOURCE_STATE_RENDER_TARGET);\n\
         mCommandList->ResourceBarrier(1, &toRenderTarget);\n\
         CD3DX12_CPU_DESCRIPTOR_HANDLE offscreenRtv(mRtvHeap->GetCPUDescriptorHandleForHeapStart(),\n\
         \x20   SwapChainBufferCount, mRtvDescriptorSize);\n\
         {CLEAR}\n\
         mCommandList->ClearRenderTargetView(offscreenRtv, clearColor, 0, nullptr);\n\
         mCommandList->ClearDepthStencilView(mOffscreenDsv, D3D12_CLEAR_FLAG_DEPTH | D3D12_CLEAR_FLAG_STENCIL, 1.0f, 0, 0, nullptr);\n\
         mCommandList->OMSetRenderTargets(1, &offscreenRtv, true, &mOffscreenDsv);\n\
         D3D12_VIEWPORT offscreenViewport = {{ 0.0f, 0.0f, {w}.0f, {h}.0f, 0.0f, 1.0f }};\n\
         D3D12_RECT offscreenScissor = {{ 0, 0, {w}, {h} }};\n\
         mCommandList->RSSetViewports(1, &offscreenViewport);\n\
         mCommandList->RSSetScissorRects(1, &offscreenScissor);\n\
         // (The pass constants of the book's camera would be bound here.) The box with the wood, slot 0:\n\
         mOpaqueRitems[0]->Mat = mMaterials[\"woodCrate\"].get();\n\
         DrawRenderItems(mCommandList.Get(), mOpaqueRitems);\n\
         auto toShaderResource = CD3DX12_RESOURCE_BARRIER::Transition(mOffscreen.Get(),\n\
         \x20   D3D12_RESOURCE_STATE_RENDER_TARGET, D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE);\n\
         mCommandList->ResourceBarrier(1, &toShaderResource);\n\n\
         // Pass 2: the back buffer. The box's material is now the one whose DiffuseSrvHeapIndex\n\
         // is {slot}, the offscreen texture's SRV, which DrawRenderItems binds with SetGraphicsRootDescriptorTable.\n\
         D3D12_CPU_DESCRIPTOR_HANDLE backBuffer = CurrentBackBufferView();\n\
         D3D12_CPU_DESCRIPTOR_HANDLE depthBuffer = DepthStencilView();\n\
         mCommandList->OMSetRenderTargets(1, &backBuffer, true, &depthBuffer);\n\
         mCommandList->RSSetViewports(1, &mScreenViewport);\n\
         mCommandList->RSSetScissorRects(1, &mScissorRect);\n\
         mOpaqueRitems[0]->Mat = mMaterials[\"offscreen\"].get();\n\
         DrawRenderItems(mCommandList.Get(), mOpaqueRitems);\n",
        slot = OFFSCREEN_SLOT,
    )
}

/// The box's second material: the offscreen texture's heap slot (BuildMaterials).
pub(super) fn material() -> String {
    format!(
        "// A second material for the box: its texture is the offscreen one (slot {OFFSCREEN_SLOT}).\n\
         auto offscreen = std::make_unique<Material>();\n\
         offscreen->Name = \"offscreen\";\n\
         offscreen->MatCBIndex = 1;\n\
         offscreen->DiffuseSrvHeapIndex = {OFFSCREEN_SLOT};\n\
         offscreen->DiffuseAlbedo = DirectX::XMFLOAT4(1.0f, 1.0f, 1.0f, 1.0f);\n\
         offscreen->FresnelR0 = DirectX::XMFLOAT3(0.05f, 0.05f, 0.05f);\n\
         offscreen->Roughness = 0.2f;\n\
         mMaterials[\"offscreen\"] = std::move(offscreen);\n"
    )
}

/// What runs here: one wgpu texture, a view to draw into and a view to sample.
pub(super) fn wgpu(t: &TextureFacts) -> String {
    format!(
        "// One texture with both usages; its two views play the RTV's and the SRV's parts.\n\
         let texture = device.create_texture(&wgpu::TextureDescriptor {{\n\
         \x20   label: Some(\"rendered_texture\"),\n\
         \x20   size: wgpu::Extent3d {{ width: {w}, height: {h}, depth_or_array_layers: 1 }},\n\
         \x20   mip_level_count: 1,\n\
         \x20   sample_count: 1,\n\
         \x20   dimension: wgpu::TextureDimension::D2,\n\
         \x20   format: wgpu::TextureFormat::Rgba8UnormSrgb,\n\
         \x20   usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,\n\
         \x20   view_formats: &[wgpu::TextureFormat::Rgba8Unorm],\n\
         }});\n\
         let target_view = texture.create_view(&Default::default()); // pass 1's colour attachment (the RTV)\n\
         let sampled_view = texture.create_view(&wgpu::TextureViewDescriptor {{\n\
         \x20   format: Some(wgpu::TextureFormat::{wf}), // {read}\n\
         \x20   ..Default::default()\n\
         }}); // pass 2's bind group (the SRV)\n\
         // No barrier to write: wgpu sees both uses in one command encoder and orders them.\n",
        w = t.width,
        h = t.height,
        wf = t.wgpu_format,
        read = if t.wgpu_format.ends_with("Srgb") {
            "_SRGB, as the SRV: decoded to linear when read"
        } else {
            "the bytes as stored, as the book's UNORM SRV"
        },
    )
}
