//! Chapter 9's vertex: TexC beside the position and normal, in the vertex
//! struct, the input layout (TEXCOORD at byte offset 24) and the vertex
//! shader's input; the texture-coordinates lesson shows it beside the
//! vertex layout that runs here.

use super::{Demo, Language, Listing, Placement};

/// The byte offset of TexC in chapter 9's vertex: after a float3 position and a float3 normal.
pub const TEXC_OFFSET: u32 = 24;
/// The size of chapter 9's vertex in bytes (the input layout's stride).
pub const VERTEX_SIZE: u32 = 32;

/// Chapter 9's `Vertex` with TexC, its `mInputLayout` and the HLSL `VertexIn` (the Crate demo's).
pub fn texcoord_input_layout() -> (Listing, Listing) {
    let cpp = format!(
        "// FrameResource.h (chapter 9): the vertex gains its texture coordinates.\n\
         struct Vertex\n{{\n    DirectX::XMFLOAT3 Pos;\n    DirectX::XMFLOAT3 Normal;\n    DirectX::XMFLOAT2 TexC;\n}};\n\
         // 12 bytes of position and 12 of normal come first, so TexC starts at byte {TEXC_OFFSET}.\n\
         static_assert(offsetof(Vertex, TexC) == {TEXC_OFFSET}, \"TexC follows Pos and Normal\");\n\
         static_assert(sizeof(Vertex) == {VERTEX_SIZE}, \"the vertex buffer's stride\");\n"
    );
    let layout = format!(
        "mInputLayout =\n{{\n\
         \x20   {{ \"POSITION\", 0, DXGI_FORMAT_R32G32B32_FLOAT, 0, 0, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 }},\n\
         \x20   {{ \"NORMAL\", 0, DXGI_FORMAT_R32G32B32_FLOAT, 0, 12, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 }},\n\
         \x20   {{ \"TEXCOORD\", 0, DXGI_FORMAT_R32G32_FLOAT, 0, {TEXC_OFFSET}, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 }},\n\
         }};\n"
    );
    let hlsl = "// The Crate demo's Default.hlsl: TexC comes in with the vertex and goes out to the rasterizer.\n\
struct VertexIn\n{\n    float3 PosL    : POSITION;\n    float3 NormalL : NORMAL;\n    float2 TexC    : TEXCOORD;\n};\n\n\
struct VertexOut\n{\n    float4 PosH    : SV_POSITION;\n    float3 PosW    : POSITION;\n    float3 NormalW : NORMAL;\n    float2 TexC    : TEXCOORD;\n};\n";
    let vs = "// The texture coordinates pass through gTexTransform and gMatTransform; the rasterizer interpolates them.\n\
float4 texC = mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform);\n\
vout.TexC = mul(texC, gMatTransform).xy;\n";
    (
        Listing::new(Language::Cpp, Demo::Crate)
            .part(Placement::File, cpp)
            .part(Placement::In { class: Demo::Crate.class(), function: "BuildShadersAndInputLayout" }, layout),
        Listing::new(Language::Hlsl, Demo::Crate)
            .part(Placement::ShaderFile { file: "Default.hlsl" }, hlsl)
            .part(Placement::VertexShader, vs),
    )
}
