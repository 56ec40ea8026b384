//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::lecture::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use texel_core::lecture::language::Language;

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
};

pub static KO: Words = Words {
    title: "법선 매핑 (NormalMap)",
    summary: "교재의 NormalMap 데모 또는 가까이 보는 받침대: 법선 매핑 켜기/끄기, 세기, 보기 모드",
    section_normal_mapping: "법선 매핑",
    section_normal_map_code: "코드: HLSL과 WGSL",
    normal_view_lit: "조명 적용",
    normal_view_albedo: "알베도만",
    normal_view_normal_map: "법선 맵(저장된 rgb)",
    normal_view_tangent: "접선 공간 법선",
    normal_view_world: "월드 공간 법선",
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
    normal_light_orbits: "주 조명 공전",
    normal_light_angle: "주 조명 각도",
    normal_light_angle_at_zero: "시간 0에서의 주 조명 각도",
    normal_code_hlsl: "HLSL (NormalMap 예제의 Default.hlsl)",
    normal_code_wgsl: "WGSL (여기서 실행되는 코드)",
    normal_code_column_major: "WGSL 행렬은 열 우선입니다: mat3x3(T, B, N) * normal_t는 HLSL의 mul(normalT, float3x3(T, B, N))과 같습니다.",
};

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
