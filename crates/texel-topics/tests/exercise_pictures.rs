//! The exercises checked by picture, on the test GPU: each fails at its
//! start, fails for the near misses a student makes, fails with the line for
//! code that does not compile (the shader exercises), and passes with its
//! solution; every target of exercise 9.1 passes with its solution.

use serde_json::Value;
use texel_core::exercise::Verdict;
use texel_core::scenes::AnyState;
use texel_topics::exercise::{PICTURE, SHADER};

/// The near misses of exercise 9.1's first target (WRAP, coordinates 0..3):
/// the state a student might reach that must fail.
const TARGET_MISSES: &[(&str, &[&str])] = &[
    (
        "CLAMP instead of WRAP",
        &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=clamp", "sampler.address_v=clamp"],
    ),
    ("coordinates 0..2 instead of 0..3", &["texture_transforms.objects.box.scale=[2,2]"]),
    (
        "a linear filter instead of the book's point",
        &["texture_transforms.objects.box.scale=[3,3]", "sampler.filter=MIN_MAG_MIP_LINEAR"],
    ),
];

/// The near misses, by exercise: code a student might write that must fail.
const NEAR_MISSES: &[(&str, &str, &str)] = &[
    (
        "water-normal-maps",
        "both maps scrolling the same way",
        "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {
    let a = textureSample(water_normal_map_0, layer_sampler, uv + time * vec2<f32>(0.05, 0.02)).rgb;
    let b = textureSample(water_normal_map_1, layer_sampler, uv + time * vec2<f32>(0.05, 0.02)).rgb;
    return normalize((2.0 * a - 1.0) + (2.0 * b - 1.0));
}",
    ),
    (
        "water-normal-maps",
        "one normal map, scrolling",
        "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {
    let a = textureSample(water_normal_map_0, layer_sampler, uv + time * vec2<f32>(0.05, 0.02)).rgb;
    return normalize(2.0 * a - 1.0);
}",
    ),
    (
        "two-channel-normals",
        "z without the square root",
        "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {
    let xy = 2.0 * stored.rg - 1.0;
    return normalize(vec3<f32>(xy, 1.0 - dot(xy, xy)));
}",
    ),
    (
        "two-channel-normals",
        "x and y not brought from [0, 1] to [-1, 1]",
        "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {
    let xy = stored.rg;
    return vec3<f32>(xy, sqrt(max(1.0 - dot(xy, xy), 0.0)));
}",
    ),
    (
        "fireball",
        "the sum instead of the product",
        "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let fire = textureSample(flare_map, layer_sampler, uv);
    let mask = textureSample(flare_alpha_map, layer_sampler, uv);
    return fire + mask;
}",
    ),
    (
        "fireball-turning",
        "a rotation about the corner instead of the centre",
        "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let c = cos(time);
    let s = sin(time);
    let turned = vec2<f32>(c * uv.x - s * uv.y, s * uv.x + c * uv.y);
    let fire = textureSample(flare_map, layer_sampler, turned);
    let mask = textureSample(flare_alpha_map, layer_sampler, turned);
    return fire * mask;
}",
    ),
    (
        "fireball-turning",
        "turned the other way",
        "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let c = cos(time);
    let s = sin(time);
    let centred = uv - vec2<f32>(0.5, 0.5);
    let turned = vec2<f32>(c * centred.x + s * centred.y, -s * centred.x + c * centred.y) + vec2<f32>(0.5, 0.5);
    let fire = textureSample(flare_map, layer_sampler, turned);
    let mask = textureSample(flare_alpha_map, layer_sampler, turned);
    return fire * mask;
}",
    ),
];

