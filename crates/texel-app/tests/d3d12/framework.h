// Texel Lab's stand-in for the book's framework (Common/d3dApp.h, d3dUtil.h,
// MathHelper.h, UploadBuffer.h, GameTimer.h, DDSTextureLoader.h, the demo's
// FrameResource.h and App class) and for DirectXMath: declarations only, with
// the book's names and signatures, so that the code panel's C++ compiles in
// the place it goes (g++ -fsyntax-only: nothing is defined or linked).
//
// The test fills in, per translation unit:
//   TEXEL_DEMO_<Class>        which demo (CrateApp, TexColumnsApp, TexWavesApp, NormalMapApp)
//   /*TEXEL_MEMBERS(<Class>)*/ the members the listing adds to a class (and its excerpt functions)
//   TEXEL_HAS_<name>          a name the listing declares itself (the framework's is left out)

#ifndef _countof
#define _countof(array) (sizeof(array) / sizeof((array)[0]))
#endif

inline void OutputDebugStringA(const char*) {}

// d3dUtil.h: the book throws a DxException; what it throws does not matter here.
#define ThrowIfFailed(x)                                                                                             \
    {                                                                                                                \
        HRESULT hr__ = (x);                                                                                          \
        if (FAILED(hr__)) throw hr__;                                                                                \
    }

// DirectXMath, the parts the listings use.
namespace DirectX
{
struct XMFLOAT2 { float x, y; XMFLOAT2() = default; constexpr XMFLOAT2(float x_, float y_) : x(x_), y(y_) {} };
struct XMFLOAT3 { float x, y, z; XMFLOAT3() = default; constexpr XMFLOAT3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {} };
struct XMFLOAT4
{
    float x, y, z, w;
    XMFLOAT4() = default;
    constexpr XMFLOAT4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
};
struct XMFLOAT4X4
{
    float m[4][4];
    float operator()(size_t row, size_t column) const;
    float& operator()(size_t row, size_t column);
};
struct XMMATRIX { float r[4][4]; };
using FXMMATRIX = const XMMATRIX;
using CXMMATRIX = const XMMATRIX&;
XMMATRIX operator*(FXMMATRIX a, CXMMATRIX b);
XMMATRIX XMMatrixIdentity();
XMMATRIX XMMatrixScaling(float x, float y, float z);
XMMATRIX XMMatrixTranslation(float x, float y, float z);
XMMATRIX XMMatrixRotationZ(float angle);
XMMATRIX XMMatrixTranspose(FXMMATRIX m);
XMMATRIX XMLoadFloat4x4(const XMFLOAT4X4* source);
void XMStoreFloat4x4(XMFLOAT4X4* destination, FXMMATRIX m);
constexpr float XM_PI = 3.141592654f;
constexpr float XMConvertToRadians(float degrees) { return degrees * (XM_PI / 180.0f); }

// DDSTextureLoader.h (the book's, namespace DirectX).
enum DDS_ALPHA_MODE { DDS_ALPHA_MODE_UNKNOWN = 0 };
HRESULT CreateDDSTextureFromFile12(ID3D12Device* device, ID3D12GraphicsCommandList* cmdList,
    const wchar_t* szFileName, Microsoft::WRL::ComPtr<ID3D12Resource>& texture,
    Microsoft::WRL::ComPtr<ID3D12Resource>& textureUploadHeap, size_t maxsize = 0,
    DDS_ALPHA_MODE* alphaMode = nullptr);
} // namespace DirectX

using Microsoft::WRL::ComPtr;
using namespace DirectX;

// dxgi.h is not among the Linux DirectX-Headers: the one swap-chain call the listings make.
struct IDXGISwapChain : public IUnknown
{
    virtual HRESULT STDMETHODCALLTYPE GetBuffer(UINT Buffer, REFIID riid, void** ppSurface) = 0;
};

// MathHelper.h
class MathHelper
{
public:
    static XMFLOAT4X4 Identity4x4();
};

// GameTimer.h
class GameTimer
{
public:
    float TotalTime() const;
    float DeltaTime() const;
};

const int gNumFrameResources = 3;

// d3dUtil.h
class d3dUtil
{
public:
    static UINT CalcConstantBufferByteSize(UINT byteSize);
};

struct SubmeshGeometry
{
    UINT IndexCount = 0;
    UINT StartIndexLocation = 0;
    INT BaseVertexLocation = 0;
};

struct MeshGeometry
{
    std::string Name;
    D3D12_VERTEX_BUFFER_VIEW VertexBufferView() const;
    D3D12_INDEX_BUFFER_VIEW IndexBufferView() const;
    std::unordered_map<std::string, SubmeshGeometry> DrawArgs;
};

