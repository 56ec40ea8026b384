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
}

pub static EN: Words = Words {
    title: "Hills and Waves",
    summary: "The book's TexWaves demo: grass tiled 5x on the hills, water scrolling through its material transform",
};

pub static KO: Words = Words {
    title: "언덕과 파도 (TexWaves)",
    summary: "교재의 TexWaves 데모: 잔디 텍스처를 5 × 5로 타일링한 언덕, 재질 변환으로 흐르는 물",
};

/// The words of `lessons.rs`, lesson for lesson.
/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_EN: &[ExerciseText] = &[ExerciseText {
    id: "water-normal-maps",
    title: "Water with two scrolling normal maps (chapter 19)",
    statement: "Give the water detail the wave grid is too coarse for: light it through two normal maps scrolling at different speeds and directions, so their ripples cross and never repeat the same way. Write exercise_water_normal, which the pixel shader calls for the water with uv (repeating 4 times across it) and time (seconds); it returns the tangent-space normal the water is lit with (the grid's tangent is +x). Scroll water_normal_map_0 by (0.05, 0.02) and water_normal_map_1 by (-0.03, 0.04) texture coordinates a second, unpack each from [0, 1] to [-1, 1], add them and normalise. With a student id, Given names your two velocities v0 and v1: scroll the maps by those instead. Check compares your water with the solution's at three times.",
    hints: &[
        "Scrolling is adding time × velocity to the texture coordinates before sampling, as the TexWaves demo's gMatTransform does to the water's colour.",
        "One normal map scrolling in one direction looks like a moving picture; two crossing ones look like water.",
    ],
    solution: "normalize((2a - 1) + (2b - 1)) with a and b the two maps read at uv + time × their velocities. In HLSL the two offsets are two texture transforms updated each frame on the CPU, as the TexWaves demo updates the water's gMatTransform: NormalSampleToWorldSpace unpacks its sample again (2x - 1), so it is given the sum packed back, 0.5 n + 0.5 with n = normalize((2a - 1) + (2b - 1)); or n goes straight into the TBN product, mul(n, TBN).",
    labels: &[],
    views: &["from the book's camera"],
}];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_KO: &[ExerciseText] = &[ExerciseText {
    id: "water-normal-maps",
    title: "흐르는 법선 맵 두 장으로 그린 물 (19장)",
    statement: "파도 격자가 너무 성겨서 표현하지 못하는 세부를 물에 더하세요: 서로 다른 속도와 방향으로 흐르는 법선 맵 두 장으로 물을 조명하면 물결이 서로 엇갈려 같은 모양으로 반복되지 않습니다. 픽셀 셰이더는 물을 그릴 때 uv(물 전체에서 네 번 반복됨)와 time(초)을 넘겨 exercise_water_normal을 호출합니다. 이 함수를 작성하세요. 이 함수는 물의 조명에 쓸 접선 공간 법선을 반환합니다(격자의 접선은 +x). water_normal_map_0은 초당 (0.05, 0.02), water_normal_map_1은 초당 (-0.03, 0.04) 텍스처 좌표만큼 흐르게 하고, 각각을 [0, 1]에서 [-1, 1] 범위로 되돌리고, 더한 뒤 정규화하세요. 수강생 번호를 적었다면 '주어진 값'에 여러분의 두 속도 v0과 v1이 나옵니다: 그때는 그 속도로 흐르게 하세요. 확인을 누르면 세 시각에서 여러분의 물과 정답의 물을 비교합니다.",
    hints: &[
        "텍스처를 흐르게 하려면 샘플링 전에 텍스처 좌표에 time × 속도를 더하면 됩니다. TexWaves 데모의 gMatTransform이 물의 색 텍스처에 하는 일과 같습니다.",
        "한 방향으로 흐르는 법선 맵 한 장은 움직이는 그림처럼 보이고, 엇갈리는 두 장은 물처럼 보입니다.",
    ],
    solution: "두 맵을 각각 uv + time × (그 맵의 속도)에서 읽은 값을 a와 b라 하면, 답은 normalize((2a - 1) + (2b - 1))입니다. HLSL에서는 두 오프셋을 텍스처 변환 두 개로 두고, TexWaves 데모가 물의 gMatTransform을 갱신하듯 CPU에서 매 프레임 갱신합니다. NormalSampleToWorldSpace는 받은 샘플을 다시 풀기(2x - 1) 때문에, n = normalize((2a - 1) + (2b - 1))을 다시 담은 0.5 n + 0.5를 넘기거나, n을 곧바로 TBN 곱 mul(n, TBN)에 넣습니다.",
    labels: &[],
    views: &["교재 카메라 시점"],
}];

