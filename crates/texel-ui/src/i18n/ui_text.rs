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
    /// The book's exercises: the section's title.
    pub section_exercises: &'static str,
    /// The exercise picker with none chosen.
    pub exercise_none: &'static str,
    /// {0}: the book's number (9.5).
    pub exercise_book: &'static str,
    /// An exercise set in a chapter's words rather than one of its numbered exercises; {0}: the chapter (19).
    pub exercise_chapter: &'static str,
    /// The problem's data.
    pub exercise_given: &'static str,
    /// The student's answers.
    pub exercise_answers: &'static str,
    /// Shows the next hint.
    pub exercise_hint: &'static str,
    /// Checks the work.
    pub exercise_check: &'static str,
    /// Shows the solution.
    pub exercise_solution: &'static str,
    /// A new problem (a new triangle).
    pub exercise_new_problem: &'static str,
    /// Stops doing the exercise.
    pub exercise_leave: &'static str,
    /// The verdict: right.
    pub exercise_passed: &'static str,
    /// The verdict: not yet; its findings follow.
    pub exercise_failed: &'static str,
    /// {0}: the answer's label, {1}: what was typed, {2}: how far off.
    pub exercise_off_by: &'static str,
    /// {0}: the answer's label.
    pub exercise_unanswered: &'static str,
    /// {0}: a part of the state, {1}: what it is (not a number).
    pub exercise_not_yet: &'static str,
    /// {0}, {1}: two neighbouring mip levels of the same colour.
    pub exercise_levels_alike: &'static str,
    /// Over the rows that follow the state as it changes (9.2's λ).
    pub exercise_now: &'static str,
    /// {0}: what was typed.
    pub exercise_not_a_number: &'static str,
    /// The verdict of a check by picture: right.
    pub exercise_passed_pictures: &'static str,
    /// Over an exercise's target picture.
    pub exercise_target: &'static str,
    /// The shader exercise's editor: the student's WGSL.
    pub exercise_code: &'static str,
    /// The code compiles and is drawn.
    pub exercise_code_ok: &'static str,
    /// {0}: the line, {1}: naga's message.
    pub exercise_code_error_at: &'static str,
    /// {0}: naga's message (placed outside the student's lines).
    pub exercise_code_error: &'static str,
    /// The code is kept but not drawn after a device loss.
    pub exercise_code_held: &'static str,
    /// Draws the held code again.
    pub exercise_run: &'static str,
    /// The student's functions as HLSL.
    pub exercise_hlsl: &'static str,
    /// While the check's pictures are drawn and compared.
    pub exercise_checking: &'static str,
    /// {0}: the time, {1}: the view (the exercise's name for it), {2}: the share of pixels that differ, {3}: the share allowed, {4}: where ([`Self::exercise_picture_region`]).
    pub exercise_picture_differs: &'static str,
    /// {0}, {1}: the differing pixels' box's width and height, {2}, {3}: its top left corner.
    pub exercise_picture_region: &'static str,
    /// {0}: where the code fails.
    pub exercise_code_fails: &'static str,
    /// The state holds no code to check.
    pub exercise_no_code: &'static str,
    /// Over the difference picture.
    pub exercise_difference: &'static str,
    /// The student id's field and what it does.
    pub exercise_student: &'static str,
    pub exercise_student_note: &'static str,
    /// Said once the solution was shown.
    pub exercise_solution_was_shown: &'static str,
    /// {0}: the student id.
    pub exercise_students_problem: &'static str,
    /// {0}: the group of render items, {1}: what its coordinates become, {2}: what the book's become.
    pub exercise_tiling: &'static str,
    /// The coloured chain switched off (9.2).
    pub exercise_chain_off: &'static str,
    /// {0}: λ at the centre, {1}: the range asked for.
    pub exercise_lambda_off: &'static str,
    pub exercise_lambda_no_box: &'static str,
    /// {0}: the filter set, {1}: a filter with the mip part asked for.
    pub exercise_filter_wanted: &'static str,
    /// {0}: the answer's label, {1}: the answer.
    pub exercise_too_small: &'static str,
    /// {0}: the score out of 1, {1}: how many parts the check weighs.
    pub exercise_score: &'static str,
    /// {0}: the id a link or the picker named.
    pub msg_unknown_exercise: &'static str,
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
    /// The camera's feel: as the book's demo, or smooth (`panels/camera.rs`).
    pub camera_book_feel: &'static str,
    pub camera_feel_why: &'static str,

    /// The code panel (`panels/code.rs`).
    pub code_nothing_emulated: &'static str,
    pub code_web_emulates: &'static str,
    /// {0}: the lecture's "live values"; {1} name, {2} DXGI format, {3} width, {4} height, {5} mip levels, {6} heap slot, {7} heap size.
    pub code_texture_facts: &'static str,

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
    /// The web: {0} the site's file; {1}: the error.
    pub file_fetch_failed: &'static str,
    /// The web: why a JPEG did not open; {0}: the browser's error.
    pub file_browser_decode_failed: &'static str,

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
    pub book_frame: &'static str,
    pub book_frame_hint: &'static str,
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

    /// The button that starts presenting (and `P`).
    pub present: &'static str,
    pub present_hint: &'static str,
    pub present_stop: &'static str,

    /// The presenter view's panel (`present/presenter.rs`).
    pub presenter_title: &'static str,
    pub presenter_clock: &'static str,
    pub presenter_elapsed: &'static str,
    pub presenter_restart_timer: &'static str,
    pub presenter_shows: &'static str,
    pub presenter_point_at: &'static str,
    pub presenter_next: &'static str,
    /// {0}: the step's number; {1}: its words.
    pub presenter_next_step: &'static str,
    /// {0}: the lesson's number; {1}: its title.
    pub presenter_next_lesson: &'static str,
    pub presenter_lecture_end: &'static str,
    pub presenter_no_lesson: &'static str,
    pub presenter_audience_sees: &'static str,
    /// {0} x {1}: the audience picture's size.
    pub presenter_audience_connected: &'static str,
    pub presenter_audience_waiting: &'static str,
    pub presenter_open_again: &'static str,
    pub presenter_blank: &'static str,
    pub presenter_full_screen: &'static str,
    pub presenter_keys: &'static str,
    /// {0}: the digits typed so far.
    pub presenter_jump: &'static str,

    /// The audience caption (`present/stage_view.rs`). {0}: the step; {1}: the steps.
    pub caption_step: &'static str,
    /// {0}: the lesson's number; {1}: its title.
    pub caption_lesson: &'static str,
    pub audience_full_screen_hint: &'static str,
    pub audience_window_title: &'static str,
    pub audience_waiting: &'static str,
}
