//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::words::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use crate::exercise::ExerciseText;
use crate::lesson::{LessonNotes, LessonText, Note};
use texel_core::words::language::Language;

#[derive(Debug)]
pub struct Words {
    /// The topic's name in the scene picker.
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
    /// The panel's section: the box's texture.
    pub texture_title: &'static str,
    pub texture_wood: &'static str,
    pub texture_coloured: &'static str,
    /// Under them.
    pub texture_note: &'static str,
    /// The render-to-texture switch.
    pub texture_rendered: &'static str,
}

pub static EN: Words = Words {
    title: "Crate",
    summary: "The book's Crate demo: a lit 1x1x1 box with a wood texture, point-filtered through s0 as the book's is",
    texture_title: "The box's texture",
    texture_wood: "The book's wood (its mips made when it is loaded)",
    texture_coloured: "A colour per mip level: red, orange, yellow, green, cyan, blue, purple",
    texture_note: "Each level of the coloured chain is one colour, so the picture shows which level the sampler reads where. A DDS file of your own (texconv, or texel dds encode) opens in Your texture.",
    texture_rendered: "Render to texture: the box samples the book's Crate drawn into a 512 x 512 texture first (its RTV, then its SRV)",
};

pub static KO: Words = Words {
    title: "상자 (Crate)",
    summary: "교재의 Crate 데모: 나무 텍스처를 입히고 조명한 1x1x1 상자, 교재처럼 s0(pointWrap)으로 점 필터링",
    texture_title: "상자의 텍스처",
    texture_wood: "교재의 나무 텍스처 (밉은 불러올 때 생성)",
    texture_coloured: "밉 수준마다 다른 색: 빨강, 주황, 노랑, 초록, 청록, 파랑, 보라",
    texture_note: "색 밉 체인은 수준마다 한 가지 색으로 칠해져 있어서, 샘플러가 어디서 어느 수준을 읽는지 그림으로 보입니다. 직접 만든 DDS 파일(texconv 또는 texel dds encode)은 '내 텍스처'에서 열 수 있습니다.",
    texture_rendered: "텍스처에 렌더링: 교재의 Crate를 먼저 512 x 512 텍스처에 그리고(RTV) 상자가 그 텍스처를 샘플링합니다(SRV)",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "texture-resources",
        title: "Texture resources: one texture, two descriptors",
        explanation: "A texture is a resource the pipeline can both write and read, through different views. Made with D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET, one texture gets a render-target view (RTV) in the RTV heap, which OMSetRenderTargets binds so a pass draws into it, and a shader resource view (SRV) in the shader-visible heap, which SetGraphicsRootDescriptorTable binds so a later pass samples it. Between the two passes a resource barrier moves it from RENDER_TARGET to PIXEL_SHADER_RESOURCE. Here the first pass draws the book's Crate into a 512 x 512 texture, and the box on screen samples that picture; the code panel shows the resource, both views and both passes.",
        formula: "OMSetRenderTargets(1, &offscreenRtv, true, &mOffscreenDsv);  ...  SetGraphicsRootDescriptorTable(0, CD3DX12_GPU_DESCRIPTOR_HANDLE(mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart(), 1, mCbvSrvDescriptorSize));",
        tries: &[
            "Come close: the rendered picture has 512 x 512 texels and one mip level, and s0's point filter shows them.",
            "Turn render to texture off: the box samples the wood loaded from its file, which needs only its SRV.",
        ],
    },
    LessonText {
        id: "srv-descriptor-heap",
        title: "SRVs and the descriptor heap",
        explanation: "A shader does not see a resource directly but through a view: a shader resource view (SRV) says which format, which mips and what kind of texture to read. Views live in a descriptor heap that is visible to shaders; CreateShaderResourceView writes one into a slot of the heap. The code panel shows the D3D12 C++ for the texture on screen beside the wgpu code that runs.",
        formula: "D3D12_SHADER_RESOURCE_VIEW_DESC { Format, ViewDimension, Texture2D.MipLevels, ... }",
        tries: &[
            "The book's crate samples through s0, pointWrap. Switch to linear filtering: the view stays the same, only the sampler changes.",
        ],
    },
    LessonText {
        id: "binding-to-the-pipeline",
        title: "Binding to the pipeline",
        explanation: "The root signature declares a descriptor table of one SRV at register t0; before drawing an item, SetGraphicsRootDescriptorTable points that table at the item's texture in the heap. In HLSL the texture is `Texture2D gDiffuseMap : register(t0)` and the sampler `SamplerState gsamLinear : register(s0)`. Each render item can point at a different heap slot, so each object gets its own texture.",
        formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize)",
        tries: &["Tile the texture twice: the same texture, a different texture transform per object."],
    },
    LessonText {
        id: "static-samplers",
        title: "Sampler objects and static samplers",
        explanation: "A sampler is its own object (D3D12_SAMPLER_DESC: filter, three address modes, LOD bias and clamps, anisotropy, comparison function, border colour). The book declares six static samplers s0 to s5 in the root signature (point, linear and anisotropic, each with WRAP and CLAMP), so no sampler heap is needed; a static sampler's border colour must be one of the five D3D12_STATIC_BORDER_COLOR values (transparent black, opaque black, opaque white, and two _UINT forms for integer textures). Pick presets in the sampler panel.",
        formula: "s0 pointWrap  s1 pointClamp  s2 linearWrap  s3 linearClamp  s4 anisotropicWrap  s5 anisotropicClamp",
        tries: &[
            "The book's crate is s0, pointWrap: single texels up close. Switch to linear filtering (s2's): they blend.",
            "CLAMP in u and v with the texture tiled 3 times: the edge texels stretch to the border.",
        ],
    },
    LessonText {
        id: "sampling-in-a-shader",
        title: "Sampling a texture in a shader",
        explanation: "The pixel shader reads the texture with gDiffuseMap.Sample(gsamLinear, pin.TexC): the sampler's settings, the texture and the interpolated coordinate decide the colour, and the GPU computes the derivatives for the LOD from neighbouring pixels. The sample then multiplies the material's DiffuseAlbedo before lighting. (The Crate demo's shader names its one sampler gsamLinear; from TexColumns on, the book's shaders declare all six static samplers and sample with gsamAnisotropicWrap, as in the formula.)",
        formula: "float4 diffuseAlbedo = gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC) * gDiffuseAlbedo;",
        tries: &[
            "Bias the LOD by +3: Sample reads a level about three steps smaller, and with s0's point filtering the crate turns blocky rather than blurred: each texel now covers about 8 x 8 texels of level 0.",
            "Move away with MaxLOD 0: without smaller levels the far crate aliases.",
        ],
    },
    LessonText {
        id: "crate-demo",
        title: "The Crate demo",
        explanation: "The book's Crate demo puts it together: a 1 × 1 × 1 box whose vertices carry positions, normals and texture coordinates, one texture in an SRV, the static samplers, and Blinn-Phong lighting with three directional lights. CreateBox gives each face's four corners the whole texture: seen from outside, (0, 0) at the top left, (1, 0) top right, (1, 1) bottom right and (0, 1) bottom left. The material's DiffuseAlbedo multiplies the texture sample.",
        formula: "litColor = ambient × albedo + Σ lights (diffuse + specular);  albedo = texture × DiffuseAlbedo",
        tries: &["Dim the key light to 0.1: the texture stays, only the lighting changes.", "Move the camera close."],
    },
    LessonText {
        id: "texture-transforms",
        title: "Texture transformations",
        explanation: "Texture coordinates can be transformed before sampling: the book multiplies (u, v, 0, 1) by gTexTransform (per object: tiling) and gMatTransform (per material: animation such as scrolling water). Scaling by 3 repeats the texture three times with WRAP; translating over time animates it.",
        formula: "texC = mul(mul(float4(vin.TexC, 0, 1), gTexTransform), gMatTransform).xy",
        tries: &["Rotate the texture by 45°.", "Scroll it: translate u by 0.25 per second."],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "texture-resources",
        title: "텍스처 리소스: 텍스처 하나, 서술자 둘",
        explanation: "텍스처는 파이프라인이 서로 다른 뷰를 통해 쓰기도 하고 읽기도 하는 리소스입니다. D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET으로 만든 텍스처 하나에 RTV 힙의 렌더 대상 뷰(RTV)와 셰이더에 보이는 힙의 셰이더 리소스 뷰(SRV)를 만듭니다. OMSetRenderTargets가 RTV를 바인딩하면 한 패스가 텍스처에 그리고, SetGraphicsRootDescriptorTable이 SRV를 바인딩하면 다음 패스가 그 텍스처를 샘플링합니다. 두 패스 사이에서는 리소스 장벽이 상태를 RENDER_TARGET에서 PIXEL_SHADER_RESOURCE로 바꿉니다. 여기서는 첫 패스가 교재의 Crate를 512 x 512 텍스처에 그리고, 화면의 상자가 그 그림을 샘플링합니다. 코드 패널에 리소스, 두 뷰, 두 패스가 나옵니다.",
        formula: "OMSetRenderTargets(1, &offscreenRtv, true, &mOffscreenDsv);  ...  SetGraphicsRootDescriptorTable(0, CD3DX12_GPU_DESCRIPTOR_HANDLE(mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart(), 1, mCbvSrvDescriptorSize));",
        tries: &[
            "가까이 다가가 보세요: 렌더링된 그림은 512 x 512 텍셀에 밉 수준이 하나이고, s0의 점 필터가 텍셀을 그대로 보여 줍니다.",
            "텍스처에 렌더링을 꺼 보세요: 상자가 파일에서 불러온 나무를 샘플링하며, 이 텍스처에는 SRV만 있으면 됩니다.",
        ],
    },
    LessonText {
        id: "srv-descriptor-heap",
        title: "SRV와 서술자 힙",
        explanation: "셰이더는 리소스를 직접 보지 않고 뷰를 통해 봅니다. 셰이더 리소스 뷰(SRV)는 어떤 포맷으로, 어떤 밉 수준을, 어떤 종류의 텍스처로 읽을지 정합니다. 뷰는 셰이더가 볼 수 있는 서술자 힙에 들어 있으며, CreateShaderResourceView가 힙의 한 슬롯에 뷰를 기록합니다. 코드 패널에는 화면의 텍스처에 대한 D3D12 C++ 코드와 실제로 실행되는 wgpu 코드가 나란히 표시됩니다.",
        formula: "D3D12_SHADER_RESOURCE_VIEW_DESC { Format, ViewDimension, Texture2D.MipLevels, ... }",
        tries: &[
            "교재의 상자는 s0, 즉 pointWrap으로 샘플링합니다. 선형 필터링으로 바꿔 보세요: 뷰는 그대로이고 샘플러만 바뀝니다.",
        ],
    },
    LessonText {
        id: "binding-to-the-pipeline",
        title: "파이프라인에 바인딩하기",
        explanation: "루트 서명(root signature)은 레지스터 t0에 SRV 하나를 두는 서술자 테이블을 선언합니다. 렌더 항목(render item)을 그리기 전에 SetGraphicsRootDescriptorTable로 그 테이블이 힙에 있는 해당 렌더 항목의 텍스처를 가리키게 합니다. HLSL에서 텍스처는 `Texture2D gDiffuseMap : register(t0)`, 샘플러는 `SamplerState gsamLinear : register(s0)`입니다. 렌더 항목마다 다른 힙 슬롯을 가리킬 수 있으므로 물체마다 다른 텍스처를 입힐 수 있습니다.",
        formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize)",
        tries: &["텍스처를 두 번 타일링해 보세요: 같은 텍스처라도 물체마다 텍스처 변환이 다를 수 있습니다."],
    },
    LessonText {
        id: "static-samplers",
        title: "샘플러 객체와 정적 샘플러",
        explanation: "샘플러는 별도의 객체입니다(D3D12_SAMPLER_DESC: 필터, 세 축의 주소 모드, LOD 바이어스와 범위 제한, 비등방성, 비교 함수, 테두리 색). 교재는 루트 서명에 정적 샘플러 s0~s5 여섯 개(점, 선형, 비등방성 필터 각각에 WRAP과 CLAMP)를 선언하므로 샘플러 힙이 필요 없습니다. 정적 샘플러의 테두리 색은 D3D12_STATIC_BORDER_COLOR 다섯 가지(투명한 검정, 불투명한 검정, 불투명한 흰색, 정수 텍스처용 _UINT 두 가지) 중 하나여야 합니다. 샘플러 패널에서 프리셋을 골라 보세요.",
        formula: "s0 pointWrap  s1 pointClamp  s2 linearWrap  s3 linearClamp  s4 anisotropicWrap  s5 anisotropicClamp",
        tries: &[
            "교재의 상자는 s0, 즉 pointWrap입니다: 가까이서 보면 텍셀 하나하나가 보입니다. 선형 필터링(s2의 필터)으로 바꿔 보세요: 텍셀이 섞입니다.",
            "텍스처를 3번 타일링한 상태에서 u와 v에 CLAMP를 써 보세요: 가장자리 텍셀이 면의 끝까지 늘어납니다.",
        ],
    },
    LessonText {
        id: "sampling-in-a-shader",
        title: "셰이더에서 텍스처 샘플링하기",
        explanation: "픽셀 셰이더는 gDiffuseMap.Sample(gsamLinear, pin.TexC)로 텍스처를 읽습니다. 샘플러의 설정, 텍스처, 보간된 좌표가 색을 결정하며, GPU는 LOD에 필요한 미분을 이웃 픽셀들로부터 계산합니다. 샘플링한 값에는 조명 계산 전에 재질의 DiffuseAlbedo를 곱합니다. (Crate 데모의 셰이더는 하나뿐인 샘플러를 gsamLinear라고 부릅니다. TexColumns부터 교재의 셰이더는 정적 샘플러 여섯 개를 모두 선언하고, 위 식처럼 gsamAnisotropicWrap으로 샘플링합니다.)",
        formula: "float4 diffuseAlbedo = gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC) * gDiffuseAlbedo;",
        tries: &[
            "LOD 바이어스를 +3으로 해 보세요: Sample이 세 단계쯤 작은 수준을 읽고, s0이 점 필터링이라 상자가 흐려지지 않고 큼직한 블록으로 보입니다. 이제 텍셀 하나가 수준 0의 텍셀 약 8 x 8개를 덮습니다.",
            "MaxLOD를 0으로 두고 멀리 물러나 보세요: 더 작은 수준이 없어서 먼 상자에 앨리어싱이 생깁니다.",
        ],
    },
    LessonText {
        id: "crate-demo",
        title: "Crate 데모",
        explanation: "교재의 Crate 데모는 지금까지의 내용을 하나로 모읍니다: 정점마다 위치, 법선, 텍스처 좌표가 있는 1 × 1 × 1 상자, SRV에 담긴 텍스처 하나, 정적 샘플러, 그리고 지향광 세 개를 쓰는 Blinn-Phong 조명입니다. CreateBox는 각 면의 네 모서리에 텍스처 전체를 줍니다: 바깥에서 볼 때 왼쪽 위 (0, 0), 오른쪽 위 (1, 0), 오른쪽 아래 (1, 1), 왼쪽 아래 (0, 1)입니다. 텍스처 샘플에 재질의 DiffuseAlbedo를 곱합니다.",
        formula: "litColor = ambient × albedo + Σ 광원 (diffuse + specular);  albedo = 텍스처 × DiffuseAlbedo",
        tries: &[
            "주 광원(key light)을 0.1로 어둡게 해 보세요: 텍스처는 그대로이고 조명만 바뀝니다.",
            "카메라를 가까이 가져가 보세요.",
        ],
    },
    LessonText {
        id: "texture-transforms",
        title: "텍스처 변환",
        explanation: "텍스처 좌표는 샘플링 전에 변환할 수 있습니다. 교재는 (u, v, 0, 1)에 gTexTransform(물체별: 타일링)과 gMatTransform(재질별: 흐르는 물 같은 애니메이션)을 곱합니다. 텍스처 좌표에 3을 곱하면(배율 3) WRAP에서 텍스처가 세 번 반복되어 작아 보이고, 시간에 따라 이동 변환하면 텍스처가 움직입니다.",
        formula: "texC = mul(mul(float4(vin.TexC, 0, 1), gTexTransform), gMatTransform).xy",
        tries: &["텍스처를 45° 회전해 보세요.", "텍스처가 흐르게 해 보세요: u를 초당 0.25만큼 이동합니다."],
    },
];

