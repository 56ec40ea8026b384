//! The topic's words in each language: its title and summary (the scene
//! picker, `texel scenes`) and what its own panel says. Templates name
//! their values `{0}`, `{1}`, ... (filled by `texel_core::words::template::fill`);
//! D3D12 and HLSL identifiers stay as they are in every language.

use crate::exercise::ExerciseText;
use crate::lesson::{LessonNotes, LessonText, Note};
use texel_core::words::language::Language;

#[derive(Debug)]
pub struct Words {
    /// The topic's name in the scene picker.
    pub title: &'static str,
    /// One line for the picker's tooltip and `texel scenes`.
    pub summary: &'static str,
    /// The panel's section: each group of render items' material.
    pub textures_title: &'static str,
    /// Under it: what a choice changes.
    pub textures_note: &'static str,
    /// The choice of no texture.
    pub untextured: &'static str,
}

pub static EN: Words = Words {
    title: "Shapes",
    summary: "The book's TexColumns demo: tiled floor, stone box, brick columns and stone spheres",
    textures_title: "Textures of the render items",
    textures_note: "Each group of render items draws with one material: its texture (the SRV its draw binds) and its constants. The floor's tiling is the grid's texture transform.",
    untextured: "none (plain grey)",
};

pub static KO: Words = Words {
    title: "도형 (TexColumns)",
    summary: "교재의 TexColumns 데모: 8배 타일링한 바닥, 돌 상자, 벽돌 기둥, 돌 구",
    textures_title: "렌더 항목의 텍스처",
    textures_note: "렌더 항목의 각 묶음은 재질 하나로 그려집니다: 그 텍스처(그리기 호출이 바인딩하는 SRV)와 상수입니다. 바닥의 타일링은 격자의 텍스처 변환입니다.",
    untextured: "없음 (회색)",
};

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_EN: &[ExerciseText] = &[ExerciseText {
    id: "texture-the-columns",
    title: "Texture the lit columns (exercise 9.6)",
    statement: "The scene is the book's lit columns before chapter 9: every render item is plain grey and the floor's texture is not tiled. Texture it as the TexColumns demo does: in Textures of the render items give the floor, the box, the columns and the spheres each their material (the texture their draw binds), and tile the floor's texture in the Texture transform section (the grid's gTexTransform). Press Check: it names each group whose texture is not yet the book's and the tiling if it is off.",
    hints: &[
        "Look at what each object is made of: a tiled floor, bricks and stone.",
        "The floor is 20 × 30 units; one copy of tile0 across all of it makes huge tiles. The book scales the grid's texture coordinates by 8 on both axes.",
    ],
    solution: "TexColumns gives the grid tile0 with gTexTransform = XMMatrixScaling(8, 8, 1), the box and the spheres stone0, the columns bricks0. Each render item's Mat points at its material, whose DiffuseSrvHeapIndex picks the SRV that DrawRenderItems binds with SetGraphicsRootDescriptorTable before the draw.",
    labels: &[],
    views: &[],
}];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_KO: &[ExerciseText] = &[ExerciseText {
    id: "texture-the-columns",
    title: "조명된 기둥에 텍스처 입히기 (연습문제 9.6)",
    statement: "이 장면은 9장 이전의 조명된 기둥 장면입니다: 모든 렌더 항목이 회색이고 바닥의 텍스처는 타일링되지 않았습니다. TexColumns 데모처럼 텍스처를 입히세요: 렌더 항목의 텍스처에서 바닥, 상자, 기둥, 구에 각각 재질(그리기 호출이 바인딩하는 텍스처)을 주고, 텍스처 변환 섹션에서 바닥의 텍스처를 타일링하세요(격자의 gTexTransform). 확인을 누르면 텍스처가 아직 교재와 다른 묶음과, 타일링이 틀렸다면 그 값을 알려 줍니다.",
    hints: &[
        "각 물체가 무엇으로 만들어졌는지 보세요: 타일을 깐 바닥, 벽돌, 돌.",
        "바닥은 20 × 30 단위입니다. tile0 하나를 바닥 전체에 펼치면 타일이 아주 커집니다. 교재는 격자의 텍스처 좌표를 두 축 모두 8배로 늘립니다.",
    ],
    solution: "TexColumns는 격자에 tile0과 gTexTransform = XMMatrixScaling(8, 8, 1)을, 상자와 구에 stone0을, 기둥에 bricks0을 줍니다. 각 렌더 항목의 Mat이 재질을 가리키고, 재질의 DiffuseSrvHeapIndex가 DrawRenderItems가 그리기 전에 SetGraphicsRootDescriptorTable로 바인딩하는 SRV를 고릅니다.",
    labels: &[],
    views: &[],
}];

