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
    title: "Hills and Waves",
    summary: "The book's TexWaves demo: grass tiled 5x on the hills, water scrolling through its material transform",
};

pub static KO: Words = Words {
    title: "언덕과 파도 (TexWaves)",
    summary: "교재의 TexWaves 데모: 풀 언덕, 파도 시뮬레이션, 재질 변환으로 흐르는 물",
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
