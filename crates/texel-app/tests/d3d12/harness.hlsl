// Texel Lab's stand-in for the book's shader files besides the code panel's
// listing: LightingUtil.hlsl's declarations (with bodies that only
// type-check); for chapter 9 the rest of Default.hlsl (the Crate's declares
// one sampler, gsamLinear at s0; TexColumns' and TexWaves' the six); for the
// NormalMap demo Common.hlsl (materials' data, the cube map, gTextureMaps[10],
// the six samplers, the constant buffers, NormalSampleToWorldSpace) and
// Default.hlsl's vertex structs. The test defines TEXEL_NORMAL_MAP or
// TEXEL_CRATE for the demo, TEXEL_HAS_<name> for what the listing declares
// in place of the book's item, and appends the listing (its Common.hlsl
// part first, then its Default.hlsl part).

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

// Common.hlsl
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
#ifndef TEXEL_HAS_gCubeMap
TextureCube gCubeMap : register(t0);
#endif
#ifndef TEXEL_HAS_gTextureMaps
Texture2D gTextureMaps[10] : register(t1);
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

// Default.hlsl of chapter 9
#ifndef TEXEL_HAS_gDiffuseMap
Texture2D gDiffuseMap : register(t0);
#endif
#ifdef TEXEL_CRATE
#ifndef TEXEL_HAS_gsamLinear
SamplerState gsamLinear : register(s0);
#endif
#endif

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

#ifndef TEXEL_CRATE
#ifndef TEXEL_HAS_gsamPointWrap
SamplerState gsamPointWrap : register(s0);
#endif
#ifndef TEXEL_HAS_gsamPointClamp
SamplerState gsamPointClamp : register(s1);
#endif
#ifndef TEXEL_HAS_gsamLinearWrap
SamplerState gsamLinearWrap : register(s2);
#endif
#ifndef TEXEL_HAS_gsamLinearClamp
SamplerState gsamLinearClamp : register(s3);
#endif
#ifndef TEXEL_HAS_gsamAnisotropicWrap
SamplerState gsamAnisotropicWrap : register(s4);
#endif
#ifndef TEXEL_HAS_gsamAnisotropicClamp
SamplerState gsamAnisotropicClamp : register(s5);
#endif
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

#if defined(TEXEL_NORMAL_MAP) && !defined(TEXEL_HAS_NormalSampleToWorldSpace)
float3 NormalSampleToWorldSpace(float3 normalMapSample, float3 unitNormalW, float3 tangentW)
{
    float3 normalT = 2.0f * normalMapSample - 1.0f;
    float3 N = unitNormalW;
    float3 T = normalize(tangentW - dot(tangentW, N) * N);
    return mul(normalT, float3x3(T, cross(N, T), N));
}
#endif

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
