//! The app's words in Korean.

use super::UiText;

pub static KO: UiText = UiText {
    // Words several panels share.
    copy: "복사",
    copy_hover: "{0} 코드를 클립보드에 복사합니다",

    // The app shell (`app.rs`): subtitle, section titles, the reset button and its messages. "Texel Lab" is a name and
    // is not translated.
    app_subtitle: "Direct3D 기초 9: 텍스처링",
    section_scene: "장면",
    section_sampler: "샘플러",
    section_code: "코드: D3D12와 WebGPU",
    section_inspector: "텍셀 검사기",
    section_animation: "애니메이션",
    section_texture_transform: "텍스처 변환",
    section_camera: "카메라",
    section_lights: "조명",
    section_your_texture: "내 텍스처",
    your_texture_hint: "PNG, JPEG, DDS 파일을 열면 그 파일이 장면의 첫 번째 텍스처를 대신합니다(법선 맵 장면에서는 *_n.png 또는 *normal* 파일을 법선 맵으로 읽습니다).",
    reset_to_book: "교재의 값으로 되돌리기",
    msg_scene_start_failed: "{0} 장면을 시작할 수 없습니다: {1}",
    msg_unknown_lesson: "`{0}` 단원은 없습니다",
    section_exercises: "연습문제",
    exercise_none: "연습문제 선택",
    exercise_book: "교재 연습문제 {0}",
    exercise_chapter: "교재 {0}장의 연습문제",
    exercise_given: "주어진 값",
    exercise_answers: "내 답",
    exercise_hint: "힌트",
    exercise_check: "확인",
    exercise_solution: "풀이 보기",
    exercise_new_problem: "새 문제",
    exercise_leave: "연습문제 닫기",
    exercise_passed: "정답입니다: 모든 답이 맞습니다.",
    exercise_failed: "아직 아닙니다:",
    exercise_off_by: "{0} = {1}: 정답과 {2}만큼 차이가 납니다",
    exercise_unanswered: "{0}: 아직 답하지 않았습니다",
    exercise_not_yet: "{0}이(가) {1}입니다. 아직 연습문제가 요구하는 값이 아닙니다",
    exercise_levels_alike: "여러분이 만든 밉 체인에서 수준 {0}과(와) {1}의 색이 같아서, 어느 수준을 읽는지 그림으로는 알 수 없습니다",
    exercise_now: "지금 그림 중앙에서",
    exercise_not_a_number: "`{0}`은(는) 숫자가 아닙니다",
    exercise_passed_pictures: "정답입니다: 모든 그림에서 여러분의 상자가 정답 상자와 똑같이 보입니다.",
    exercise_target: "목표",
    exercise_code: "내 코드 (WGSL)",
    exercise_code_ok: "컴파일되었습니다: 이제 이 코드로 상자를 그립니다.",
    exercise_code_error_at: "{0}번째 줄: {1}. 상자는 컴파일에 성공한 마지막 코드로 계속 그립니다.",
    exercise_code_error: "{0}. 상자는 컴파일에 성공한 마지막 코드로 계속 그립니다.",
    exercise_code_held: "이 코드를 실행하는 동안 GPU 장치가 손실되어(끝나지 않는 반복문이나, 픽셀당 작업이 너무 많은 경우) 장면을 이 코드 없이 다시 시작합니다. 코드는 여기에 그대로 있으니, 고치거나 실행을 눌러 다시 시도하세요.",
    exercise_run: "실행",
    exercise_hlsl: "HLSL로 쓴 같은 함수",
    exercise_checking: "여러분의 상자와 정답 상자를 그려 비교하는 중입니다…",
    exercise_picture_differs: "{0}초, 시점 {1}의 그림은 픽셀의 {2}가 정답 그림과 다릅니다(허용: 최대 {3}){4}",
    exercise_picture_region: ". 다른 픽셀은 모두 ({2}, {3})부터 {0} × {1} 픽셀 영역 안에 있습니다",
    exercise_code_fails: "코드가 컴파일되지 않아({0}) 상자를 컴파일에 성공한 마지막 코드로 그렸습니다",
    exercise_no_code: "확인할 코드가 없습니다: exercise_colour 함수를 작성하세요",
    exercise_difference: "정답과 다른 첫 그림에서, 다른 곳(빨간색)을 회색으로 그린 정답 그림 위에 표시했습니다:",
    msg_unknown_exercise: "`{0}` 연습문제는 없습니다",
    msg_link_state: "링크에 담긴 상태를 적용하지 못했습니다: {0}",
    msg_lesson_state: "단원의 상태를 적용하지 못했습니다: {0}",
    msg_lesson_step: "단원의 단계를 적용하지 못했습니다: {0}",
    gpu_error: "GPU 오류: {0}",
    msg_device_lost: "GPU 장치가 손실되었습니다({0}). 페이지를 새로 고쳐 다시 시작하십시오.",
    msg_no_wgpu_renderer: "eframe이 wgpu 렌더러 없이 시작되었습니다. Texel Lab에는 wgpu 렌더러가 필요합니다",

    // The Address modes scene's panel (`panels/address_modes.rs`).

    // The animation clock (`panels/animation.rs`).
    animation_pause: "일시 정지",
    animation_play: "재생",
    animation_step: "한 단계",
    animation_step_hover: "일시 정지하고 파도를 한 단계 진행합니다(1/30초: 60 FPS에서 교재 데모가 진행하는 간격)",
    animation_reset: "시간 초기화",
    animation_time: "시간",
    animation_speed: "속도",

    // The material rows of the "as the book" panel (`panels/book.rs`; the rest is the lecture's `BookText`).
    book_shininess: "광택 지수 (1 - roughness) × 256 = {0}",

    // The orbit camera (`panels/camera.rs`).
    camera_theta: "θ (y축 둘레)",
    camera_phi: "φ (+y축에서)",
    camera_radius: "반지름",
    camera_reset: "카메라 초기화",
    camera_help: "드래그하면 회전합니다. 휠, 오른쪽 드래그, 핀치로 확대/축소하고, 더블 클릭하면 처음 상태로 돌아갑니다.",
    camera_book_feel: "교재 데모처럼 확대/축소 (오른쪽 드래그 한 픽셀에 {0}, 반지름 5~150)",
    camera_feel_why: "교재의 데모는 오른쪽 드래그 한 픽셀마다 카메라를 정해진 거리만큼 옮기고, 거리를 5~150으로 제한합니다. 그래서 거리 2.5에서 시작하는 상자 장면은 처음 확대/축소하는 순간 카메라가 단번에 거리 5로 물러납니다. 이 설정을 끄면 거리에 비례해 확대/축소하고 거리 1까지 다가갈 수 있어, 텍셀 하나하나가 보일 만큼 가까이 볼 수 있습니다.",

    // The code panel (`panels/code.rs`).
    code_nothing_emulated: "에뮬레이션 없음: WebGPU 샘플러가 D3D12 샘플러와 같습니다.",
    code_web_emulates: "웹에서 에뮬레이션하는 부분:",
    code_texture_facts: "{0}: {1} ({2}), {3} x {4}, 밉 {5}개, SRV 힙 슬롯 {6}번(전체 {7}개).",

    // The DDS viewer (`panels/dds_viewer.rs`): the file section, the header table and the view.

    // The Filtering scene's panel (`panels/filtering.rs`).

    // The texel inspector (`panels/inspector.rs`). The report's rows are texel-core's.
    inspector_switch: "검사: 픽셀 클릭(I 키로 켜고 끄기, 또는 길게 누르기)",
    inspector_reading: "GPU에서 픽셀을 읽어 오는 중…",
    inspector_intro: "GPU가 픽셀의 색을 얻은 과정을 uv, texC, 미분, LOD, 밉, 탭과 가중치, GPU 샘플과 나란히 놓은 CPU 기준값, 조명 순서로 보여 줍니다.",
    inspector_no_item: "픽셀 ({0}, {1})에는 텍스처를 입힌 물체가 없습니다",
    inspector_magnifier: "밉 수준 {0}: 주소 모드 적용 전 텍셀 ({1}, {2})부터 ({3}, {4})까지. 노란색: 탭과 그 가중치, 빨간색: 텍셀 단위로 ({5}, {6})인 샘플 위치.",

    // The three directional lights (`panels/lighting.rs`).
    lights_key: "주 광원",
    lights_fill: "보조 광원",
    lights_back: "후면 광원",

    // Numbers about texels in the 1D example and the texture-coordinate probe.
    texel_index: "텍셀 {0}",

    // The Normal-map scene's panel (`panels/normal_map.rs`) and its code (`panels/normal_map_code.rs`).

    // The sampler panel (`panels/sampler.rs`). `D3D12_SAMPLER_DESC` field names (Filter, AddressU, BorderColor,
    // MipLODBias, ...) stay as they are.
    sampler_static: "정적 샘플러",
    sampler_point: "점",
    sampler_linear: "선형",
    sampler_min: "축소",
    sampler_mag: "확대",
    sampler_mip: "밉",
    sampler_not_on_webgpu: "WebGPU의 색 샘플링에는 쓸 수 없습니다: {0}",
    sampler_anisotropic_hover: "D3D12_FILTER_ANISOTROPIC: 축소, 확대, 밉 모두 선형이고, 여기에 최대 MaxAnisotropy개의 탭을 더합니다",
    sampler_border_transparent_black: "투명한 검정",
    sampler_border_opaque_black: "불투명한 검정",
    sampler_border_opaque_white: "불투명한 흰색",
    sampler_border_unused: "테두리 색은 주소 모드가 BORDER인 축에서만 쓰입니다.",
    sampler_min_above_max: "MinLOD > MaxLOD는 잘못된 값이라 디버그 레이어가 보고합니다. 실행되는 곳에서는 명세가 MinLOD로 마지막에 제한하므로 MinLOD가 이겨 모든 샘플이 그 값을 씁니다.",
    sampler_no_anisotropy: "이 장치는 비등방성 필터링을 지원하지 않으므로 삼선형으로 샘플링합니다.",
    sampler_plain_webgpu: "일반 WebGPU 샘플러로 이 모두를 처리할 수 있습니다.",
    sampler_emulated: "셰이더에서 에뮬레이션하는 기능(WebGPU에 없음):",

    // The status line (`panels/status.rs`).
    status_frame: "프레임당 CPU {0} ms",

    // The texture-transform panel (`panels/texture.rs`).
    transform_object: "물체",
    transform_note: "강의에서는 물체별 gTexTransform으로 타일링하고 재질별 gMatTransform으로 물 텍스처를 흐르게 합니다: texC = (uv, 0, 1) × gTexTransform × gMatTransform.",
    transform_tex_header: "{0}의 gTexTransform (물체별)",
    transform_mat_header: "{0}의 gMatTransform (재질별)",
    transform_scale: "배율",
    transform_translation: "이동",
    transform_rotation: "회전",
    transform_about_origin: "(0, 0) 기준",
    transform_about_centre: "중심 기준",
    transform_scroll: "초당 이동",
    transform_spin: "초당 회전",
    transform_wrap: "이동량의 소수 부분만 쓰기(1 미만으로)",
    transform_matrix_caption: "셰이더가 받는 그대로(HLSL 행 기준, 이동 성분은 행 3):",

    // Opening files (`file_open.rs`).
    file_read_failed: "{0} 파일을 읽을 수 없습니다: {1}",
    file_too_large: "{0} 파일은 {1} MB입니다. {2} MB를 넘는 파일은 열지 않습니다",
    file_open_type: "{0} 파일 열기…",
    file_path_hint: "파일 경로",
    file_open: "열기",
    file_drop_hint: "파일을 창에 끌어다 놓아도 됩니다.",
    file_sample_failed: "{0} 파일을 만들 수 없습니다: {1}",
    file_fetch_failed: "{0} 파일을 가져올 수 없습니다: {1}",
    file_browser_decode_failed: "브라우저가 이 파일을 디코딩하지 못했습니다: {0}",

    // The site's own controls, the overlay, notices.
    language: "언어",
    copy_link: "링크 복사",
    copy_link_hint: "지금 화면에 보이는 그대로를 여는 링크를 복사합니다. 링크에는 장면과 단원, 그리고 처음 상태와 달라진 모든 설정이 담깁니다.",
    screenshot: "그림 저장",
    screenshot_hint: "그림을 PNG 파일로 저장합니다. `texel render --link`가 이 링크로 만드는 그림과 같습니다.",
    screenshot_saved: "{0} 파일을 저장했습니다",
    screenshot_failed: "그림을 저장할 수 없습니다: {0}",
    overlay: "프레임 정보 표시(FPS, CPU·GPU 시간)",
    book_frame: "4:3 화면 (교재의 800 × 600 창처럼)",
    book_frame_hint: "교재의 데모가 여는 창(800 × 600)처럼 화면 비율을 맞춰, 스크린샷을 교재의 그림과 비교할 수 있게 합니다. 더 넓은 창에서는 양옆이 더 보입니다.",
    overlay_not_available: "사용할 수 없음",
    overlay_cpu: "프레임당 CPU",
    overlay_gpu: "프레임당 GPU",
    overlay_backend: "백엔드",
    overlay_adapter: "어댑터",
    overlay_target: "렌더 대상",
    reset_everything: "모두 초기화",
    reset_everything_hint: "교재의 값으로 첫 번째 장면을 다시 열고, 열린 단원을 닫으며, 언어는 브라우저의 언어로, 패널 배치는 기본값으로 되돌립니다.",
    device_recovered: "GPU 장치가 손실되어 Texel Lab이 새 장치로 다시 시작했습니다. 설정은 그대로입니다.",
    show_settings: "설정",
    hide_settings: "설정 닫기",
    msg_saved_dropped: "저장된 설정을 읽을 수 없어({0}) 교재의 기본값을 보여 줍니다.",
    msg_link_parts: "링크의 `{0}` 부분은 Texel Lab이 알아볼 수 없어 무시했습니다.",
    no_webgpu_or_webgl2: "Texel Lab에는 WebGPU나 WebGL2가 필요한데, 이 브라우저에서는 둘 다 시작할 수 없습니다({0}). 하드웨어 가속을 켠 최신 Chrome, Edge, Firefox 또는 Safari에서 열어 보십시오.",
    font_failed: "UI 글꼴을 불러올 수 없습니다: {0}",

    image_too_large: "{0} 파일은 {1} x {2} 텍셀로, 이 장치가 허용하는 크기(한 변 {3})보다 큽니다.",
    image_too_large_title: "이미지가 너무 큼",
    image_downscale: "맞게 줄여서({0}) 열기",
    image_keep_scene: "장면의 텍스처 유지",

    // Presenting: the button, the presenter view, the audience caption.
    present: "발표하기",
    present_hint: "프로젝터용 청중 화면을 두 번째 창으로 엽니다. 이 창은 발표자 화면이 되어 노트, 시계, 청중이 보는 화면의 축소판을 보여 줍니다. P 키를 눌러도 됩니다.",
    present_stop: "발표 끝내기",
    presenter_title: "발표자",
    presenter_clock: "시계",
    presenter_elapsed: "경과 시간",
    presenter_restart_timer: "타이머 다시 시작",
    presenter_shows: "화면",
    presenter_point_at: "가리킬 곳",
    presenter_next: "다음",
    presenter_next_step: "따라 하기 {0}: {1}",
    presenter_next_lesson: "단원 {0}: {1}",
    presenter_lecture_end: "여기서 강의가 끝납니다.",
    presenter_no_lesson: "열린 단원이 없습니다. PageDown을 누르면 첫 단원이 열립니다.",
    presenter_audience_sees: "청중이 보는 화면 (여기를 가리키면 레이저 포인터)",
    presenter_audience_connected: "청중 화면: {0} × {1} 픽셀",
    presenter_audience_waiting: "청중 화면을 기다리는 중입니다. 브라우저가 창을 막았다면 이 사이트의 팝업을 허용하고 '청중 화면 열기'를 다시 누르세요.",
    presenter_open_again: "청중 화면 열기",
    presenter_blank: "검은 화면 (B)",
    presenter_full_screen: "청중 화면 전체 화면 (F)",
    presenter_keys: "PageDown 또는 오른쪽 화살표 키: 다음 단계, PageUp 또는 왼쪽 화살표 키: 이전 단계, B 검은 화면, F 전체 화면, I 텍셀 검사기, 단원 번호와 Enter로 이동, L을 누르고 있으면 레이저 포인터.",
    presenter_jump: "단원 {0}…",
    caption_step: "{1}단계 중 {0}단계",
    caption_lesson: "{0}. {1}",
    audience_full_screen_hint: "F 또는 더블 클릭: 전체 화면",
    audience_window_title: "Texel Lab: 청중 화면",
    audience_waiting: "발표자 창을 기다리는 중입니다…",
};
