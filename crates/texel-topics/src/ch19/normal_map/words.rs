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
    /// The Normal-map scene's panel (`panel.rs`) and its code (`panel_code.rs`).
    pub section_normal_mapping: &'static str,
    pub section_normal_map_code: &'static str,
    pub normal_view_lit: &'static str,
    pub normal_view_albedo: &'static str,
    pub normal_view_normal_map: &'static str,
    pub normal_view_tangent: &'static str,
    pub normal_view_world: &'static str,
    pub normal_camera_position: &'static str,
    pub normal_camera_yaw_pitch: &'static str,
    pub normal_camera_reset: &'static str,
    pub normal_without: &'static str,
    pub normal_with: &'static str,
    pub normal_without_note: &'static str,
    pub normal_strength: &'static str,
    pub normal_strength_hover: &'static str,
    pub normal_flip_green: &'static str,
    pub normal_two_channel: &'static str,
    pub normal_two_channel_hover: &'static str,
    pub normal_convention: &'static str,
    pub normal_view_title: &'static str,
    pub normal_view_colours: &'static str,
    pub normal_show_tbn: &'static str,
    pub normal_tbn_length: &'static str,
    pub normal_tbn_note: &'static str,
    pub normal_light_orbits: &'static str,
    pub normal_light_angle: &'static str,
    pub normal_light_angle_at_zero: &'static str,
    pub normal_code_hlsl: &'static str,
    pub normal_code_wgsl: &'static str,
    pub normal_code_column_major: &'static str,
    /// The maps switch: the book's files or the site's glazed maps, and why they differ.
    pub normal_maps_book: &'static str,
    pub normal_maps_glazed: &'static str,
    pub normal_maps_why: &'static str,
}

pub static EN: Words = Words {
    title: "Normal mapping",
    summary: "The book's NormalMap demo (box, mirror globe, columns, sky cube map) and a close-up stand: normal mapping on and off, TBN vectors",
    section_normal_mapping: "Normal mapping",
    section_normal_map_code: "Code: HLSL and WGSL",
    normal_view_lit: "Lit",
    normal_view_albedo: "Albedo only",
    normal_view_normal_map: "Normal map (stored rgb)",
    normal_view_tangent: "Tangent-space normal",
    normal_view_world: "World-space normal",
    normal_camera_position: "position",
    normal_camera_yaw_pitch: "yaw, pitch",
    normal_camera_reset: "Reset camera: (0, 2, -15)",
    normal_without: "Without normal mapping",
    normal_with: "With normal mapping",
    normal_without_note: "Lit with the interpolated vertex normal: bumpedNormalW = pin.NormalW.",
    normal_strength: "strength",
    normal_strength_hover: "Scales the tangent-space x and y before renormalising: 0 is flat, 2 twice as steep",
    normal_flip_green: "Flip green (OpenGL-convention map)",
    normal_two_channel: "Two-channel map (BC5 / RG): z = √(1 − x² − y²)",
    normal_two_channel_hover: "Reads r and g only, as a BC5 texture stores them; no alpha, so no gloss mask",
    normal_convention: "Decode n = 2c − 1. Red is +x = T (+u, right), green is +y = B = N × T (+v, down the image: the DirectX convention), blue is +z = N. An OpenGL map stores green up; flip green reads it as y = −y.",
    normal_view_title: "View",
    normal_view_colours: "Vectors are drawn as colour n × 0.5 + 0.5: flat (0, 0, 1) is the familiar lavender (128, 128, 255).",
    normal_show_tbn: "Show T, B, N",
    normal_tbn_length: "length",
    normal_tbn_note: "At the wall's and sphere's vertices: T red, B green, N blue. T = normalize(T0 − (T0·N)N), B = N × T.",
    normal_light_orbits: "Key light orbits",
    normal_light_angle: "key light angle",
    normal_light_angle_at_zero: "key light angle at time 0",
    normal_code_hlsl: "HLSL (the NormalMap demo's Default.hlsl)",
    normal_code_wgsl: "WGSL (what runs here)",
    normal_code_column_major: "WGSL matrices are column-major: mat3x3(T, B, N) * normal_t is HLSL's mul(normalT, float3x3(T, B, N)).",
    normal_maps_book: "The book's normal maps: one mip level, gloss (alpha) about 0.5",
    normal_maps_glazed: "Glazed maps: full mip chains renormalised per level, gloss about 0.9",
    normal_maps_why: "The book's bricks2_nmap.dds and tile_nmap.dds have a single level and a gloss near 0.5, so far bricks shimmer and the floor reflects the sky softly. Mips keep distant bumps from aliasing, and a higher gloss makes glazed tiles reflect about 1.75 times as strongly: the gloss mask scales the shininess.",
};

