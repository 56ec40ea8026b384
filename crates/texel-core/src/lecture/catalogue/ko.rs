//! The Korean catalogue of the lecture track ([`super::KO`]): the
//! same [`Catalogue`] as the English one, in the words of a Korean lecture.
//! D3D12, DXGI, HLSL, WGSL and wgpu identifiers, code, formulas, numbers and
//! the lesson ids (link keys) stay exactly as in English.

use super::{Catalogue, ChannelTypeText};

pub static KO: Catalogue = Catalogue {
    language: "한국어",
    lecture: "강의",
    lesson_of: "단원",
    previous: "< 이전",
    next: "다음 >",
    open_lesson: "이 단원 다시 열기",
    try_this: "해 보기",
    opens_scene: "여는 장면",
    strip_title: "1D 확대 예제",
    strip_size: "텍셀 수 N",
    strip_u: "u",
    strip_slide: "슬라이드의 수치",
    strip_scaled: "u × N (슬라이드의 텍셀 좌표)",
    strip_nearest: "최근접(점): 텍셀 floor(u × N)",
    strip_centred: "u × N − 0.5 (Direct3D의 텍셀 중심)",
    strip_linear: "선형: 주변의 두 텍셀과 각각의 가중치",
    strip_definitions: "슬라이드는 두 용어를 반대로 정의합니다(\"텍스처 이미지가 표면보다 클 때 사용\"). 확대는 표면에 보이는 텍셀 수가 픽셀 수보다 적을 때, 즉 텍셀 하나가 여러 픽셀을 덮을 때이며 LOD는 0 이하입니다. 축소는 그 반대로 픽셀 하나가 여러 텍셀을 덮을 때이며 LOD는 0보다 큽니다.",
    strip_centres: "슬라이드의 32.38은 텍셀 공간의 올바른 좌표이고, 점 필터링은 이 값을 그대로 써서 텍셀 32를 읽습니다. Direct3D는 텍셀 i의 중심을 i + 0.5에 두므로, 선형 필터링만 먼저 0.5를 빼서 그 좌표 양옆에 중심이 놓인 두 텍셀을 섞습니다. 그러면 31.88이 되어 텍셀 31과 32를 각각 12%와 88%로 섞습니다.",
    strip_source: "CPU 기준 샘플러로 계산한 값입니다 (`texel sample --texture strip`과 같은 수치).",
    formats_title: "DXGI 포맷",
    format_name: "포맷",
    format_bits: "텍셀당 비트 수",
    format_channels: "채널",
    format_type: "채널 타입의 의미",
    bytes_title: "저장된 바이트 패턴 하나를 모든 방식으로 읽기",
    bytes_hint: "네 바이트(저장된 순서대로 R, G, B, A)를 고쳐 보세요. 각 행은 셰이더가 그 포맷으로 읽었을 때 보는 값입니다.",
    read_as: "읽는 방식",
    r32_note: "네 바이트 전체를 하나의 32비트 값으로 읽은 결과입니다. SRV나 RTV로는 이렇게 읽을 수 없습니다. 뷰는 리소스의 포맷 계열을 벗어나지 않습니다(R8G8B8A8_TYPELESS 리소스에는 UNORM, UNORM_SRGB, SNORM, UINT, SINT 뷰를 만들 수 있습니다). UAV로는 읽을 수 있습니다: 포맷이 정해진(typed) UAV 규칙에 따라 R8G8B8A8_TYPELESS 리소스에 R32_UINT, R32_SINT, R32_FLOAT UAV를 만들 수 있습니다. CopyResource로는 안 됩니다: 같은 포맷 계열 안에서만 복사하므로 R8G8B8A8 바이트를 R32 텍스처로 복사할 수 없습니다.",
    this_file: "이 파일의 포맷",
    texcoord_title: "텍스처 좌표",
    texcoord_vertex: "정점",
    texcoord_depth: "w (거리)",
    texcoord_point: "측정 점",
    texcoord_perspective: "원근 보정 보간 (GPU가 하는 방식)",
    texcoord_axes: "u축(빨강)과 v축(초록) 그리기",
    texcoord_drag: "그림에서 흰색 고리(정점)와 노란색 고리(측정 점)를 드래그해 보세요.",
    texcoord_screen_weights: "화면에서의 무게중심 가중치 (w0, w1, w2)",
    texcoord_weights: "보간에 쓰이는 가중치",
    texcoord_uv: "보간된 (u, v)",
    texcoord_texel: "텍셀 좌표 (u × N, v × N)와 해당 텍셀",
    texcoord_texel_is: "텍셀은 텍스처를 이루는 원소 하나입니다. 64 × 64 텍스처는 한 변에 텍셀이 64개이고, 텍셀 (i, j)는 u 방향으로 i/64부터 (i+1)/64까지를 차지합니다. (u, v)는 텍스처 안의 한 점을 가리키며, 그 점이 속한 텍셀은 floor(u × 64), floor(v × 64)입니다.",
    texcoord_nearest: "최근접(점) 샘플",
    texcoord_bilinear: "쌍선형 샘플",
    texcoord_outside: "점이 삼각형 바깥에 있습니다: 가중치 가운데 양수가 아닌 것이 있습니다.",
    texcoord_perspective_why: "래스터라이저는 각 속성을 w로 나눈 값과 1/w를 함께 보간하고, 픽셀마다 앞의 값을 보간된 1/w로 나눕니다. 그래서 (u, v)는 화면이 아니라 3D 공간의 삼각형 위에서 선형으로 변합니다. 아핀 보간(스위치를 끈 상태)은 화면 위에서 선형이어서, 한 정점이 더 멀리 있으면 텍스처의 간격이 틀어지고 두 삼각형이 만나는 곳에서 꺾입니다. 초기 플레이스테이션 게임에서 볼 수 있던 현상입니다.",
    compression_title: "법선을 텍셀로 압축했다가 되돌리기",
    compression_normal: "법선 (x, y, z), 정규화됨",
    compression_stored: "저장된 바이트 f(x) = 255 (0.5 x + 0.5), 반올림",
    compression_decoded: "복원 f^-1(c) = 2 c / 255 - 1, 다시 정규화",
    compression_error: "원래 법선과 압축 후 복원한 법선 사이의 각도",
    compression_typo: "슬라이드의 역함수에는 실수가 있습니다. c = 255 (0.5 x + 0.5)를 x에 대해 풀면 x = 2 c / 255 - 1 (c는 0..255)이고, c를 0..1 범위의 UNORM으로 읽으면 x = 2 c - 1입니다. 셰이더가 하는 계산이 바로 이것입니다: normalT = 2.0f * normalMapSample - 1.0f.",
    layout_title: "정점의 TangentU와 입력 레이아웃",
    texc_layout_title: "정점의 TexC와 입력 레이아웃",
    texc_layout_here: "여기서 실행되는 것: 이 사이트의 정점에는 (법선 매핑을 위한) 접선도 있어서 uv가 44바이트 정점의 바이트 오프셋 36에서 시작합니다. 교재 9장의 정점에는 접선이 없으므로 TexC가 32바이트 정점의 바이트 오프셋 24에서 시작합니다.",
    tbn_title: "접선 공간에서 세계 공간으로, 그리고 다시 접선 공간으로",
    tbn_yaw: "벽을 y축 둘레로 돌린 각도(gWorld), 단위는 도",
    tbn_stored: "법선 맵의 텍셀 (r, g, b)",
    tbn_normal_w: "정점 셰이더: NormalW = mul(NormalL, (float3x3)gWorld), 정규화",
    tbn_tangent_w: "정점 셰이더: TangentW = mul(TangentU, (float3x3)gWorld)",
    tbn_t: "픽셀 셰이더: T = normalize(TangentW - dot(TangentW, N) N)",
    tbn_b: "픽셀 셰이더: B = cross(N, T)",
    tbn_normal_t: "픽셀 셰이더: normalT = 2 c / 255 - 1",
    tbn_bumped: "픽셀 셰이더: bumpedNormalW = mul(normalT, TBN)",
    tbn_back: "되돌리기: mul(TBN, bumpedNormalW), 즉 전치 행렬을 곱함",
    tbn_note: "벽은 -z를 향하고 TangentU는 +x 방향입니다. TBN의 행들은 길이가 1이고 서로 수직이므로 역행렬이 곧 전치 행렬입니다: T, B, N과의 내적이 변환을 되돌리므로 마지막 줄의 값이 normalT와 같아집니다.",
    code_sampler_tab: "샘플러",
    code_live_values: "현재 값",
    code_d3d12: "D3D12",
    code_wgpu: "wgpu / WGSL (여기서 실제로 실행되는 코드)",
    transform_code: "C++와 HLSL",
    sample_files: "예제 파일:",
    grid_title: "격자의 텍스처 좌표",
    grid_show: "격자에 uv 규칙 표시 (빨강: u, 초록: v)",
    grid_rule: "CreateGrid는 m x n 격자의 정점 (i, j)에 u = j / (n - 1), v = i / (m - 1)을 줍니다. u는 열 번호를 따라 오른쪽으로, v는 행 번호를 따라 아래쪽으로 커지며, 격자 전체에 걸쳐 0에서 1까지 변합니다. 정점 위에 마우스를 올리면 그 정점의 i, j와 (u, v), 그리고 텍스처 변환을 거친 texC가 표시됩니다 (타일링은 gTexTransform이 합니다).",
    waves_seed: "무작위 파도의 시드",
    waves_disturbances: "0.25초마다 무작위 교란 (교재 데모처럼)",
    channel_types: ChannelTypeText {
        float: "FLOAT: IEEE 부동소수점 수, 범위 제한 없음 (HDR 색, 위치).",
        unorm: "UNORM: 부호 없는 정수를 0..1 범위로 대응시킨 값 (x / max): 8비트 255는 1.0으로 읽힙니다.",
        snorm: "SNORM: 부호 있는 정수를 -1..1 범위로 대응시킨 값 (8비트는 max(x / 127, -1)): 법선 등.",
        uint: "UINT: 부호 없는 정수, 정수 그대로 읽음 (필터링 없음): ID, 개수 등.",
        sint: "SINT: 부호 있는 정수, 정수 그대로 읽음 (필터링 없음).",
        typeless: "TYPELESS: 포맷 계열(채널과 비트 수)만 정해져 있고, 각 SRV나 RTV가 그 안에서 타입을 고릅니다: 예를 들어 R8G8B8A8_TYPELESS는 UNORM, UNORM_SRGB, SNORM, UINT, SINT 중 하나로 볼 수 있습니다(UAV는 R32_UINT, R32_SINT, R32_FLOAT로도 읽을 수 있습니다).",
        unorm_srgb: "_SRGB: RGB가 sRGB로 인코딩된 UNORM입니다. 샘플러가 선형 값으로 디코딩합니다 (알파는 선형 그대로).",
        block_compressed: "BC: 64비트 또는 128비트로 된 4 x 4 텍셀 블록입니다. GPU가 샘플링할 때 디코딩합니다.",
    },
    book: &crate::words::book_text_ko::KO,
    sampler: &crate::words::sampler_text_ko::KO,
    code: &crate::words::code_text_ko::KO,
    inspect: &crate::words::inspect_text_ko::KO,
    dds: &crate::words::dds_text_ko::KO,
    dds_errors: &crate::words::dds_error_text_ko::KO,
    files: &crate::words::file_text_ko::KO,
};