struct Material
{
    std::string Name;
    int MatCBIndex = -1;
    int DiffuseSrvHeapIndex = -1;
    int NormalSrvHeapIndex = -1;
    int NumFramesDirty = gNumFrameResources;
    XMFLOAT4 DiffuseAlbedo = { 1.0f, 1.0f, 1.0f, 1.0f };
    XMFLOAT3 FresnelR0 = { 0.01f, 0.01f, 0.01f };
    float Roughness = .25f;
    XMFLOAT4X4 MatTransform = MathHelper::Identity4x4();
};

struct Texture
{
    std::string Name;
    std::wstring Filename;
    Microsoft::WRL::ComPtr<ID3D12Resource> Resource = nullptr;
    Microsoft::WRL::ComPtr<ID3D12Resource> UploadHeap = nullptr;
};

// UploadBuffer.h
template <typename T>
class UploadBuffer
{
public:
    ID3D12Resource* Resource() const;
    void CopyData(int elementIndex, const T& data);
};

// The demo's FrameResource.h.
struct PassConstants
{
    XMFLOAT4X4 ViewProj = MathHelper::Identity4x4();
    XMFLOAT3 EyePosW = { 0.0f, 0.0f, 0.0f };
};

#if defined(TEXEL_DEMO_NormalMapApp)
struct ObjectConstants
{
    XMFLOAT4X4 World = MathHelper::Identity4x4();
    XMFLOAT4X4 TexTransform = MathHelper::Identity4x4();
    UINT MaterialIndex;
    UINT ObjPad0;
    UINT ObjPad1;
    UINT ObjPad2;
};

struct MaterialData
{
    XMFLOAT4 DiffuseAlbedo = { 1.0f, 1.0f, 1.0f, 1.0f };
    XMFLOAT3 FresnelR0 = { 0.01f, 0.01f, 0.01f };
    float Roughness = 64.0f;
    XMFLOAT4X4 MatTransform = MathHelper::Identity4x4();
    UINT DiffuseMapIndex = 0;
    UINT NormalMapIndex = 0;
    UINT MaterialPad1;
    UINT MaterialPad2;
};

#ifndef TEXEL_HAS_Vertex
struct Vertex
{
    XMFLOAT3 Pos;
    XMFLOAT3 Normal;
    XMFLOAT2 TexC;
    XMFLOAT3 TangentU;
};
#endif

struct FrameResource
{
    Microsoft::WRL::ComPtr<ID3D12CommandAllocator> CmdListAlloc;
    std::unique_ptr<UploadBuffer<PassConstants>> PassCB = nullptr;
    std::unique_ptr<UploadBuffer<MaterialData>> MaterialBuffer = nullptr;
    std::unique_ptr<UploadBuffer<ObjectConstants>> ObjectCB = nullptr;
    UINT64 Fence = 0;
};
#else
struct ObjectConstants
{
    XMFLOAT4X4 World = MathHelper::Identity4x4();
    XMFLOAT4X4 TexTransform = MathHelper::Identity4x4();
};

struct MaterialConstants
{
    XMFLOAT4 DiffuseAlbedo = { 1.0f, 1.0f, 1.0f, 1.0f };
    XMFLOAT3 FresnelR0 = { 0.01f, 0.01f, 0.01f };
    float Roughness = 0.25f;
    XMFLOAT4X4 MatTransform = MathHelper::Identity4x4();
};

#ifndef TEXEL_HAS_Vertex
struct Vertex
{
    XMFLOAT3 Pos;
    XMFLOAT3 Normal;
    XMFLOAT2 TexC;
};
#endif

struct FrameResource
{
    Microsoft::WRL::ComPtr<ID3D12CommandAllocator> CmdListAlloc;
    std::unique_ptr<UploadBuffer<PassConstants>> PassCB = nullptr;
    std::unique_ptr<UploadBuffer<MaterialConstants>> MaterialCB = nullptr;
    std::unique_ptr<UploadBuffer<ObjectConstants>> ObjectCB = nullptr;
    UINT64 Fence = 0;
};
#endif

// The demo's RenderItem.
struct RenderItem
{
    RenderItem() = default;
    XMFLOAT4X4 World = MathHelper::Identity4x4();
    XMFLOAT4X4 TexTransform = MathHelper::Identity4x4();
    int NumFramesDirty = gNumFrameResources;
    UINT ObjCBIndex = -1;
    Material* Mat = nullptr;
    MeshGeometry* Geo = nullptr;
    D3D12_PRIMITIVE_TOPOLOGY PrimitiveType = D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST;
    UINT IndexCount = 0;
    UINT StartIndexLocation = 0;
    int BaseVertexLocation = 0;
};

