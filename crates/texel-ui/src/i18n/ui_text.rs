//! The shape of a language's app words: one field per string, grouped by
//! the panel that shows it. Templates with values name them `{0}`, `{1}`,
//! ... and are filled with [`super::fill`].

/// Every user-visible string of the app's panels, file opener and shell.
#[derive(Debug)]
pub struct UiText {
    /// Words several panels share.
    pub copy: &'static str,
    /// {0}: the listing's title.
    pub copy_hover: &'static str,

    /// The app shell (`app.rs`): subtitle, section titles, the reset button and its messages. "Texel Lab" is a name and
    /// is not translated.
    pub app_subtitle: &'static str,
    pub section_scene: &'static str,
    pub section_sampler: &'static str,
    pub section_code: &'static str,
    pub section_inspector: &'static str,
    pub section_animation: &'static str,
    pub section_texture_transform: &'static str,
    pub section_camera: &'static str,
    pub section_lights: &'static str,
    pub section_your_texture: &'static str,
    pub your_texture_hint: &'static str,
    pub reset_to_book: &'static str,
    /// {0}: the scene's title; {1}: the error.
    pub msg_scene_start_failed: &'static str,
    /// {0}: the lesson id the link names.
    pub msg_unknown_lesson: &'static str,
    /// {0}: the error.
    pub msg_link_state: &'static str,
    /// {0}: the error.
    pub msg_lesson_state: &'static str,
    /// {0}: the error.
    pub msg_lesson_step: &'static str,
    /// {0}: the error.
    pub gpu_error: &'static str,
    /// {0}: why the device was lost.
    pub msg_device_lost: &'static str,
    pub msg_no_wgpu_renderer: &'static str,

    /// The Address modes scene's panel (`panels/address_modes.rs`).
    pub section_address_modes: &'static str,
    pub address_single: &'static str,
    pub address_five_up: &'static str,
    /// Slider text; {0}: the axis, u or v.
    pub address_from: &'static str,
    pub address_to: &'static str,
    pub address_books_range: &'static str,
    pub address_outline: &'static str,
    pub address_note: &'static str,

    /// The animation clock (`panels/animation.rs`).
    pub animation_pause: &'static str,
    pub animation_play: &'static str,
    pub animation_step: &'static str,
    pub animation_step_hover: &'static str,
    pub animation_reset: &'static str,
    pub animation_time: &'static str,
    pub animation_speed: &'static str,

    /// The material rows of the "as the book" panel (`panels/book.rs`; the rest is the lecture's `BookText`).
    ///
    /// {0}: the exponent.
    pub book_shininess: &'static str,

    /// The orbit camera (`panels/camera.rs`).
    pub camera_theta: &'static str,
    pub camera_phi: &'static str,
    pub camera_radius: &'static str,
    pub camera_reset: &'static str,
    pub camera_help: &'static str,

    /// The code panel (`panels/code.rs`).
    pub code_nothing_emulated: &'static str,
    pub code_web_emulates: &'static str,
    /// {0}: the lecture's "live values"; {1} name, {2} DXGI format, {3} width, {4} height, {5} mip levels, {6} heap slot, {7} heap size.
    pub code_texture_facts: &'static str,

    /// The DDS viewer (`panels/dds_viewer.rs`): the file section, the header table and the view.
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

    /// The Filtering scene's panel (`panels/filtering.rs`).
    pub section_filtering: &'static str,
    pub filtering_plane_texture: &'static str,
    pub filtering_checker: &'static str,
    pub filtering_coloured_mips: &'static str,
    pub filtering_your_file: &'static str,
    pub filtering_mip_colours: &'static str,
    pub filtering_heat_map: &'static str,
    pub filtering_heat_map_hover: &'static str,
    pub filtering_close_up: &'static str,
    pub filtering_tiling: &'static str,

    /// The texel inspector (`panels/inspector.rs`). The report's rows are texel-core's.
    pub inspector_switch: &'static str,
    pub inspector_reading: &'static str,
    pub inspector_intro: &'static str,
    /// {0}, {1}: the pixel.
    pub inspector_no_item: &'static str,
    /// {0}: the level; {1}..{4}: the first and last texel; {5}, {6}: the sample position.
    pub inspector_magnifier: &'static str,

    /// The three directional lights (`panels/lighting.rs`).
    pub lights_key: &'static str,
    pub lights_fill: &'static str,
    pub lights_back: &'static str,

    /// Numbers about texels in the 1D example and the texture-coordinate probe.
    ///
    /// {0}: the texel's index.
    pub texel_index: &'static str,
    /// {0}, {1}: the texel coordinate; {2}, {3}: the texel.
    pub texel_at: &'static str,

