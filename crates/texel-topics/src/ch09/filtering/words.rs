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
}

pub static EN: Words = Words {
    title: "Filtering",
    summary: "A receding ground plane and a magnified close-up: point, linear and anisotropic filtering, mip levels, LOD bias and clamps",
    section_filtering: "Filtering",
    filtering_plane_texture: "Plane texture",
    filtering_checker: "Checkerboard",
    filtering_coloured_mips: "Coloured mips",
    filtering_your_file: "Your file",
    filtering_mip_colours: "Level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 purple: the colour says which level is read.",
    filtering_heat_map: "LOD heat map",
    filtering_heat_map_hover: "Colour by the LOD after MipLODBias, MinLOD and MaxLOD: white magnified, then the level colours",
    filtering_close_up: "Magnification close-up (8 x 8 texels)",
    filtering_tiling: "copies across the plane",
};

pub static KO: Words = Words {
    title: "필터링",
    summary: "멀어지는 바닥과 확대한 8 x 8: 점, 선형, 비등방 필터링과 밉 수준",
    section_filtering: "필터링",
    filtering_plane_texture: "평면 텍스처",
    filtering_checker: "체커보드",
    filtering_coloured_mips: "레벨별 색 밉",
    filtering_your_file: "내 파일",
    filtering_mip_colours: "레벨 0 빨강, 1 주황, 2 노랑, 3 초록, 4 청록, 5 파랑, 6 보라: 색을 보면 어느 레벨을 읽는지 알 수 있습니다.",
    filtering_heat_map: "LOD 히트맵",
    filtering_heat_map_hover: "MipLODBias, MinLOD, MaxLOD를 적용한 LOD로 색을 칠합니다: 확대는 흰색, 그다음은 레벨별 색입니다",
    filtering_close_up: "확대 부분 보기(8 x 8 텍셀)",
    filtering_tiling: "평면 위 반복 횟수",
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
