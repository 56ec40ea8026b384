//! The Korean words of opening a file (the [`FileText`] of
//! [`super::catalogue::KO`]). File names, format names and the `{n}`
//! placeholders stay as in English.

use super::file_text::FileText;

pub static KO: FileText = FileText {
    file: "{0} ({1})",
    file_uploaded: "{0} ({1}; {2})",
    dds_file: "DDS {0} {1} x {2}, 밉 {3}개",
    image_file: "{0} {1} x {2}",
    image_levels: "{1}로 밉 수준 {0}개",
    image_as_colour_space: "RGBA8, 교재처럼 UNORM으로 또는 색 공간 설정에 따라 _SRGB로",
    now_material: "{0}: 이제 {1} 재질의 디퓨즈 맵입니다",
    now_ground_plane: "{0}: 이제 바닥 평면에 입혔습니다",
    now_triangle: "{0}: 이제 삼각형에 입혔습니다",
    now_quads: "{0}: 이제 사각형들의 텍스처입니다",
    now_bricks_colour: "{0}: 이제 벽돌의 색 맵입니다 (법선 맵을 읽으려면 파일 이름을 *_n.png 또는 *normal*로 지으세요)",
    now_bricks_normal: "{0}: 이제 벽돌의 법선 맵입니다",
    now_bricks_normal_two_channel: "{0}: 이제 벽돌의 법선 맵입니다. 2채널 법선 맵이라서 z를 재구성하도록 켰습니다",
    opened_in_viewer: "{0} 파일을 열었습니다: {1} {2} x {3} x {4}, 밉 {5}개, 레이어 {6}개",
    not_an_image: "{0} 파일은 PNG, JPEG, DDS 파일이 아닙니다",
    not_decoded: "{0} 파일을 디코딩할 수 없습니다: {1}",
    no_image: "{0} 파일에 이미지가 없습니다",
    not_scaled: "{0} 파일을 줄일 수 없습니다: {1}",
    wrong_byte_count: "{0} 파일의 바이트 수가 맞지 않습니다",
    not_here: "이 장면은 파일을 열지 않습니다({0} 파일을 열지 않았습니다). 파일은 DDS 뷰어에서 열 수 있습니다",
    not_opened: "{0} 파일을 열 수 없습니다: {1}",
    not_shown: "{0} 파일을 보여 줄 수 없습니다: {1}",
    target_too_large: "{0} x {1} 크기의 대상은 이 장치가 허용하는 한 변의 최대 크기({2}텍셀)를 넘습니다",
    upload_too_large: "이 {0} x {1}{2} 텍스처는 이 장치가 허용하는 것보다 큽니다: 한 변은 많아야 {3}텍셀입니다",
    upload_too_many_layers: "이 텍스처의 레이어는 {0}개(배열 슬라이스 수 × 큐브 면 수)로, 이 장치가 허용하는 수({1})보다 많습니다",
    upload_no_block_layout: "{0} 포맷은 보여 줄 수 없습니다: 업로드할 블록 배치가 없습니다 (2평면 비디오 포맷은 지원하지 않습니다)",
    image_wrong_length: "{0} x {1} 텍셀 이미지에는 {2}바이트가 필요한데, {3}바이트를 받았습니다",
    image_too_large: "{0} x {1} 텍셀 이미지는 이 컴퓨터의 메모리에 담기에는 너무 큽니다",
};
