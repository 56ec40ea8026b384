//! The app's words in English.

use super::UiText;

pub static EN: UiText = UiText {
    // Words several panels share.
    copy: "Copy",
    copy_hover: "Copy the {0} to the clipboard",

    // The app shell (`app.rs`): subtitle, section titles, the reset button and its messages. "Texel Lab" is a name and
    // is not translated.
    app_subtitle: "Direct3D Foundations 9: Texturing",
    section_scene: "Scene",
    section_sampler: "Sampler",
    section_code: "Code: D3D12 and WebGPU",
    section_inspector: "Texel inspector",
    section_animation: "Animation",
    section_texture_transform: "Texture transform",
    section_camera: "Camera",
    section_lights: "Lights",
    section_your_texture: "Your texture",
    your_texture_hint: "A PNG, JPEG or DDS file replaces the scene's first texture (the normal-map scene: *_n.png or *normal* files are normal maps).",
    reset_to_book: "Reset to the book's values",
    msg_scene_start_failed: "the {0} scene could not start: {1}",
    msg_unknown_lesson: "there is no lesson `{0}`",
    section_exercises: "Exercises",
    exercise_none: "Choose an exercise",
    exercise_book: "Book exercise {0}",
    exercise_chapter: "An exercise on the book's chapter {0}",
    exercise_given: "Given",
    exercise_answers: "Your answers",
    exercise_hint: "Hint",
    exercise_check: "Check",
    exercise_solution: "Show solution",
    exercise_new_problem: "New problem",
    exercise_leave: "Leave exercise",
    exercise_passed: "Right: every answer checks out.",
    exercise_failed: "Not yet:",
    exercise_off_by: "{0} = {1} is off by {2}",
    exercise_unanswered: "{0} is not answered yet",
    exercise_not_yet: "{0} is {1}: not yet what the exercise asks for",
    exercise_levels_alike: "levels {0} and {1} of your chain have the same colour, so the picture cannot show which one is read",
    exercise_now: "Now, at the centre of the picture",
    exercise_not_a_number: "`{0}` is not a number",
    exercise_passed_pictures: "Right: your Crate looks like the solution's in every picture.",
    exercise_target: "Target",
    exercise_code: "Your code (WGSL)",
    exercise_code_ok: "It compiles: the Crate draws it.",
    exercise_code_error_at: "Line {0}: {1}. The Crate keeps drawing your last code that compiled.",
    exercise_code_error: "{0}. The Crate keeps drawing your last code that compiled.",
    exercise_code_held: "The GPU was lost while this code ran (an endless loop, or too much work a pixel), so the scene starts again without it. Your code is kept here: fix it, or press Run to try it again.",
    exercise_run: "Run",
    exercise_hlsl: "The same functions in HLSL",
    exercise_checking: "Drawing your Crate and the solution's, and comparing them…",
    exercise_picture_differs: "the picture at {0} s from view {1} differs from the solution's in {2} of its pixels{4} (at most {3} may)",
    exercise_picture_region: ", within the {0} × {1} pixels from ({2}, {3})",
    exercise_code_fails: "your code does not compile ({0}), so the Crate drew your last code that did",
    exercise_no_code: "there is no code to check: write exercise_colour",
    exercise_difference: "Where the first differing picture differs (red), over the solution's picture in grey:",
    msg_unknown_exercise: "there is no exercise `{0}`",
    msg_link_state: "the link's state: {0}",
    msg_lesson_state: "the lesson's state: {0}",
    msg_lesson_step: "the lesson's step: {0}",
    gpu_error: "GPU error: {0}",
    msg_device_lost: "The GPU device was lost ({0}). Reload the page to start again.",
    msg_no_wgpu_renderer: "eframe started without its wgpu renderer, which Texel Lab needs",

    // The Address modes scene's panel (`panels/address_modes.rs`).

    // The animation clock (`panels/animation.rs`).
    animation_pause: "Pause",
    animation_play: "Play",
    animation_step: "Step",
    animation_step_hover: "Pause and advance one wave step (1/30 s, the book's rate at 60 FPS)",
    animation_reset: "Reset time",
    animation_time: "time",
    animation_speed: "speed",

    // The material rows of the "as the book" panel (`panels/book.rs`; the rest is the lecture's `BookText`).
    book_shininess: "shininess exponent (1 - roughness) × 256 = {0}",

    // The orbit camera (`panels/camera.rs`).
    camera_theta: "θ (around y)",
    camera_phi: "φ (from +y)",
    camera_radius: "radius",
    camera_reset: "Reset camera",
    camera_help: "Drag to rotate; wheel, right-drag or pinch to zoom; double-click to reset.",
    camera_book_feel: "Zoom as the book's demo ({0} units a pixel of right-drag, radius 5 to 150)",
    camera_feel_why: "The book's demos move the camera a fixed distance per pixel of right-drag and keep it 5 to 150 units away, so the Crate, which starts at 2.5, jumps out to 5 on its first zoom. Off, the zoom scales the distance instead and comes within 1 unit, close enough to see single texels.",

    // The code panel (`panels/code.rs`).
    code_nothing_emulated: "Nothing emulated: the WebGPU sampler matches the D3D12 one.",
    code_web_emulates: "What the web emulates:",
    code_texture_facts: "{0}: {1} ({2}), {3} x {4}, {5} mips, SRV heap slot {6} of {7}.",

    // The DDS viewer (`panels/dds_viewer.rs`): the file section, the header table and the view.

    // The Filtering scene's panel (`panels/filtering.rs`).

    // The texel inspector (`panels/inspector.rs`). The report's rows are texel-core's.
    inspector_switch: "Inspect: click a pixel (I switches it; or long-press)",
    inspector_reading: "Reading the pixel back from the GPU…",
    inspector_intro: "How the GPU got the pixel's colour: uv, texC, derivatives, LOD, mips, taps and weights, the CPU reference beside the GPU's sample, then the lighting.",
    inspector_no_item: "pixel ({0}, {1}) shows no textured item",
    inspector_magnifier: "Level {0}: texels ({1}, {2}) to ({3}, {4}) before addressing; yellow: the taps and their weights; red: the sample at ({5}, {6}) texels.",

    // The three directional lights (`panels/lighting.rs`).
    lights_key: "Key light",
    lights_fill: "Fill light",
    lights_back: "Back light",

    // Numbers about texels in the 1D example and the texture-coordinate probe.
    texel_index: "texel {0}",

    // The Normal-map scene's panel (`panels/normal_map.rs`) and its code (`panels/normal_map_code.rs`).

    // The sampler panel (`panels/sampler.rs`). `D3D12_SAMPLER_DESC` field names (Filter, AddressU, BorderColor,
    // MipLODBias, ...) stay as they are.
    sampler_static: "Static sampler",
    sampler_point: "point",
    sampler_linear: "linear",
    sampler_min: "min",
    sampler_mag: "mag",
    sampler_mip: "mip",
    sampler_not_on_webgpu: "Not applicable to colour sampling on WebGPU: {0}",
    sampler_anisotropic_hover: "D3D12_FILTER_ANISOTROPIC: min, mag and mip all linear, plus up to MaxAnisotropy taps",
    sampler_border_transparent_black: "transparent black",
    sampler_border_opaque_black: "opaque black",
    sampler_border_opaque_white: "opaque white",
    sampler_border_unused: "The border colour is used only where an address mode is BORDER.",
    sampler_min_above_max: "MinLOD > MaxLOD is invalid: the debug layer reports it. Where it runs, the spec clamps to MinLOD last, so MinLOD wins and every sample uses it.",
    sampler_no_anisotropy: "This device has no anisotropic filtering: it samples trilinearly.",
    sampler_plain_webgpu: "A plain WebGPU sampler does all of this.",
    sampler_emulated: "Emulated in the shader (WebGPU lacks it):",

    // The status line (`panels/status.rs`).
    status_frame: "frame {0} ms CPU",

    // The texture-transform panel (`panels/texture.rs`).
    transform_object: "Object",
    transform_note: "The lecture tiles with the per-object gTexTransform and scrolls the water with the per-material gMatTransform: texC = (uv, 0, 1) × gTexTransform × gMatTransform.",
    transform_tex_header: "gTexTransform of {0} (per object)",
    transform_mat_header: "gMatTransform of {0} (per material)",
    transform_scale: "Scale",
    transform_translation: "Translation",
    transform_rotation: "Rotation",
    transform_about_origin: "about (0, 0)",
    transform_about_centre: "about the centre",
    transform_scroll: "Scroll / s",
    transform_spin: "Spin / s",
    transform_wrap: "wrap translation below 1",
    transform_matrix_caption: "As the shader receives it (HLSL rows, translation in row 3):",

    // Opening files (`file_open.rs`).
    file_read_failed: "{0} could not be read: {1}",
    file_too_large: "{0} is {1} MB; files above {2} MB are not opened",
    file_open_type: "Open a {0} file…",
    file_path_hint: "path/to/file",
    file_open: "Open",
    file_drop_hint: "Or drop a file on the window.",
    file_sample_failed: "{0} could not be made: {1}",
    file_fetch_failed: "{0} could not be fetched: {1}",
    file_browser_decode_failed: "the browser could not decode it: {0}",

    // The site's own controls, the overlay, notices.
    language: "Language",
    copy_link: "Copy link",
    copy_link_hint: "Copies a link to exactly what is on screen: the scene, the lesson and every setting that differs from where they start.",
    screenshot: "Save picture",
    screenshot_hint: "Saves the picture as a PNG file: the same picture `texel render --link` makes for this link.",
    screenshot_saved: "Saved {0}",
    screenshot_failed: "The picture could not be saved: {0}",
    overlay: "Frame overlay (FPS, CPU and GPU time)",
    book_frame: "4:3 picture, as the book's 800 × 600 window",
    book_frame_hint: "Frames the picture as the book's demos open (800 × 600), so a screenshot compares with the book's figures; the wider window shows more at the sides.",
    overlay_not_available: "not available",
    overlay_cpu: "CPU per frame",
    overlay_gpu: "GPU per frame",
    overlay_backend: "Backend",
    overlay_adapter: "Adapter",
    overlay_target: "Target",
    reset_everything: "Reset everything",
    reset_everything_hint: "Back to the first scene with the book's values, no lesson, the browser's language and the default panel layout.",
    device_recovered: "The GPU device was lost; Texel Lab started a new one and kept your settings.",
    show_settings: "Settings",
    hide_settings: "Close settings",
    msg_saved_dropped: "The saved settings could not be read ({0}), so the book's defaults are shown.",
    msg_link_parts: "The link's parts `{0}` mean nothing to Texel Lab and were left out.",
    no_webgpu_or_webgl2: "Texel Lab needs WebGPU or WebGL2, and neither could start in this browser ({0}). Try a current Chrome, Edge, Firefox or Safari, with hardware acceleration on.",
    font_failed: "The UI font could not load: {0}",

    image_too_large: "{0} is {1} x {2} texels, larger than this device allows ({3} a side).",
    image_too_large_title: "Image too large",
    image_downscale: "Scale it down to fit ({0}) and open it",
    image_keep_scene: "Keep the scene's texture",

    // Presenting: the button, the presenter view, the audience caption.
    present: "Present",
    present_hint: "Opens the audience view in a second window for the projector; this window becomes the presenter's, with notes, a clock and a small copy of what the audience sees. P does the same.",
    present_stop: "Stop presenting",
    presenter_title: "Presenter",
    presenter_clock: "Clock",
    presenter_elapsed: "Elapsed",
    presenter_restart_timer: "Restart timer",
    presenter_shows: "On screen",
    presenter_point_at: "Point at",
    presenter_next: "Next",
    presenter_next_step: "Try step {0}: {1}",
    presenter_next_lesson: "Lesson {0}: {1}",
    presenter_lecture_end: "The end of the lecture.",
    presenter_no_lesson: "No lesson is open: PageDown opens the first.",
    presenter_audience_sees: "The audience sees (point here for the laser)",
    presenter_audience_connected: "Audience view: {0} × {1} pixels",
    presenter_audience_waiting: "Waiting for the audience view. If the browser blocked the window, allow pop-ups for this site and press Open again.",
    presenter_open_again: "Open the audience view",
    presenter_blank: "Black screen (B)",
    presenter_full_screen: "Audience full screen (F)",
    presenter_keys: "PageDown or the right arrow: next step; PageUp or the left arrow: back; B black screen, F full screen, I inspector, a lesson's number and Enter to jump, hold L for the laser pointer.",
    presenter_jump: "Lesson {0}…",
    caption_step: "step {0} of {1}",
    caption_lesson: "{0}. {1}",
    audience_full_screen_hint: "F or double-click: full screen",
    audience_window_title: "Texel Lab: the audience view",
    audience_waiting: "Waiting for the presenter's window…",
};
