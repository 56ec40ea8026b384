//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::words::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use crate::lesson::{LessonNotes, LessonText, Note};
use texel_core::words::language::Language;

#[derive(Debug)]
pub struct Words {
    /// The topic's name in the scene picker.
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
    /// The Filtering scene's panel (`panel.rs`).
    pub section_filtering: &'static str,
    pub filtering_plane_texture: &'static str,
    pub filtering_checker: &'static str,
    pub filtering_coloured_mips: &'static str,
    pub filtering_your_file: &'static str,
    pub filtering_mip_colours: &'static str,
    pub filtering_heat_map: &'static str,
    pub filtering_heat_map_hover: &'static str,
    pub filtering_close_up: &'static str,
    pub filtering_tiling: &'static str,
    /// The plane's view (`D3D12_TEX2D_SRV`): its section, fields and readouts.
    pub srv_title: &'static str,
    pub srv_mip_levels: &'static str,
    /// {0} first level, {1} last level, {2} the texture's levels, {3} the first level's side.
    pub srv_sees: &'static str,
    /// {0} the lowest LOD of the view.
    pub srv_clamp: &'static str,
    pub srv_note: &'static str,
    pub srv_reset: &'static str,
    /// The inspector's object row for the plane seen through a view: {0} first level, {1} last, {2} the texture's levels.
    pub srv_object: &'static str,
}

pub static EN: Words = Words {
    title: "Filtering",
    summary: "A receding ground plane and a magnified close-up: point, linear and anisotropic filtering, mip levels, LOD bias and clamps",
    section_filtering: "Filtering",
    filtering_plane_texture: "Plane texture",
    filtering_checker: "Checkerboard",
    filtering_coloured_mips: "Coloured mips",
    filtering_your_file: "Your file",
    filtering_mip_colours: "Level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 purple, 7 and smaller grey: the colour says which level is read.",
    filtering_heat_map: "LOD heat map",
    filtering_heat_map_hover: "Colour by the LOD after MipLODBias, MinLOD and MaxLOD: white magnified, then the level colours",
    filtering_close_up: "Magnification close-up (8 x 8 texels)",
    filtering_tiling: "copies across the plane",
    srv_title: "The plane's view (D3D12_TEX2D_SRV)",
    srv_mip_levels: "MipLevels (-1: all the rest)",
    srv_sees: "The shader sees the resource's levels {0} to {1} of {2}: level {0} ({3} x {3}) is the view's level 0, which L = 0 reads.",
    srv_clamp: "No sample reads below LOD {0} of the view: ResourceMinLODClamp counts from the resource's level 0.",
    srv_note: "A view's range belongs to the view: every sampler that reads through it sees only these levels, and the LOD is computed from its first level's size. The sampler's MinLOD and MaxLOD (the sampler panel) belong to the sampler: they clamp L for every texture it reads, in that texture's view's levels.",
    srv_reset: "The book's view: every level, no clamp",
    srv_object: "ground plane, SRV levels {0} to {1} of {2}",
};