/// Right answers written another way: they must pass (the tolerance forgives the last bits).
const EQUIVALENTS: &[(&str, &str)] = &[
    (
        "fireball",
        "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    return textureSample(flare_alpha_map, layer_sampler, uv) * textureSample(flare_map, layer_sampler, uv);
}",
    ),
    (
        "fireball-turning",
        "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let turn = mat2x2<f32>(cos(time), sin(time), -sin(time), cos(time));
    let p = turn * (uv - 0.5) + 0.5;
    return textureSample(flare_map, layer_sampler, p) * textureSample(flare_alpha_map, layer_sampler, p);
}",
    ),
    (
        "water-normal-maps",
        "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {
    let b = 2.0 * textureSample(water_normal_map_1, layer_sampler, uv + vec2<f32>(-0.03, 0.04) * time).rgb - 1.0;
    let a = 2.0 * textureSample(water_normal_map_0, layer_sampler, uv + vec2<f32>(0.05, 0.02) * time).rgb - 1.0;
    return normalize(b + a);
}",
    ),
    (
        "two-channel-normals",
        "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {
    let x = stored.r * 2.0 - 1.0;
    let y = stored.g * 2.0 - 1.0;
    return vec3<f32>(x, y, sqrt(clamp(1.0 - x * x - y * y, 0.0, 1.0)));
}",
    ),
];

fn state_with(exercise: &texel_topics::Exercise, extra: &[String]) -> Box<dyn AnyState> {
    let topic = texel_topics::find(exercise.topic).expect("its topic");
    let mut state = topic.new_state();
    state.assign(exercise.set).expect("its start");
    let start = exercise.check.state_start();
    state.assign(&start.iter().map(String::as_str).collect::<Vec<_>>()).expect("its state start");
    state.assign(&extra.iter().map(String::as_str).collect::<Vec<_>>()).expect("the code");
    state
}

fn judge(gpu: &texel_render::GpuContext, exercise: &texel_topics::Exercise, state: &dyn AnyState) -> Verdict {
    let work = exercise.check.start(0);
    let (verdict, difference) = texel_topics::judge::verdict(gpu, exercise, &work, state)
        .unwrap_or_else(|err| panic!("{}: {err}", exercise.id));
    // Code that does not compile fails without one where the scene's own shader drew the pictures right.
    assert!(difference.is_none() || !verdict.passed, "{}: a difference picture only when it fails", exercise.id);
    verdict
}

fn code(code: &str) -> Vec<String> {
    vec![format!("shader={}", Value::String(code.to_owned()))]
}

#[test]
fn every_exercise_checked_by_picture_fails_its_start_and_near_misses_and_passes_its_solution() {
    let gpu = texel_render::testing::gpu("the exercise picture checks");
    let by_picture: Vec<_> = texel_topics::exercises()
        .iter()
        .filter(|exercise| {
            let state = state_with(exercise, &[]);
            !exercise.pictures(&exercise.check.start(0), state.as_ref()).is_empty()
        })
        .collect();
    assert!(by_picture.len() >= 5, "9.1, 9.3, 9.4, the two-channel normal map and the water are checked by picture");
    for exercise in by_picture {
        let start = judge(&gpu, exercise, state_with(exercise, &[]).as_ref());
        assert!(!start.passed, "{} passes at its start", exercise.id);
        assert!(start.findings.iter().all(|f| f.what.starts_with(PICTURE)), "{}: {start:?}", exercise.id);
        let (_, set) = exercise.check.solution(&exercise.check.start(0));
        let solved = judge(&gpu, exercise, state_with(exercise, &set).as_ref());
        assert!(solved.passed, "{}'s solution fails: {solved:?}", exercise.id);
        let mut misses: Vec<(&str, Vec<String>)> = NEAR_MISSES
            .iter()
            .filter(|(id, _, _)| *id == exercise.id)
            .map(|(_, what, near)| (*what, code(near)))
            .collect();
        if exercise.id == "address-modes" {
            misses
                .extend(TARGET_MISSES.iter().map(|(what, set)| (*what, set.iter().map(|s| (*s).to_owned()).collect())));
        }
        assert!(!misses.is_empty(), "{} has no near miss to test", exercise.id);
        for (what, near) in misses {
            let verdict = judge(&gpu, exercise, state_with(exercise, &near).as_ref());
            assert!(!verdict.passed, "{}: {what} passes", exercise.id);
        }
        if exercise.check.shader_path().is_none() {
            continue;
        }
        for (_, right) in EQUIVALENTS.iter().filter(|(id, _)| *id == exercise.id) {
            let verdict = judge(&gpu, exercise, state_with(exercise, &code(right)).as_ref());
            assert!(verdict.passed, "{}: a right answer written another way fails: {verdict:?}\n{right}", exercise.id);
        }
        // Code that does not compile: the finding says where; the last code that worked drew the pictures.
        let broken = match exercise.id {
            "two-channel-normals" => "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {\n    return stored.rgb\n}",
            "water-normal-maps" => {
                "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {\n    return vec3<f32>(0.0, 0.0, 1.0)\n}"
            }
            _ => "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {\n    return vec4<f32>(uv, 0.0, 1.0)\n}",
        };
        let verdict = judge(&gpu, exercise, state_with(exercise, &code(broken)).as_ref());
        let shader = verdict.findings.iter().find(|f| f.what == SHADER).expect("a finding for the code");
        assert!(shader.given.starts_with("3:"), "{}: {}", exercise.id, shader.given);
        // Alone: the pictures show the last code that compiled, not the student's.
        assert_eq!(verdict.findings.len(), 1, "{}: {:?}", exercise.id, verdict.findings);
    }
}