#[cfg(test)]
mod tests {
    use super::super::{self as catalogue, Catalogue, ChannelTypeText};
    use super::*;
    use crate::words::book_text::{self, BookText};
    use crate::words::code_text::CodeText;
    use crate::words::dds_error_text::{self, DdsErrorText};
    use crate::words::dds_text::{self, DdsText};
    use crate::words::file_text::{self, FileText};
    use crate::words::inspect_text::{self, InspectText};
    use crate::words::language::Language;
    use crate::words::sampler_text::{self, SamplerText};

    /// The `&str` fields of a struct, by an exhaustive destructuring (no
    /// `..`): a field added to the struct and not listed here stops the
    /// tests from compiling, so no field can escape them. `skip` lists the
    /// fields that are not strings.
    macro_rules! strings {
        ($value:expr, $ty:ident { $($field:ident),* $(,)? } skip { $($other:ident),* $(,)? }) => {{
            let $ty { $($field,)* $($other: _,)* } = $value;
            vec![$((stringify!($field), *$field)),*]
        }};
    }

    /// Every string of a catalogue and its book, sampler, code, inspector, DDS, DDS error and file texts, as
    /// (field, text): all of them words for people, to be translated.
    fn all_strings(catalogue: &'static Catalogue) -> Vec<(String, &'static str)> {
        let mut all: Vec<(String, &'static str)> = Vec::new();
        let top = strings!(catalogue, Catalogue {
            language, lecture, lesson_of, previous, next, open_lesson, try_this, opens_scene, strip_title,
            strip_size, strip_u, strip_slide, strip_scaled, strip_nearest, strip_centred, strip_linear,
            strip_definitions, strip_centres, strip_source, formats_title, format_name, format_bits, format_channels, format_type,
            bytes_title, bytes_hint, read_as, r32_note, this_file, texcoord_title, texcoord_vertex,
            texcoord_depth, texcoord_point, texcoord_perspective, texcoord_axes, texcoord_drag,
            texcoord_screen_weights, texcoord_weights, texcoord_uv, texcoord_texel, texcoord_texel_is,
            texcoord_nearest, texcoord_bilinear, texcoord_outside, texcoord_perspective_why, compression_title,
            compression_normal, compression_stored, compression_decoded, compression_error, compression_typo,
            layout_title, texc_layout_title, texc_layout_here, tbn_title, tbn_yaw, tbn_stored, tbn_normal_w,
            tbn_tangent_w, tbn_t, tbn_b, tbn_normal_t, tbn_bumped, tbn_back, tbn_note, code_sampler_tab, code_live_values, code_d3d12, code_wgpu, transform_code,
            sample_files, grid_title, grid_show, grid_rule, waves_seed, waves_disturbances,
        } skip { channel_types, book, sampler, code, inspect, dds, dds_errors, files });
        all.extend(top.into_iter().map(|(field, text)| (field.to_owned(), text)));
        let channel_types = strings!(&catalogue.channel_types, ChannelTypeText {
            float, unorm, snorm, uint, sint, typeless, unorm_srgb, block_compressed,
        } skip {});
        all.extend(channel_types.into_iter().map(|(field, text)| (format!("channel_types.{field}"), text)));
        let book: &'static BookText = catalogue.book;
        let book = strings!(book, BookText {
            colour_space_title, colour_book, colour_srgb, split_view, colour_why, colour_book_note, mips_title,
            mips_full, mips_one, mips_why, materials_title, book_value, reset, ambient, lens_title, fov, near,
            far, crate_sampler_note, follows_book, follows_slide, waves_title, waves_speed, waves_damping,
            waves_dt, waves_interval, waves_magnitude, waves_note, waves_book_stepping, box_slide, box_book, box_note, layout_title,
            layout_book, layout_stand, layout_note, camera_first_person, camera_orbit, first_person_help,
            reflections,
        } skip {});
        all.extend(book.into_iter().map(|(field, text)| (format!("book.{field}"), text)));
        let sampler: &'static SamplerText = catalogue.sampler;
        let sampler = strings!(sampler, SamplerText {
            webgpu_supported, webgpu_comparison_depth_only, webgpu_no_min_max, anisotropy_off, anisotropy_active,
            anisotropy_ignored, anisotropy_ignored_all_linear, anisotropy_ignored_not_linear, error_max_anisotropy,
            error_not_a_number, error_infinite_bias, instead_standard_filter, instead_mirror_once,
            instead_manual_border, instead_bias, instead_inverted_lod, note_native_border,
            note_no_anisotropic_filtering, note_max_anisotropy_range,
        } skip {});
        all.extend(sampler.into_iter().map(|(field, text)| (format!("sampler.{field}"), text)));
        let code: &'static CodeText = catalogue.code;
        let code = strings!(code, CodeText {
            load, srv, materials, root_signature, back_buffer, draw, shader, texconv, render_target, binding_book, binding_seventh,
            binding_heap, binding_w_ignored, out_of_range, range_mip_lod_bias, range_max_anisotropy, range_min_above_max,
            range_border_color, range_nan,
        } skip {});
        all.extend(code.into_iter().map(|(field, text)| (format!("code.{field}"), text)));
        let inspect: &'static InspectText = catalogue.inspect;
        let inspect = strings!(inspect, InspectText {
            row_pixel, row_object, row_mesh_uv, row_tex_c, derivative, lod, step_one, step_many, magnified,
            minified, row_filters, filters, point, linear, row_level, level, row_taps, taps, row_tap, tap, border,
            stored, decoded, read_as, row_cpu_reference, row_gpu_sample, row_unlit, row_albedo, row_ambient,
            row_light, light, row_lit_cpu, row_lit_gpu,
        } skip {});
        all.extend(inspect.into_iter().map(|(field, text)| (format!("inspect.{field}"), text)));
        let dds: &'static DdsText = catalogue.dds;
        let dds = strings!(dds, DdsText {
            sample_cube, sample_array, sample_volume, sample_bricks_bc7, generated_sample, showing_mip,
            showing_slice, showing_layer, showing_face, showing_all_faces, dimension_cube, header_legacy,
            upload_native, upload_cpu, not_uploadable, reason_forced, reason_no_bc, reason_not_block_aligned,
            reason_no_bc_volumes, reason_no_bgra_on_gl, reason_float32_not_filterable, reason_no_native_format,
        } skip {});
        all.extend(dds.into_iter().map(|(field, text)| (format!("dds.{field}"), text)));
        let dds_errors: &'static DdsErrorText = catalogue.dds_errors;
        let dds_errors = strings!(dds_errors, DdsErrorText {
            empty, not_dds, looks_png, looks_jpeg, looks_ktx, looks_gif, looks_bmp, looks_radiance,
            looks_magic_case, truncated_header, missing_dx10_header, invalid_header, header_size,
            header_pixel_format_size, header_rgb_bit_count, header_dxgi_format, header_resource_dimension,
            header_alpha_mode, header_volume_array_size, header_ends, header_cube_not_2d, header_cube_and_volume,
            header_cube_no_faces, header_other, zero_size, too_large, too_many_mips, too_many_layers, layers_array,
            layers_cubes, unsupported_legacy_signed, unsupported_legacy_masks, unsupported_dxgi, dxgi_integer,
            dxgi_depth_stencil, dxgi_typeless, unsupported_four_cc, four_cc_atc, four_cc_astc, four_cc_etc,
            four_cc_pvrtc, truncated, surface_level, surface_layer, surface_face, surface_cube_face, surface_data,
            size_overflow, decoded_too_large, too_large_for_memory, out_of_range, part_array_layer, part_cube_face,
            part_mip_level, part_depth_slice, decode, encode,
        } skip {});
        all.extend(dds_errors.into_iter().map(|(field, text)| (format!("dds_errors.{field}"), text)));
        let files: &'static FileText = catalogue.files;
        let files = strings!(files, FileText {
            file, file_uploaded, dds_file, image_file, image_levels, image_as_colour_space, now_material,
            now_ground_plane, now_triangle, now_quads, now_bricks_colour, now_bricks_normal,
            now_bricks_normal_two_channel, opened_in_viewer, not_an_image, not_decoded, no_image, not_scaled,
            wrong_byte_count, not_here, not_opened, not_shown, target_too_large, upload_too_large,
            upload_too_many_layers, upload_no_block_layout, image_wrong_length, image_too_large,
        } skip {});
        all.extend(files.into_iter().map(|(field, text)| (format!("files.{field}"), text)));
        all
    }

    fn has_hangul(text: &str) -> bool {
        text.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
    }

    fn placeholders(text: &str) -> (usize, usize) {
        (text.matches('{').count(), text.matches('}').count())
    }

    /// EN's and KO's strings side by side, field for field.
    fn pairs() -> Vec<(String, &'static str, &'static str)> {
        let en = all_strings(&catalogue::EN);
        let ko = all_strings(&KO);
        assert_eq!(
            en.iter().map(|(field, _)| field).collect::<Vec<_>>(),
            ko.iter().map(|(field, _)| field).collect::<Vec<_>>(),
            "the same fields in both"
        );
        en.into_iter().zip(ko).map(|((field, en), (_, ko))| (field, en, ko)).collect()
    }

    #[test]
    #[allow(unused_qualifications, reason = "the re-exports are what is tested")]
    fn ko_is_reachable_by_its_language_and_the_reexports() {
        assert!(std::ptr::eq(Language::Ko.catalogue(), &catalogue::KO));
        assert!(std::ptr::eq(catalogue::KO.book, &crate::words::book_text_ko::KO));
        assert!(std::ptr::eq(Language::En.catalogue().book, &book_text::EN));
        assert!(std::ptr::eq(catalogue::KO.sampler, &crate::words::sampler_text_ko::KO));
        assert!(std::ptr::eq(catalogue::KO.inspect, &crate::words::inspect_text_ko::KO));
        assert!(std::ptr::eq(catalogue::KO.dds, &crate::words::dds_text_ko::KO));
        assert!(std::ptr::eq(Language::En.catalogue().sampler, &sampler_text::EN));
        assert!(std::ptr::eq(Language::En.catalogue().inspect, &inspect_text::EN));
        assert!(std::ptr::eq(Language::En.catalogue().dds, &dds_text::EN));
        assert!(std::ptr::eq(catalogue::KO.dds_errors, &crate::words::dds_error_text_ko::KO));
        assert!(std::ptr::eq(Language::En.catalogue().dds_errors, &dds_error_text::EN));
        assert!(std::ptr::eq(catalogue::KO.files, &crate::words::file_text_ko::KO));
        assert!(std::ptr::eq(Language::En.catalogue().files, &file_text::EN));
        assert_eq!(KO.language, "한국어");
    }

    #[test]
    fn every_ko_string_is_filled_and_translated() {
        let pairs = pairs();
        assert!(pairs.len() > 180, "{} strings", pairs.len());
        for (field, en, ko) in pairs {
            if !en.is_empty() {
                assert!(!ko.trim().is_empty(), "{field} is empty in KO");
            }
            assert_eq!(placeholders(ko), placeholders(en), "{field}: the same {{...}} in KO as in EN");
            if en.chars().count() > 40 && !has_hangul(ko) {
                assert_ne!(ko, en, "{field} is left in English");
            }
        }
    }

    /// The `{n}` of a template, sorted (other braces are not placeholders).
    fn placeholder_indices(text: &str) -> Vec<usize> {
        let mut found: Vec<usize> = text
            .split('{')
            .skip(1)
            .filter_map(|after| after.split_once('}').and_then(|(digits, _)| digits.parse().ok()))
            .collect();
        found.sort_unstable();
        found
    }

    #[test]
    fn ko_templates_take_the_same_values_as_en() {
        for (field, en, ko) in pairs() {
            assert_eq!(placeholder_indices(ko), placeholder_indices(en), "{field}: EN {en:?}, KO {ko:?}");
        }
        assert_eq!(placeholder_indices("{1} x {0}, {0}; {x} { Format }"), [0, 0, 1]);
    }

    #[test]
    fn every_longer_ko_prose_string_is_korean() {
        for (field, _, ko) in pairs() {
            if ko.chars().count() > 20 {
                assert!(has_hangul(ko), "{field} has no Hangul: {ko}");
            }
        }
    }

    #[test]
    fn ko_channel_types_are_korean_and_en_keeps_its_sentences() {
        use crate::lecture::formats::ChannelType;
        assert!(has_hangul(KO.channel_type(ChannelType::Snorm)));
        assert!(KO.channel_type(ChannelType::UnormSrgb).starts_with("_SRGB: "));
        assert_eq!(
            catalogue::EN.channel_type(ChannelType::Float),
            "FLOAT: IEEE floating-point numbers, any range (HDR colour, positions)."
        );
    }

    #[test]
    fn preferences_choose_korean_where_asked() {
        assert_eq!(Language::from_preferences(&["fr-FR", "ko-KR", "en"]), Language::Ko);
        assert_eq!(Language::from_preferences(&["de"]), Language::En);
    }
}