pub static KO: Words = Words {
    title: "법선 매핑 (NormalMap)",
    summary: "교재의 NormalMap 데모(상자, 거울 구, 기둥, 하늘 큐브 맵)와 가까이 보는 받침대: 법선 매핑 켜기/끄기, TBN 벡터",
    section_normal_mapping: "법선 매핑",
    section_normal_map_code: "코드: HLSL과 WGSL",
    normal_view_lit: "조명 적용",
    normal_view_albedo: "알베도만",
    normal_view_normal_map: "법선 맵(저장된 rgb)",
    normal_view_tangent: "접선 공간 법선",
    normal_view_world: "세계 공간 법선",
    normal_camera_position: "위치",
    normal_camera_yaw_pitch: "요, 피치",
    normal_camera_reset: "카메라 초기화: (0, 2, -15)",
    normal_without: "법선 매핑 없이",
    normal_with: "법선 매핑 사용",
    normal_without_note: "보간된 정점 법선으로 조명합니다: bumpedNormalW = pin.NormalW.",
    normal_strength: "세기",
    normal_strength_hover: "다시 정규화하기 전에 접선 공간의 x와 y에 곱합니다: 0이면 평평하고, 2이면 두 배로 가파릅니다",
    normal_flip_green: "초록 채널 뒤집기(OpenGL 규약의 맵)",
    normal_two_channel: "2채널 맵(BC5 / RG): z = √(1 − x² − y²)",
    normal_two_channel_hover: "BC5 텍스처가 저장하는 대로 r과 g만 읽습니다. 알파가 없으므로 광택 마스크도 없습니다",
    normal_convention: "n = 2c − 1로 디코딩합니다. 빨강은 +x = T(+u, 오른쪽), 초록은 +y = B = N × T(+v, 이미지의 아래쪽: DirectX 규약), 파랑은 +z = N입니다. OpenGL 맵은 초록을 위쪽으로 저장하므로, 초록 채널 뒤집기를 켜면 y = −y로 읽습니다.",
    normal_view_title: "보기",
    normal_view_colours: "벡터는 색 n × 0.5 + 0.5로 그립니다: 평평한 (0, 0, 1)은 익숙한 연보라색 (128, 128, 255)입니다.",
    normal_show_tbn: "T, B, N 표시",
    normal_tbn_length: "길이",
    normal_tbn_note: "벽과 구의 정점에 그립니다: T 빨강, B 초록, N 파랑. T = normalize(T0 − (T0·N)N), B = N × T.",
    normal_light_orbits: "주 광원 공전",
    normal_light_angle: "주 광원 각도",
    normal_light_angle_at_zero: "시간 0에서의 주 광원 각도",
    normal_code_hlsl: "HLSL (NormalMap 예제의 Default.hlsl)",
    normal_code_wgsl: "WGSL (여기서 실행되는 코드)",
    normal_code_column_major: "WGSL 행렬은 열 우선입니다: mat3x3(T, B, N) * normal_t는 HLSL의 mul(normalT, float3x3(T, B, N))과 같습니다.",
    normal_maps_book: "교재의 법선 맵: 밉 수준 하나, 광택(알파) 약 0.5",
    normal_maps_glazed: "유약 바른 맵: 수준마다 다시 정규화한 전체 밉 체인, 광택 약 0.9",
    normal_maps_why: "교재의 bricks2_nmap.dds와 tile_nmap.dds는 수준이 하나이고 광택이 0.5 근처여서, 먼 벽돌이 반짝이고 바닥은 하늘을 은은하게 비춥니다. 밉은 먼 요철의 앨리어싱을 막고, 광택을 높이면 유약 바른 타일이 약 1.75배 강하게 비춥니다: 광택 마스크가 광택도(shininess)에 곱해지기 때문입니다.",
};