#[test]
fn every_target_of_the_address_mode_exercise_passes_its_solution_and_not_the_first() {
    let gpu = texel_render::testing::gpu("the exercise picture checks");
    let exercise = texel_topics::exercise::find("address-modes").expect("exercise 9.1").1;
    let first = exercise.check.solution(&exercise.check.start(0)).1;
    for attempt in 1..5 {
        let work = exercise.check.start(attempt);
        let solved = exercise.check.solution(&work).1;
        for (set, passes) in [(&solved, true), (&first, false)] {
            let state = state_with(exercise, set);
            let (verdict, _) = texel_topics::judge::verdict(&gpu, exercise, &work, state.as_ref()).expect("judged");
            assert_eq!(verdict.passed, passes, "target {attempt}: {verdict:?}");
        }
    }
}

/// Settings a student reaches with the panels' own controls, each of which
/// once hid what the student's code does, so that the untouched start passed:
/// the check draws both pictures from the exercise's own frame.
const HIDING_SETTINGS: &[(&str, &[&str])] = &[
    ("two-channel-normals", &["normal_map.enabled=false"]),
    ("two-channel-normals", &["normal_map.view=albedo"]),
    ("two-channel-normals", &["normal_map.view=normal_map"]),
    ("fireball", &["light_strengths=[0,0,0]", "ambient_light=[0,0,0,1]"]),
    ("fireball", &["materials.wood_crate.diffuse_albedo=[0,0,0,1]"]),
    ("water-normal-maps", &["light_strengths=[0,0,0]", "ambient_light=[0,0,0,1]"]),
];

fn with(mut set: Vec<String>, more: &[&str]) -> Vec<String> {
    set.extend(more.iter().map(|s| (*s).to_owned()));
    set
}

fn exercise(id: &str) -> &'static texel_topics::Exercise {
    texel_topics::exercise::find(id).unwrap_or_else(|| panic!("exercise {id}")).1
}

#[test]
fn no_setting_of_the_students_hides_the_code_from_the_check() {
    let gpu = texel_render::testing::gpu("the exercise picture checks");
    for (id, set) in HIDING_SETTINGS {
        let exercise = exercise(id);
        let start = state_with(exercise, &with(Vec::new(), set));
        let verdict = judge(&gpu, exercise, start.as_ref());
        assert!(!verdict.passed, "{id}: the start passes with {set:?}");
        // And the solution still passes with them: the student is not punished for a view.
        let solution = exercise.check.solution(&exercise.check.start(0)).1;
        let solved = judge(&gpu, exercise, state_with(exercise, &with(solution, set)).as_ref());
        assert!(solved.passed, "{id}: the solution fails with {set:?}: {solved:?}");
    }
    // 9.1: code in the state (from another exercise's link) does not make WRAP pass BORDER or CLAMP.
    let address = exercise("address-modes");
    let wrap = address.check.solution(&address.check.start(0)).1;
    let shader = format!("shader={}", Value::String(texel_topics::ch09::crate_box::exercises::FIREBALL.to_owned()));
    for attempt in [1, 2] {
        let work = address.check.start(attempt);
        let state = state_with(address, &with(wrap.clone(), &[&shader]));
        let (verdict, _) = texel_topics::judge::verdict(&gpu, address, &work, state.as_ref()).expect("judged");
        assert!(!verdict.passed, "target {attempt} passes WRAP with code in the state");
    }
}

