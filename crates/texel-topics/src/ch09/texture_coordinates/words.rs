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
    summary: "정점마다 (u, v)가 있는 삼각형: 정점과 측정 점을 끌어 봅니다. 무게중심 가중치, 원근 보정 보간과 아핀 보간",
    texel_at: "({0}, {1}) -> 텍셀 ({2}, {3})",
};

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_EN: &[LessonText] = &[
    LessonText {
        id: "texture-coordinates",
        title: "Texture coordinates",
        explanation: "A texture coordinate (u, v) says where in the texture a point of a triangle reads: u runs left to right, v top to bottom, (0, 0) is the top-left corner and (1, 1) the bottom-right, whatever the texture's size. Each vertex carries one; the rasterizer interpolates them across the triangle with the point's barycentric weights, so every pixel gets its own (u, v). Multiplying by the size gives texel coordinates. Drag the point: the panel shows its weights, (u, v) and texel.",
        formula: "texel = (u × width, v × height); (0, 0) top-left, (1, 1) bottom-right",
        tries: &[
            "Switch to affine interpolation: p1 is three times farther away, and the texture's spacing changes (it is no longer squeezed toward the far vertex p1).",
            "Give p1 u = 2 and p2 v = 2: the texture repeats twice, because WRAP uses only the fraction.",
            "Bring p1 as near as the others (w = 1): perspective and affine now agree.",
        ],
    },
    LessonText {
        id: "vertex-texture-coordinates",
        title: "TexC in the vertex and the input layout",
        explanation: "Texture coordinates reach the shaders as part of each vertex. Chapter 9's Vertex adds an XMFLOAT2 TexC after the position and the normal, so TexC starts at byte 24 (12 + 12) and a vertex is 32 bytes. The input layout gains one element, semantic TEXCOORD, format DXGI_FORMAT_R32G32_FLOAT, offset 24, and the vertex shader receives it as float2 TexC : TEXCOORD. Below are the C++ and the HLSL (the tests compile both) beside the vertex layout that runs here.",
        formula: "{ \"TEXCOORD\", 0, DXGI_FORMAT_R32G32_FLOAT, 0, 24, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 }",
        tries: &[
            "Write u = 0.5 into p1's TexC: only the left half of the texture now spans p0 to p1, so it looks stretched.",
            "Write v = 0.5 into p2's TexC as well: the triangle's TexC are (0, 0), (0.5, 0) and (0, 0.5), the half of the texture's top-left quarter above its diagonal.",
        ],
    },
];

