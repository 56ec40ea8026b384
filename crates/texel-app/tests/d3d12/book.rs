//! A model of the book's projects (Frank Luna's d3d12book: Common/d3dApp.cpp
//! and the Crate, TexColumns, TexWaves and NormalMap demos), written from
//! what their code does, for the run-time checks (`run_checks.rs`): the
//! start-up call order and which function makes each member, the heaps'
//! sizes and the descriptors the framework writes, the texture files with
//! what is known of their formats and mip counts, the materials and what
//! the render items use, and the shader files' declarations as the book
//! splits them. Nothing here is read from the code panel's generator.

use texel_core::lecture::code_path::Demo;

/// `D3DApp::SwapChainBufferCount`.
pub const SWAP_CHAIN_BUFFER_COUNT: u32 = 2;

/// The framework's start-up, in the order the calls happen, then the
/// per-frame functions. `D3DApp::Initialize` runs InitMainWindow and
/// InitDirect3D (which ends with the virtual CreateRtvAndDsvDescriptorHeaps),
/// then the virtual OnResize; only after it returns does the demo's
/// Initialize reset the command list, set mCbvSrvDescriptorSize and build
/// its resources. OnResize runs again on every resize (WM_SIZE, WM_EXITSIZEMOVE).
pub fn call_order(demo: Demo) -> Vec<&'static str> {
    let mut order = vec!["InitDirect3D", "CreateRtvAndDsvDescriptorHeaps", "OnResize", "Initialize", "LoadTextures"];
    order.extend(["BuildRootSignature", "BuildDescriptorHeaps", "BuildShadersAndInputLayout"]);
    match demo {
        Demo::TexWaves => order.extend(["BuildLandGeometry", "BuildWavesGeometry", "BuildBoxGeometry"]),
        _ => order.push("BuildShapeGeometry"),
    }
    order.extend(["BuildMaterials", "BuildRenderItems", "BuildFrameResources", "BuildPSOs"]);
    // Each frame, after start-up: Update's parts, then Draw (which calls DrawRenderItems).
    order.extend(["Update", "AnimateMaterials", "UpdateObjectCBs", "UpdateMaterialCBs", "UpdateMaterialBuffer"]);
    order.extend(["UpdateMainPassCB", "UpdateWaves", "Draw", "DrawRenderItems"]);
    order
}

/// The function of the book's that first gives each member a value.
pub fn made_by(demo: Demo, member: &str) -> Option<&'static str> {
    Some(match member {
        "md3dDevice"
        | "mFence"
        | "mCommandQueue"
        | "mDirectCmdListAlloc"
        | "mCommandList"
        | "mSwapChain"
        | "mRtvDescriptorSize"
        | "mDsvDescriptorSize"
        | "mCbvSrvUavDescriptorSize"
        | "m4xMsaaQuality"
        | "mBackBufferFormat"
        | "mDepthStencilFormat"
        | "mClientWidth"
        | "mClientHeight" => "InitDirect3D",
        "mRtvHeap" | "mDsvHeap" => "CreateRtvAndDsvDescriptorHeaps",
        "mSwapChainBuffer" | "mDepthStencilBuffer" | "mScreenViewport" | "mScissorRect" | "mProj" => "OnResize",
        "mCbvSrvDescriptorSize" => "Initialize",
        "mWaves" if demo == Demo::TexWaves => "Initialize",
        "mCamera" if demo == Demo::NormalMap => "Initialize",
        "mTextures" => "LoadTextures",
        "mRootSignature" => "BuildRootSignature",
        "mSrvDescriptorHeap" => "BuildDescriptorHeaps",
        "mSkyTexHeapIndex" if demo == Demo::NormalMap => "BuildDescriptorHeaps",
        "mShaders" | "mInputLayout" => "BuildShadersAndInputLayout",
        "mGeometries" => match demo {
            Demo::TexWaves => "BuildLandGeometry",
            _ => "BuildShapeGeometry",
        },
        "mMaterials" => "BuildMaterials",
        "mAllRitems" | "mOpaqueRitems" | "mRitemLayer" | "mWavesRitem" => "BuildRenderItems",
        "mFrameResources" => "BuildFrameResources",
        "mPSOs" | "mOpaquePSO" => "BuildPSOs",
        "mCurrFrameResource" | "mCurrFrameResourceIndex" => "Update",
        _ => return None,
    })
}

/// The descriptor heaps the framework makes, and how many descriptors each holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heap {
    Rtv,
    Dsv,
    Srv,
    Sampler,
}

