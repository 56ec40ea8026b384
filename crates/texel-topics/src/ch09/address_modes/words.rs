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
    summary: "텍스처 좌표가 -1에서 2까지인 사각형: WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE를 축마다 또는 나란히",
    section_address_modes: "주소 모드",
    address_single: "사각형 하나(샘플러의 AddressU/V)",
    address_five_up: "다섯 가지 모두 나란히",
    address_from: "{0} 최솟값",
    address_to: "최댓값",
    address_books_range: "교재의 범위: -1 ~ 2",
    address_outline: "[0, 1] 정사각형 윤곽 표시(텍스처 자체)",
    address_note: "[0, 1] 밖에서는 주소 모드가 좌표가 읽을 텍셀을 결정합니다.",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "address-modes",
        title: "Address modes",
        explanation: "Texture coordinates outside [0, 1] are mapped back by the address mode, per axis: WRAP repeats, MIRROR repeats flipped every other time, CLAMP repeats the edge texels, BORDER uses a fixed border colour, and MIRROR_ONCE mirrors once around 0 and then clamps. The quad here runs from −1 to 2, so the texture and its eight neighbours show the mode.",
        formula: "WRAP: frac(u)   MIRROR: reflect every 1   CLAMP: saturate(u)   BORDER: colour outside [0, 1]",
        tries: &[
            "Set AddressU to MIRROR: the F flips at every integer u.",
            "Set both axes to BORDER: the blue border colour fills everything outside [0, 1].",
            "Show all five modes side by side.",
        ],
    },
    LessonText {
        id: "sampler-heap",
        title: "Sampler heaps and CreateSampler",
        explanation: "A static sampler lives in the root signature: it takes no descriptor and none of the root signature's 64 DWORDs, but its border colour must be a D3D12_STATIC_BORDER_COLOR (transparent black, opaque black, opaque white, or an integer _UINT form). A BORDER sampler with any other colour needs a sampler heap: a D3D12_DESCRIPTOR_HEAP_TYPE_SAMPLER heap, CreateSampler with a D3D12_SAMPLER_DESC whose BorderColor holds the colour, a SAMPLER descriptor table in the root signature (one more root parameter, one DWORD), and both heaps in SetDescriptorHeaps. The code panel switches between the two as the colour changes.",
        formula: "md3dDevice->CreateSampler(&samplerDesc, mSamplerHeap->GetCPUDescriptorHandleForHeapStart());",
        tries: &[
            "Make the border blue (0, 0, 1, 1): no static border colour is blue, so the code panel moves the sampler into a sampler heap.",
            "Make it white (1, 1, 1, 1): OPAQUE_WHITE is a static border colour, so a seventh static sampler at s6 holds it again.",
        ],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "address-modes",
        title: "주소 모드(address mode)",
        explanation: "[0, 1]을 벗어난 텍스처 좌표는 축마다 주소 모드에 따라 다시 범위 안으로 대응됩니다. WRAP은 반복하고, MIRROR는 한 번씩 뒤집으며 반복하고, CLAMP는 가장자리 텍셀을 계속 이어 쓰고, BORDER는 정해진 테두리 색(border colour)을 쓰며, MIRROR_ONCE는 0을 기준으로 한 번 뒤집은 다음 클램프합니다. 여기 사각형은 −1부터 2까지이므로 텍스처와 주변 여덟 칸에서 모드의 효과를 볼 수 있습니다.",
        formula: "WRAP: frac(u)   MIRROR: 1마다 반사   CLAMP: saturate(u)   BORDER: [0, 1] 밖은 테두리 색",
        tries: &[
            "AddressU를 MIRROR로 설정해 보세요: 정수 u마다 F가 뒤집힙니다.",
            "두 축을 모두 BORDER로 설정해 보세요: [0, 1] 바깥이 모두 파란 테두리 색으로 채워집니다.",
            "다섯 가지 모드를 나란히 표시해 보세요.",
        ],
    },
    LessonText {
        id: "sampler-heap",
        title: "샘플러 힙과 CreateSampler",
        explanation: "정적 샘플러는 루트 서명 안에 있습니다: 서술자가 필요 없고 루트 서명의 64 DWORD도 차지하지 않지만, 테두리 색은 D3D12_STATIC_BORDER_COLOR 중 하나(투명한 검정, 불투명한 검정, 불투명한 흰색, 또는 정수용 _UINT 형태)여야 합니다. 그 밖의 색을 쓰는 BORDER 샘플러에는 샘플러 힙이 필요합니다: D3D12_DESCRIPTOR_HEAP_TYPE_SAMPLER 힙, BorderColor에 그 색을 담은 D3D12_SAMPLER_DESC로 호출하는 CreateSampler, 루트 서명의 SAMPLER 서술자 테이블(루트 매개변수 하나, DWORD 하나), 그리고 SetDescriptorHeaps에 두 힙을 모두 넘기는 것입니다. 색이 바뀌면 코드 패널도 두 방식 사이를 오갑니다.",
        formula: "md3dDevice->CreateSampler(&samplerDesc, mSamplerHeap->GetCPUDescriptorHandleForHeapStart());",
        tries: &[
            "테두리 색을 파랑(0, 0, 1, 1)으로 해 보세요: 파랑인 정적 테두리 색은 없으므로 코드 패널이 샘플러를 샘플러 힙으로 옮깁니다.",
            "흰색(1, 1, 1, 1)으로 해 보세요: OPAQUE_WHITE는 정적 테두리 색이므로 다시 s6의 일곱 번째 정적 샘플러로 충분합니다.",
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
        id: "address-modes",
        steps: &[
            Note {
                shows: "One quad with uv from −1 to 2 under s0 pointWrap: nine crisp copies of the F; the outlined square, [0, 1], is the texture itself.",
                point_at: "Point at the outlined square, then its eight neighbours: WRAP reads frac(u), frac(v), so every copy is the same upright F.",
            },
            Note {
                shows: "AddressU is MIRROR, AddressV still WRAP: along u every other copy of the F is flipped left to right.",
                point_at: "Point at the outline's edges u = 0 and u = 1: the F's on either side of each are mirror images.",
            },
            Note {
                shows: "Both axes BORDER: only the outlined square shows the F; everything outside [0, 1] is the blue border colour.",
                point_at: "Point at the blue: BorderColor (0, 0, 1, 1) is no static border colour, so this sampler needs a sampler heap.",
            },
            Note {
                shows: "Five quads side by side, each with one mode on both axes: WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE.",
                point_at: "Point at CLAMP's stretched edge texels, then MIRROR_ONCE: mirrored once on the −1..0 side, clamped past 1.",
            },
        ],
    },
    LessonNotes {
        id: "sampler-heap",
        steps: &[
            Note {
                shows: "BORDER on u and v with an opaque black border: outside [0, 1] every tap reads black. The code panel declares a seventh static sampler at s6 with D3D12_STATIC_BORDER_COLOR_OPAQUE_BLACK.",
                point_at: "Point at the black around the F, then at the root signature step: there is no sampler table; the seventh sampler sits beside the book's six.",
            },
            Note {
                shows: "A blue border: no static border colour is blue, so the code makes a sampler heap, calls CreateSampler with BorderColor (0, 0, 1, 1) and adds a sampler table as root parameter 4.",
                point_at: "Point at the root signature step: slotRootParameter[4] is a SAMPLER table, and Draw passes both heaps to SetDescriptorHeaps.",
            },
            Note {
                shows: "A white border: D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE fits a static sampler, so the heap and its table are gone again.",
                point_at: "Point at the inspector's taps outside [0, 1]: they read the border colour, a linear colour that is never sRGB-decoded.",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "address-modes",
        steps: &[
            Note {
                shows: "uv가 −1부터 2까지인 사각형 하나를 s0 pointWrap으로 그립니다: 선명한 F가 아홉 개 보이고, 윤곽선 안의 [0, 1] 정사각형이 텍스처 자체입니다.",
                point_at: "윤곽선 정사각형과 주변 여덟 칸을 가리키세요: WRAP은 frac(u), frac(v)를 읽으므로 모두 같은 방향의 F입니다.",
            },
            Note {
                shows: "AddressU는 MIRROR, AddressV는 그대로 WRAP입니다: u 방향으로 F가 한 칸 걸러 좌우로 뒤집힙니다.",
                point_at: "윤곽선의 u = 0, u = 1 경계를 가리키세요: 경계 양쪽의 F는 서로 거울상입니다.",
            },
            Note {
                shows: "두 축 모두 BORDER입니다: 윤곽선 안에만 F가 있고 [0, 1] 밖은 모두 파란 테두리 색입니다.",
                point_at: "파란 부분을 가리키세요: BorderColor (0, 0, 1, 1)은 정적 샘플러의 테두리 색에 없으므로 샘플러 힙이 필요합니다.",
            },
            Note {
                shows: "사각형 다섯 개가 나란히 있고, 각각 두 축에 WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE를 씁니다.",
                point_at: "CLAMP에서 늘어난 가장자리 텍셀을, MIRROR_ONCE에서 −1..0 쪽은 한 번 뒤집히고 1 너머는 클램프된 모습을 가리키세요.",
            },
        ],
    },
    LessonNotes {
        id: "sampler-heap",
        steps: &[
            Note {
                shows: "u와 v 모두 BORDER이고 테두리 색은 불투명한 검정입니다: [0, 1] 밖의 탭은 모두 검정을 읽습니다. 코드 패널은 D3D12_STATIC_BORDER_COLOR_OPAQUE_BLACK을 쓰는 일곱 번째 정적 샘플러를 s6에 선언합니다.",
                point_at: "F 둘레의 검정을 가리킨 다음 루트 서명 단계를 가리키세요: 샘플러 테이블이 없고, 일곱 번째 샘플러가 교재의 여섯 개 옆에 있습니다.",
            },
            Note {
                shows: "테두리 색이 파랑입니다: 파랑인 정적 테두리 색은 없으므로 코드가 샘플러 힙을 만들고 BorderColor (0, 0, 1, 1)로 CreateSampler를 호출하며, 루트 매개변수 4에 샘플러 테이블을 추가합니다.",
                point_at: "루트 서명 단계를 가리키세요: slotRootParameter[4]가 SAMPLER 테이블이고, Draw는 SetDescriptorHeaps에 두 힙을 모두 넘깁니다.",
            },
            Note {
                shows: "테두리 색이 흰색입니다: D3D12_STATIC_BORDER_COLOR_OPAQUE_WHITE는 정적 샘플러에 들어가므로 힙과 테이블이 다시 사라집니다.",
                point_at: "텍셀 검사기에서 [0, 1] 밖의 탭을 가리키세요: 테두리 색을 읽으며, 이 색은 선형 색이라 sRGB 디코딩을 거치지 않습니다.",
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