enum class RenderLayer : int
{
    Opaque = 0,
    Sky,
    Count
};

// d3dApp.h: the members the listings use.
class D3DApp
{
protected:
    virtual void OnResize();
    virtual void CreateRtvAndDsvDescriptorHeaps();

    static const int SwapChainBufferCount = 2;
    Microsoft::WRL::ComPtr<ID3D12Device> md3dDevice;
    Microsoft::WRL::ComPtr<IDXGISwapChain> mSwapChain;
    Microsoft::WRL::ComPtr<ID3D12GraphicsCommandList> mCommandList;
    Microsoft::WRL::ComPtr<ID3D12Resource> mSwapChainBuffer[SwapChainBufferCount];
    Microsoft::WRL::ComPtr<ID3D12DescriptorHeap> mRtvHeap;
    Microsoft::WRL::ComPtr<ID3D12DescriptorHeap> mDsvHeap;
    UINT mRtvDescriptorSize = 0;
    UINT mDsvDescriptorSize = 0;
    D3D12_VIEWPORT mScreenViewport;
    D3D12_RECT mScissorRect;
    D3D12_CPU_DESCRIPTOR_HANDLE CurrentBackBufferView() const;
    D3D12_CPU_DESCRIPTOR_HANDLE DepthStencilView() const;
    DXGI_FORMAT mBackBufferFormat = DXGI_FORMAT_R8G8B8A8_UNORM;
    DXGI_FORMAT mDepthStencilFormat = DXGI_FORMAT_D24_UNORM_S8_UINT;
    UINT mCbvSrvUavDescriptorSize = 0;
    /*TEXEL_MEMBERS(D3DApp)*/
};

// The demo's App class (CrateApp.cpp, TexColumnsApp.cpp, TexWavesApp.cpp, NormalMapApp.cpp).
class TEXEL_APP : public D3DApp
{
private:
    void OnResize() override;
    void Update(const GameTimer& gt);
    void Draw(const GameTimer& gt);
    void AnimateMaterials(const GameTimer& gt);
    void UpdateObjectCBs(const GameTimer& gt);
#if defined(TEXEL_DEMO_NormalMapApp)
    void UpdateMaterialBuffer(const GameTimer& gt);
#else
    void UpdateMaterialCBs(const GameTimer& gt);
#endif
    void UpdateMainPassCB(const GameTimer& gt);
    void LoadTextures();
    void BuildRootSignature();
    void BuildDescriptorHeaps();
    void BuildShadersAndInputLayout();
    void BuildShapeGeometry();
    void BuildPSOs();
    void BuildFrameResources();
    void BuildMaterials();
    void BuildRenderItems();
    void DrawRenderItems(ID3D12GraphicsCommandList* cmdList, const std::vector<RenderItem*>& ritems);
    std::array<const CD3DX12_STATIC_SAMPLER_DESC, 6> GetStaticSamplers();

    std::vector<std::unique_ptr<FrameResource>> mFrameResources;
    FrameResource* mCurrFrameResource = nullptr;
    int mCurrFrameResourceIndex = 0;
    UINT mCbvSrvDescriptorSize = 0;
    Microsoft::WRL::ComPtr<ID3D12RootSignature> mRootSignature = nullptr;
    Microsoft::WRL::ComPtr<ID3D12DescriptorHeap> mSrvDescriptorHeap = nullptr;
    std::unordered_map<std::string, std::unique_ptr<MeshGeometry>> mGeometries;
    std::unordered_map<std::string, std::unique_ptr<Material>> mMaterials;
    std::unordered_map<std::string, std::unique_ptr<Texture>> mTextures;
    std::vector<D3D12_INPUT_ELEMENT_DESC> mInputLayout;
    std::vector<std::unique_ptr<RenderItem>> mAllRitems;
#if defined(TEXEL_DEMO_CrateApp) || defined(TEXEL_DEMO_TexColumnsApp)
    std::vector<RenderItem*> mOpaqueRitems;
#else
    std::vector<RenderItem*> mRitemLayer[(int)RenderLayer::Count];
#endif
#if defined(TEXEL_DEMO_TexWavesApp)
    RenderItem* mWavesRitem = nullptr;
#endif
#if defined(TEXEL_DEMO_NormalMapApp)
    UINT mSkyTexHeapIndex = 0;
#endif
    /*TEXEL_MEMBERS(App)*/
};