/// The words of `lessons.rs`, lesson for lesson.
/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_EN: &[ExerciseText] = &[ExerciseText {
    id: "two-channel-normals",
    title: "A two-channel normal map (chapter 19)",
    statement: "A unit normal's z follows from its x and y, so a normal map can keep two channels: BC5 (DXGI_FORMAT_BC5_UNORM) stores only red and green, and a BC5 texture samples as (r, g, 0, 1). The scene now reads its normal maps that way. Write exercise_normal, which the pixel shader calls with the stored texel where the NormalMap demo's NormalSampleToWorldSpace unpacks it: return the tangent-space normal, with x and y from r and g (from [0, 1] to [-1, 1]) and z rebuilt. Check compares the close-up stand and the book's layout with the solution's.",
    hints: &[
        "The three-channel decoding 2 × stored.rgb - 1 makes z = -1 here: the normals point into the wall, and it goes dark.",
        "A unit vector has x² + y² + z² = 1, and a tangent-space normal points out of the surface: z ≥ 0.",
        "Filtering and rounding can push x² + y² a little past 1: keep what is under the square root from going negative.",
    ],
    solution: "z = sqrt(1 - x² - y²), clamped at 0. In HLSL: float2 xy = 2.0f * normalMapSample.rg - 1.0f; float3 normalT = float3(xy, sqrt(saturate(1.0f - dot(xy, xy)))); BC5 spends its 16 bytes a block on two channels, so x and y keep more precision than in BC1 or BC3.",
    labels: &[],
    views: &["of the close-up stand", "of the book's layout"],
}];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_KO: &[ExerciseText] = &[ExerciseText {
    id: "two-channel-normals",
    title: "2채널 법선 맵 (19장)",
    statement: "단위 법선의 z는 x와 y로 정해지므로 법선 맵은 2채널이면 충분합니다: BC5(DXGI_FORMAT_BC5_UNORM)는 빨강과 초록만 저장하고, BC5 텍스처를 샘플링하면 (r, g, 0, 1)이 됩니다. 이제 장면이 법선 맵을 그렇게 읽습니다. NormalMap 데모의 NormalSampleToWorldSpace가 저장된 텍셀을 풀어내는 자리에서 픽셀 셰이더가 호출하는 exercise_normal을 작성하세요: r과 g에서 x와 y를 만들고([0, 1]에서 [-1, 1]로) z를 다시 계산해 접선 공간 법선을 반환합니다. 확인을 누르면 가까이 보는 받침대와 교재의 배치를 정답과 비교합니다.",
    hints: &[
        "세 채널 디코딩 2 × stored.rgb - 1은 여기서 z = -1을 만듭니다: 법선이 벽 안쪽을 향해 어두워집니다.",
        "단위 벡터는 x² + y² + z² = 1이고, 접선 공간 법선은 표면 바깥을 향합니다: z ≥ 0.",
        "필터링과 반올림 때문에 x² + y²가 1을 조금 넘을 수 있습니다: 제곱근 안의 값이 음수가 되지 않게 하세요.",
    ],
    solution: "z = sqrt(1 - x² - y²)이고 0에서 자릅니다. HLSL로는 float2 xy = 2.0f * normalMapSample.rg - 1.0f; float3 normalT = float3(xy, sqrt(saturate(1.0f - dot(xy, xy))));입니다. BC5는 블록마다 16바이트를 2채널에 쓰므로 x와 y의 정밀도가 BC1이나 BC3보다 높습니다.",
    labels: &[],
    views: &["가까이 보는 받침대", "교재의 배치"],
}];

/// The words of `exercises.rs` in `language`.
pub fn exercises(language: Language) -> &'static [ExerciseText] {
    match language {
        Language::En => EXERCISES_EN,
        Language::Ko => EXERCISES_KO,
    }
}

pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "normal-mapping-motivation",
        title: "Normal mapping: why",
        explanation: "A flat wall lit with its vertex normals looks flat even when its texture shows bricks, because its vertex normals, interpolated across the wall, cannot change from one brick to the next. Adding geometry for every brick is expensive. Normal mapping keeps the flat geometry and reads a normal per texel from a texture.",
        formula: "bumpedNormalW = pin.NormalW (without normal mapping)",
        tries: &["Switch normal mapping on: the bricks catch the light."],
    },
    LessonText {
        id: "normal-maps",
        title: "Normal maps",
        explanation: "A normal map stores a unit vector per texel in its RGB channels. A vector's components lie in −1..1, so they are compressed into 0..255 bytes and decompressed in the shader; mostly-flat normals point along +z, which is why normal maps look blue.",
        formula: "f(x) = 255 (0.5 x + 0.5);   f^-1(c) = 2 c / 255 − 1  (the slide's inverse has a typo)",
        tries: &["Back to the lit view.", "Flip green (an OpenGL-convention map): the bricks look lit from below."],
    },
    LessonText {
        id: "texture-space",
        title: "Texture space (tangent space)",
        explanation: "The normals in the map are relative to the texture itself: x along u, y along v, z out of the surface. That space is tangent space; because the map does not know where the surface is, the same map fits any surface its texture is applied to.",
        formula: "T along +u, B along +v, N = the surface normal",
        tries: &["Double the strength: the tangent-space x and y grow, so the bumps look steeper."],
    },
    LessonText {
        id: "vertex-tangent-space",
        title: "Vertex tangent space",
        explanation: "Each vertex carries its normal N and a tangent T (TangentU, along +u) as vertex attributes; the bitangent follows as B = N × T. Interpolated across the triangle they give the tangent frame at every pixel. The coloured lines show T (red), B (green) and N (blue).",
        formula: "T = normalize(T − dot(T, N) N);   B = cross(N, T)",
        tries: &["Lengthen the lines to see the frame on the sphere."],
    },
    LessonText {
        id: "tangent-to-object-space",
        title: "From tangent space to object and world space",
        explanation: "With T, B and N given in object space as the rows of M_object, n_object = n_tangent M_object, and the world matrix takes it on: n_world = n_tangent (M_object M_world), the slide's form. The book's vertex shader takes T and N to world space first (TangentW = TangentU (float3x3)gWorld, NormalW likewise), so its TBN holds the rows of M_object M_world, made orthonormal again (Gram-Schmidt, B = N × T), and normalW = mul(normalT, TBN) is that product. This view shows the result as colour; the lighting uses this normal instead of the vertex normal.",
        formula: "n_world = n_tangent (M_object M_world);   float3x3 TBN = float3x3(T, B, N);   bumpedNormalW = mul(normalT, TBN);",
        tries: &["Back to the lit view.", "Put the key light on the right."],
    },
    LessonText {
        id: "tangent-to-world",
        title: "Tangent space to world space, and back",
        explanation: "The book does not build TBN in object space: the vertex shader takes the normal and the tangent to world space with the world matrix (NormalW = mul(NormalL, (float3x3)gWorld), TangentW = mul(TangentU, (float3x3)gWorld)). The pixel shader makes T perpendicular to the interpolated N again, sets B = cross(N, T) and turns the sample with mul(normalT, TBN). T, B and N are unit length and perpendicular, so the inverse of TBN is its transpose: mul(TBN, normalW), the dot products with T, B and N, takes a world-space vector back to tangent space. The lecture panel works one texel through every step for the stand's wall: turn the wall and check that the last row gives normalT back.",
        formula: "normalW = mul(normalT, TBN);   normalT = mul(TBN, normalW);   inverse(TBN) = transpose(TBN)",
        tries: &[
            "Show the world-space normal: the same texels after mul(normalT, TBN), coloured n × 0.5 + 0.5.",
            "Turn the normal map off: every pixel gets the vertex normal N, the third row of TBN.",
        ],
    },
    LessonText {
        id: "normal-map-shader",
        title: "The normal-mapping shader",
        explanation: "The NormalMap demo's shader samples the normal map, decompresses it with 2c − 1, builds the TBN frame from the interpolated normal and tangent, and lights with the bumped normal; the map's alpha scales the shininess (a gloss mask), and the bumped normal also reflects the sky's cube map, weighted by Fresnel and shininess. This is the book's demo: walk with W/A/S/D and drag to look. The code panel shows the HLSL beside the WGSL that runs.",
        formula: "normalT = 2.0f * normalMapSample - 1.0f;",
        tries: &[
            "Treat the map as two-channel (BC5): z is rebuilt from x and y.",
            "Strength 0: the normal map is ignored and the bricks are flat again.",
        ],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "normal-mapping-motivation",
        title: "법선 매핑: 왜 필요한가",
        explanation: "평평한 벽을 정점 법선으로 조명하면, 텍스처에 벽돌이 그려져 있어도 평평하게 보입니다. 벽 위에서 보간되는 정점 법선은 벽돌마다 달라질 수 없기 때문입니다. 벽돌마다 기하 구조를 더하는 것은 비용이 큽니다. 법선 매핑은 평평한 기하 구조를 그대로 두고, 텍셀마다 법선을 텍스처에서 읽습니다.",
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
        title: "접선 공간에서 물체 공간과 세계 공간(world space)으로",
        explanation: "물체 공간의 T, B, N을 행으로 하는 M_object가 있으면 n_object = n_tangent M_object이고, 세계 행렬을 곱하면 n_world = n_tangent (M_object M_world)로 슬라이드의 형태가 됩니다. 교재의 정점 셰이더는 T와 N을 먼저 세계 공간으로 옮기므로(TangentW = TangentU (float3x3)gWorld, NormalW도 같습니다) TBN은 M_object M_world의 행을 다시 정규 직교로 만든 것(Gram-Schmidt, B = N × T)이고, normalW = mul(normalT, TBN)이 바로 그 곱입니다. 이 화면은 그 결과를 색으로 보여 줍니다. 조명은 정점 법선 대신 이 법선을 사용합니다.",
        formula: "n_world = n_tangent (M_object M_world);   float3x3 TBN = float3x3(T, B, N);   bumpedNormalW = mul(normalT, TBN);",
        tries: &["조명된 화면으로 돌아가 보세요.", "주 광원을 오른쪽에 두어 보세요."],
    },
    LessonText {
        id: "tangent-to-world",
        title: "접선 공간에서 세계 공간으로, 그리고 다시",
        explanation: "교재는 TBN을 물체 공간에서 만들지 않습니다: 정점 셰이더가 세계 행렬로 법선과 접선을 세계 공간으로 옮기고(NormalW = mul(NormalL, (float3x3)gWorld), TangentW = mul(TangentU, (float3x3)gWorld)), 픽셀 셰이더가 T를 보간된 N에 다시 수직으로 만든 다음 B = cross(N, T)로 두고 mul(normalT, TBN)으로 샘플을 돌립니다. T, B, N은 길이가 1이고 서로 수직이므로 TBN의 역행렬은 전치 행렬입니다: T, B, N과의 내적인 mul(TBN, normalW)가 세계 공간의 벡터를 접선 공간으로 되돌립니다. 강의 패널에서 받침대의 벽을 예로 텍셀 하나를 모든 단계에 따라 계산합니다: 벽을 돌려 보고 마지막 행이 normalT로 돌아오는지 확인하세요.",
        formula: "normalW = mul(normalT, TBN);   normalT = mul(TBN, normalW);   inverse(TBN) = transpose(TBN)",
        tries: &[
            "세계 공간 법선을 보세요: 같은 텍셀에 mul(normalT, TBN)을 적용한 결과를 n × 0.5 + 0.5의 색으로 나타냅니다.",
            "법선 맵을 꺼 보세요: 모든 픽셀이 TBN의 세 번째 행인 정점 법선 N을 씁니다.",
        ],
    },
    LessonText {
        id: "normal-map-shader",
        title: "법선 매핑 셰이더",
        explanation: "NormalMap 데모의 셰이더는 법선 맵을 샘플링해 2c − 1로 복원하고, 보간된 법선과 접선으로 TBN 좌표계를 만든 다음, 요철이 반영된 법선으로 조명을 계산합니다. 맵의 알파는 광택도를 조절하며(광택 마스크), 요철 법선으로 하늘의 큐브 맵도 반사하는데 그 반사는 프레넬 항과 광택도로 가중됩니다. 교재의 데모 그대로입니다: W/A/S/D로 걷고 드래그해서 둘러보세요. 코드 패널에는 HLSL과 실제로 실행되는 WGSL이 나란히 표시됩니다.",
        formula: "normalT = 2.0f * normalMapSample - 1.0f;",
        tries: &[
            "맵을 2채널(two-channel)(BC5)로 다뤄 보세요: z를 x와 y로부터 다시 계산합니다.",
            "세기를 0으로 해 보세요: 법선 맵이 무시되어 벽돌이 다시 평평해집니다.",
        ],
    },
];