pub static KO: Words = Words {
    title: "필터링",
    summary: "멀어지는 바닥 평면과 확대한 근접 화면: 점, 선형, 비등방성 필터링, 밉 수준, LOD 바이어스와 범위 제한",
    section_filtering: "필터링",
    filtering_plane_texture: "평면 텍스처",
    filtering_checker: "체커보드",
    filtering_coloured_mips: "밉 수준별 색",
    filtering_your_file: "내 파일",
    filtering_mip_colours: "수준 0 빨강, 1 주황, 2 노랑, 3 초록, 4 청록, 5 파랑, 6 보라, 7부터 더 작은 수준은 회색: 색을 보면 어느 수준을 읽는지 알 수 있습니다.",
    filtering_heat_map: "LOD 히트맵",
    filtering_heat_map_hover: "MipLODBias, MinLOD, MaxLOD를 적용한 LOD로 색을 칠합니다: 확대되는 곳은 흰색, 나머지는 수준별 색입니다",
    filtering_close_up: "확대 화면 (8 x 8 텍셀)",
    filtering_tiling: "평면 위 반복 횟수",
    srv_title: "평면의 뷰 (D3D12_TEX2D_SRV)",
    srv_mip_levels: "MipLevels (-1: 나머지 전부)",
    srv_sees: "셰이더는 리소스의 수준 {2}개 중 {0}부터 {1}까지를 봅니다: 수준 {0}({3} x {3})이 뷰의 수준 0이고, L = 0이면 이 수준을 읽습니다.",
    srv_clamp: "어떤 샘플도 뷰의 LOD {0}보다 낮은 수준을 읽지 않습니다: ResourceMinLODClamp는 리소스의 수준 0부터 셉니다.",
    srv_note: "뷰의 범위는 뷰에 속합니다: 이 뷰로 읽는 모든 샘플러가 이 수준들만 보며, LOD는 뷰의 첫 수준 크기로 계산됩니다. 샘플러의 MinLOD와 MaxLOD(샘플러 패널)는 샘플러에 속합니다: 그 샘플러가 읽는 모든 텍스처의 L을, 그 텍스처 뷰의 수준 안에서 제한합니다.",
    srv_reset: "교재의 뷰: 모든 수준, 제한 없음",
    srv_object: "바닥 평면, SRV 수준 {2}개 중 {0}~{1}",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "srv-mip-range",
        title: "The SRV description: which mips the shader sees",
        explanation: "D3D12_SHADER_RESOURCE_VIEW_DESC's Texture2D fields choose the levels a shader sees: MostDetailedMip is the view's level 0, MipLevels how many levels the view has, starting at MostDetailedMip (-1: all the rest), and ResourceMinLODClamp the lowest LOD any sample may use, counted from the resource's level 0; PlaneSlice picks the plane of a planar format (a depth-stencil format's depth or stencil, NV12's Y or UV), and a colour format has one, so 0. They belong to the view, not the sampler: the sampler's MinLOD and MaxLOD clamp L for whatever it samples. The plane shows the coloured chain (level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan), so each colour names the resource's level a pixel reads; the panel's view section edits the three fields and the inspector names the levels the view exposes.",
        formula: "srvDesc.Texture2D.MostDetailedMip = 0;  srvDesc.Texture2D.MipLevels = -1;  srvDesc.Texture2D.ResourceMinLODClamp = 0.0f;",
        tries: &[
            "View levels 2 to 4 only (MostDetailedMip 2, MipLevels 3): the near ground turns yellow, level 2, and the far ground stops at cyan, level 4.",
            "All levels again, with ResourceMinLODClamp 2: the near ground reads level 2 again, but the far ground goes on to the last levels.",
            "Move the clamp to the sampler (MinLOD 2, the view's clamp 0): the same picture, from another object: the sampler's clamp would hold for every texture it samples.",
        ],
    },
    LessonText {
        id: "magnification",
        title: "Magnification: nearest and bilinear",
        explanation: "When a texel covers many pixels the texture is magnified, and the sampler must decide what lies between texel centres. Point filtering takes the nearest texel, so texels show as squares; linear filtering blends the nearest 2 × 2 texels by distance, which is smooth but blurry. The close-up in the corner magnifies an 8 × 8 texture; the 1D example below works the slide's numbers.",
        formula: "256 × 0.126484375 = 32.38  ->  nearest: texel 32;  linear: 31.88 -> texels 31, 32 at 0.12, 0.88",
        tries: &[
            "Switch to point filtering: the close-up shows square texels.",
            "Point filtering with the LOD heat map: white pixels are magnified (LOD at most 0), coloured ones read that mip level.",
        ],
    },
    LessonText {
        id: "minification",
        title: "Minification and mipmaps",
        explanation: "Far away, one pixel covers many texels, and reading only one or four of them makes the texture shimmer and alias. Mipmaps are the texture pre-filtered at half, quarter, ... size; the sampler picks the level whose texels are about pixel-sized, from the screen-space derivatives of (u, v). Here every mip level has its own colour, so you see which level each pixel reads.",
        formula: "LOD = log2(max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texels);  MIP_POINT: level round(LOD);  MIP_LINEAR: blend",
        tries: &[
            "Use MIP_POINT: the colours change in hard bands where the level switches.",
            "Show the checkerboard with MaxLOD 0 (level 0 only): the distance shimmers and aliases.",
        ],
    },
    LessonText {
        id: "anisotropic-filtering",
        title: "Anisotropic filtering",
        explanation: "A plane seen at a grazing angle is squeezed in one screen direction far more than in the other. Trilinear filtering picks the mip level for the larger footprint and blurs the other direction; anisotropic filtering takes several samples along the long axis and uses a sharper level. MaxAnisotropy caps how many. The LOD is the long axis's divided by the number of taps, log2(major / N): the minor axis's LOD only while the ratio stays under MaxAnisotropy. This lesson starts at 16, the most D3D12 allows; the book's anisotropic samplers use 8.",
        formula: "N = min(major / minor, MaxAnisotropy) taps;  LOD = log2(major / N)  (the minor axis's until N reaches MaxAnisotropy)",
        tries: &[
            "Switch to trilinear: the far checkerboard turns grey.",
            "Back to anisotropic, with the coloured mips: anisotropic filtering reads sharper (lower) levels far away than trilinear did.",
        ],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "srv-mip-range",
        title: "SRV 서술: 셰이더가 보는 밉",
        explanation: "D3D12_SHADER_RESOURCE_VIEW_DESC의 Texture2D 필드가 셰이더가 볼 수준을 고릅니다: MostDetailedMip는 뷰의 수준 0, MipLevels는 MostDetailedMip부터 세어 뷰에 드는 수준의 개수(-1: 나머지 전부), ResourceMinLODClamp는 어떤 샘플이든 쓸 수 있는 가장 낮은 LOD로, 리소스의 수준 0부터 셉니다. PlaneSlice는 평면 포맷(planar format)의 평면(plane: 깊이-스텐실 포맷의 깊이나 스텐실, NV12의 Y나 UV)을 고르며, 색 포맷은 평면이 하나이므로 0입니다. 이 필드들은 샘플러가 아니라 뷰에 속합니다: 샘플러의 MinLOD와 MaxLOD는 그 샘플러가 읽는 모든 것의 L을 제한합니다. 평면에는 색 밉 체인(수준 0 빨강, 1 주황, 2 노랑, 3 초록, 4 청록)이 있어서 색이 곧 픽셀이 읽는 리소스의 수준입니다. 패널의 ‘평면의 뷰’에서 세 필드를 바꾸고, 텍셀 검사기가 뷰가 보여 주는 수준을 알려 줍니다.",
        formula: "srvDesc.Texture2D.MostDetailedMip = 0;  srvDesc.Texture2D.MipLevels = -1;  srvDesc.Texture2D.ResourceMinLODClamp = 0.0f;",
        tries: &[
            "수준 2부터 4까지만 보이게 해 보세요(MostDetailedMip 2, MipLevels 3): 가까운 바닥이 수준 2인 노랑이 되고, 먼 바닥은 수준 4인 청록에서 멈춥니다.",
            "다시 모든 수준을 보이게 하고 ResourceMinLODClamp를 2로 해 보세요: 가까운 바닥은 다시 수준 2를 읽지만, 먼 바닥은 마지막 수준까지 내려갑니다.",
            "제한을 샘플러로 옮겨 보세요(MinLOD 2, 뷰의 제한 0): 그림은 같지만 다른 객체의 설정입니다. 샘플러의 제한은 그 샘플러가 읽는 모든 텍스처에 적용됩니다.",
        ],
    },
    LessonText {
        id: "magnification",
        title: "확대(magnification): 최근접 필터링과 쌍선형 필터링",
        explanation: "텍셀 하나가 여러 픽셀을 덮으면 텍스처가 확대된 것이고, 샘플러는 텍셀 중심들 사이에 무엇이 있는지 정해야 합니다. 점 필터링은 가장 가까운 텍셀을 취하므로 텍셀이 사각형으로 보입니다. 선형 필터링은 가장 가까운 2 × 2 텍셀을 거리에 따라 섞으므로 부드럽지만 흐릿합니다. 화면 구석의 확대 화면은 8 × 8 텍스처를 확대해 보여 주고, 아래의 1D 예제는 슬라이드의 수치를 직접 계산합니다.",
        formula: "256 × 0.126484375 = 32.38  ->  최근접: 텍셀 32;  선형: 31.88 -> 텍셀 31, 32를 0.12, 0.88로",
        tries: &[
            "점 필터링으로 바꿔 보세요: 확대 화면에 사각형 텍셀이 보입니다.",
            "점 필터링에 LOD 히트맵을 켜 보세요: 흰색 픽셀은 확대된 곳(LOD 0 이하)이고, 색이 있는 픽셀은 그 색의 밉 수준을 읽습니다.",
        ],
    },
    LessonText {
        id: "minification",
        title: "축소와 밉맵",
        explanation: "멀리 있는 곳에서는 한 픽셀이 많은 텍셀을 덮으므로, 그중 한 개나 네 개만 읽으면 텍스처가 반짝거리고 앨리어싱이 생깁니다. 밉맵은 텍스처를 절반, 4분의 1, ... 크기로 미리 필터링해 둔 것입니다. 샘플러는 (u, v)의 화면 공간 미분으로부터 텍셀이 대략 픽셀 크기가 되는 수준을 고릅니다. 여기서는 밉 수준마다 색이 달라서 각 픽셀이 어느 수준을 읽는지 볼 수 있습니다.",
        formula: "LOD = log2(max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) 텍셀 단위);  MIP_POINT: 수준 round(LOD);  MIP_LINEAR: 두 수준 혼합",
        tries: &[
            "MIP_POINT를 써 보세요: 수준이 바뀌는 곳에서 색이 뚜렷한 띠 모양으로 바뀝니다.",
            "MaxLOD를 0으로 두고(수준 0만) 체커보드를 표시해 보세요: 먼 곳이 반짝거리고 앨리어싱이 생깁니다.",
        ],
    },
    LessonText {
        id: "anisotropic-filtering",
        title: "비등방성(anisotropic) 필터링",
        explanation: "비스듬히 보이는 평면은 화면의 한 방향으로 다른 방향보다 훨씬 더 많이 압축됩니다. 삼선형 필터링은 더 큰 풋프린트에 맞춰 밉 수준을 고르므로 다른 방향이 흐려집니다. 비등방성 필터링은 긴 축을 따라 여러 번 샘플링하고 더 선명한 수준을 씁니다. MaxAnisotropy는 그 샘플 수의 상한입니다. LOD는 긴 축을 탭 수로 나눈 길이의 LOD, 즉 log2(major / N)이며, 비율이 MaxAnisotropy보다 작을 때만 짧은 축의 LOD와 같습니다. 이 단원은 D3D12가 허용하는 최댓값인 16에서 시작하고, 교재의 비등방성 샘플러는 8을 씁니다.",
        formula: "N = min(major / minor, MaxAnisotropy)개 탭;  LOD = log2(major / N)  (N이 MaxAnisotropy에 닿기 전까지는 짧은 축의 LOD)",
        tries: &[
            "삼선형 필터링으로 바꿔 보세요: 먼 곳의 체커보드가 회색이 됩니다.",
            "비등방성 필터링으로 되돌리고 밉 수준을 색으로 표시해 보세요: 비등방성 필터링은 먼 곳에서 삼선형 필터링보다 더 선명한(낮은) 밉 수준을 읽습니다.",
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
        id: "srv-mip-range",
        steps: &[
            Note {
                shows: "The coloured chain on the receding plane with point filtering: red near (level 0), then orange, yellow, green and cyan bands towards the horizon. The view holds every level.",
                point_at: "Point at the code panel's SRV: MostDetailedMip = 0, MipLevels = the resource's own count (GetDesc().MipLevels; the formula's -1, every level from MostDetailedMip on, means the same, and both are valid), ResourceMinLODClamp = 0.0f. The inspector's object row names the view.",
            },
            Note {
                shows: "MostDetailedMip 2, MipLevels 3: the near ground is yellow (the resource's level 2 is the view's level 0) and the far ground stops at cyan (level 4, the view's last).",
                point_at: "Point at the inspector: its levels count from the view (level 0 is 64 x 64), and the object row says SRV levels 2 to 4 of 9. The code shows base_mip_level 2 and mip_level_count 3 in wgpu.",
            },
            Note {
                shows: "Every level again, ResourceMinLODClamp 2: near pixels are clamped up to yellow, level 2, while the far bands go on to the smallest levels.",
                point_at: "Point at the far bands: the clamp is a lower bound only. The LOD is again computed from level 0's size, unlike with MostDetailedMip.",
            },
            Note {
                shows: "The same picture with the view's clamp back at 0 and the sampler's MinLOD 2: both are lower bounds of the same L.",
                point_at: "Point at the sampler panel's MinLOD and the code's SRV: the clamp moved from the view, which every sampler of this texture obeys, to the sampler, which every texture it reads obeys.",
            },
        ],
    },
    LessonNotes {
        id: "magnification",
        steps: &[
            Note {
                shows: "s2 linearWrap: in the close-up at the bottom right, the magnified 8 × 8 texture's texels blend smoothly into each other.",
                point_at: "Point at the 1D example: 256 × 0.126484375 = 32.38; linear uses 31.88: texels 31 and 32 at 0.12 and 0.88.",
            },
            Note {
                shows: "MIN_MAG_MIP_POINT: the close-up turns into 64 hard-edged squares, one per texel.",
                point_at: "Point at the inspector on the close-up: one tap, the texel floor(u × 8); in the 1D example that is texel 32.",
            },
            Note {
                shows: "LOD heat map with point filtering: the close-up is white (LOD ≤ 0, magnified); coloured plane pixels show the mip level they read.",
                point_at: "Point from the white close-up to the plane: red is level 0, then orange, yellow, green, cyan toward the horizon.",
            },
        ],
    },
    LessonNotes {
        id: "minification",
        steps: &[
            Note {
                shows: "Coloured mips on the receding plane, trilinear (MIN_MAG_MIP_LINEAR): red level 0 nearby blends smoothly into higher levels toward the horizon.",
                point_at: "Point at the inspector's far pixel: its LOD lies between two levels, and it blends those two mips by frac(LOD).",
            },
            Note {
                shows: "MIN_MAG_LINEAR_MIP_POINT: the colours now change in hard bands, one mip level per band.",
                point_at: "Point at a band's edge: there floor(LOD + 0.5) switches to the next level.",
            },
            Note {
                shows: "The checkerboard with MaxLOD 0: every pixel reads level 0 only, so the far plane breaks into moiré and noise.",
                point_at: "Point near the horizon: each pixel covers many texels but reads only 2 × 2; orbit a little to show the shimmer.",
            },
        ],
    },
    LessonNotes {
        id: "anisotropic-filtering",
        steps: &[
            Note {
                shows: "ANISOTROPIC with MaxAnisotropy 16 on the checkerboard: the squares stay distinct far toward the horizon.",
                point_at: "Point at the far checkerboard: several taps along the squeezed direction; the LOD is log2(major / N), the minor axis's while N is under 16.",
            },
            Note {
                shows: "MIN_MAG_MIP_LINEAR (trilinear): the same far checkerboard blurs to grey.",
                point_at: "Point at the grey band: the level is chosen for the footprint's long axis, which blurs the short one.",
            },
            Note {
                shows: "ANISOTROPIC again, on the coloured mips: toward the horizon the colours stay at lower, sharper levels than trilinear reads.",
                point_at: "Point at the far colours: with N taps along the long axis the LOD is log2(major / N), lower than trilinear's log2(major).",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "srv-mip-range",
        steps: &[
            Note {
                shows: "멀어지는 평면에 색 밉 체인을 점 필터링으로 입혔습니다: 가까운 곳은 빨강(수준 0), 지평선 쪽으로 주황, 노랑, 초록, 청록 띠가 이어집니다. 뷰에는 모든 수준이 들어 있습니다.",
                point_at: "코드 패널의 SRV를 가리키세요: MostDetailedMip = 0, MipLevels = 리소스 자신의 수준 개수(GetDesc().MipLevels. 공식의 -1은 MostDetailedMip부터 모든 수준이라는 뜻으로 결과가 같고, 둘 다 올바릅니다), ResourceMinLODClamp = 0.0f입니다. 텍셀 검사기의 물체 줄에 뷰가 나옵니다.",
            },
            Note {
                shows: "MostDetailedMip 2, MipLevels 3: 가까운 바닥은 노랑(리소스의 수준 2가 뷰의 수준 0)이고, 먼 바닥은 청록(수준 4, 뷰의 마지막 수준)에서 멈춥니다.",
                point_at: "텍셀 검사기를 가리키세요: 수준 번호는 뷰 기준이고(수준 0이 64 x 64), 물체 줄에 SRV 수준 9개 중 2부터 4까지라고 나옵니다. wgpu 코드에는 base_mip_level 2, mip_level_count 3이 보입니다.",
            },
            Note {
                shows: "다시 모든 수준, ResourceMinLODClamp 2: 가까운 픽셀은 수준 2인 노랑까지 올라가 제한되고, 먼 띠는 가장 작은 수준까지 이어집니다.",
                point_at: "먼 띠를 가리키세요: 이 제한은 하한일 뿐입니다. MostDetailedMip와 달리 LOD는 다시 수준 0의 크기로 계산됩니다.",
            },
            Note {
                shows: "뷰의 제한을 0으로 되돌리고 샘플러의 MinLOD를 2로 했더니 같은 그림입니다: 둘 다 같은 L의 하한입니다.",
                point_at: "샘플러 패널의 MinLOD와 코드의 SRV를 가리키세요: 제한이 뷰(이 텍스처를 읽는 모든 샘플러가 따름)에서 샘플러(그 샘플러가 읽는 모든 텍스처가 따름)로 옮겨 갔습니다.",
            },
        ],
    },
    LessonNotes {
        id: "magnification",
        steps: &[
            Note {
                shows: "s2 linearWrap: 오른쪽 아래의 확대 화면에서 확대된 8 × 8 텍스처의 텍셀들이 부드럽게 섞여 보입니다.",
                point_at: "1D 예제를 가리키세요: 256 × 0.126484375 = 32.38이고, 선형 필터링은 31.88을 써서 텍셀 31과 32를 0.12, 0.88로 섞습니다.",
            },
            Note {
                shows: "MIN_MAG_MIP_POINT: 확대 화면이 텍셀마다 하나씩, 경계가 뚜렷한 사각형 64개로 바뀝니다.",
                point_at: "확대 화면을 검사한 텍셀 검사기를 가리키세요: 탭은 텍셀 floor(u × 8) 하나뿐이며, 1D 예제에서는 텍셀 32입니다.",
            },
            Note {
                shows: "점 필터링에 LOD 히트맵: 확대 화면은 흰색(LOD ≤ 0, 확대)이고, 평면의 색은 그 픽셀이 읽는 밉 수준입니다.",
                point_at: "흰 확대 화면에서 평면으로 옮겨 가리키세요: 빨강이 수준 0이고, 지평선 쪽으로 주황, 노랑, 초록, 청록이 이어집니다.",
            },
        ],
    },
    LessonNotes {
        id: "minification",
        steps: &[
            Note {
                shows: "멀어지는 평면에 밉 수준별 색을 입히고 삼선형(MIN_MAG_MIP_LINEAR)으로 필터링합니다: 가까이 있는 빨강 수준 0이 지평선 쪽의 높은 수준으로 부드럽게 이어집니다.",
                point_at: "텍셀 검사기로 본 먼 픽셀을 가리키세요: LOD가 두 수준 사이에 있고, 두 밉을 frac(LOD)로 섞습니다.",
            },
            Note {
                shows: "MIN_MAG_LINEAR_MIP_POINT: 이제 색이 뚜렷한 띠로 바뀌며, 띠 하나가 밉 수준 하나입니다.",
                point_at: "띠의 경계를 가리키세요: 거기서 floor(LOD + 0.5)가 다음 수준으로 바뀝니다.",
            },
            Note {
                shows: "MaxLOD 0인 체커보드: 모든 픽셀이 수준 0만 읽으므로 먼 평면이 모아레와 잡음으로 깨집니다.",
                point_at: "지평선 근처를 가리키세요: 픽셀 하나가 많은 텍셀을 덮지만 2 × 2만 읽습니다. 카메라를 살짝 돌려 반짝임을 보여 주세요.",
            },
        ],
    },
    LessonNotes {
        id: "anisotropic-filtering",
        steps: &[
            Note {
                shows: "체커보드에 MaxAnisotropy 16인 ANISOTROPIC 필터: 지평선 가까이까지 사각형이 또렷하게 구분됩니다.",
                point_at: "먼 체커보드를 가리키세요: 압축된 방향을 따라 여러 번 샘플링합니다. LOD는 log2(major / N)이며, N이 16보다 작은 동안에는 짧은 축의 LOD와 같습니다.",
            },
            Note {
                shows: "MIN_MAG_MIP_LINEAR(삼선형): 같은 먼 체커보드가 회색으로 뭉개집니다.",
                point_at: "회색 띠를 가리키세요: 풋프린트의 긴 축에 맞춰 수준을 고르므로 짧은 축 방향이 흐려집니다.",
            },
            Note {
                shows: "다시 ANISOTROPIC으로, 밉 수준별 색을 표시합니다: 지평선 쪽에서도 삼선형보다 더 낮고 선명한 밉 수준의 색이 유지됩니다.",
                point_at: "먼 곳의 색을 가리키세요: 긴 축을 따라 N번 샘플링하므로 LOD는 log2(major / N)이며, 삼선형의 log2(major)보다 낮습니다.",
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

#[cfg(test)]
mod tests {
    /// The plane's colour list names every colour of texel_core::lab::MIP_COLOURS:
    /// its last, grey, from level 7 on (the chain has more levels than colours).
    #[test]
    fn the_colour_list_covers_the_chain() {
        let grey_from = texel_core::lab::MIP_COLOURS.len() - 1;
        let size = super::super::scene::PLANE_TEXTURE_SIZE;
        let chain = texel_core::mip::full_mip_count(size, size) as usize;
        assert!(chain > grey_from);
        assert!(super::EN.filtering_mip_colours.contains(&format!("{grey_from} and smaller grey")));
        assert!(super::KO.filtering_mip_colours.contains(&format!("{grey_from}부터 더 작은 수준은 회색")));
    }
}
