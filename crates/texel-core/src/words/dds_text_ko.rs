//! The Korean words of the DDS viewer (the [`DdsText`] of
//! [`super::catalogue::KO`]). Format names, face names, file names and the
//! `{n}` placeholders stay as in English.

use super::dds_text::DdsText;

pub static KO: DdsText = DdsText {
    sample_cube: "큐브 맵, 이름표를 붙인 면 6개, BC1 sRGB, 밉맵 포함",
    sample_array: "번호를 매긴 레이어 4개로 된 텍스처 배열, BC1 sRGB, 밉맵 포함",
    sample_volume: "볼륨 텍스처, 64 x 64 x 8 (번호를 매긴 깊이 슬라이스 8개), RGBA8 sRGB",
    sample_bricks_bc7: "벽돌, BC7 sRGB, 밉맵 포함",
    generated_sample: "{0} (코드로 생성: BC1 sRGB, {1} x {2}, 밉 {3}개)",
    showing_mip: "밉 {0} ({1})",
    showing_slice: ", 깊이 슬라이스 {0}",
    showing_layer: ", 레이어 {0}",
    showing_face: ", 면 {0}",
    showing_all_faces: ", 모든 면",
    dimension_cube: "큐브",
    header_legacy: "레거시",
    upload_native: "{0}: 저장된 그대로 업로드합니다",
    upload_cpu: "{0}: CPU에서 {1} 포맷으로 디코딩해 업로드합니다. {2}",
    not_uploadable: "여기서는 업로드할 수 없습니다: {0} x {1} 크기가 이 장치가 허용하는 한 변의 최대 크기({2}텍셀)를 넘습니다",
    reason_forced: "CPU 경로를 요청했기 때문입니다",
    reason_no_bc: "이 장치가 BC 압축을 지원하지 않기 때문입니다",
    reason_not_block_aligned: "밉 수준 0의 크기가 {0} x {1}인데, WebGPU는 두 변이 모두 4의 배수일 때만 BC 데이터를 업로드하기 때문입니다",
    reason_no_bc_volumes: "이 장치는 BC 데이터를 3D 텍스처에 담을 수 없기 때문입니다",
    reason_no_bgra_on_gl: "OpenGL ES / WebGL2는 BGRA 텍셀을 업로드할 수 없기 때문입니다",
    reason_float32_not_filterable: "이 장치는 RGBA32F 텍스처를 필터링할 수 없기 때문입니다(RGBA16F는 필터링할 수 있습니다)",
    reason_no_native_format: "{0} 텍셀을 그대로 저장할 수 있는 GPU 포맷이 없기 때문입니다",
};