    /// The Normal-map scene's panel (`panels/normal_map.rs`) and its code (`panels/normal_map_code.rs`).
    pub section_normal_mapping: &'static str,
    pub section_normal_map_code: &'static str,
    pub normal_view_lit: &'static str,
    pub normal_view_albedo: &'static str,
    pub normal_view_normal_map: &'static str,
    pub normal_view_tangent: &'static str,
    pub normal_view_world: &'static str,
    pub normal_camera_position: &'static str,
    pub normal_camera_yaw_pitch: &'static str,
    pub normal_camera_reset: &'static str,
    pub normal_without: &'static str,
    pub normal_with: &'static str,
    pub normal_without_note: &'static str,
    pub normal_strength: &'static str,
    pub normal_strength_hover: &'static str,
    pub normal_flip_green: &'static str,
    pub normal_two_channel: &'static str,
    pub normal_two_channel_hover: &'static str,
    pub normal_convention: &'static str,
    pub normal_view_title: &'static str,
    pub normal_view_colours: &'static str,
    pub normal_show_tbn: &'static str,
    pub normal_tbn_length: &'static str,
    pub normal_tbn_note: &'static str,
    pub normal_light_orbits: &'static str,
    pub normal_light_angle: &'static str,
    pub normal_light_angle_at_zero: &'static str,
    pub normal_code_hlsl: &'static str,
    pub normal_code_wgsl: &'static str,
    pub normal_code_column_major: &'static str,

    /// The sampler panel (`panels/sampler.rs`). `D3D12_SAMPLER_DESC` field names (Filter, AddressU, BorderColor,
    /// MipLODBias, ...) stay as they are.
    pub sampler_static: &'static str,
    pub sampler_point: &'static str,
    pub sampler_linear: &'static str,
    pub sampler_min: &'static str,
    pub sampler_mag: &'static str,
    pub sampler_mip: &'static str,
    /// {0}: why.
    pub sampler_not_on_webgpu: &'static str,
    pub sampler_anisotropic_hover: &'static str,
    pub sampler_border_transparent_black: &'static str,
    pub sampler_border_opaque_black: &'static str,
    pub sampler_border_opaque_white: &'static str,
    pub sampler_border_unused: &'static str,
    pub sampler_min_above_max: &'static str,
    pub sampler_no_anisotropy: &'static str,
    pub sampler_plain_webgpu: &'static str,
    pub sampler_emulated: &'static str,

    /// The status line (`panels/status.rs`).
    ///
    /// {0}: the CPU time of one frame.
    pub status_frame: &'static str,

    /// The texture-transform panel (`panels/texture.rs`).
    pub transform_object: &'static str,
    pub transform_note: &'static str,
    /// {0}: the object.
    pub transform_tex_header: &'static str,
    /// {0}: the material.
    pub transform_mat_header: &'static str,
    pub transform_scale: &'static str,
    pub transform_translation: &'static str,
    pub transform_rotation: &'static str,
    pub transform_about_origin: &'static str,
    pub transform_about_centre: &'static str,
    pub transform_scroll: &'static str,
    pub transform_spin: &'static str,
    pub transform_wrap: &'static str,
    pub transform_matrix_caption: &'static str,

    /// Opening files (`file_open.rs`).
    ///
    /// {0}: the file; {1}: the error.
    pub file_read_failed: &'static str,
    /// {0}: the file; {1}: its size; {2}: the limit.
    pub file_too_large: &'static str,
    /// {0}: the accepted extensions.
    pub file_open_type: &'static str,
    pub file_path_hint: &'static str,
    pub file_open: &'static str,
    pub file_drop_hint: &'static str,
    /// {0}: the sample file; {1}: the error.
    pub file_sample_failed: &'static str,

    /// The site's own controls (`app.rs`: language, link, screenshot, overlay, reset everything).
    pub language: &'static str,
    pub copy_link: &'static str,
    pub copy_link_hint: &'static str,
    pub screenshot: &'static str,
    pub screenshot_hint: &'static str,
    /// {0}: the file.
    pub screenshot_saved: &'static str,
    /// {0}: the error.
    pub screenshot_failed: &'static str,
    pub overlay: &'static str,
    pub overlay_not_available: &'static str,
    pub overlay_cpu: &'static str,
    pub overlay_gpu: &'static str,
    pub overlay_backend: &'static str,
    pub overlay_adapter: &'static str,
    pub overlay_target: &'static str,
    pub reset_everything: &'static str,
    pub reset_everything_hint: &'static str,
    pub device_recovered: &'static str,
    pub show_settings: &'static str,
    pub hide_settings: &'static str,
    /// {0}: why.
    pub msg_saved_dropped: &'static str,
    /// {0}: the parts.
    pub msg_link_parts: &'static str,
    /// {0}: the browser's error.
    pub no_webgpu_or_webgl2: &'static str,
    /// {0}: the error.
    pub font_failed: &'static str,

    /// An image larger than the device allows (`app/files.rs`).
    /// {0}: the file; {1} x {2}: its size; {3}: the device's largest side.
    pub image_too_large: &'static str,
    pub image_too_large_title: &'static str,
    /// {0}: the largest side.
    pub image_downscale: &'static str,
    pub image_keep_scene: &'static str,
}
