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
}

pub static EN: Words = Words {
    title: "Crate",
    summary: "The book's Crate demo: a lit 1x1x1 box with a wood texture, point-filtered through s0 as the book's is",
};

pub static KO: Words = Words {
    title: "상자 (Crate)",
    summary: "교재의 Crate 데모: 조명을 받는 단위 상자와 나무 텍스처, s0(pointWrap)으로 점 필터링",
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
