//! The Korean catalogue of the lecture track ([`super::catalogue::KO`]): the
//! same [`Catalogue`] as the English one, in the words of a Korean lecture.
//! D3D12, DXGI, HLSL, WGSL and wgpu identifiers, code, formulas, numbers and
//! the lesson ids (link keys) stay exactly as in English.

use super::catalogue::{Catalogue, ChannelTypeText, LessonText};

pub static KO: Catalogue = Catalogue {
    language: "한국어",
    lecture: "강의",
    lesson_of: "단원",
    previous: "< 이전",
    next: "다음 >",
    open_lesson: "이 단원 다시 열기",
    try_this: "해 보기",
    opens_scene: "여는 장면",
    strip_title: "1D 확대 예제",
    strip_size: "텍셀 수 N",
    strip_u: "u",
    strip_slide: "슬라이드의 수치",
    strip_scaled: "u × N (슬라이드의 텍셀 좌표)",
    strip_nearest: "최근접(점): 텍셀 floor(u × N)",
    strip_centred: "u × N − 0.5 (Direct3D의 텍셀 중심)",
    strip_linear: "선형: 주변의 두 텍셀과 각각의 가중치",
    strip_centres: "Direct3D는 텍셀 i의 중심을 i + 0.5에 둡니다. 그래서 선형 필터링은 u × N의 양쪽에 중심이 있는 두 텍셀을 섞으며, 이를 위해 먼저 0.5를 뺍니다. 슬라이드의 32.38은 이 과정을 빠뜨린 값입니다. 0.5를 빼면 31.88이 되어 텍셀 31과 32가 12 %와 88 %로 섞입니다.",
    strip_source: "CPU 참조 샘플러로 계산한 값입니다 (`texel sample --texture strip`과 같은 수치).",
    formats_title: "DXGI 포맷",
    format_name: "포맷",
    format_bits: "텍셀당 비트 수",
    format_channels: "채널",
    format_type: "채널 타입의 의미",
    bytes_title: "저장된 바이트 패턴 하나를 모든 방식으로 읽기",
    bytes_hint: "네 바이트(저장된 순서대로 R, G, B, A)를 고쳐 보세요. 각 행은 셰이더가 그 포맷을 통해 보는 값입니다.",
    read_as: "읽는 방식",
    r32_note: "네 바이트 전체를 하나의 R32 값으로 읽은 결과 (TYPELESS 리소스를 R32_UINT나 R32_FLOAT로 본 경우):",
    this_file: "이 파일의 포맷",
    texcoord_title: "텍스처 좌표",
    texcoord_vertex: "정점",
    texcoord_depth: "w (거리)",
    texcoord_point: "측정 점",
    texcoord_perspective: "원근 보정 보간 (GPU가 하는 방식)",
    texcoord_axes: "u축(빨강)과 v축(초록) 그리기",
    texcoord_drag: "그림에서 흰색 고리(정점)와 노란색 고리(측정 점)를 드래그해 보세요.",
    texcoord_screen_weights: "화면에서의 무게중심 가중치 (w0, w1, w2)",
    texcoord_weights: "보간에 쓰이는 가중치",
    texcoord_uv: "보간된 (u, v)",
    texcoord_texel: "텍셀 좌표 (u × N, v × N)와 해당 텍셀",
    texcoord_texel_is: "텍셀은 텍스처를 이루는 원소 하나입니다. 64 × 64 텍스처는 한 변에 텍셀이 64개이고, 텍셀 (i, j)는 u 방향으로 i/64부터 (i+1)/64까지를 차지합니다. (u, v)는 텍스처 안의 한 점을 가리키며, 그 점이 들어가는 텍셀은 floor(u × 64), floor(v × 64)입니다.",
    texcoord_nearest: "최근접(점) 샘플",
    texcoord_bilinear: "쌍선형 샘플",
    texcoord_outside: "점이 삼각형 바깥에 있습니다: 가중치가 모두 양수는 아닙니다.",
    texcoord_perspective_why: "래스터라이저는 모든 속성을 w로 나눈 값을 보간한 다음 다시 w를 곱해 되돌립니다. 그래서 (u, v)는 화면이 아니라 3D 공간의 삼각형 위에서 선형으로 변합니다. 아핀 보간(스위치를 끈 상태)을 쓰면 한 정점이 더 멀리 있을 때 텍스처가 삼각형의 대각선을 따라 휘어집니다. 초기 플레이스테이션 게임에서 볼 수 있던 현상입니다.",
    compression_title: "법선을 텍셀로 압축했다가 되돌리기",
    compression_normal: "법선 (x, y, z), 정규화됨",
    compression_stored: "저장된 바이트 f(x) = 255 (0.5 x + 0.5), 반올림",
    compression_decoded: "복원 f^-1(c) = 2 c / 255 - 1, 다시 정규화",
    compression_error: "원래 법선과 압축 후 복원한 법선 사이의 각도",
    compression_typo: "슬라이드의 역함수에는 실수가 있습니다. c = 255 (0.5 x + 0.5)를 x에 대해 풀면 x = 2 c / 255 - 1 (c는 0..255)이고, c를 0..1 범위의 UNORM으로 읽으면 x = 2 c - 1입니다. 셰이더가 하는 계산이 바로 이것입니다: normalT = 2.0f * normalMapSample - 1.0f.",
    layout_title: "정점의 TangentU와 입력 레이아웃",
    code_sampler_tab: "샘플러",
    code_live_values: "현재 값",
    code_d3d12: "D3D12",
    code_wgpu: "wgpu / WGSL (여기서 실제로 실행되는 코드)",
    transform_code: "C++와 HLSL",
    sample_files: "예제 파일:",
    grid_title: "격자의 텍스처 좌표",
    grid_show: "격자에 uv 규칙 표시 (빨강: u, 초록: v)",
    grid_rule: "CreateGrid는 m x n 격자의 정점 (i, j)에 u = j / (n - 1), v = i / (m - 1)을 줍니다. u는 열을 따라 가로로, v는 행을 따라 아래로 증가하며, 격자 전체에 걸쳐 0에서 1까지 변합니다. 정점 위에 마우스를 올리면 그 정점의 i, j와 (u, v), 그리고 텍스처 변환을 거친 texC가 표시됩니다 (타일링은 gTexTransform이 합니다).",
    waves_seed: "무작위 파도의 시드",
    waves_disturbances: "0.25초마다 무작위 교란 (데모와 같음)",
    channel_types: ChannelTypeText {
        float: "FLOAT: IEEE 부동소수점 수, 범위 제한 없음 (HDR 색, 위치).",
        unorm: "UNORM: 부호 없는 정수를 0..1로 대응 (x / max): 8비트 255는 1.0으로 읽힙니다.",
        snorm: "SNORM: 부호 있는 정수를 -1..1로 대응 (8비트는 max(x / 127, -1)): 법선.",
        uint: "UINT: 부호 없는 정수, 정수 그대로 읽음 (필터링 없음): ID, 개수.",
        sint: "SINT: 부호 있는 정수, 정수 그대로 읽음 (필터링 없음).",
        typeless: "TYPELESS: 비트 배치만 정해져 있고, 각 뷰(SRV, RTV)가 UNORM, UINT, _SRGB, ... 중에서 고릅니다.",
        unorm_srgb: "_SRGB: RGB가 sRGB로 인코딩된 UNORM입니다. 샘플러가 선형 값으로 디코딩합니다 (알파는 원래 선형).",
        block_compressed: "BC: 64비트 또는 128비트로 된 4 x 4 텍셀 블록입니다. GPU가 샘플링할 때 디코딩합니다.",
    },
    book: &super::book_text_ko::KO,
    sampler: &super::sampler_text_ko::KO,
    code: &super::code_text_ko::KO,
    inspect: &super::inspect_text_ko::KO,
    dds: &super::dds_text_ko::KO,
    lessons: &[
        LessonText {
            id: "textures-and-formats",
            title: "텍스처와 포맷",
            explanation: "텍스처는 텍셀로 이루어진 GPU 리소스이며, DXGI 포맷으로 저장됩니다. 포맷은 각 채널의 비트 수와 셰이더가 그 값을 읽는 방식을 정합니다. 버퍼와 달리 텍스처는 밉 수준과 배열 슬라이스를 가질 수 있고, 샘플러로 필터링할 수 있습니다. 포맷은 비트에 대한 약속입니다: 같은 네 바이트라도 UNORM, SNORM, UINT, _SRGB 중 무엇으로 읽느냐에 따라 다른 수가 됩니다.",
            formula: "UNORM x / 255    SNORM max(x / 127, −1)    _SRGB: UNORM 다음에 sRGB 곡선",
            tries: &[
                "빨강 채널만 표시해 보세요: 채널 하나는 회색으로 그려집니다.",
                "밉 수준 4를 골라 보세요: 256 × 256 텍스처의 16 × 16 레벨입니다.",
            ],
        },
        LessonText {
            id: "texture-coordinates",
            title: "텍스처 좌표",
            explanation: "텍스처 좌표 (u, v)는 삼각형 위의 한 점이 텍스처의 어디를 읽을지 나타냅니다. 텍스처 크기와 상관없이 u는 왼쪽에서 오른쪽으로, v는 위에서 아래로 증가하며, (0, 0)은 왼쪽 위 모서리, (1, 1)은 오른쪽 아래 모서리입니다. 정점마다 텍스처 좌표가 하나씩 있고, 래스터라이저가 점의 무게중심 가중치로 삼각형 전체에 걸쳐 보간하므로 픽셀마다 자기 (u, v)를 얻습니다. 여기에 텍스처 크기를 곱하면 텍셀 좌표가 됩니다. 점을 드래그해 보세요: 패널에 그 점의 가중치, (u, v), 텍셀이 표시됩니다.",
            formula: "텍셀 = (u × width, v × height); (0, 0) 왼쪽 위, (1, 1) 오른쪽 아래",
            tries: &[
                "아핀 보간으로 바꿔 보세요: p1이 세 배 더 멀리 있으므로 텍스처가 대각선을 따라 휘어집니다.",
                "p1의 u를 2로, p2의 v를 2로 바꿔 보세요: WRAP은 소수 부분만 쓰므로 텍스처가 두 번 반복됩니다.",
                "p1을 다른 정점만큼 가깝게(w = 1) 가져와 보세요: 이제 원근 보정 보간과 아핀 보간의 결과가 같습니다.",
            ],
        },
        LessonText {
            id: "creating-and-loading",
            title: "텍스처 생성과 로딩 (DDS, texconv)",
            explanation: "Direct3D 프로그램은 보통 DDS 파일에서 텍스처를 읽어 옵니다. DDS 파일은 텍셀을 이미 GPU 포맷으로 저장하며, 모든 밉 수준과 배열 슬라이스, 큐브 면을 함께 담습니다. texconv는 PNG를 DDS로 변환하고(포맷, 밉맵, sRGB 여부를 고릅니다), CreateDDSTextureFromFile12는 그 파일로부터 리소스와 업로드 힙을 만듭니다. 여기서 직접 만든 DDS 파일을 열거나, 생성된 예제를 살펴보세요.",
            formula: "texconv -f BC1_UNORM_SRGB -m 0 wood_crate.png   (-m 0: 전체 밉 체인)",
            tries: &[
                "밉 3을 가까이서 보세요: 레벨마다 크기가 절반으로 줄어 1 × 1까지 내려갑니다.",
                "알파만 표시해 보세요: 이 BC1 파일의 알파는 모든 곳에서 1입니다.",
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
            explanation: "루트 시그니처는 레지스터 t0에 SRV 하나를 두는 서술자 테이블을 선언합니다. 항목을 그리기 전에 SetGraphicsRootDescriptorTable로 그 테이블이 힙에 있는 해당 항목의 텍스처를 가리키게 합니다. HLSL에서 텍스처는 `Texture2D gDiffuseMap : register(t0)`, 샘플러는 `SamplerState gsamLinear : register(s0)`입니다. 렌더 항목마다 다른 힙 슬롯을 가리킬 수 있으므로 물체마다 자기 텍스처를 가집니다.",
            formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize)",
            tries: &["텍스처를 두 번 타일링해 보세요: 같은 텍스처라도 물체마다 텍스처 변환이 다를 수 있습니다."],
        },
        LessonText {
            id: "magnification",
            title: "확대: 최근접 필터링과 쌍선형 필터링",
            explanation: "텍셀 하나가 여러 픽셀을 덮으면 텍스처가 확대된 것이고, 샘플러는 텍셀 중심들 사이에 무엇이 있는지 정해야 합니다. 점 필터링은 가장 가까운 텍셀을 취하므로 텍셀이 사각형으로 보입니다. 선형 필터링은 가장 가까운 2 × 2 텍셀을 거리에 따라 섞으므로 부드럽지만 흐릿합니다. 모서리의 확대 화면은 8 × 8 텍스처를 확대한 것이고, 아래의 1D 예제는 슬라이드의 수치를 직접 계산해 봅니다.",
            formula: "256 × 0.126484375 = 32.38  ->  최근접: 텍셀 32;  선형: 31.88 -> 텍셀 31, 32를 0.12, 0.88로",
            tries: &[
                "점 필터링으로 바꿔 보세요: 확대 화면에 사각형 텍셀이 보입니다.",
                "점 필터링에 LOD 히트맵을 켜 보세요: 흰색 픽셀은 확대된 곳(LOD 0 이하)이고, 색이 있는 픽셀은 그 색의 밉 수준을 읽습니다.",
            ],
        },
        LessonText {
            id: "minification",
            title: "축소와 밉맵",
            explanation: "멀리 있는 곳에서는 한 픽셀이 많은 텍셀을 덮으므로, 그중 한 개나 네 개만 읽으면 텍스처가 반짝거리고 앨리어싱이 생깁니다. 밉맵은 텍스처를 절반, 4분의 1, ... 크기로 미리 필터링해 둔 것입니다. 샘플러는 (u, v)의 화면 공간 미분으로부터 텍셀이 대략 픽셀 크기가 되는 레벨을 고릅니다. 여기서는 밉 수준마다 색이 달라서 각 픽셀이 어느 레벨을 읽는지 볼 수 있습니다.",
            formula: "LOD = log2(max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) 텍셀 단위);  MIP_POINT: 레벨 round(LOD);  MIP_LINEAR: 두 레벨 혼합",
            tries: &[
                "MIP_POINT를 써 보세요: 레벨이 바뀌는 곳에서 색이 뚜렷한 띠 모양으로 바뀝니다.",
                "MaxLOD 0(레벨 0만)으로 체커보드를 표시해 보세요: 먼 곳이 반짝거리고 앨리어싱이 생깁니다.",
            ],
        },
        LessonText {
            id: "anisotropic-filtering",
            title: "비등방성 필터링",
            explanation: "비스듬히 보이는 평면은 화면의 한 방향으로 다른 방향보다 훨씬 더 많이 압축됩니다. 삼선형 필터링은 더 큰 풋프린트에 맞춰 밉 수준을 고르므로 다른 방향이 흐려집니다. 비등방성 필터링은 긴 축을 따라 여러 번 샘플링하고 더 선명한 레벨을 씁니다. MaxAnisotropy는 그 샘플 수의 상한입니다.",
            formula: "ratio = min(major / minor, MaxAnisotropy);  LOD는 짧은 축에서",
            tries: &[
                "삼선형 필터링으로 바꿔 보세요: 먼 곳의 체커보드가 회색이 됩니다.",
                "밉 수준을 색으로 표시해 보세요: 비등방성 필터링은 먼 곳에서도 더 선명한(낮은) 레벨을 읽습니다.",
            ],
        },
        LessonText {
            id: "address-modes",
            title: "주소 모드",
            explanation: "[0, 1]을 벗어난 텍스처 좌표는 축마다 주소 모드에 따라 다시 범위 안으로 대응됩니다. WRAP은 반복하고, MIRROR는 한 번씩 뒤집으며 반복하고, CLAMP는 가장자리 텍셀을 계속 이어 쓰고, BORDER는 정해진 테두리 색을 쓰며, MIRROR_ONCE는 0을 기준으로 한 번 뒤집은 다음 클램프합니다. 여기 사각형은 −1부터 2까지이므로 텍스처와 주변 여덟 칸에서 모드의 효과를 볼 수 있습니다.",
            formula: "WRAP: frac(u)   MIRROR: 1마다 반사   CLAMP: saturate(u)   BORDER: [0, 1] 밖은 테두리 색",
            tries: &[
                "AddressU를 MIRROR로 설정해 보세요: 정수 u마다 F가 뒤집힙니다.",
                "두 축을 모두 BORDER로 설정해 보세요: [0, 1] 바깥이 모두 파란 테두리 색으로 채워집니다.",
                "다섯 가지 모드를 나란히 표시해 보세요.",
            ],
        },
        LessonText {
            id: "static-samplers",
            title: "샘플러 객체와 정적 샘플러",
            explanation: "샘플러는 별도의 객체입니다(D3D12_SAMPLER_DESC: 필터, 세 축의 주소 모드, LOD 바이어스와 범위 제한, 비등방성, 테두리 색). 교재는 루트 시그니처에 정적 샘플러 여섯 개 s0부터 s5까지를 선언하므로(점, 선형, 비등방성 필터마다 WRAP과 CLAMP) 샘플러 힙이 필요 없습니다. 정적 샘플러에서는 테두리 색을 세 가지만 쓸 수 있습니다. 샘플러 패널에서 프리셋을 골라 보세요.",
            formula: "s0 pointWrap  s1 pointClamp  s2 linearWrap  s3 linearClamp  s4 anisotropicWrap  s5 anisotropicClamp",
            tries: &[
                "교재의 상자는 s0, 즉 pointWrap입니다: 가까이서 보면 텍셀 하나하나가 보입니다. 선형 필터링(s2의 필터)으로 바꿔 보세요: 텍셀이 섞입니다.",
                "텍스처를 3번 타일링한 상태에서 CLAMP를 써 보세요: 가장자리 텍셀이 테두리까지 늘어납니다.",
            ],
        },
        LessonText {
            id: "sampling-in-a-shader",
            title: "셰이더에서 텍스처 샘플링하기",
            explanation: "픽셀 셰이더는 gDiffuseMap.Sample(gsamLinear, pin.TexC)로 텍스처를 읽습니다. 샘플러의 설정, 텍스처, 보간된 좌표가 색을 결정하며, GPU는 LOD에 필요한 미분을 이웃 픽셀들로부터 계산합니다. 샘플링한 값에는 조명 계산 전에 재질의 DiffuseAlbedo를 곱합니다.",
            formula: "float4 diffuseAlbedo = gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC) * gDiffuseAlbedo;",
            tries: &[
                "LOD 바이어스를 +3으로 해 보세요: Sample이 세 레벨 더 작은 밉을 읽어 상자가 흐려집니다.",
                "MaxLOD 0으로 두고 멀리 물러나 보세요: 더 작은 레벨이 없어서 먼 상자에 앨리어싱이 생깁니다.",
            ],
        },
        LessonText {
            id: "crate-demo",
            title: "Crate 데모",
            explanation: "교재의 Crate 데모는 지금까지의 내용을 하나로 모읍니다: 위치, 법선, 텍스처 좌표를 가진 정점들로 된 1 × 1 × 1 상자, SRV에 담긴 텍스처 하나, 정적 샘플러, 그리고 지향광 세 개를 쓰는 Blinn-Phong 조명입니다. 텍스처 샘플에 재질의 DiffuseAlbedo를 곱합니다.",
            formula: "litColor = ambient × albedo + Σ 광원 (diffuse + specular);  albedo = 텍스처 × DiffuseAlbedo",
            tries: &[
                "주 광원을 0.1로 어둡게 해 보세요: 텍스처는 그대로이고 조명만 바뀝니다.",
                "카메라를 가까이 가져가 보세요.",
            ],
        },
        LessonText {
            id: "texture-transforms",
            title: "텍스처 변환",
            explanation: "텍스처 좌표는 샘플링 전에 변환할 수 있습니다. 교재는 (u, v, 0, 1)에 gTexTransform(물체별: 타일링)과 gMatTransform(재질별: 흐르는 물 같은 애니메이션)을 곱합니다. 3배로 확대 변환하면 WRAP에서 텍스처가 세 번 반복되고, 시간에 따라 이동 변환하면 텍스처가 움직입니다.",
            formula: "texC = mul(mul(float4(vin.TexC, 0, 1), gTexTransform), gMatTransform).xy",
            tries: &["텍스처를 45° 회전해 보세요.", "텍스처를 흘려 보세요: u를 초당 0.25만큼 이동합니다."],
        },
        LessonText {
            id: "hills-and-waves",
            title: "텍스처를 입힌 언덕과 파도",
            explanation: "교재의 TexWaves 데모는 잔디 텍스처를 언덕 위에 5 × 5로 타일링해 가까이서도 선명하게 보이게 하고, 물 재질의 변환으로 물 텍스처를 이동시켜 물이 흐르는 것처럼 보이게 합니다. 격자의 텍스처 좌표는 정점 인덱스에서 나옵니다: u = j / (n − 1), v = i / (m − 1).",
            formula: "u_ij = j / (n − 1),  v_ij = i / (m − 1);  물의 gMatTransform: 초당 (0.1, 0.02)만큼 이동",
            tries: &[
                "물의 흐름을 멈춰 보세요: 파도는 움직이지만 텍스처는 제자리에 있습니다.",
                "잔디를 한 번만 타일링해 보세요: 256텍셀 텍스처 하나를 160단위에 펼치면 흐릿해집니다.",
            ],
        },
        LessonText {
            id: "normal-mapping-motivation",
            title: "법선 매핑: 왜 필요한가",
            explanation: "평평한 벽을 정점 법선으로 조명하면, 텍스처에 벽돌이 그려져 있어도 평평하게 보입니다. 조명은 면마다 법선 하나만 보기 때문입니다. 벽돌마다 기하 구조를 더하는 것은 비용이 큽니다. 법선 매핑은 평평한 기하 구조를 그대로 두고, 텍셀마다 법선을 텍스처에서 읽습니다.",
            formula: "bumpedNormalW = pin.NormalW (법선 매핑을 쓰지 않을 때)",
            tries: &["법선 매핑을 켜 보세요: 벽돌이 빛을 받아 입체적으로 보입니다."],
        },
        LessonText {
            id: "normal-maps",
            title: "법선 맵",
            explanation: "법선 맵은 텍셀마다 단위 벡터 하나를 RGB 채널에 저장합니다. 벡터의 성분은 −1..1 범위이므로 0..255 바이트로 압축해 저장하고 셰이더에서 다시 복원합니다. 거의 평평한 곳의 법선은 +z를 향하므로 법선 맵은 파랗게 보입니다.",
            formula: "f(x) = 255 (0.5 x + 0.5);   f^-1(c) = 2 c / 255 − 1  (슬라이드의 역함수에는 오타가 있습니다)",
            tries: &[
                "조명된 화면으로 돌아가 보세요.",
                "초록 채널을 뒤집어 보세요(OpenGL 규약의 맵): 벽돌이 아래에서 빛을 받는 것처럼 보입니다.",
            ],
        },
        LessonText {
            id: "texture-space",
            title: "텍스처 공간 (접선 공간)",
            explanation: "법선 맵의 법선은 텍스처 자체를 기준으로 합니다: x는 u 방향, y는 v 방향, z는 표면 바깥 방향입니다. 이 공간이 접선 공간입니다. 법선 맵은 표면이 어디에 있는지 모르므로, 같은 맵을 그 텍스처가 입혀지는 어떤 표면에든 쓸 수 있습니다.",
            formula: "T는 +u 방향, B는 +v 방향, N = 표면 법선",
            tries: &["세기를 두 배로 해 보세요: 접선 공간의 x와 y가 커져서 요철이 더 가파르게 보입니다."],
        },
        LessonText {
            id: "vertex-tangent-space",
            title: "정점 접선 공간",
            explanation: "정점마다 법선 N과 접선 T(TangentU, +u 방향)를 정점 속성으로 가지며, 종접선은 B = N × T로 구합니다. 이들을 삼각형 위에서 보간하면 모든 픽셀에서 접선 좌표계를 얻습니다. 색이 있는 선은 T(빨강), B(초록), N(파랑)을 나타냅니다.",
            formula: "T = normalize(T − dot(T, N) N);   B = cross(N, T)",
            tries: &["선을 길게 늘여 구 위의 좌표계를 살펴보세요."],
        },
        LessonText {
            id: "tangent-to-object-space",
            title: "접선 공간에서 물체 공간과 세계 공간으로",
            explanation: "T, B, N을 행으로 하는 TBN 행렬은 접선 공간의 법선을 세계 공간으로 변환합니다: normalW = mul(normalT, TBN). 이 화면은 그 결과를 색으로 보여 줍니다. 조명은 정점 법선 대신 이 법선을 사용합니다.",
            formula: "float3x3 TBN = float3x3(T, B, N);   bumpedNormalW = mul(normalT, TBN);",
            tries: &["조명된 화면으로 돌아가 보세요.", "주 광원을 오른쪽에 두어 보세요."],
        },
        LessonText {
            id: "normal-map-shader",
            title: "법선 매핑 셰이더",
            explanation: "NormalMap 데모의 셰이더는 법선 맵을 샘플링해 2c − 1로 복원하고, 보간된 법선과 접선으로 TBN 좌표계를 만든 다음, 요철이 반영된 법선으로 조명을 계산합니다. 맵의 알파는 광택도를 조절하며(광택 마스크), 요철 법선으로 하늘의 큐브 맵도 반사하는데 그 반사는 프레넬 항과 광택도로 가중됩니다. 교재의 데모 그대로입니다: W/A/S/D로 걷고 드래그해서 둘러보세요. 코드 패널에는 HLSL과 실제로 실행되는 WGSL이 나란히 표시됩니다.",
            formula: "normalT = 2.0f * normalMapSample - 1.0f;",
            tries: &[
                "맵을 2채널(BC5)로 다뤄 보세요: z를 x와 y로부터 다시 계산합니다.",
                "세기를 0으로 해 보세요: 법선 맵이 무시되어 벽돌이 다시 평평해집니다.",
            ],
        },
    ],
};