/// The words of `exercises.rs` in `language`.
pub fn exercises(language: Language) -> &'static [ExerciseText] {
    match language {
        Language::En => EXERCISES_EN,
        Language::Ko => EXERCISES_KO,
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

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[LessonText {
    id: "render-items",
    title: "A texture per render item",
    explanation: "In TexColumns each render item points at a material (ri->Mat), and each material names its texture's slot in the SRV heap, DiffuseSrvHeapIndex (bricks0 0, stone0 1, tile0 2). Before each draw, DrawRenderItems offsets the heap's GPU handle by that index and binds it with SetGraphicsRootDescriptorTable, so one shader and one root signature draw every item with its own texture. The sample is multiplied by the material's DiffuseAlbedo, which TexColumns sets to white so the texture shows as it is.",
    formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize);  cmdList->SetGraphicsRootDescriptorTable(0, tex);",
    tries: &[
        "Point the box at bricks0's material: its draw now binds heap slot 0, and the box shows bricks.",
        "Give the materials chapter 8's colours (ForestGreen, LightSteelBlue, LightGray): they multiply the textures and tint them, which is why TexColumns sets DiffuseAlbedo to white.",
    ],
}];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[LessonText {
    id: "render-items",
    title: "렌더 항목마다 텍스처 하나",
    explanation: "TexColumns에서 렌더 항목은 각자 재질을 가리키고(ri->Mat), 재질은 자기 텍스처가 SRV 힙의 몇 번 슬롯에 있는지 DiffuseSrvHeapIndex로 밝힙니다(bricks0 0, stone0 1, tile0 2). DrawRenderItems는 그리기 직전에 힙의 GPU 핸들을 그 인덱스만큼 옮겨 SetGraphicsRootDescriptorTable로 바인딩하므로, 셰이더 하나와 루트 서명 하나로 모든 렌더 항목을 각자의 텍스처로 그립니다. 샘플에는 재질의 DiffuseAlbedo가 곱해지는데, TexColumns는 텍스처가 그대로 보이도록 이 값을 흰색으로 둡니다.",
    formula: "tex.Offset(ri->Mat->DiffuseSrvHeapIndex, mCbvSrvDescriptorSize);  cmdList->SetGraphicsRootDescriptorTable(0, tex);",
    tries: &[
        "상자가 bricks0의 재질을 가리키게 해 보세요: 이제 상자를 그릴 때 힙 슬롯 0이 바인딩되어 상자에 벽돌이 보입니다.",
        "재질에 8장의 색(ForestGreen, LightSteelBlue, LightGray)을 줘 보세요: 이 색이 텍스처에 곱해져 색조가 생깁니다. 그래서 TexColumns는 DiffuseAlbedo를 흰색으로 둡니다.",
    ],
}];

/// The lessons' words in `language`.
pub fn lessons(language: Language) -> &'static [LessonText] {
    match language {
        Language::En => LESSONS_EN,
        Language::Ko => LESSONS_KO,
    }
}

/// The presenter's notes, lesson for lesson.
pub static NOTES_EN: &[LessonNotes] = &[LessonNotes {
    id: "render-items",
    steps: &[
        Note {
            shows: "TexColumns: the floor with tile0 tiled 8 × 8, the box and the spheres with stone0, the columns with bricks0, each texture from its own slot of one SRV heap.",
            point_at: "Point at the code panel's DrawRenderItems: tex.Offset(ri->Mat->DiffuseSrvHeapIndex, ...) picks the slot item by item.",
        },
        Note {
            shows: "The box draws with bricks0's material now: the same mesh and shader, but its table points at heap slot 0.",
            point_at: "Point at the box and at a column: they read the same SRV now. Nothing in the heap changed, only the item's material.",
        },
        Note {
            shows: "Chapter 8's colours multiply the textures: green bricks, blue-grey stone, grey tiles.",
            point_at: "Point at the columns: the colour is texture × DiffuseAlbedo; with white (1, 1, 1, 1) the texture shows as it is.",
        },
    ],
}];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[LessonNotes {
    id: "render-items",
    steps: &[
        Note {
            shows: "TexColumns입니다: 바닥에는 tile0이 8 × 8번 반복되고, 상자와 구에는 stone0, 기둥에는 bricks0이 입혀집니다. 각 텍스처는 SRV 힙 하나의 서로 다른 슬롯에서 옵니다.",
            point_at: "코드 패널의 DrawRenderItems를 가리키세요: tex.Offset(ri->Mat->DiffuseSrvHeapIndex, ...)가 렌더 항목마다 슬롯을 고릅니다.",
        },
        Note {
            shows: "이제 상자를 bricks0의 재질로 그립니다: 메시와 셰이더는 같고, 테이블만 힙 슬롯 0을 가리킵니다.",
            point_at: "상자와 기둥을 가리키세요: 이제 같은 SRV를 읽습니다. 힙은 그대로이고 렌더 항목의 재질만 바뀌었습니다.",
        },
        Note {
            shows: "8장의 색이 텍스처에 곱해집니다: 초록 벽돌, 푸르스름한 회색 돌, 회색 타일.",
            point_at: "기둥을 가리키세요: 색은 텍스처 × DiffuseAlbedo입니다. 흰색(1, 1, 1, 1)이면 텍스처가 그대로 보입니다.",
        },
    ],
}];

/// The presenter's notes in `language`.
pub fn notes(language: Language) -> &'static [LessonNotes] {
    match language {
        Language::En => NOTES_EN,
        Language::Ko => NOTES_KO,
    }
}