/// The lessons' words in `language`.
pub fn lessons(language: Language) -> &'static [LessonText] {
    match language {
        Language::En => LESSONS_EN,
        Language::Ko => LESSONS_KO,
    }
}

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_EN: &[ExerciseText] = &[
    ExerciseText {
        id: "mip-levels",
        title: "Which mip level is sampled (exercise 9.2)",
        statement: "The box now shows a chain whose every level is its own colour: make it yours by picking each level's colour in The box's texture (each must differ from its neighbours), or open a DDS of your own whose levels differ, such as one made with texel dds encode --levels from your own pictures, in Your texture to see the levels in your own pictures (Check measures λ on the coloured chain, so switch back to it before you press Check). Given names the target: MIP_POINT L2 means that the centre of your picture must read level 2 alone, MIP_LINEAR L1 × 0.50 + L2 × 0.50 that it must blend levels 1 and 2 half and half. Choose the sampler's filter and move the camera nearer or further until Now shows the target; λ is log2 of how many texels one pixel steps over, at your picture's own size. Check measures it; New problem gives the next target.",
        hints: &[
            "Each time the distance to the box doubles, a pixel covers twice as many texels: λ grows by 1.",
            "MIP_POINT reads the level nearest to λ; MIP_LINEAR reads the two levels around it, weighted by how far λ is from each.",
            "A bigger window has more pixels for the same box: λ is smaller there.",
        ],
        solution: "D3D12 takes λ = log2(max(‖(W·∂u/∂x, H·∂v/∂x)‖, ‖(W·∂u/∂y, H·∂v/∂y)‖)) for a W × H texture (the derivatives scaled to texels before the lengths are taken), adds MipLODBias and clamps it to [MinLOD, MaxLOD]; the filter's mip part then picks the nearest level or blends the two around λ. A chain drawn by hand (texel dds encode --levels, level 0 first) is how artists and engine programmers see which level shows where.",
        labels: &[],
        views: &[],
    },
    ExerciseText {
        id: "address-modes",
        title: "Address modes on the Crate (exercise 9.1)",
        statement: "The target picture shows the Crate with texture coordinates that run past 1 across each face, and an address mode (with BORDER, a border colour) that decides what is sampled outside [0, 1]. Reproduce it: scale the box's texture coordinates in the Texture transform section (gTexTransform, which the vertex shader applies to each vertex's coordinates), and choose the address modes, the border colour and the filter in the Sampler section. Check compares your Crate with the target from the same camera; New problem gives the next of five targets.",
        hints: &[
            "Count how often the texture repeats across a face, along u and along v: that is the scale of the texture coordinates.",
            "WRAP repeats the texture, MIRROR flips every other copy, CLAMP stretches the edge texels, BORDER fills with the border colour.",
            "Soft, blended texels come from a linear filter; the book's Crate samples through s0, point filtering.",
        ],
        solution: "The texture transform decides which coordinates each point gets; the address modes decide what a coordinate outside [0, 1] samples. In D3D12 they are the sampler's AddressU, AddressV and BorderColor, in a static sampler (GetStaticSamplers) or a sampler heap.",
        labels: &[],
        views: &["from the book's camera"],
    },
    ExerciseText {
        id: "fireball",
        title: "A fireball on every face (exercise 9.3)",
        statement: "Multitexturing: the pixel shader may read more than one texture. flare_map holds a fire and flare_alpha_map a grey mask, white in the middle and black at the edges; both are read through layer_sampler (linear filtering, WRAP). Edit exercise_colour, which the Crate's pixel shader calls where the book samples gDiffuseMap, so that it returns the component-wise product of the two, a fireball on each face. The lighting stays the book's. With a student id, Given may name a tint c: multiply the product by it as well. Your code is compiled as you type; press Check to compare your Crate with the solution's from two views.",
        hints: &[
            "Read the mask the way the fire is read: textureSample(flare_alpha_map, layer_sampler, uv).",
            "In WGSL (and HLSL), multiplying two vectors multiplies them component by component.",
        ],
        solution: "return fire * mask; the mask keeps the fire where it is white and removes it where it is black. In HLSL: return gFlareMap.Sample(gsamLinearWrap, pin.TexC) * gFlareAlphaMap.Sample(gsamLinearWrap, pin.TexC); with the two textures at t0 and t1 of the SRV table.",
        labels: &[],
        views: &["from the book's camera", "from behind the box"],
    },
    ExerciseText {
        id: "fireball-turning",
        title: "The fireball turning (exercise 9.4)",
        statement: "Turn the fireball of exercise 9.3 with time: rotate the texture coordinates about the face's centre (0.5, 0.5) by time radians (time is the scene's clock in seconds), turning +u toward +v, which is clockwise on the texture's image, since v points down it: (u, v) goes to (c u' - s v', s u' + c v') + (0.5, 0.5), where (u', v') = (u, v) - (0.5, 0.5), c = cos(time) and s = sin(time). Read both textures at the turned coordinates. With a student id, Given names your speed ω: turn by ω · time radians instead. Press Check to compare your Crate with the solution's at several times.",
        hints: &[
            "A rotation turns about the origin: move the centre to the origin first, rotate, then move it back.",
            "Rotating about (0, 0), the texture's corner, makes the fireball swing off the face.",
        ],
        solution: "Translate by -(0.5, 0.5), rotate, translate by (0.5, 0.5): the matrix T(-0.5) R(time) T(0.5) that the book's own solution builds on the CPU as gTexTransform (XMMatrixTranslation, XMMatrixRotationZ, XMMatrixTranslation) and the shader applies to every texture coordinate.",
        labels: &[],
        views: &["from the book's camera", "from behind the box"],
    },
];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_KO: &[ExerciseText] = &[
    ExerciseText {
        id: "mip-levels",
        title: "어느 밉 수준이 샘플링되는가 (연습문제 9.2)",
        statement: "이제 상자에는 수준마다 색이 다른 밉 체인이 입혀져 있습니다. '상자의 텍스처'에서 수준마다 색을 골라 나만의 체인을 만드세요(이웃한 수준과는 색이 달라야 합니다). 또는 직접 그린 그림들로 texel dds encode --levels를 써서 만든 파일처럼, 수준마다 내용이 다른 DDS 파일을 '내 텍스처'에서 열어 여러분의 그림으로 수준을 확인하세요(확인은 색 밉 체인으로 λ를 측정하므로, 확인을 누르기 전에 색 밉 체인으로 돌아가세요). 주어진 값이 목표입니다: MIP_POINT L2는 그림의 중앙이 수준 2만 읽어야 한다는 뜻이고, MIP_LINEAR L1 × 0.50 + L2 × 0.50은 수준 1과 2를 반씩 섞어야 한다는 뜻입니다. 샘플러의 필터를 고르고, '지금'에 표시되는 값이 목표와 같아질 때까지 카메라를 가까이 또는 멀리 옮기세요. λ는 한 픽셀을 건너갈 때 지나가는 텍셀 수의 log2이며, 여러분 화면에 그려진 그림의 실제 크기를 기준으로 합니다. 확인을 누르면 이 값을 측정하고, 새 문제를 누르면 다음 목표가 나옵니다.",
        hints: &[
            "상자까지의 거리가 두 배가 될 때마다 한 픽셀이 덮는 텍셀이 두 배가 됩니다: λ가 1 커집니다.",
            "MIP_POINT는 λ에 가장 가까운 수준을 읽고, MIP_LINEAR는 λ 양옆의 두 수준을 읽어, λ가 각 수준에서 떨어진 정도에 따른 가중치로 섞습니다.",
            "창이 크면 같은 상자를 더 많은 픽셀로 그립니다: 그래서 λ가 작아집니다.",
        ],
        solution: "D3D12는 W × H 텍스처에서 λ = log2(max(‖(W·∂u/∂x, H·∂v/∂x)‖, ‖(W·∂u/∂y, H·∂v/∂y)‖))를 구해(길이를 재기 전에 미분을 텍셀 단위로 늘립니다) MipLODBias를 더하고 [MinLOD, MaxLOD] 범위로 제한합니다. 그다음 필터의 밉 부분이 가장 가까운 수준을 고르거나 λ 양옆의 두 수준을 섞습니다. 아티스트와 엔진 프로그래머는 이렇게 손으로 그린 체인(texel dds encode --levels, 수준 0부터)으로 어느 수준이 어디에 보이는지 확인합니다.",
        labels: &[],
        views: &[],
    },
    ExerciseText {
        id: "address-modes",
        title: "상자의 주소 모드 (연습문제 9.1)",
        statement: "목표 그림은 각 면에서 텍스처 좌표가 1을 넘어가는 상자를 보여 주며, [0, 1] 밖에서 무엇을 샘플링할지는 주소 모드(BORDER라면 테두리 색)가 정합니다. 이 그림을 재현하세요: 텍스처 변환 섹션의 gTexTransform(정점 셰이더가 각 정점의 좌표에 적용하는 행렬)으로 상자의 텍스처 좌표에 배율을 곱하고, 샘플러 섹션에서 주소 모드, 테두리 색, 필터를 고르세요. 확인을 누르면 같은 카메라 시점에서 여러분의 상자와 목표를 비교합니다. 새 문제를 누르면 다섯 목표 중 다음 목표가 나옵니다.",
        hints: &[
            "한 면에서 u 방향과 v 방향으로 텍스처가 몇 번 반복되는지 세어 보세요: 그것이 텍스처 좌표의 배율입니다.",
            "WRAP은 텍스처를 반복하고, MIRROR는 하나 걸러 하나씩 뒤집고, CLAMP는 가장자리 텍셀을 늘이고, BORDER는 테두리 색으로 채웁니다.",
            "부드럽게 섞인 텍셀은 선형 필터에서 나옵니다. 교재의 상자는 s0, 즉 점 필터링으로 샘플링합니다.",
        ],
        solution: "텍스처 변환은 각 점이 어떤 좌표를 받을지 정하고, 주소 모드는 [0, 1] 밖의 좌표가 무엇을 샘플링할지 정합니다. D3D12에서 주소 모드와 테두리 색은 정적 샘플러(GetStaticSamplers)나 샘플러 힙에 있는 샘플러의 AddressU, AddressV, BorderColor입니다.",
        labels: &[],
        views: &["교재 카메라 시점"],
    },
    ExerciseText {
        id: "fireball",
        title: "모든 면에 불덩이 (연습문제 9.3)",
        statement: "다중 텍스처링: 픽셀 셰이더는 텍스처를 여러 개 읽을 수 있습니다. flare_map에는 불꽃이, flare_alpha_map에는 가운데가 흰색이고 가장자리가 검은색인 회색조 마스크가 있습니다. 두 텍스처 모두 layer_sampler(선형 필터링, WRAP)로 읽습니다. 상자의 픽셀 셰이더는 교재가 gDiffuseMap을 샘플링하는 자리에서 exercise_colour를 호출합니다. 이 함수를 고쳐 두 텍스처의 성분별 곱을 반환하게 하면 각 면에 불덩이가 나타납니다. 조명은 교재 그대로입니다. 수강생 번호를 적었다면 '주어진 값'에 색 c가 나올 수 있습니다: 그때는 곱에 c도 곱하세요. 코드는 입력하는 동안 컴파일됩니다. 확인을 누르면 두 시점에서 여러분의 상자와 정답 상자를 비교합니다.",
        hints: &[
            "마스크도 불꽃과 같은 방법으로 읽으세요: textureSample(flare_alpha_map, layer_sampler, uv).",
            "WGSL(그리고 HLSL)에서 두 벡터를 곱하면 성분별로 곱해집니다.",
        ],
        solution: "return fire * mask; 마스크가 흰 곳에서는 불꽃이 남고 검은 곳에서는 사라집니다. HLSL로는 두 텍스처를 SRV 테이블의 t0와 t1에 두고 return gFlareMap.Sample(gsamLinearWrap, pin.TexC) * gFlareAlphaMap.Sample(gsamLinearWrap, pin.TexC);입니다.",
        labels: &[],
        views: &["교재 카메라 시점", "상자 뒤쪽 시점"],
    },
    ExerciseText {
        id: "fireball-turning",
        title: "회전하는 불덩이 (연습문제 9.4)",
        statement: "연습문제 9.3의 불덩이를 시간에 따라 회전시키세요: 텍스처 좌표를 면의 중심 (0.5, 0.5)을 기준으로 time 라디안(time은 장면의 시계, 단위는 초)만큼 +u를 +v 쪽으로 회전합니다. v가 텍스처 이미지의 아래쪽을 향하므로 이미지에서는 시계 방향입니다. (u', v') = (u, v) - (0.5, 0.5), c = cos(time), s = sin(time)일 때 (u, v)는 (c u' - s v', s u' + c v') + (0.5, 0.5)가 됩니다. 두 텍스처 모두 회전한 좌표에서 읽으세요. 수강생 번호를 적었다면 '주어진 값'에 여러분의 속도 ω가 나옵니다: 그때는 ω · time 라디안만큼 회전하세요. 확인을 누르면 여러 시각에서 여러분의 상자와 정답 상자를 비교합니다.",
        hints: &[
            "회전은 원점을 중심으로 일어납니다: 먼저 면의 중심을 원점으로 옮기고, 회전한 다음, 다시 제자리로 옮기세요.",
            "텍스처의 모서리인 (0, 0)을 기준으로 회전하면 불덩이가 면 밖으로 휘돌아 나갑니다.",
        ],
        solution: "-(0.5, 0.5)만큼 이동하고, 회전하고, (0.5, 0.5)만큼 이동합니다. 이것이 교재의 풀이가 CPU에서 gTexTransform으로 만드는 행렬 T(-0.5) R(time) T(0.5)(XMMatrixTranslation, XMMatrixRotationZ, XMMatrixTranslation)이며, 셰이더는 이 행렬을 모든 텍스처 좌표에 적용합니다.",
        labels: &[],
        views: &["교재 카메라 시점", "상자 뒤쪽 시점"],
    },
];

