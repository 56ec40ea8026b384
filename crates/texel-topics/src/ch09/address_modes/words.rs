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
    /// The Address modes scene's panel (`panel.rs`).
    pub section_address_modes: &'static str,
    pub address_single: &'static str,
    pub address_five_up: &'static str,
    /// Slider text; {0}: the axis, u or v.
    pub address_from: &'static str,
    pub address_to: &'static str,
    pub address_books_range: &'static str,
    pub address_outline: &'static str,
    pub address_note: &'static str,
}

pub static EN: Words = Words {
    title: "Address modes",
    summary: "A quad with texture coordinates from -1 to 2: WRAP, MIRROR, CLAMP, BORDER and MIRROR_ONCE, per axis or side by side",
    section_address_modes: "Address modes",
    address_single: "One quad (sampler's AddressU/V)",
    address_five_up: "All five side by side",
    address_from: "{0} from",
    address_to: "to",
    address_books_range: "Book's range: -1 to 2",
    address_outline: "Outline the [0, 1] square (the texture itself)",
    address_note: "Outside [0, 1] the address mode decides which texel a coordinate reads.",
};

pub static KO: Words = Words {
    title: "주소 모드",
    summary: "uv가 -1에서 2까지인 사각형: WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE",
    section_address_modes: "주소 모드",
    address_single: "사각형 하나(샘플러의 AddressU/V)",
    address_five_up: "다섯 가지 모두 나란히",
    address_from: "{0} 최솟값",
    address_to: "최댓값",
    address_books_range: "책의 범위: -1 ~ 2",
    address_outline: "[0, 1] 정사각형 윤곽 표시(텍스처 자체)",
    address_note: "[0, 1] 밖에서는 주소 모드가 좌표가 읽을 텍셀을 결정합니다.",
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
