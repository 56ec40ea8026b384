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