/// The words of `exercises.rs` in `language`.
pub fn exercises(language: Language) -> &'static [ExerciseText] {
    match language {
        Language::En => EXERCISES_EN,
        Language::Ko => EXERCISES_KO,
    }
}

/// The words in `language`.
pub fn of(language: Language) -> &'static Words {
    match language {
        Language::En => &EN,
        Language::Ko => &KO,
    }
}

/// The words in the UI's language.
#[cfg(feature = "ui")]
pub fn ui() -> &'static Words {
    of(texel_ui::i18n::language())
}

/// The presenter's notes on `lessons.rs`, lesson for lesson: for its start
/// and each try step, what the audience sees and what to point at.
pub static NOTES_EN: &[LessonNotes] = &[
    LessonNotes {
        id: "texture-resources",
        steps: &[
            Note {
                shows: "The box is covered with a picture of the book's Crate: pass 1 drew the crate into a 512 x 512 texture, pass 2 samples that texture on every face.",
                point_at: "Point at the code panel's first step: one CreateCommittedResource with ALLOW_RENDER_TARGET, then CreateRenderTargetView and CreateShaderResourceView of the same resource.",
            },
            Note {
                shows: "The camera close to a face: the rendered picture's texels show as squares (one mip level, point-filtered through s0).",
                point_at: "Point at the Draw step: the two barriers, RENDER_TARGET before pass 1 and PIXEL_SHADER_RESOURCE before pass 2.",
            },
            Note {
                shows: "Render to texture off: the box shows the wood again, a texture loaded from its DDS file.",
                point_at: "Point at the code panel: LoadTextures and one SRV are back; a texture that is only read needs no RTV.",
            },
        ],
    },
    LessonNotes {
        id: "srv-descriptor-heap",
        steps: &[
            Note {
                shows: "The book's Crate: the wood texture on the 1 × 1 × 1 box, sampled through s0 pointWrap; the code panel shows its SRV description.",
                point_at: "Point at the code panel's D3D12_SHADER_RESOURCE_VIEW_DESC: Format, ViewDimension and MipLevels describe this texture.",
            },
            Note {
                shows: "Filter MIN_MAG_MIP_LINEAR: the same wood texture, now with neighbouring texels blended instead of point-sampled.",
                point_at: "Point at the code panel: the SRV and its heap slot are unchanged; only the sampler's Filter differs.",
            },
        ],
    },
    LessonNotes {
        id: "binding-to-the-pipeline",
        steps: &[
            Note {
                shows: "The Crate with its one texture: every face shows the whole wood texture once, uv 0 to 1.",
                point_at: "Point at the code panel: SetGraphicsRootDescriptorTable binds the texture's heap slot to t0; gsamLinear is s0.",
            },
            Note {
                shows: "The box's texture transform scales uv by 2: every face now shows the wood 2 × 2 times (WRAP).",
                point_at: "Point at one face's four copies: the same SRV in the same heap slot; only gTexTransform changed.",
            },
        ],
    },
    LessonNotes {
        id: "static-samplers",
        steps: &[
            Note {
                shows: "The camera 1.2 from the box's centre, facing its front face: under s0 pointWrap the wood's single texels show as small squares.",
                point_at: "Point at a texel's hard edge: MIN_MAG_MIP_POINT takes the nearest texel, with no blending.",
            },
            Note {
                shows: "Filter MIN_MAG_MIP_LINEAR (s2 linearWrap's filter): the same texels now blend smoothly into one another.",
                point_at: "Point where the squares were: bilinear filtering mixes the nearest 2 × 2 texels by distance.",
            },
            Note {
                shows: "uv scaled by 3 and AddressU and AddressV CLAMP: the crate shows once in the corner, then its edge texels stretch to the face's edges.",
                point_at: "Point right of u = 1, a third of the way across the face: the last column of texels is smeared to the face's edge.",
            },
        ],
    },
    LessonNotes {
        id: "sampling-in-a-shader",
        steps: &[
            Note {
                shows: "The Crate as the book draws it: Sample(gsamLinear, pin.TexC) through s0 pointWrap, times DiffuseAlbedo, then lit.",
                point_at: "Point at the Sample line in the code panel: the texture, the sampler and the interpolated TexC decide each pixel's colour.",
            },
            Note {
                shows: "MipLODBias +3: every pixel reads a level about three steps smaller, so the wood loses its fine grain and turns blocky.",
                point_at: "Point at the grain: L = LOD + 3, so a level 8 times smaller per side is stretched over the face.",
            },
            Note {
                shows: "MaxLOD 0 and the camera at radius 6: L is clamped to 0, so the small, far crate reads level 0 only; the +3 bias no longer matters.",
                point_at: "Point at the far crate's grain: point-sampled level 0 aliases; orbit a little to show it shimmer.",
            },
        ],
    },
    LessonNotes {
        id: "crate-demo",
        steps: &[
            Note {
                shows: "The Crate demo: the textured box under three directional lights (0.6, 0.3, 0.15) plus ambient (0.25, 0.25, 0.35).",
                point_at: "Compare the brightest face with the darker ones: the same texture, a different N·L; albedo = texture × DiffuseAlbedo.",
            },
            Note {
                shows: "The key light dimmed from 0.6 to 0.1: the faces it lit darken, while the wood pattern stays exactly the same.",
                point_at: "Point at the wood on a darkened face: the texture sample is unchanged; only the lighting term shrank.",
            },
            Note {
                shows: "The camera moved in to radius 1.5 (key light still 0.1): the box fills the view and each wood texel is larger on screen.",
                point_at: "Point at the nearest face: a texel now covers more than one pixel, so pointWrap's hard texel edges begin to show.",
            },
        ],
    },
    LessonNotes {
        id: "texture-transforms",
        steps: &[
            Note {
                shows: "gTexTransform scales the box's uv by 3: every face shows the crate's boards 3 × 3 times, repeated by WRAP.",
                point_at: "Count the copies along one edge: three; the vertex shader computes texC = (uv, 0, 1) × gTexTransform × gMatTransform.",
            },
            Note {
                shows: "Rotation 45° about uv (0, 0), after the ×3 scale: the tiled pattern on every face now runs diagonally.",
                point_at: "Point at the boards' lines: they turned 45°; the code panel shows the new rows of gTexTransform.",
            },
            Note {
                shows: "Scrolling: u translates by 0.25 per second, wrapped to [0, 1); it comes after the 45° rotation, so the pattern drifts diagonally.",
                point_at: "Follow one board's corner: it moves one tile every 4 s; only the matrix changes each frame, never the vertices.",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "texture-resources",
        steps: &[
            Note {
                shows: "상자가 교재의 Crate 그림으로 덮여 있습니다: 패스 1이 상자를 512 x 512 텍스처에 그렸고, 패스 2가 모든 면에 그 텍스처를 샘플링합니다.",
                point_at: "코드 패널의 첫 단계를 가리키세요: ALLOW_RENDER_TARGET을 준 CreateCommittedResource 하나, 그리고 같은 리소스에 대한 CreateRenderTargetView와 CreateShaderResourceView입니다.",
            },
            Note {
                shows: "카메라가 한 면에 가까이 있습니다: 렌더링된 그림의 텍셀이 사각형으로 보입니다(밉 수준 하나, s0으로 점 필터링).",
                point_at: "Draw 단계를 가리키세요: 두 장벽, 패스 1 전의 RENDER_TARGET과 패스 2 전의 PIXEL_SHADER_RESOURCE입니다.",
            },
            Note {
                shows: "텍스처에 렌더링을 껐습니다: 상자에 다시 나무가 보입니다. DDS 파일에서 불러온 텍스처입니다.",
                point_at: "코드 패널을 가리키세요: LoadTextures와 SRV 하나가 돌아왔습니다. 읽기만 하는 텍스처에는 RTV가 필요 없습니다.",
            },
        ],
    },
    LessonNotes {
        id: "srv-descriptor-heap",
        steps: &[
            Note {
                shows: "교재의 Crate입니다: 1 × 1 × 1 상자에 나무 텍스처를 s0 pointWrap으로 샘플링합니다. 코드 패널에 이 텍스처의 SRV 서술이 보입니다.",
                point_at: "코드 패널의 D3D12_SHADER_RESOURCE_VIEW_DESC를 가리키세요: Format, ViewDimension, MipLevels가 이 텍스처를 설명합니다.",
            },
            Note {
                shows: "필터가 MIN_MAG_MIP_LINEAR입니다: 같은 나무 텍스처지만 이제 점 샘플링 대신 이웃한 텍셀들이 섞입니다.",
                point_at: "코드 패널을 가리키세요: SRV와 힙 슬롯은 그대로이고 샘플러의 Filter만 달라졌습니다.",
            },
        ],
    },
    LessonNotes {
        id: "binding-to-the-pipeline",
        steps: &[
            Note {
                shows: "텍스처 하나를 입힌 상자입니다: 각 면에 uv 0부터 1까지, 나무 텍스처 전체가 한 번씩 보입니다.",
                point_at: "코드 패널을 가리키세요: SetGraphicsRootDescriptorTable이 텍스처의 힙 슬롯을 t0에 바인딩하고, gsamLinear는 s0입니다.",
            },
            Note {
                shows: "상자의 텍스처 변환이 uv에 2를 곱합니다: 이제 각 면에 나무 텍스처가 2 × 2번 반복됩니다(WRAP).",
                point_at: "한 면의 네 복사본을 가리키세요: 같은 힙 슬롯의 같은 SRV이고, gTexTransform만 바뀌었습니다.",
            },
        ],
    },
    LessonNotes {
        id: "static-samplers",
        steps: &[
            Note {
                shows: "카메라가 상자 중심에서 1.2만큼 떨어져 앞면을 정면으로 봅니다: s0 pointWrap이라 나무의 텍셀 하나하나가 작은 사각형으로 보입니다.",
                point_at: "텍셀의 날카로운 경계를 가리키세요: MIN_MAG_MIP_POINT는 섞지 않고 가장 가까운 텍셀 하나를 취합니다.",
            },
            Note {
                shows: "필터가 MIN_MAG_MIP_LINEAR(s2 linearWrap의 필터)입니다: 같은 텍셀들이 이제 부드럽게 섞입니다.",
                point_at: "사각형이 보이던 곳을 가리키세요: 쌍선형 필터링은 가장 가까운 2 × 2 텍셀을 거리에 따라 섞습니다.",
            },
            Note {
                shows: "uv에 3을 곱하고 AddressU와 AddressV를 CLAMP로 했습니다: 상자 무늬가 모서리에 한 번 나오고, 그 가장자리 텍셀이 면의 끝까지 늘어납니다.",
                point_at: "면의 3분의 1 지점인 u = 1의 오른쪽을 가리키세요: 마지막 열의 텍셀이 면의 끝까지 번져 있습니다.",
            },
        ],
    },
    LessonNotes {
        id: "sampling-in-a-shader",
        steps: &[
            Note {
                shows: "교재가 그리는 그대로의 상자입니다: s0 pointWrap을 거쳐 Sample(gsamLinear, pin.TexC)로 샘플링하고, DiffuseAlbedo를 곱한 다음 조명합니다.",
                point_at: "코드 패널의 Sample 줄을 가리키세요: 텍스처, 샘플러, 보간된 TexC가 각 픽셀의 색을 정합니다.",
            },
            Note {
                shows: "MipLODBias +3: 모든 픽셀이 세 단계쯤 작은 수준을 읽어서 나무결이 뭉개지고 텍셀이 큼직한 블록으로 보입니다.",
                point_at: "나무결을 가리키세요: L = LOD + 3이므로 한 변이 8배 작은 수준이 면 전체에 늘어납니다.",
            },
            Note {
                shows: "MaxLOD 0, 카메라 반지름 6: L이 0으로 제한되어 작고 먼 상자가 수준 0만 읽습니다. +3 바이어스는 이제 소용이 없습니다.",
                point_at: "먼 상자의 나무결을 가리키세요: 점 샘플링한 수준 0에 앨리어싱이 생깁니다. 카메라를 살짝 돌려 반짝임을 보여 주세요.",
            },
        ],
    },
    LessonNotes {
        id: "crate-demo",
        steps: &[
            Note {
                shows: "Crate 데모입니다: 텍스처를 입힌 상자를 지향광 세 개(0.6, 0.3, 0.15)와 주변광 (0.25, 0.25, 0.35)으로 조명합니다.",
                point_at: "가장 밝은 면과 어두운 면을 비교하세요: 텍스처는 같고 N·L만 다릅니다. albedo = 텍스처 × DiffuseAlbedo입니다.",
            },
            Note {
                shows: "주 광원을 0.6에서 0.1로 어둡게 했습니다: 그 빛을 받던 면이 어두워지지만 나무 무늬는 그대로입니다.",
                point_at: "어두워진 면의 나무 무늬를 가리키세요: 텍스처 샘플은 같고 조명 항만 작아졌습니다.",
            },
            Note {
                shows: "카메라를 반지름 1.5로 가까이 옮겼습니다(주 광원은 여전히 0.1): 상자가 화면을 채우고 나무 텍셀이 더 크게 보입니다.",
                point_at: "가장 가까운 면을 가리키세요: 텍셀 하나가 픽셀 여러 개를 덮어 pointWrap의 날카로운 텍셀 경계가 보이기 시작합니다.",
            },
        ],
    },
    LessonNotes {
        id: "texture-transforms",
        steps: &[
            Note {
                shows: "gTexTransform이 상자의 uv에 3을 곱합니다: 모든 면에 상자 무늬가 WRAP으로 3 × 3번 반복됩니다.",
                point_at: "한 모서리를 따라 복사본 수를 세어 보세요: 세 개입니다. 정점 셰이더가 texC = (uv, 0, 1) × gTexTransform × gMatTransform을 계산합니다.",
            },
            Note {
                shows: "배율 ×3에 이어 uv (0, 0)을 중심으로 45° 회전합니다: 모든 면의 반복 무늬가 대각선 방향으로 놓입니다.",
                point_at: "판자의 선을 가리키세요: 45° 돌아갔습니다. 코드 패널에 gTexTransform의 새 행들이 보입니다.",
            },
            Note {
                shows: "흐르게 했습니다: u가 초당 0.25씩 이동하며, 이동량은 소수 부분만 남겨 [0, 1) 범위에 둡니다. 45° 회전 다음에 이동하므로 무늬가 대각선으로 흘러갑니다.",
                point_at: "판자 모서리 하나를 따라가 보세요: 4초마다 타일 하나만큼 움직입니다. 매 프레임 바뀌는 것은 정점이 아니라 행렬뿐입니다.",
            },
        ],
    },
];

pub fn notes(language: Language) -> &'static [LessonNotes] {
    match language {
        Language::En => NOTES_EN,
        Language::Ko => NOTES_KO,
    }
}
