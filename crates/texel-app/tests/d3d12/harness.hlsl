// Texel Lab's stand-in for what the book's Default.hlsl has besides the code
// panel's listing: LightingUtil.hlsl's declarations (with bodies that only
// type-check), the constant buffers, the vertex structs. The test defines
// TEXEL_NORMAL_MAP for the NormalMap demo (Common.hlsl), TEXEL_HAS_<name>
// for what the listing declares itself, and appends the listing.

#define MaxLights 16

struct Light
{
    float3 Strength;
    float FalloffStart;
    float3 Direction;
    float FalloffEnd;
    float3 Position;
    float SpotPower;
};

struct Material
{
    float4 DiffuseAlbedo;
    float3 FresnelR0;
    float Shininess;
};

float3 SchlickFresnel(float3 R0, float3 normal, float3 lightVec)
{
    float cosIncidentAngle = saturate(dot(normal, lightVec));
    float f0 = 1.0f - cosIncidentAngle;
    return R0 + (1.0f - R0) * (f0 * f0 * f0 * f0 * f0);
}

float4 ComputeLighting(Light gLights[MaxLights], Material mat, float3 pos, float3 normal, float3 toEye, float3 shadowFactor)
{
    return float4(mat.DiffuseAlbedo.rgb * gLights[0].Strength * dot(normal, toEye) * shadowFactor + pos * 0.0f, 0.0f);
}

#ifdef TEXEL_NORMAL_MAP

#ifndef TEXEL_HAS_MaterialData
struct MaterialData
{
    float4   DiffuseAlbedo;
    float3   FresnelR0;
    float    Roughness;
    float4x4 MatTransform;
    uint     DiffuseMapIndex;
    uint     NormalMapIndex;
    uint     MatPad1;
    uint     MatPad2;
};
#endif
#ifndef TEXEL_HAS_gMaterialData
StructuredBuffer<MaterialData> gMaterialData : register(t0, space1);
#endif

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
    float4x4 gTexTransform;
    uint gMaterialIndex;
    uint gObjPad0;
    uint gObjPad1;
    uint gObjPad2;
};

#else

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
    float4x4 gTexTransform;
};

cbuffer cbMaterial : register(b2)
{
    float4 gDiffuseAlbedo;
    float3 gFresnelR0;
    float  gRoughness;
    float4x4 gMatTransform;
};

#endif

cbuffer cbPass : register(b1)
{
    float4x4 gView;
    float4x4 gInvView;
    float4x4 gProj;
    float4x4 gInvProj;
    float4x4 gViewProj;
    float4x4 gInvViewProj;
    float3 gEyePosW;
    float cbPerObjectPad1;
    float2 gRenderTargetSize;
    float2 gInvRenderTargetSize;
    float gNearZ;
    float gFarZ;
    float gTotalTime;
    float gDeltaTime;
    float4 gAmbientLight;
    Light gLights[MaxLights];
};

#ifndef TEXEL_HAS_VertexIn
struct VertexIn
{
    float3 PosL    : POSITION;
    float3 NormalL : NORMAL;
    float2 TexC    : TEXCOORD;
#ifdef TEXEL_NORMAL_MAP
    float3 TangentU : TANGENT;
#endif
};
#endif

#ifndef TEXEL_HAS_VertexOut
struct VertexOut
{
    float4 PosH    : SV_POSITION;
    float3 PosW    : POSITION;
    float3 NormalW : NORMAL;
#ifdef TEXEL_NORMAL_MAP
    float3 TangentW : TANGENT;
#endif
    float2 TexC    : TEXCOORD;
};
#endif

// ---- the listing ----