impl Heap {
    /// The member that holds the heap.
    pub fn member(self) -> &'static str {
        match self {
            Heap::Rtv => "mRtvHeap",
            Heap::Dsv => "mDsvHeap",
            Heap::Srv => "mSrvDescriptorHeap",
            Heap::Sampler => "mSamplerHeap",
        }
    }

    pub fn from_member(member: &str) -> Option<Heap> {
        [Heap::Rtv, Heap::Dsv, Heap::Srv, Heap::Sampler].into_iter().find(|h| h.member() == member)
    }
}

/// The book's heap sizes: CreateRtvAndDsvDescriptorHeaps makes the RTV heap
/// SwapChainBufferCount large and the DSV heap 1; each demo's
/// BuildDescriptorHeaps its SRV heap. The book has no sampler heap.
pub fn heap_size(demo: Demo, heap: Heap) -> Option<u32> {
    match heap {
        Heap::Rtv => Some(SWAP_CHAIN_BUFFER_COUNT),
        Heap::Dsv => Some(1),
        Heap::Srv => Some(match demo {
            Demo::Crate => 1,
            Demo::TexColumns | Demo::TexWaves => 3,
            Demo::NormalMap => 10,
        }),
        Heap::Sampler => None,
    }
}

/// A texture file in the book's Textures folder, with what is known of it
/// (the files are binary; only some formats and mip counts are documented).
#[derive(Clone, Copy, Debug)]
pub struct BookFile {
    pub file: &'static str,
    pub format: Option<&'static str>,
    pub mips: Option<u32>,
}

const fn file(file: &'static str, format: Option<&'static str>, mips: Option<u32>) -> BookFile {
    BookFile { file, format, mips }
}

/// The files of the book's Textures folder the four demos load.
pub const BOOK_FILES: [BookFile; 12] = [
    file("WoodCrate01", Some("BC3_UNORM"), None),
    file("bricks", None, Some(1)),
    file("stone", None, Some(1)),
    file("tile", None, Some(1)),
    file("grass", None, None),
    file("water1", None, None),
    file("bricks2", None, None),
    file("bricks2_nmap", None, Some(1)),
    file("tile_nmap", None, Some(1)),
    file("white1x1", None, Some(1)),
    file("default_nmap", None, None),
    file("snowcube1024", None, None),
];

pub fn book_file(name: &str) -> Option<BookFile> {
    BOOK_FILES.iter().copied().find(|f| f.file == name)
}

/// What each demo's LoadTextures loads: (key, file), in heap order.
pub fn textures(demo: Demo) -> &'static [(&'static str, &'static str)] {
    match demo {
        Demo::Crate => &[("woodCrateTex", "WoodCrate01")],
        Demo::TexColumns => &[("bricksTex", "bricks"), ("stoneTex", "stone"), ("tileTex", "tile")],
        // The book's TexWaves loads WoodCrate01 for its box under the key fenceTex.
        Demo::TexWaves => &[("grassTex", "grass"), ("waterTex", "water1"), ("fenceTex", "WoodCrate01")],
        Demo::NormalMap => &[
            ("bricksDiffuseMap", "bricks2"),
            ("bricksNormalMap", "bricks2_nmap"),
            ("tileDiffuseMap", "tile"),
            ("tileNormalMap", "tile_nmap"),
            ("defaultDiffuseMap", "white1x1"),
            ("defaultNormalMap", "default_nmap"),
            ("skyCubeMap", "snowcube1024"),
        ],
    }
}

/// A material as BuildMaterials makes it: (name, MatCBIndex, DiffuseSrvHeapIndex, NormalSrvHeapIndex).
pub type BookMaterial = (&'static str, u32, u32, Option<u32>);

pub fn materials(demo: Demo) -> &'static [BookMaterial] {
    match demo {
        Demo::Crate => &[("woodCrate", 0, 0, None)],
        Demo::TexColumns => &[("bricks0", 0, 0, None), ("stone0", 1, 1, None), ("tile0", 2, 2, None)],
        Demo::TexWaves => &[("grass", 0, 0, None), ("water", 1, 1, None), ("wirefence", 2, 2, None)],
        // MatCBIndex 1 is unused; the sky's 4 is past the end of a material buffer of 4.
        Demo::NormalMap => {
            &[("bricks0", 0, 0, Some(1)), ("tile0", 2, 2, Some(3)), ("mirror0", 3, 4, Some(5)), ("sky", 4, 6, Some(7))]
        }
    }
}

/// The materials BuildRenderItems looks up by name (`mMaterials["sky"].get()`).
pub fn materials_used(demo: Demo) -> &'static [&'static str] {
    match demo {
        Demo::Crate => &["woodCrate"],
        Demo::TexColumns => &["bricks0", "stone0", "tile0"],
        Demo::TexWaves => &["grass", "water", "wirefence"],
        Demo::NormalMap => &["sky", "bricks0", "mirror0", "tile0"],
    }
}