/// The lessons' words in `language`.
pub fn lessons(language: Language) -> &'static [LessonText] {
    match language {
        Language::En => LESSONS_EN,
        Language::Ko => LESSONS_KO,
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
        id: "normal-mapping-motivation",
        steps: &[
            Note {
                shows: "The stand: brick wall, tiled floor and stone sphere, lit with vertex normals only (normal mapping off): the bricks look painted on.",
                point_at: "Point at the wall: one normal for the whole face, so bricks and mortar catch the light evenly.",
            },
            Note {
                shows: "Normal mapping on: each pixel reads its normal from the map, so brick edges and mortar catch light and shade.",
                point_at: "Point at a brick's edges: the geometry is the same flat wall; only the per-pixel normal changed.",
            },
        ],
    },
    LessonNotes {
        id: "normal-maps",
        steps: &[
            Note {
                shows: "The normal map's stored RGB on wall, floor and sphere: mostly lavender, since a flat normal (0, 0, 1) is stored as (128, 128, 255).",
                point_at: "Point at the compression panel: f(x) = 255(0.5x + 0.5) maps −1..1 to bytes; the shader's 2c − 1 undoes it.",
            },
            Note {
                shows: "Back to the lit view: the same normals, decoded with 2c − 1, now drive the lighting; the bricks look raised.",
                point_at: "Point at a brick's upper edge: its normal tilts up toward the light, so it is brighter than the lower edge.",
            },
            Note {
                shows: "Flip green: y = −y after decoding, as for an OpenGL-convention map; the bricks now look lit from below.",
                point_at: "Point at the bricks' top and bottom edges: their bright and dark sides have swapped.",
            },
        ],
    },
    LessonNotes {
        id: "texture-space",
        steps: &[
            Note {
                shows: "The decoded tangent-space normal as colour n × 0.5 + 0.5: blue where the surface is flat, red and green tints where bricks slope.",
                point_at: "Point at a brick's side and top edges: x (red) runs along u, y (green) along v, z (blue) out of the surface.",
            },
            Note {
                shows: "Strength 2: tangent-space x and y are doubled before renormalising, so the red and green tints at brick edges grow stronger.",
                point_at: "Point at the brick edges, then switch to the lit view: the doubled x and y make the bumps look steeper.",
            },
        ],
    },
    LessonNotes {
        id: "vertex-tangent-space",
        steps: &[
            Note {
                shows: "TBN lines at the wall's and sphere's vertices, 0.25 long: T red (along +u), B green (B = N × T), N blue.",
                point_at: "Point at one vertex on the sphere: T follows u around it, N points outward, B completes the frame.",
            },
            Note {
                shows: "The TBN lines lengthened to 0.6: the frame at every vertex is now visible from the back of the hall.",
                point_at: "Point along the sphere's equator: T turns with the surface; interpolated per pixel, it gives a frame everywhere.",
            },
        ],
    },
    LessonNotes {
        id: "tangent-to-object-space",
        steps: &[
            Note {
                shows: "The world-space normal as colour n × 0.5 + 0.5: the wall (facing −z) olive, the floor (facing +y) light green, each brick's tilt around that.",
                point_at: "Point at the code: bumpedNormalW = mul(normalT, TBN), with T, B and N as the rows of the matrix.",
            },
            Note {
                shows: "Back to the lit view: the lighting uses that world-space bumped normal instead of the vertex normal.",
                point_at: "Point at the bricks: each pixel's N·L uses the normal the previous view showed as colour.",
            },
            Note {
                shows: "The key light turned 270° round the vertical axis: it now comes from the right, so the bricks' right-hand edges light up.",
                point_at: "Point at a brick's right and left edges: the lit side moved with the light, as world-space normals should.",
            },
        ],
    },
    LessonNotes {
        id: "tangent-to-world",
        steps: &[
            Note {
                shows: "The stand with its TBN axes drawn; the view shows the normal map's tangent-space values as colour, mostly blue, since most texels point along +z, which is N.",
                point_at: "Point at the lecture panel's example: the wall's TangentW and NormalW from gWorld, then T, B and the sample decoded with 2c/255 − 1.",
            },
            Note {
                shows: "The world-space normal as colour: the same texels after mul(normalT, TBN). The wall (facing −z) and the floor (facing +y) now differ in colour.",
                point_at: "Point at the example's last two rows: bumpedNormalW, then mul(TBN, bumpedNormalW), which equals normalT: the transpose undoes TBN.",
            },
            Note {
                shows: "Normal mapping off: each face has one flat colour, its vertex normal N.",
                point_at: "Point at the wall: its colour is N = (0, 0, −1) as n × 0.5 + 0.5. The normal map only tilts N within the frame T, B, N.",
            },
        ],
    },
    LessonNotes {
        id: "normal-map-shader",
        steps: &[
            Note {
                shows: "The book's NormalMap demo: brick box and columns, tiled floor, mirror globe and spheres under the sky, first-person camera at (0, 2, −15).",
                point_at: "Point at the code panel: normalT = 2 × sample − 1, the TBN from normal and tangent, and alpha as the gloss mask.",
            },
            Note {
                shows: "Two-channel (BC5): only r and g are read and z = sqrt(1 − x² − y²); there is no alpha, so the gloss mask is 1 everywhere.",
                point_at: "Point at the mortar lines: the bumps look the same, but the mortar now gets the bricks' shininess and sky reflection.",
            },
            Note {
                shows: "Strength 0 (two-channel still on): the normal map is ignored and every surface is lit as flat again.",
                point_at: "Point at the columns: the brick pattern is colour only now; the shading follows the smooth vertex normals.",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "normal-mapping-motivation",
        steps: &[
            Note {
                shows: "받침대 배치: 벽돌 벽, 타일 바닥, 돌 구를 정점 법선만으로 조명합니다(법선 매핑 끔). 벽돌이 그려 놓은 그림처럼 보입니다.",
                point_at: "벽을 가리키세요: 면 전체에 법선이 하나뿐이라 벽돌과 줄눈이 똑같이 빛을 받습니다.",
            },
            Note {
                shows: "법선 매핑을 켰습니다: 픽셀마다 맵에서 법선을 읽으므로 벽돌 가장자리와 줄눈에 빛과 그늘이 생깁니다.",
                point_at: "벽돌 가장자리를 가리키세요: 기하 구조는 같은 평평한 벽이고, 픽셀마다의 법선만 바뀌었습니다.",
            },
        ],
    },
    LessonNotes {
        id: "normal-maps",
        steps: &[
            Note {
                shows: "벽, 바닥, 구에 법선 맵에 저장된 RGB가 보입니다: 평평한 법선 (0, 0, 1)이 (128, 128, 255)로 저장되므로 대부분 연한 파랑입니다.",
                point_at: "압축 패널을 가리키세요: f(x) = 255(0.5x + 0.5)가 −1..1을 바이트로 바꾸고, 셰이더의 2c − 1이 되돌립니다.",
            },
            Note {
                shows: "조명된 화면으로 돌아왔습니다: 같은 법선을 2c − 1로 복원해 조명에 쓰므로 벽돌이 튀어나와 보입니다.",
                point_at: "벽돌의 위쪽 가장자리를 가리키세요: 법선이 빛 쪽인 위로 기울어 아래쪽 가장자리보다 밝습니다.",
            },
            Note {
                shows: "초록 채널 뒤집기: 복원한 뒤 y = −y로 바꿉니다(OpenGL 규약의 맵). 이제 벽돌이 아래에서 빛을 받는 것처럼 보입니다.",
                point_at: "벽돌의 위아래 가장자리를 가리키세요: 밝은 쪽과 어두운 쪽이 서로 바뀌었습니다.",
            },
        ],
    },
    LessonNotes {
        id: "texture-space",
        steps: &[
            Note {
                shows: "복원한 접선 공간 법선을 색 n × 0.5 + 0.5로 보여 줍니다: 평평한 곳은 파랗고, 벽돌이 기운 곳에는 빨강과 초록이 섞입니다.",
                point_at: "벽돌의 옆과 위 가장자리를 가리키세요: x(빨강)는 u 방향, y(초록)는 v 방향, z(파랑)는 표면 바깥 방향입니다.",
            },
            Note {
                shows: "세기 2: 다시 정규화하기 전에 접선 공간의 x와 y를 두 배로 하므로 벽돌 가장자리의 빨강과 초록이 더 진해집니다.",
                point_at: "벽돌 가장자리를 가리킨 뒤 조명된 화면으로 바꿔 보세요: 두 배가 된 x와 y로 요철이 더 가파르게 보입니다.",
            },
        ],
    },
    LessonNotes {
        id: "vertex-tangent-space",
        steps: &[
            Note {
                shows: "벽과 구의 정점마다 길이 0.25인 TBN 선이 보입니다: T는 빨강(+u 방향), B는 초록(B = N × T), N은 파랑입니다.",
                point_at: "구의 정점 하나를 가리키세요: T는 구를 도는 u 방향을 따르고, N은 바깥을 향하며, B가 좌표계를 완성합니다.",
            },
            Note {
                shows: "TBN 선을 0.6으로 늘였습니다: 이제 강의실 뒤에서도 정점마다의 좌표계가 보입니다.",
                point_at: "구의 적도를 따라 가리키세요: T가 표면을 따라 돌아가며, 픽셀마다 보간하면 모든 곳에서 좌표계가 생깁니다.",
            },
        ],
    },
    LessonNotes {
        id: "tangent-to-object-space",
        steps: &[
            Note {
                shows: "세계 공간 법선을 색 n × 0.5 + 0.5로 보여 줍니다: −z를 향한 벽은 올리브색, +y를 향한 바닥은 연두색이고, 벽돌마다 기울기만큼 색이 달라집니다.",
                point_at: "코드를 가리키세요: bumpedNormalW = mul(normalT, TBN)이며, T, B, N이 행렬의 행입니다.",
            },
            Note {
                shows: "조명된 화면으로 돌아왔습니다: 조명은 정점 법선 대신 그 세계 공간 요철 법선을 씁니다.",
                point_at: "벽돌을 가리키세요: 픽셀마다의 N·L에 앞 화면에서 색으로 본 법선이 쓰입니다.",
            },
            Note {
                shows: "주 광원을 수직축 둘레로 270° 돌렸습니다: 이제 빛이 오른쪽에서 오므로 벽돌의 오른쪽 가장자리가 밝아집니다.",
                point_at: "벽돌의 오른쪽과 왼쪽 가장자리를 가리키세요: 세계 공간 법선이므로 밝은 쪽이 광원을 따라 옮겨 갔습니다.",
            },
        ],
    },
    LessonNotes {
        id: "tangent-to-world",
        steps: &[
            Note {
                shows: "TBN 축을 그린 받침대입니다. 법선 맵의 접선 공간 값을 색으로 보여 주는데, 대부분의 텍셀이 N인 +z 쪽을 가리키므로 거의 파랗습니다.",
                point_at: "강의 패널의 예를 가리키세요: gWorld로 구한 벽의 TangentW와 NormalW, 그다음 T, B, 그리고 2c/255 − 1로 디코딩한 샘플입니다.",
            },
            Note {
                shows: "세계 공간 법선을 색으로 보여 줍니다: 같은 텍셀에 mul(normalT, TBN)을 적용한 결과입니다. 이제 벽(−z 방향)과 바닥(+y 방향)의 색이 다릅니다.",
                point_at: "예의 마지막 두 행을 가리키세요: bumpedNormalW, 그리고 normalT와 같아지는 mul(TBN, bumpedNormalW)입니다. 전치 행렬이 TBN을 되돌립니다.",
            },
            Note {
                shows: "법선 매핑을 껐습니다: 면마다 정점 법선 N 하나의 단색입니다.",
                point_at: "벽을 가리키세요: 색은 N = (0, 0, −1)을 n × 0.5 + 0.5로 나타낸 것입니다. 법선 맵은 T, B, N 틀 안에서 N을 기울일 뿐입니다.",
            },
        ],
    },
    LessonNotes {
        id: "normal-map-shader",
        steps: &[
            Note {
                shows: "교재의 NormalMap 데모입니다: 벽돌 상자와 기둥, 타일 바닥, 하늘 아래의 거울 구들이 있고, 1인칭 카메라가 (0, 2, −15)에 있습니다.",
                point_at: "코드 패널을 가리키세요: normalT = 2 × sample − 1, 법선과 접선으로 만든 TBN, 광택 마스크로 쓰는 알파가 보입니다.",
            },
            Note {
                shows: "2채널(BC5): r과 g만 읽고 z = sqrt(1 − x² − y²)로 구합니다. 알파가 없으므로 광택 마스크가 모든 곳에서 1입니다.",
                point_at: "줄눈을 가리키세요: 요철은 그대로지만 이제 줄눈도 벽돌과 같은 광택과 하늘 반사를 받습니다.",
            },
            Note {
                shows: "세기 0(2채널은 그대로): 법선 맵이 무시되어 모든 표면이 다시 평평하게 조명됩니다.",
                point_at: "기둥을 가리키세요: 벽돌 무늬는 색으로만 남고, 음영은 매끈한 정점 법선을 따릅니다.",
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