#[cfg(test)]
mod tests {
    use super::super::book_text::{self, BookText};
    use super::super::catalogue::{self, Catalogue, ChannelTypeText};
    use super::super::code_text::CodeText;
    use super::super::dds_text::{self, DdsText};
    use super::super::inspect_text::{self, InspectText};
    use super::super::language::Language;
    use super::super::sampler_text::{self, SamplerText};
    use super::*;

    /// The `&str` fields of a struct, by an exhaustive destructuring (no
    /// `..`): a field added to the struct and not listed here stops the
    /// tests from compiling, so no field can escape them. `skip` lists the
    /// fields that are not strings.
    macro_rules! strings {
        ($value:expr, $ty:ident { $($field:ident),* $(,)? } skip { $($other:ident),* $(,)? }) => {{
            let $ty { $($field,)* $($other: _,)* } = $value;
            vec![$((stringify!($field), *$field)),*]
        }};
    }

    /// How a string may be written in another language.
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Kind {
        /// Words for people: must be translated.
        Prose,
        /// Code, a formula or numbers (the lessons' `formula`): may stay as is.
        Formula,
        /// A link key (the lessons' `id`): must stay as is.
        Id,
    }

    /// Every string of a catalogue, its book, sampler, inspector and DDS texts and its lessons, as
    /// (field, kind, text).
    fn all_strings(catalogue: &'static Catalogue) -> Vec<(String, Kind, &'static str)> {
        let mut all: Vec<(String, Kind, &'static str)> = Vec::new();
        let top = strings!(catalogue, Catalogue {
            language, lecture, lesson_of, previous, next, open_lesson, try_this, opens_scene, strip_title,
            strip_size, strip_u, strip_slide, strip_scaled, strip_nearest, strip_centred, strip_linear,
            strip_centres, strip_source, formats_title, format_name, format_bits, format_channels, format_type,
            bytes_title, bytes_hint, read_as, r32_note, this_file, texcoord_title, texcoord_vertex,
            texcoord_depth, texcoord_point, texcoord_perspective, texcoord_axes, texcoord_drag,
            texcoord_screen_weights, texcoord_weights, texcoord_uv, texcoord_texel, texcoord_texel_is,
            texcoord_nearest, texcoord_bilinear, texcoord_outside, texcoord_perspective_why, compression_title,
            compression_normal, compression_stored, compression_decoded, compression_error, compression_typo,
            layout_title, code_sampler_tab, code_live_values, code_d3d12, code_wgpu, transform_code,
            sample_files, grid_title, grid_show, grid_rule, waves_seed, waves_disturbances,
        } skip { channel_types, book, sampler, code, inspect, dds, lessons });
        all.extend(top.into_iter().map(|(field, text)| (field.to_owned(), Kind::Prose, text)));
        let channel_types = strings!(&catalogue.channel_types, ChannelTypeText {
            float, unorm, snorm, uint, sint, typeless, unorm_srgb, block_compressed,
        } skip {});
        all.extend(
            channel_types.into_iter().map(|(field, text)| (format!("channel_types.{field}"), Kind::Prose, text)),
        );
        let book: &'static BookText = catalogue.book;
        let book = strings!(book, BookText {
            colour_space_title, colour_book, colour_srgb, split_view, colour_why, colour_book_note, mips_title,
            mips_full, mips_one, mips_why, materials_title, book_value, reset, ambient, lens_title, fov, near,
            far, crate_sampler_note, follows_book, follows_slide, waves_title, waves_speed, waves_damping,
            waves_dt, waves_interval, waves_magnitude, waves_note, box_slide, box_book, box_note, layout_title,
            layout_book, layout_stand, layout_note, camera_first_person, camera_orbit, first_person_help,
            reflections,
        } skip {});
        all.extend(book.into_iter().map(|(field, text)| (format!("book.{field}"), Kind::Prose, text)));
        let sampler: &'static SamplerText = catalogue.sampler;
        let sampler = strings!(sampler, SamplerText {
            webgpu_supported, webgpu_comparison_depth_only, webgpu_no_min_max, anisotropy_off, anisotropy_active,
            anisotropy_ignored, anisotropy_ignored_all_linear, anisotropy_ignored_not_linear, error_max_anisotropy,
            error_not_a_number, error_infinite_bias, instead_standard_filter, instead_mirror_once,
            instead_manual_border, instead_bias, instead_inverted_lod, note_native_border,
            note_no_anisotropic_filtering, note_max_anisotropy_range,
        } skip {});
        all.extend(sampler.into_iter().map(|(field, text)| (format!("sampler.{field}"), Kind::Prose, text)));
        let code: &'static CodeText = catalogue.code;
        let code = strings!(code, CodeText {
            load, srv, materials, root_signature, back_buffer, draw, shader, texconv, binding_book, binding_seventh,
            binding_heap, out_of_range,
        } skip {});
        all.extend(code.into_iter().map(|(field, text)| (format!("code.{field}"), Kind::Prose, text)));
        let inspect: &'static InspectText = catalogue.inspect;
        let inspect = strings!(inspect, InspectText {
            row_pixel, row_object, row_mesh_uv, row_tex_c, derivative, lod, step_one, step_many, magnified,
            minified, row_filters, filters, point, linear, row_level, level, row_taps, taps, row_tap, tap, border,
            stored, decoded, read_as, row_cpu_reference, row_gpu_sample, row_unlit, row_albedo, row_ambient,
            row_light, light, row_lit_cpu, row_lit_gpu,
        } skip {});
        all.extend(inspect.into_iter().map(|(field, text)| (format!("inspect.{field}"), Kind::Prose, text)));
        let dds: &'static DdsText = catalogue.dds;
        let dds = strings!(dds, DdsText {
            sample_cube, sample_array, sample_volume, sample_bricks_bc7, generated_sample, showing_mip,
            showing_slice, showing_layer, showing_face, showing_all_faces, dimension_cube, header_legacy,
            upload_native, upload_cpu, not_uploadable, reason_forced, reason_no_bc, reason_not_block_aligned,
            reason_no_bc_volumes, reason_no_bgra_on_gl, reason_float32_not_filterable, reason_no_native_format,
        } skip {});
        all.extend(dds.into_iter().map(|(field, text)| (format!("dds.{field}"), Kind::Prose, text)));
        for lesson in catalogue.lessons {
            let LessonText { id, title, explanation, formula, tries } = lesson;
            all.push((format!("{id}.id"), Kind::Id, *id));
            all.push((format!("{id}.title"), Kind::Prose, *title));
            all.push((format!("{id}.explanation"), Kind::Prose, *explanation));
            all.push((format!("{id}.formula"), Kind::Formula, *formula));
            for (index, text) in tries.iter().enumerate() {
                all.push((format!("{id}.tries[{index}]"), Kind::Prose, *text));
            }
        }
        all
    }

    fn has_hangul(text: &str) -> bool {
        text.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
    }

    fn placeholders(text: &str) -> (usize, usize) {
        (text.matches('{').count(), text.matches('}').count())
    }

    /// EN's and KO's strings side by side, field for field.
    fn pairs() -> Vec<(String, Kind, &'static str, &'static str)> {
        let en = all_strings(&catalogue::EN);
        let ko = all_strings(&KO);
        assert_eq!(
            en.iter().map(|(field, kind, _)| (field, kind)).collect::<Vec<_>>(),
            ko.iter().map(|(field, kind, _)| (field, kind)).collect::<Vec<_>>(),
            "the same fields, lessons and tries in both"
        );
        en.into_iter().zip(ko).map(|((field, kind, en), (_, _, ko))| (field, kind, en, ko)).collect()
    }

    #[test]
    #[allow(unused_qualifications, reason = "the re-exports are what is tested")]
    fn ko_is_reachable_by_its_language_and_the_reexports() {
        assert!(std::ptr::eq(Language::Ko.catalogue(), &catalogue::KO));
        assert!(std::ptr::eq(catalogue::KO.book, &book_text::KO));
        assert!(std::ptr::eq(Language::En.catalogue().book, &book_text::EN));
        assert!(std::ptr::eq(catalogue::KO.sampler, &sampler_text::KO));
        assert!(std::ptr::eq(catalogue::KO.inspect, &inspect_text::KO));
        assert!(std::ptr::eq(catalogue::KO.dds, &dds_text::KO));
        assert!(std::ptr::eq(Language::En.catalogue().sampler, &sampler_text::EN));
        assert!(std::ptr::eq(Language::En.catalogue().inspect, &inspect_text::EN));
        assert!(std::ptr::eq(Language::En.catalogue().dds, &dds_text::EN));
        assert_eq!(KO.language, "한국어");
    }

    #[test]
    fn ko_lessons_have_en_ids_in_en_order_and_as_many_tries() {
        let en: Vec<_> = catalogue::EN.lessons.iter().map(|text| (text.id, text.tries.len())).collect();
        let ko: Vec<_> = KO.lessons.iter().map(|text| (text.id, text.tries.len())).collect();
        assert_eq!(ko, en);
    }

    #[test]
    fn every_ko_string_is_filled_and_translated() {
        let pairs = pairs();
        assert!(pairs.len() > 200, "{} strings", pairs.len());
        for (field, kind, en, ko) in pairs {
            if !en.is_empty() {
                assert!(!ko.trim().is_empty(), "{field} is empty in KO");
            }
            assert_eq!(placeholders(ko), placeholders(en), "{field}: the same {{...}} in KO as in EN");
            match kind {
                Kind::Id => assert_eq!(ko, en, "{field}: ids are link keys"),
                Kind::Prose if en.chars().count() > 40 && !has_hangul(ko) => {
                    assert_ne!(ko, en, "{field} is left in English")
                }
                Kind::Prose | Kind::Formula => {}
            }
        }
    }

    /// The `{n}` of a template, sorted (other braces are not placeholders).
    fn placeholder_indices(text: &str) -> Vec<usize> {
        let mut found: Vec<usize> = text
            .split('{')
            .skip(1)
            .filter_map(|after| after.split_once('}').and_then(|(digits, _)| digits.parse().ok()))
            .collect();
        found.sort_unstable();
        found
    }

    #[test]
    fn ko_templates_take_the_same_values_as_en() {
        for (field, _, en, ko) in pairs() {
            assert_eq!(placeholder_indices(ko), placeholder_indices(en), "{field}: EN {en:?}, KO {ko:?}");
        }
        assert_eq!(placeholder_indices("{1} x {0}, {0}; {x} { Format }"), [0, 0, 1]);
    }

    #[test]
    fn every_longer_ko_prose_string_is_korean() {
        for (field, kind, _, ko) in pairs() {
            if kind == Kind::Prose && ko.chars().count() > 20 {
                assert!(has_hangul(ko), "{field} has no Hangul: {ko}");
            }
        }
    }

    #[test]
    fn ko_channel_types_are_korean_and_en_keeps_its_sentences() {
        use super::super::formats::ChannelType;
        assert!(has_hangul(KO.channel_type(ChannelType::Snorm)));
        assert!(KO.channel_type(ChannelType::UnormSrgb).starts_with("_SRGB: "));
        assert_eq!(
            catalogue::EN.channel_type(ChannelType::Float),
            "FLOAT: IEEE floating-point numbers, any range (HDR colour, positions)."
        );
    }

    #[test]
    fn preferences_choose_korean_where_asked() {
        assert_eq!(Language::from_preferences(&["fr-FR", "ko-KR", "en"]), Language::Ko);
        assert_eq!(Language::from_preferences(&["de"]), Language::En);
    }
}
