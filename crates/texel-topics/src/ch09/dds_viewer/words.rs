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
    /// The DDS viewer (`panel.rs`): the file section, the header table and the view.
    pub section_dds_file: &'static str,
    pub section_dds_view: &'static str,
    pub dds_dxgi_format: &'static str,
    pub dds_legacy_fourcc: &'static str,
    pub dds_no_fourcc: &'static str,
    pub dds_header: &'static str,
    pub dds_size: &'static str,
    pub dds_mip_levels: &'static str,
    pub dds_array_size: &'static str,
    pub dds_dimension: &'static str,
    /// After the dimension, with its leading space.
    pub dds_cube_suffix: &'static str,
    pub dds_total_bytes: &'static str,
    pub dds_vs_rgba8: &'static str,
    pub dds_decoded_as: &'static str,
    pub dds_gpu_upload: &'static str,
    pub dds_bytes_per_level: &'static str,
    /// {0}: the level; {1}: its size.
    pub dds_mip_bytes: &'static str,
    /// {0}: the surface shown.
    pub dds_showing: &'static str,
    pub dds_mip_level: &'static str,
    pub dds_array_layer: &'static str,
    pub dds_cube_cross: &'static str,
    pub dds_depth_slice: &'static str,
    pub dds_zoom: &'static str,
    pub dds_zoom_fit: &'static str,
    pub dds_pixels_per_texel: &'static str,
    pub dds_centre_u: &'static str,
    pub dds_centre_v: &'static str,
    pub dds_channels: &'static str,
    pub dds_exposure: &'static str,
    pub dds_texel_grid: &'static str,
    pub dds_point_sampled: &'static str,
}

pub static EN: Words = Words {
    title: "DDS viewer",
    summary: "Open a DDS file: its header, every mip level, array slice, cube face and volume slice, texel by texel",
    section_dds_file: "File",
    section_dds_view: "View",
    dds_dxgi_format: "DXGI format",
    dds_legacy_fourcc: "Legacy FourCC",
    dds_no_fourcc: "- (DX10 header)",
    dds_header: "Header",
    dds_size: "Size",
    dds_mip_levels: "Mip levels",
    dds_array_size: "Array size",
    dds_dimension: "Dimension",
    dds_cube_suffix: " (cube map: 6 faces)",
    dds_total_bytes: "Total bytes",
    dds_vs_rgba8: "vs RGBA8",
    dds_decoded_as: "Decoded as",
    dds_gpu_upload: "GPU upload",
    dds_bytes_per_level: "Bytes per level",
    dds_mip_bytes: "mip {0}: {1}",
    dds_showing: "Showing {0}",
    dds_mip_level: "mip level",
    dds_array_layer: "array slice",
    dds_cube_cross: "All faces as a cross",
    dds_depth_slice: "depth slice",
    dds_zoom: "Zoom",
    dds_zoom_fit: "fit",
    dds_pixels_per_texel: "pixels per texel",
    dds_centre_u: "centre u",
    dds_centre_v: "centre v",
    dds_channels: "Channels",
    dds_exposure: "exposure (stops)",
    dds_texel_grid: "Texel grid (from 6 pixels per texel)",
    dds_point_sampled: "Point sampled: every screen pixel shows exactly one stored texel.",
};