#[test]
fn times_no_speed_aliases_with_and_the_books_own_method() {
    use texel_topics::ch09::crate_box::exercises::{FIREBALL, TURNING};
    let gpu = texel_render::testing::gpu("the exercise picture checks");
    let fails = |id: &str, what: &str, set: Vec<String>| {
        let exercise = exercise(id);
        let verdict = judge(&gpu, exercise, state_with(exercise, &set).as_ref());
        assert!(!verdict.passed, "{id}: {what} passes");
    };
    // 9.3 is a still fireball: scrolling, flickering or turning fail.
    let scrolling = FIREBALL.replace("uv)", "uv + vec2<f32>(time * 0.25, 0.0))");
    fails("fireball", "a scrolling fireball", code(&scrolling));
    let flickering =
        FIREBALL.replace("return fire * mask;", "return fire * mask * (0.75 + 0.25 * cos(time * 6.2831853 * 10.0));");
    fails("fireball", "a flickering fireball", code(&flickering));
    fails("fireball", "9.4's turning code", code(TURNING));
    // 9.4: the solution turned again through gTexTransform turns twice as fast.
    let turn_box = [
        "texture_transforms.objects.box.pivot=\"center\"",
        "texture_transforms.objects.box.rotation_degrees_per_second=57.29578",
    ];
    fails("fireball-turning", "the solution turned twice", with(code(TURNING), &turn_box));
    // A speed that turns whole turns between the times once checked (1 + 20π rad/s at multiples of 0.1 s).
    let aliasing = TURNING.replace("cos(time)", "cos(time * 63.83185)").replace("sin(time)", "sin(time * 63.83185)");
    fails("fireball-turning", "a speed aliasing at steps of 0.1 s", code(&aliasing));
    // The water: a map scrolling 2 more texture widths a second looks the same at multiples of 0.5 s.
    let water =
        texel_topics::ch09::hills_waves::exercises::TWO_MAPS.replace("vec2<f32>(0.05, 0.02)", "vec2<f32>(2.05, 0.02)");
    fails("water-normal-maps", "a speed aliasing at steps of 0.5 s", code(&water));
    // The book's own method for 9.4: 9.3's code, the texture turned by gTexTransform about its centre.
    let turning = exercise("fireball-turning");
    let book = judge(&gpu, turning, state_with(turning, &with(code(FIREBALL), &turn_box)).as_ref());
    assert!(book.passed, "the book's method (a gTexTransform rotation) fails 9.4: {book:?}");
}

#[test]
fn each_problem_a_student_id_gives_passes_its_own_solution_and_not_another_problems() {
    let gpu = texel_render::testing::gpu("the exercise picture checks");
    for exercise in texel_topics::exercises() {
        let Some(problems) = exercise.check.problems() else { continue };
        if exercise.pictures(&exercise.check.start(0), state_with(exercise, &[]).as_ref()).is_empty() {
            continue;
        }
        // Problem 0 and two others (all of 9.1's tilings are covered by its targets' test).
        for attempt in [1, problems / 2, problems - 1] {
            let work = exercise.check.start(attempt);
            let own = exercise.check.solution(&work).1;
            let first = exercise.check.solution(&exercise.check.start(0)).1;
            for (set, passes) in [(own, true), (first, false)] {
                let state = state_with(exercise, &set);
                let (verdict, _) = texel_topics::judge::verdict(&gpu, exercise, &work, state.as_ref()).expect("judged");
                assert_eq!(verdict.passed, passes, "{} problem {attempt}: {verdict:?}", exercise.id);
            }
        }
    }
}