/// The ObjectConstants fields the demo's shaders read (cbPerObject), which
/// UpdateObjectCBs writes.
pub fn object_constants(demo: Demo) -> &'static [&'static str] {
    match demo {
        Demo::NormalMap => &["World", "TexTransform", "MaterialIndex"],
        _ => &["World", "TexTransform"],
    }
}

/// One top-level HLSL item of the book's shader files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShaderItem {
    pub file: &'static str,
    pub name: &'static str,
    /// The register class, first register, count and space, for a resource or sampler.
    pub register: Option<(char, u32, u32, u32)>,
}

const fn item(file: &'static str, name: &'static str) -> ShaderItem {
    ShaderItem { file, name, register: None }
}

const fn reg(file: &'static str, name: &'static str, class: char, first: u32, count: u32, space: u32) -> ShaderItem {
    ShaderItem { file, name, register: Some((class, first, count, space)) }
}

const SIX_SAMPLERS: [(&str, u32); 6] = [
    ("gsamPointWrap", 0),
    ("gsamPointClamp", 1),
    ("gsamLinearWrap", 2),
    ("gsamLinearClamp", 3),
    ("gsamAnisotropicWrap", 4),
    ("gsamAnisotropicClamp", 5),
];

/// Every top-level item of the demo's shader files, with the file it is in.
/// Chapter 9: one Default.hlsl (including LightingUtil.hlsl); the Crate's
/// declares one sampler, gsamLinear at s0; TexWaves' (and TexColumns', which
/// the book ships with the same layout) the six. NormalMap: Default.hlsl
/// includes Common.hlsl, which holds the materials' data, the textures, the
/// samplers, the constant buffers and NormalSampleToWorldSpace.
pub fn shader_items(demo: Demo) -> Vec<ShaderItem> {
    let mut items = vec![
        item("LightingUtil.hlsl", "Light"),
        item("LightingUtil.hlsl", "Material"),
        item("LightingUtil.hlsl", "SchlickFresnel"),
        item("LightingUtil.hlsl", "ComputeLighting"),
    ];
    let (resources, ps) = match demo {
        Demo::NormalMap => ("Common.hlsl", "Default.hlsl"),
        _ => ("Default.hlsl", "Default.hlsl"),
    };
    match demo {
        Demo::NormalMap => {
            items.push(item(resources, "MaterialData"));
            items.push(reg(resources, "gCubeMap", 't', 0, 1, 0));
            items.push(reg(resources, "gTextureMaps", 't', 1, 10, 0));
            items.push(reg(resources, "gMaterialData", 't', 0, 1, 1));
            items.push(item(resources, "NormalSampleToWorldSpace"));
        }
        _ => {
            items.push(reg(resources, "gDiffuseMap", 't', 0, 1, 0));
            items.push(reg(resources, "cbMaterial", 'b', 2, 1, 0));
        }
    }
    match demo {
        Demo::Crate => items.push(reg(resources, "gsamLinear", 's', 0, 1, 0)),
        _ => items.extend(SIX_SAMPLERS.iter().map(|(name, r)| reg(resources, name, 's', *r, 1, 0))),
    }
    items.push(reg(resources, "cbPerObject", 'b', 0, 1, 0));
    items.push(reg(resources, "cbPass", 'b', 1, 1, 0));
    items.extend([item(ps, "VertexIn"), item(ps, "VertexOut"), item(ps, "VS"), item(ps, "PS")]);
    items
}

/// The shader files of the demo, in include order (what the compiler sees first comes first).
pub fn shader_files(demo: Demo) -> &'static [&'static str] {
    match demo {
        Demo::NormalMap => &["LightingUtil.hlsl", "Common.hlsl", "Default.hlsl"],
        _ => &["LightingUtil.hlsl", "Default.hlsl"],
    }
}

/// The locals the book's function has where a listing's lines go into it
/// (BuildMaterials' materials, BuildPSOs' pipeline description).
/// A local the lines make themselves (`auto water = ...`) takes the book's line's place.
pub fn locals(demo: Demo, function: &str, lines: &str) -> String {
    let own = |name: &str| lines.contains(&format!("auto {name} = ")) || lines.contains(&format!(" {name};"));
    match function {
        "BuildMaterials" => materials(demo)
            .iter()
            .filter(|(name, ..)| !own(name))
            .map(|(name, ..)| format!("auto {name} = std::make_unique<Material>();\n"))
            .collect(),
        "BuildPSOs" if !own("opaquePsoDesc") => "D3D12_GRAPHICS_PIPELINE_STATE_DESC opaquePsoDesc;\n".to_owned(),
        _ => String::new(),
    }
}