pub static KO: Words = Words {
    title: "DDS 보기",
    summary: "DDS 파일 열기: 헤더와 모든 밉 수준, 배열 슬라이스, 큐브 면, 깊이 슬라이스를 텍셀 단위로",
    section_dds_file: "파일",
    section_dds_view: "보기",
    dds_dxgi_format: "DXGI 포맷",
    dds_legacy_fourcc: "레거시 FourCC",
    dds_no_fourcc: "- (DX10 헤더)",
    dds_header: "헤더",
    dds_size: "크기",
    dds_mip_levels: "밉 수준 수",
    dds_array_size: "배열 크기",
    dds_dimension: "차원",
    dds_cube_suffix: " (큐브 맵: 면 6개)",
    dds_total_bytes: "전체 바이트",
    dds_vs_rgba8: "RGBA8 대비",
    dds_decoded_as: "디코딩 포맷",
    dds_gpu_upload: "GPU 업로드",
    dds_bytes_per_level: "수준별 바이트",
    dds_mip_bytes: "밉 {0}: {1}",
    dds_showing: "표시 중: {0}",
    dds_mip_level: "밉 수준",
    dds_array_layer: "배열 슬라이스",
    dds_cube_cross: "모든 면을 십자형으로 펼치기",
    dds_depth_slice: "깊이 슬라이스",
    dds_zoom: "확대/축소",
    dds_zoom_fit: "맞춤",
    dds_pixels_per_texel: "텍셀당 픽셀 수",
    dds_centre_u: "중심 u",
    dds_centre_v: "중심 v",
    dds_channels: "채널",
    dds_exposure: "노출(스톱)",
    dds_texel_grid: "텍셀 격자(텍셀당 6픽셀 이상에서)",
    dds_point_sampled: "점 샘플링: 화면의 각 픽셀은 저장된 텍셀 하나를 그대로 보여 줍니다.",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "textures-and-formats",
        title: "Textures and formats",
        explanation: "A texture is a GPU resource made of texels, stored in a DXGI format that fixes how many bits each channel has and how a shader reads them. Unlike a buffer it can have mip levels and array slices, and the sampler can filter it. A texture the sampler reads has one sample a texel (D3D12_RESOURCE_DESC's SampleDesc.Count 1, Quality 0); a multisampled one (Count 4, as an MSAA render target has) has a single mip level and is read with Texture2DMS.Load, or resolved to one sample a texel first (ResolveSubresource), never with Sample. The format is a promise about bits: the same four bytes mean different numbers as UNORM, SNORM, UINT or _SRGB.",
        formula: "UNORM x / 255    SNORM max(x / 127, −1)    _SRGB: x / 255 decoded to linear when read (the sRGB curve undone)",
        tries: &[
            "Show red only: a single channel is drawn as grey.",
            "Pick mip level 4: a 16 × 16 level of the 256 × 256 texture.",
        ],
    },
    LessonText {
        id: "creating-and-loading",
        title: "Creating and loading textures (DDS, texconv)",
        explanation: "Direct3D programs usually load textures from DDS files, which store the texels already in a GPU format, with every mip level, array slice or cube face. texconv converts a PNG into one (choosing the format, the mips and sRGB); CreateDDSTextureFromFile12 creates the resource and the upload heap from it. Open your own DDS file here, or look at the generated sample.",
        formula: "texconv -f BC1_UNORM_SRGB -m 0 -srgb -w 256 -h 256 -o Textures wood_crate.png   (-m 0: the full mip chain; -srgb: -srgbi and -srgbo, the input and the output are both sRGB)",
        tries: &[
            "Look at mip 3 up close: every level halves the size until 1 × 1.",
            "Show alpha only: this BC1 file's alpha is 1 everywhere.",
        ],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "textures-and-formats",
        title: "텍스처와 포맷",
        explanation: "텍스처는 텍셀로 이루어진 GPU 리소스이며, DXGI 포맷으로 저장됩니다. 포맷은 각 채널의 비트 수와 셰이더가 그 값을 읽는 방식을 정합니다. 텍스처에는 버퍼와 달리 밉 수준(mip level)과 배열 슬라이스(array slice)가 있을 수 있고, 샘플러로 필터링할 수도 있습니다. 샘플러가 읽는 텍스처는 텍셀마다 샘플이 하나입니다(D3D12_RESOURCE_DESC의 SampleDesc.Count 1, Quality 0). 다중 샘플 텍스처(MSAA 렌더 대상처럼 Count 4)는 밉 수준이 하나뿐이며, Sample이 아니라 Texture2DMS.Load로 읽거나 먼저 텍셀마다 샘플 하나로 합친(ResolveSubresource) 뒤 읽습니다. 포맷은 비트에 대한 약속입니다: 같은 네 바이트라도 UNORM, SNORM, UINT, _SRGB 중 무엇으로 읽느냐에 따라 다른 수가 됩니다.",
        formula: "UNORM x / 255    SNORM max(x / 127, −1)    _SRGB: 읽을 때 x / 255를 선형으로 디코딩(sRGB 곡선을 되돌림)",
        tries: &[
            "빨강 채널만 표시해 보세요: 채널 하나만 표시하면 회색으로 그려집니다.",
            "밉 수준 4를 골라 보세요: 256 × 256 텍스처의 16 × 16 수준입니다.",
        ],
    },
    LessonText {
        id: "creating-and-loading",
        title: "텍스처 만들기와 불러오기 (DDS, texconv)",
        explanation: "Direct3D 프로그램은 보통 DDS 파일에서 텍스처를 불러옵니다. DDS 파일은 텍셀을 이미 GPU 포맷으로 저장하며, 모든 밉 수준과 배열 슬라이스, 큐브 면을 함께 담습니다. texconv는 PNG를 DDS로 변환하고(포맷, 밉맵, sRGB 여부를 고릅니다), CreateDDSTextureFromFile12는 그 파일로부터 리소스와 업로드 힙을 만듭니다. 여기서 직접 만든 DDS 파일을 열거나, 코드로 생성한 예제를 살펴보세요.",
        formula: "texconv -f BC1_UNORM_SRGB -m 0 -srgb -w 256 -h 256 -o Textures wood_crate.png   (-m 0: 전체 밉 체인, -srgb: -srgbi와 -srgbo, 입력과 출력이 모두 sRGB)",
        tries: &[
            "밉 3을 가까이서 보세요: 수준마다 크기가 절반으로 줄어 1 × 1까지 내려갑니다.",
            "알파만 표시해 보세요: 이 BC1 파일의 알파는 어디서나 1입니다.",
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
        id: "textures-and-formats",
        steps: &[
            Note {
                shows: "The generated wood_crate.dds (BC1_UNORM_SRGB, 256 × 256, nine mip levels), beside the format table and one byte pattern.",
                point_at: "Point at the bytes 00 80 FF 40: 0x80 reads 0.502 as UNORM but −1.0 as SNORM; the same bits in another format.",
            },
            Note {
                shows: "Red channel only: the crate's red values drawn as grey, brighter where the wood has more red.",
                point_at: "Point at light and dark boards: a single channel carries no hue, so the viewer shows it as grey.",
            },
            Note {
                shows: "Mip level 4, 16 × 16 (256 / 16), still red only, fitted to the view: each texel is a large square.",
                point_at: "Point at the texel grid: 16 texels a side, which BC1 stores as 4 × 4 blocks of 4 × 4 texels.",
            },
        ],
    },
    LessonNotes {
        id: "creating-and-loading",
        steps: &[
            Note {
                shows: "wood_crate.dds as texconv would make it: BC1_UNORM_SRGB with the full mip chain; level 0, 256 × 256, fitted to the view.",
                point_at: "Point at the texconv line: -f picks the format, -m 0 the full chain; CreateDDSTextureFromFile12 loads the file.",
            },
            Note {
                shows: "Mip 3, the 32 × 32 level, at zoom 8: each texel is 8 × 8 pixels, with the texel grid drawn between them.",
                point_at: "Point at a 4 × 4 group of texels: BC1 stores each such block in 8 bytes, two colours and 2-bit indices.",
            },
            Note {
                shows: "Alpha only: the whole 32 × 32 level is white, because alpha is 1 at every texel.",
                point_at: "Point at the flat white: this BC1 file has no transparent texels, so every alpha decodes to 1.",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "textures-and-formats",
        steps: &[
            Note {
                shows: "생성된 wood_crate.dds(BC1_UNORM_SRGB, 256 × 256, 밉 수준 9개)와 포맷 표, 바이트 패턴 하나가 보입니다.",
                point_at: "바이트 00 80 FF 40을 가리키세요: 0x80은 UNORM으로 읽으면 0.502지만 SNORM으로 읽으면 −1.0입니다. 같은 비트라도 포맷이 다르면 다른 값이 됩니다.",
            },
            Note {
                shows: "빨강 채널만 표시합니다: 상자의 빨강 값이 회색으로 그려지며, 빨강이 많은 곳일수록 밝습니다.",
                point_at: "밝은 판자와 어두운 판자를 가리키세요: 채널 하나에는 색상이 없으므로 회색으로 표시됩니다.",
            },
            Note {
                shows: "밉 수준 4, 16 × 16(256 / 16)입니다. 여전히 빨강만 표시하며, 화면에 맞춰 확대했으므로 텍셀 하나가 큰 사각형으로 보입니다.",
                point_at: "텍셀 격자를 가리키세요: 한 변에 16텍셀이며, BC1은 이를 4 × 4텍셀 블록 4 × 4개로 저장합니다.",
            },
        ],
    },
    LessonNotes {
        id: "creating-and-loading",
        steps: &[
            Note {
                shows: "texconv로 만든 것과 같은 wood_crate.dds입니다: 전체 밉 체인이 있는 BC1_UNORM_SRGB이며, 256 × 256인 수준 0을 화면에 맞춰 보여 줍니다.",
                point_at: "texconv 명령을 가리키세요: -f가 포맷을, -m 0이 전체 밉 체인을 고르고, CreateDDSTextureFromFile12가 파일을 읽습니다.",
            },
            Note {
                shows: "밉 3, 즉 32 × 32 수준을 확대/축소 8배로 봅니다: 텍셀 하나가 8 × 8픽셀이고 텍셀 사이에 격자가 그려집니다.",
                point_at: "4 × 4 텍셀 묶음을 가리키세요: BC1은 이런 블록 하나를 8바이트, 즉 색 두 개와 2비트 인덱스로 저장합니다.",
            },
            Note {
                shows: "알파만 표시합니다: 모든 텍셀의 알파가 1이므로 32 × 32 수준 전체가 흰색입니다.",
                point_at: "균일한 흰색을 가리키세요: 이 BC1 파일에는 투명한 텍셀이 없어서 디코딩하면 알파가 모두 1입니다.",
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
