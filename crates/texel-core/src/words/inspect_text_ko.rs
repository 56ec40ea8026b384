//! The Korean words of the texel inspector's report (the [`InspectText`]
//! of [`super::catalogue::KO`]). HLSL names, `d(texC)/dx`, LOD and the
//! `{n}` placeholders stay as in English.

use super::inspect_text::InspectText;

pub static KO: InspectText = InspectText {
    row_pixel: "픽셀",
    row_object: "물체",
    row_mesh_uv: "메시의 uv",
    row_tex_c: "texC (gTexTransform, gMatTransform 적용 후)",
    derivative: "{0} uv = {1} 텍셀",
    lod: "{0} (비등방성 비율 {1}, {2}) -> 바이어스 적용 {3} -> 범위 제한 {4}: {5}",
    step_one: "{0}단계",
    step_many: "{0}단계",
    magnified: "확대 (확대 필터, 밉 수준 0)",
    minified: "축소",
    row_filters: "필터",
    filters: "텍셀 {0}, 밉 {1}",
    point: "점",
    linear: "선형",
    row_level: "밉 수준 {0} ({1} x {2})",
    level: "가중치 {0}; u*W - 0.5 = {1} + {2}, v*H - 0.5 = {3} + {4}",
    row_taps: "탭",
    taps: "텍셀 {0}개 읽음",
    row_tap: "  밉 수준 {0} ({1}, {2})",
    tap: "-> {0}: {1}{2} {3} x 가중치 {4}",
    border: "테두리 색",
    stored: "저장값 {0}, ",
    decoded: "디코딩 값",
    read_as: "읽은 값",
    row_cpu_reference: "CPU 기준값",
    row_gpu_sample: "GPU 샘플",
    row_unlit: "화면의 색 (조명 없음)",
    row_albedo: "albedo = DiffuseAlbedo x 샘플",
    row_ambient: "주변광 = gAmbientLight x albedo",
    row_light: "광원 {0}",
    light: "N.L {0}: 난반사 {1} + 정반사 {2}",
    row_lit_cpu: "조명 결과 (CPU)",
    row_lit_gpu: "조명 결과 (GPU)",
};