/// The words of `lessons.rs`, lesson for lesson.
pub static LESSONS_KO: &[LessonText] = &[
    LessonText {
        id: "texture-coordinates",
        title: "텍스처 좌표",
        explanation: "텍스처 좌표 (u, v)는 삼각형 위의 한 점이 텍스처의 어디를 읽을지 나타냅니다. 텍스처 크기와 상관없이 u는 왼쪽에서 오른쪽으로, v는 위에서 아래로 증가하며, (0, 0)은 왼쪽 위 모서리, (1, 1)은 오른쪽 아래 모서리입니다. 정점마다 텍스처 좌표가 하나씩 있고, 래스터라이저가 점의 무게중심 가중치로 삼각형 전체에 걸쳐 보간하므로 픽셀마다 자기 (u, v)를 얻습니다. 여기에 텍스처 크기를 곱하면 텍셀 좌표가 됩니다. 점을 드래그해 보세요: 패널에 그 점의 가중치, (u, v), 텍셀이 표시됩니다.",
        formula: "텍셀 = (u × width, v × height); (0, 0) 왼쪽 위, (1, 1) 오른쪽 아래",
        tries: &[
            "아핀 보간으로 바꿔 보세요: p1이 세 배 더 멀리 있어서 텍스처의 간격이 달라집니다(더는 먼 정점 p1 쪽으로 눌리지 않습니다).",
            "p1의 u를 2로, p2의 v를 2로 바꿔 보세요: WRAP은 소수 부분만 쓰므로 텍스처가 두 번 반복됩니다.",
            "p1을 다른 정점만큼 가깝게(w = 1) 가져와 보세요: 이제 원근 보정 보간과 아핀 보간의 결과가 같습니다.",
        ],
    },
    LessonText {
        id: "vertex-texture-coordinates",
        title: "정점의 TexC와 입력 레이아웃(input layout)",
        explanation: "텍스처 좌표는 정점의 일부로 셰이더에 전달됩니다. 9장의 Vertex는 위치와 법선 다음에 XMFLOAT2 TexC를 더하므로 TexC는 24바이트(12 + 12)에서 시작하고 정점 하나는 32바이트입니다. 입력 레이아웃에는 원소가 하나 늘어납니다: 의미소(semantic) TEXCOORD, 포맷 DXGI_FORMAT_R32G32_FLOAT, 오프셋 24이고, 정점 셰이더는 이 값을 float2 TexC : TEXCOORD로 받습니다. 아래에 C++와 HLSL(테스트가 둘 다 컴파일합니다), 그리고 여기서 실행되는 정점 레이아웃이 있습니다.",
        formula: "{ \"TEXCOORD\", 0, DXGI_FORMAT_R32G32_FLOAT, 0, 24, D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA, 0 }",
        tries: &[
            "p1의 TexC에 u = 0.5를 써 보세요: 이제 p0에서 p1까지 텍스처의 왼쪽 절반만 펼쳐지므로 늘어나 보입니다.",
            "p2의 TexC에도 v = 0.5를 써 보세요: 삼각형의 TexC가 (0, 0), (0.5, 0), (0, 0.5)가 되어, 텍스처의 왼쪽 위 4분의 1 중 대각선 위쪽 절반이 삼각형을 덮습니다.",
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

/// The answers' labels (formulas: the same in every language).
const LABELS: &[&str] =
    &["s", "t", "p.x", "p.y", "p.z", "∂p/∂u.x", "∂p/∂u.y", "∂p/∂u.z", "∂p/∂v.x", "∂p/∂v.y", "∂p/∂v.z"];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_EN: &[ExerciseText] = &[ExerciseText {
    id: "surface-maths",
    title: "The texture coordinates of a point (exercise 9.5)",
    statement: "A triangle has the positions p0, p1, p2 and the texture coordinates q0, q1, q2. One of its points has the texture coordinates (u, v). Find (s, t) with (u, v) - q0 = s (q1 - q0) + t (q2 - q0); the point p(u, v) = p0 + s (p1 - p0) + t (p2 - p0); and its derivatives ∂p/∂u and ∂p/∂v. Type each number (three decimals are enough) and press Check. Each new problem is a new triangle.",
    hints: &[
        "Write (u, v) - q0 as the 2 × 2 matrix [q1 - q0, q2 - q0] (its columns) times (s, t), and invert the matrix.",
        "p(u, v) is linear in s and t, and s and t are linear in u and v: ∂p/∂u = (∂s/∂u)(p1 - p0) + (∂t/∂u)(p2 - p0). The four ∂s/∂u, ∂t/∂u, ∂s/∂v, ∂t/∂v are the inverse matrix's entries.",
        "The inverse of [[a, b], [c, d]] is [[d, -b], [-c, a]] / (ad - bc).",
    ],
    solution: "∂p/∂u and ∂p/∂v are the directions in which u and v grow across the surface: the tangent T and bitangent B of normal mapping (chapter 19), before they are normalised. The same 2 × 2 inverse is what texel_core::tangent::triangle_uv_frame computes for every triangle of a normal-mapped mesh.",
    labels: LABELS,
    views: &[],
}];

/// The words of `exercises.rs`, exercise for exercise.
pub static EXERCISES_KO: &[ExerciseText] = &[ExerciseText {
    id: "surface-maths",
    title: "한 점의 텍스처 좌표 (연습문제 9.5)",
    statement: "삼각형의 정점 위치가 p0, p1, p2이고 텍스처 좌표가 q0, q1, q2입니다. 삼각형 위의 한 점의 텍스처 좌표가 (u, v)일 때, (u, v) - q0 = s (q1 - q0) + t (q2 - q0)를 만족하는 (s, t), 그 점의 위치 p(u, v) = p0 + s (p1 - p0) + t (p2 - p0), 그리고 도함수 ∂p/∂u와 ∂p/∂v를 구하세요. 각 값을 입력하고(소수 셋째 자리면 충분합니다) 확인을 누르세요. 새 문제마다 삼각형이 바뀝니다.",
    hints: &[
        "(u, v) - q0를 2 × 2 행렬 [q1 - q0, q2 - q0](두 열)와 (s, t)의 곱으로 쓰고, 그 행렬의 역행렬을 구하세요.",
        "p(u, v)는 s와 t에 대해 선형이고, s와 t는 u와 v에 대해 선형입니다: ∂p/∂u = (∂s/∂u)(p1 - p0) + (∂t/∂u)(p2 - p0). ∂s/∂u, ∂t/∂u, ∂s/∂v, ∂t/∂v 네 값이 역행렬의 성분입니다.",
        "[[a, b], [c, d]]의 역행렬은 [[d, -b], [-c, a]] / (ad - bc)입니다.",
    ],
    solution: "∂p/∂u와 ∂p/∂v는 표면 위에서 u와 v가 증가하는 방향입니다. 즉 법선 매핑(19장)의 접선 T와 종접선 B를 정규화하기 전의 값입니다. 법선 매핑된 메시의 모든 삼각형에 대해 texel_core::tangent::triangle_uv_frame이 계산하는 것도 바로 이 2 × 2 역행렬입니다.",
    labels: LABELS,
    views: &[],
}];

/// The words of `exercises.rs` in `language`.
pub fn exercises(language: Language) -> &'static [ExerciseText] {
    match language {
        Language::En => EXERCISES_EN,
        Language::Ko => EXERCISES_KO,
    }
}

/// The presenter's notes on `lessons.rs`, lesson for lesson: for its start
/// and each try step, what the audience sees and what to point at.
pub static NOTES_EN: &[LessonNotes] = &[
    LessonNotes {
        id: "texture-coordinates",
        steps: &[
            Note {
                shows: "A triangle with uv (0, 0), (1, 0), (0, 1) at p0, p1, p2 showing the F; p1 is three times farther (w = 3), perspective-correct.",
                point_at: "Point at the probe point and the panel: its barycentric weights, interpolated (u, v) and texel (u × 64, v × 64).",
            },
            Note {
                shows: "Affine interpolation: (u, v) blended with the screen-space weights, so the F no longer crowds toward the far vertex p1.",
                point_at: "Point at the probe's (u, v) in the panel: it changed though the point did not move, since nothing is divided by w.",
            },
            Note {
                shows: "p1's u = 2 and p2's v = 2: (u, v) now spans 0 to 2, so the F repeats twice along each axis (WRAP uses the fraction).",
                point_at: "Point at the copy past u = 1: WRAP reads frac(u), so texel coordinates start again from 0.",
            },
            Note {
                shows: "p1 brought to w = 1 like the others: with equal w, perspective-correct and affine interpolation give the same (u, v).",
                point_at: "Toggle the perspective switch now: nothing moves, since dividing every weight by the same w changes nothing.",
            },
        ],
    },
    LessonNotes {
        id: "vertex-texture-coordinates",
        steps: &[
            Note {
                shows: "The previous lesson's triangle with uv (0, 0), (1, 0), (0, 1); the lecture panel shows chapter 9's Vertex, its input layout and the VertexIn that receives TexC.",
                point_at: "Point at the TEXCOORD row: offset 24 is where TexC starts, after 12 bytes of position and 12 of normal. The two static_assert lines check both numbers.",
            },
            Note {
                shows: "p1's TexC is now (0.5, 0): the left half of the texture stretches along the triangle's top edge.",
                point_at: "Point at the F: it is twice as wide as before, and only the two floats at byte 24 of one vertex changed.",
            },
            Note {
                shows: "p2's TexC is (0, 0.5) as well: the triangle shows half of the texture's top-left quarter, the half above the diagonal from (0.5, 0) to (0, 0.5).",
                point_at: "Point at the vertices: their positions did not move; only TexC changed, and the rasterizer interpolates it as before.",
            },
        ],
    },
];

/// The presenter's notes, lesson for lesson.
pub static NOTES_KO: &[LessonNotes] = &[
    LessonNotes {
        id: "texture-coordinates",
        steps: &[
            Note {
                shows: "p0, p1, p2에 uv (0, 0), (1, 0), (0, 1)을 준 삼각형에 F 텍스처가 보입니다. p1은 세 배 멀리(w = 3) 있고 원근 보정 보간을 씁니다.",
                point_at: "측정 점과 패널을 가리키세요: 그 점의 무게중심 가중치, 보간된 (u, v), 텍셀 (u × 64, v × 64)가 나옵니다.",
            },
            Note {
                shows: "아핀 보간: (u, v)를 화면 공간 가중치로 섞으므로 F가 더 이상 먼 정점 p1 쪽으로 몰리지 않습니다.",
                point_at: "패널에서 측정 점의 (u, v)를 가리키세요: 점은 그대로인데 값이 바뀌었습니다. w로 나누지 않기 때문입니다.",
            },
            Note {
                shows: "p1의 u = 2, p2의 v = 2: (u, v)가 0부터 2까지 이어지므로 F가 축마다 두 번 반복됩니다(WRAP은 소수 부분만 씁니다).",
                point_at: "u = 1 너머의 복사본을 가리키세요: WRAP은 frac(u)를 읽으므로 텍셀 좌표가 다시 0부터 시작합니다.",
            },
            Note {
                shows: "p1을 다른 정점처럼 w = 1로 가져왔습니다: w가 모두 같으면 원근 보정 보간과 아핀 보간이 같은 (u, v)를 줍니다.",
                point_at: "이제 원근 보정 스위치를 켜고 꺼 보세요: 모든 가중치를 같은 w로 나누므로 아무것도 움직이지 않습니다.",
            },
        ],
    },
    LessonNotes {
        id: "vertex-texture-coordinates",
        steps: &[
            Note {
                shows: "앞 단원의 삼각형(uv (0, 0), (1, 0), (0, 1))입니다. 강의 패널에 9장의 Vertex, 입력 레이아웃, TexC를 받는 VertexIn이 보입니다.",
                point_at: "TEXCOORD 줄을 가리키세요: 위치 12바이트와 법선 12바이트 다음인 오프셋 24에서 TexC가 시작합니다. static_assert 두 줄이 두 숫자를 검사합니다.",
            },
            Note {
                shows: "p1의 TexC가 이제 (0.5, 0)입니다: 텍스처의 왼쪽 절반이 삼각형의 위쪽 변을 따라 늘어납니다.",
                point_at: "F를 가리키세요: 전보다 두 배 넓습니다. 바뀐 것은 정점 하나의 24바이트 위치에 있는 float 두 개뿐입니다.",
            },
            Note {
                shows: "p2의 TexC도 (0, 0.5)입니다: 삼각형에는 텍스처의 왼쪽 위 4분의 1 중 (0.5, 0)에서 (0, 0.5)까지의 대각선 위쪽 절반이 보입니다.",
                point_at: "정점들을 가리키세요: 위치는 그대로이고 TexC만 바뀌었으며, 래스터라이저는 전과 같이 이 값을 보간합니다.",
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
