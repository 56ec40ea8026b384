//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::words::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use crate::lesson::LessonText;
use texel_core::words::language::Language;

#[derive(Debug)]
pub struct Words {
    /// The topic's name in the scene picker.
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
    /// {0}, {1}: the texel coordinate; {2}, {3}: the texel.
    pub texel_at: &'static str,
}

pub static EN: Words = Words {
    title: "Texture coordinates",
    summary: "A textured triangle with (u, v) per vertex: drag vertices and a point, barycentric weights, perspective vs affine",
    texel_at: "({0}, {1}) -> texel ({2}, {3})",
};

pub static KO: Words = Words {
    title: "텍스처 좌표",
    summary: "정점마다 (u, v)가 있는 삼각형: 정점과 탐침을 끌어 보간과 텍셀을 봅니다",
    texel_at: "({0}, {1}) -> 텍셀 ({2}, {3})",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[LessonText {
    id: "texture-coordinates",
    title: "Texture coordinates",
    explanation: "A texture coordinate (u, v) says where in the texture a point of a triangle reads: u runs left to right, v top to bottom, (0, 0) is the top-left corner and (1, 1) the bottom-right, whatever the texture's size. Each vertex carries one; the rasterizer interpolates them across the triangle with the point's barycentric weights, so every pixel gets its own (u, v). Multiplying by the size gives texel coordinates. Drag the point: the panel shows its weights, (u, v) and texel.",
    formula: "texel = (u × width, v × height); (0, 0) top-left, (1, 1) bottom-right",
    tries: &[
        "Switch to affine interpolation: the texture bends along the diagonal, because p1 is three times farther away.",
        "Give p1 u = 2 and p2 v = 2: the texture repeats twice, because WRAP uses only the fraction.",
        "Bring p1 as near as the others (w = 1): perspective and affine now agree.",
    ],
}];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[LessonText {
    id: "texture-coordinates",
    title: "텍스처 좌표",
    explanation: "텍스처 좌표 (u, v)는 삼각형 위의 한 점이 텍스처의 어디를 읽을지 나타냅니다. 텍스처 크기와 상관없이 u는 왼쪽에서 오른쪽으로, v는 위에서 아래로 증가하며, (0, 0)은 왼쪽 위 모서리, (1, 1)은 오른쪽 아래 모서리입니다. 정점마다 텍스처 좌표가 하나씩 있고, 래스터라이저가 점의 무게중심 가중치로 삼각형 전체에 걸쳐 보간하므로 픽셀마다 자기 (u, v)를 얻습니다. 여기에 텍스처 크기를 곱하면 텍셀 좌표가 됩니다. 점을 드래그해 보세요: 패널에 그 점의 가중치, (u, v), 텍셀이 표시됩니다.",
    formula: "텍셀 = (u × width, v × height); (0, 0) 왼쪽 위, (1, 1) 오른쪽 아래",
    tries: &[
        "아핀 보간으로 바꿔 보세요: p1이 세 배 더 멀리 있으므로 텍스처가 대각선을 따라 휘어집니다.",
        "p1의 u를 2로, p2의 v를 2로 바꿔 보세요: WRAP은 소수 부분만 쓰므로 텍스처가 두 번 반복됩니다.",
        "p1을 다른 정점만큼 가깝게(w = 1) 가져와 보세요: 이제 원근 보정 보간과 아핀 보간의 결과가 같습니다.",
    ],
}];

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