/// The words of `exercises.rs` in `language`.
pub fn exercises(language: Language) -> &'static [ExerciseText] {
    match language {
        Language::En => EXERCISES_EN,
        Language::Ko => EXERCISES_KO,
    }
}

pub static LESSONS_EN: &[LessonText] = &[LessonText {
    id: "hills-and-waves",
    title: "Textured hills and waves",
    explanation: "The book's TexWaves demo tiles the grass texture 5 × 5 over the hills, so it stays sharp up close, tiles the water 5 × 5 as well (both items' gTexTransform), and scrolls the water texture through the water material's transform, so the water seems to flow. The grid's texture coordinates come from the vertex indices: u = j / (n − 1), v = i / (m − 1).",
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
    explanation: "교재의 TexWaves 데모는 잔디 텍스처를 언덕 위에 5 × 5로 타일링해 가까이서도 선명하게 보이게 하고, 물도 5 × 5로 타일링하며(두 렌더 항목의 gTexTransform), 물 재질의 변환으로 물 텍스처를 움직여 물이 흐르는 것처럼 보이게 합니다. 격자의 텍스처 좌표는 정점 인덱스에서 나옵니다: u = j / (n − 1), v = i / (m − 1).",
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

/// The presenter's notes on `lessons.rs`, lesson for lesson: for its start
/// and each try step, what the audience sees and what to point at.
pub static NOTES_EN: &[LessonNotes] = &[LessonNotes {
    id: "hills-and-waves",
    steps: &[
        Note {
            shows: "TexWaves: grass tiled 5 × 5 over the 160 × 160 hills, water scrolling (0.1, 0.02) per second, the crate at (3, 5, −9).",
            point_at: "Point at the water: gMatTransform's translation moves the texture, while the wave simulation moves the vertices.",
        },
        Note {
            shows: "The water's scrolling stopped, (0, 0) per second: the waves still rise and fall, but the water texture stays put.",
            point_at: "Point at one spot of the water texture: it bobs with the waves but no longer drifts.",
        },
        Note {
            shows: "The land's texture scale at 1 × 1: one 256-texel grass texture spread over 160 units, magnified into a blur.",
            point_at: "Point at the hills near the camera: 1.6 texels per unit, so each texel is smeared over many pixels.",
        },
    ],
}];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[LessonNotes {
    id: "hills-and-waves",
    steps: &[
        Note {
            shows: "TexWaves: 160 × 160 언덕에 잔디를 5 × 5로 타일링하고, 물은 초당 (0.1, 0.02)만큼 흐르며, 상자는 (3, 5, −9)에 있습니다.",
            point_at: "물을 가리키세요: gMatTransform의 이동이 텍스처를 움직이고, 파도 시뮬레이션이 정점을 움직입니다.",
        },
        Note {
            shows: "물의 흐름을 멈췄습니다(초당 (0, 0)): 파도는 계속 오르내리지만 물 텍스처는 제자리에 있습니다.",
            point_at: "물 텍스처의 한 지점을 가리키세요: 파도를 따라 오르내릴 뿐 더는 흘러가지 않습니다.",
        },
        Note {
            shows: "땅의 텍스처 배율을 1 × 1로 했습니다: 256텍셀 잔디 텍스처 하나가 160단위에 펼쳐져 흐릿하게 확대됩니다.",
            point_at: "카메라 가까이의 언덕을 가리키세요: 단위당 1.6텍셀이라 텍셀 하나가 여러 픽셀에 걸쳐 번집니다.",
        },
    ],
}];

pub fn notes(language: Language) -> &'static [LessonNotes] {
    match language {
        Language::En => NOTES_EN,
        Language::Ko => NOTES_KO,
    }
}
