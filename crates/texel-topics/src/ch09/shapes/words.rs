//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::words::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use texel_core::words::language::Language;

#[derive(Debug)]
pub struct Words {
    /// The topic's name in the scene picker.
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
}

pub static EN: Words = Words {
    title: "Shapes",
    summary: "The book's TexColumns demo: tiled floor, stone box, brick columns and stone spheres",
};

pub static KO: Words = Words {
    title: "도형 (TexColumns)",
    summary: "교재의 TexColumns 데모: 8배 타일링한 바닥, 돌 상자, 벽돌 기둥, 돌 구",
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
