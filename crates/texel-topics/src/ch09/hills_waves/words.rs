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
}

pub static EN: Words = Words {
    title: "Hills and Waves",
    summary: "The book's TexWaves demo: grass tiled 5x on the hills, water scrolling through its material transform",
};

pub static KO: Words = Words {
    title: "언덕과 파도 (TexWaves)",
    summary: "교재의 TexWaves 데모: 풀 언덕, 파도 시뮬레이션, 재질 변환으로 흐르는 물",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[LessonText {
    id: "hills-and-waves",
    title: "Textured hills and waves",
    explanation: "The book's TexWaves demo tiles the grass texture 5 × 5 over the hills, so it stays sharp up close, and scrolls the water texture through the water material's transform, so the water seems to flow. The grid's texture coordinates come from the vertex indices: u = j / (n − 1), v = i / (m − 1).",
    formula: "u_ij = j / (n − 1),  v_ij = i / (m − 1);  gMatTransform of water: translate (0.1, 0.02) per second",
    tries: &[
        "Stop the water's scrolling: the waves move, the texture stays put.",
        "Tile the grass only once: one 256-texel texture over 160 units is a blur.",
    ],
}];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[LessonText {
    id: "hills-and-waves",
    title: "텍스처를 입힌 언덕과 파도",
    explanation: "교재의 TexWaves 데모는 잔디 텍스처를 언덕 위에 5 × 5로 타일링해 가까이서도 선명하게 보이게 하고, 물 재질의 변환으로 물 텍스처를 이동시켜 물이 흐르는 것처럼 보이게 합니다. 격자의 텍스처 좌표는 정점 인덱스에서 나옵니다: u = j / (n − 1), v = i / (m − 1).",
    formula: "u_ij = j / (n − 1),  v_ij = i / (m − 1);  물의 gMatTransform: 초당 (0.1, 0.02)만큼 이동",
    tries: &[
        "물의 흐름을 멈춰 보세요: 파도는 움직이지만 텍스처는 제자리에 있습니다.",
        "잔디를 한 번만 타일링해 보세요: 256텍셀 텍스처 하나를 160단위에 펼치면 흐릿해집니다.",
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
