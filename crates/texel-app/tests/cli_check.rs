//! `texel check` grades a file of students' links for an exercise with the
//! browser's check: the solution passes, the start and near misses fail
//! with the answer that is off, links for another exercise or with parts
//! that are not Texel Lab's fail, and the exit status says whether all passed.
//! And as a course grades with it: the verdicts as JSON Lines, Gradescope's
//! results.json and CSV on a links file of good, bad and garbage lines;
//! `--reject-shown`, `--student`, `--diff`, the time limit and `--jobs`; a
//! Gradescope autograder bundle run on a fake submission; an empty links
//! file; Korean verdicts.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use texel_core::exercise::surface_maths::{self, Problem};
use texel_core::link::Link;

fn texel(args: &[&str]) -> Output {
    texel_in("C", args)
}

/// A link to exercise 9.5, attempt `attempt`, with these answers.
fn answered(attempt: u32, answers: &[(&str, f64)]) -> String {
    let mut work = vec![format!("attempt={attempt}")];
    work.extend(answers.iter().map(|(field, value)| format!("{field}={value}")));
    let link = Link {
        scene: Some("texture-coordinates".into()),
        exercise: Some("surface-maths".into()),
        work,
        ..Link::default()
    };
    format!("https://example.invalid/texel/{}", link.to_fragment())
}

fn solved(attempt: u32) -> Vec<(&'static str, f64)> {
    surface_maths::FIELDS.into_iter().zip(Problem::of_attempt(attempt).solution().values()).collect()
}

#[test]
fn a_file_of_links_gets_a_verdict_each() {
    let good = answered(4, &solved(4));
    let mut near = solved(2);
    near[0].1 += 0.1;
    let near_miss = answered(2, &near);
    let start = answered(0, &[]);
    let other = "#scene=filtering&lesson=minification".to_owned();
    let junk = format!("{}&zzz", answered(1, &solved(1)));
    let file = std::env::temp_dir().join(format!("texel-check-{}.txt", std::process::id()));
    let text = format!("# the class's links\n{good}\n\n{near_miss}\n{start}\n{other}\n{junk}\n");
    std::fs::write(&file, text).expect("a temporary file");
    let output = texel(&["check", "--exercise", "surface-maths", "--links", &file.to_string_lossy()]);
    let _ = std::fs::remove_file(&file);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 5, "{stdout}");
    assert!(lines[0].starts_with("pass  ") && lines[0].ends_with(&good), "{}", lines[0]);
    assert!(
        lines[1].starts_with("fail  ") && lines[1].contains("s = ") && lines[1].contains("is too large"),
        "{}",
        lines[1]
    );
    assert!(!lines[1].contains("dp/du"), "only the answer that is off: {}", lines[1]);
    let reason = lines[1].rsplit_once(": ").map_or("", |(_, reason)| reason);
    assert!(!reason.contains("0.1"), "not by how much (the answer would follow): {}", lines[1]);
    assert!(lines[2].starts_with("fail  ") && lines[2].contains("not answered"), "{}", lines[2]);
    assert!(lines[3].starts_with("fail  ") && lines[3].contains("names no exercise"), "{}", lines[3]);
    assert!(lines[4].starts_with("fail  ") && lines[4].contains("zzz"), "{}", lines[4]);
    assert!(!output.status.success(), "some links fail");
    assert!(String::from_utf8_lossy(&output.stderr).contains("4 of 5 links do not pass"));

    let one = texel(&["check", "--exercise", "surface-maths", "--link", &good]);
    assert!(one.status.success(), "{}", String::from_utf8_lossy(&one.stdout));
}

#[test]
fn unknown_exercises_and_missing_files_are_errors_not_panics() {
    let unknown = texel(&["check", "--exercise", "teapot", "--link", "#exercise=teapot"]);
    assert!(!unknown.status.success());
    let said = String::from_utf8_lossy(&unknown.stderr).into_owned();
    assert!(said.contains("exercises are: address-modes, mip-levels, fireball, fireball-turning, surface-maths, texture-the-columns, water-normal-maps, two-channel-normals"), "{said}");
    let missing = texel(&["check", "--exercise", "surface-maths", "--links", "/nonexistent/links.txt"]);
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("opening /nonexistent/links.txt"));
    let listed = texel(&["exercises"]);
    assert!(String::from_utf8_lossy(&listed.stdout).contains("surface-maths"));
}

/// A link to a shader exercise with this code.
fn coded(exercise: &str, code: &str) -> String {
    let link = Link {
        scene: Some("crate".into()),
        exercise: Some(exercise.into()),
        set: vec![format!("shader={}", serde_json::Value::String(code.to_owned()))],
        ..Link::default()
    };
    format!("https://example.invalid/texel/{}", link.to_fragment())
}

#[test]
fn links_to_a_shader_exercise_are_graded_by_their_pictures() {
    use texel_topics::ch09::crate_box::exercises::{FIRE_ONLY, FIREBALL};
    let good = coded("fireball", FIREBALL);
    let start = coded("fireball", FIRE_ONLY);
    let sum = coded("fireball", &FIREBALL.replace("fire * mask", "fire + mask"));
    let broken = coded("fireball", &FIREBALL.replace("return fire * mask;", "return fire * mask"));
    let file = std::env::temp_dir().join(format!("texel-check-shader-{}.txt", std::process::id()));
    std::fs::write(&file, format!("{good}\n{start}\n{sum}\n{broken}\n")).expect("a temporary file");
    let output = texel(&["check", "--exercise", "fireball", "--links", &file.to_string_lossy()]);
    let _ = std::fs::remove_file(&file);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 4, "{stdout}{}", String::from_utf8_lossy(&output.stderr));
    assert!(lines[0].starts_with("pass  "), "{}", lines[0]);
    for line in &lines[1..3] {
        assert!(line.starts_with("fail  ") && line.contains("differs from the solution's in"), "{line}");
    }
    assert!(lines[3].starts_with("fail  ") && lines[3].contains("does not compile (5:1:"), "{}", lines[3]);
    assert!(!lines[3].contains("differs"), "no picture findings after a compile failure: {}", lines[3]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("3 of 4 links do not pass"));
}

/// A link to exercise 9.6 with these assignments on the Shapes' state.
fn textured(set: &[&str]) -> String {
    let link = Link {
        scene: Some("shapes".into()),
        exercise: Some("texture-the-columns".into()),
        set: set.iter().map(|s| (*s).to_owned()).collect(),
        ..Link::default()
    };
    format!("https://example.invalid/texel/{}", link.to_fragment())
}

#[test]
fn links_to_the_columns_exercise_are_graded_by_their_state() {
    let textures = [
        "textures.grid=\"tile0\"",
        "textures.box=\"stone0\"",
        "textures.cylinders=\"bricks0\"",
        "textures.spheres=\"stone0\"",
    ];
    let tiled = "texture_transforms.objects.grid.scale=[8,8]";
    let mut all = textures.to_vec();
    all.push(tiled);
    let good = textured(&all);
    let untiled = textured(&textures);
    let mut swapped = all.clone();
    swapped[2] = "textures.cylinders=\"stone0\"";
    let swapped = textured(&swapped);
    let start = textured(&[]);
    let output = texel(&["check", "--exercise", "texture-the-columns", "--link", &good]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stdout));
    for (link, said) in [
        (
            &untiled,
            "the grid's texture coordinates become 1 × 1 (gTexTransform × gMatTransform); the book's TexColumns makes them 8 × 8",
        ),
        (&swapped, "textures.cylinders is stone0: not yet what the exercise asks for"),
        (&start, "textures.grid is none"),
    ] {
        let output = texel(&["check", "--exercise", "texture-the-columns", "--link", link]);
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(!output.status.success() && stdout.starts_with("fail  ") && stdout.contains(said), "{stdout}");
    }
}

fn texel_in(lang: &str, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_texel")).env("LANG", lang).args(args).output().expect("the texel binary runs")
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// A fresh folder under the system's temporary one.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("texel-grading-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// Exercise 9.5's link for `student` (or none), solved, or not.
fn surface_link(student: Option<&str>, solved: bool, hints: u32, shown: bool) -> String {
    let attempt = student.map_or(0, |id| texel_topics::exercise::student_attempt("surface-maths", id, u32::MAX));
    let mut work = vec![format!("attempt={attempt}")];
    if solved {
        let values = Problem::of_attempt(attempt).solution().values();
        work.extend(surface_maths::FIELDS.iter().zip(values).map(|(field, value)| format!("{field}={value}")));
    }
    let link = Link {
        scene: Some("texture-coordinates".into()),
        exercise: Some("surface-maths".into()),
        work,
        student: student.map(str::to_owned),
        hints,
        solution_shown: shown,
        ..Link::default()
    };
    format!("https://example.invalid/texel/{}", link.to_fragment())
}

fn links_file(dir: &Path, links: &[String]) -> PathBuf {
    let file = dir.join("links.txt");
    std::fs::write(&file, format!("# the class\n{}\n", links.join("\n"))).expect("the links file");
    file
}

#[test]
fn each_format_gives_every_link_its_verdict() {
    let dir = folder("formats");
    let good = surface_link(Some("s1"), true, 1, false);
    let shown = surface_link(Some("s2"), true, 0, true);
    let bad = surface_link(None, false, 0, false);
    let garbage = "this is not a link, \"quoted\"".to_owned();
    let file = links_file(&dir, &[good.clone(), shown.clone(), bad, garbage]);
    let file = file.to_string_lossy();

    // JSON Lines: one object a link, with the fields a grader scripts against.
    let json = texel(&["check", "--links", &file, "--format", "json"]);
    assert!(!json.status.success(), "two links fail");
    let rows: Vec<Value> = stdout(&json).lines().map(|l| serde_json::from_str(l).expect("a JSON line")).collect();
    assert_eq!(rows.len(), 4);
    for key in ["exercise", "student", "passed", "score", "findings", "hints", "solution_shown"] {
        assert!(rows.iter().all(|row| row.get(key).is_some()), "every row has `{key}`");
    }
    assert_eq!(
        (rows[0]["passed"].as_bool(), rows[0]["score"].as_f64(), rows[0]["hints"].as_u64()),
        (Some(true), Some(1.0), Some(1))
    );
    assert_eq!(rows[0]["student"], "s1");
    assert_eq!((rows[1]["passed"].as_bool(), rows[1]["solution_shown"].as_bool()), (Some(true), Some(true)));
    assert_eq!((rows[2]["passed"].as_bool(), rows[2]["score"].as_f64()), (Some(false), Some(0.0)));
    assert_eq!(rows[2]["findings"].as_array().map(Vec::len), Some(surface_maths::FIELDS.len()));
    assert!(rows[3]["reason"].as_str().is_some_and(|r| r.contains("are not Texel Lab's")), "{}", rows[3]);
    // Partial credit: 9.5 with one answer wrong scores 10 of 11.
    let mut near = Link::parse(good.split_once('#').map_or("", |(_, f)| f));
    near.work[1] = format!("{}=123", surface_maths::FIELDS[0]);
    let one_off = texel(&["check", "--link", &near.to_fragment(), "--format", "json"]);
    let row: Value = serde_json::from_str(stdout(&one_off).trim()).expect("a JSON line");
    assert!((row["score"].as_f64().unwrap_or(0.0) - 10.0 / 11.0).abs() < 1e-3, "{row}");

    // Gradescope: the spec's fields (score; tests[] with name, score, max_score, status, output, visibility).
    let gradescope = texel(&["check", "--links", &file, "--format", "gradescope", "--reject-shown"]);
    let results: Value = serde_json::from_str(&stdout(&gradescope)).expect("results.json");
    let tests = results["tests"].as_array().expect("tests");
    assert_eq!(tests.len(), 4);
    for test in tests {
        for key in ["name", "score", "max_score", "status", "output", "visibility"] {
            assert!(test.get(key).is_some(), "a test has `{key}`: {test}");
        }
    }
    assert_eq!(results["score"].as_f64(), Some(1.0), "only the first passes with --reject-shown: {results:#}");
    assert_eq!(tests[1]["status"], "failed");
    assert!(tests[1]["output"].as_str().is_some_and(|o| o.contains("solution was shown")), "{}", tests[1]);
    assert!(tests[0]["name"].as_str().is_some_and(|n| n.contains("9.5") && n.contains("s1")), "{}", tests[0]);

    // CSV: a header and a row a link, quoted where the reason needs it.
    let csv = stdout(&texel(&["check", "--links", &file, "--format", "csv"]));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "student,exercise,score,passed,hints,solution_shown,reason");
    assert!(lines[1].starts_with("s1,surface-maths,1,true,1,false,"), "{}", lines[1]);
    assert!(lines[2].starts_with("s2,surface-maths,1,true,0,true,"), "{}", lines[2]);
    assert!(lines[4].starts_with(",,0,false,0,false,"), "{}", lines[4]);
    assert_eq!(lines.len(), 5);

    // Text says what the link recorded.
    let text = stdout(&texel(&["check", "--links", &file]));
    assert!(text.lines().nth(1).is_some_and(|l| l.starts_with("pass  ") && l.ends_with("[solution shown]")), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_student_id_and_the_solution_shown_are_enforced_when_asked() {
    let mine = surface_link(Some("2024-0007"), true, 0, false);
    assert!(texel(&["check", "--link", &mine, "--student", "2024-0007"]).status.success());
    let other = texel(&["check", "--link", &mine, "--student", "2024-0008"]);
    assert!(stdout(&other).contains("the link is student 2024-0007's, not 2024-0008's"), "{}", stdout(&other));
    // A classmate's solved link with only the id changed: another problem.
    let borrowed = mine.replace("student=2024-0007", "student=2024-0008");
    let copied = texel(&["check", "--link", &borrowed]);
    assert!(stdout(&copied).contains("is not the one student id 2024-0008 gets"), "{}", stdout(&copied));
    let shown = surface_link(None, true, 2, true);
    assert!(texel(&["check", "--link", &shown]).status.success(), "shown is reported, not failed, by default");
    assert!(!texel(&["check", "--link", &shown, "--reject-shown"]).status.success());
}

#[test]
fn an_empty_links_file_is_an_error_and_a_slow_check_is_stopped() {
    let dir = folder("limits");
    let empty = dir.join("empty.txt");
    std::fs::write(&empty, "# nothing yet\n\n#\n").expect("a file");
    let output = texel(&["check", "--links", &empty.to_string_lossy()]);
    assert!(!output.status.success());
    assert!(
        String::from_utf8_lossy(&output.stderr).contains("has no links"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // Code that keeps the GPU busy for minutes: stopped at the limit, and the next link is still graded.
    let slow = "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {\n    var x = uv.x;\n    for (var i = 0u; i < 2000000000u; i = i + 1u) {\n        x = fract(x * 1.0001 + uv.y);\n    }\n    return vec4<f32>(x);\n}\n";
    let slow = Link {
        exercise: Some("fireball".into()),
        set: vec![format!("shader={}", Value::String(slow.into()))],
        ..Link::default()
    };
    let file = links_file(&dir, &[slow.to_fragment(), surface_link(None, true, 0, false)]);
    let started = std::time::Instant::now();
    let output = texel(&["check", "--links", &file.to_string_lossy(), "--timeout", "3", "--jobs", "2"]);
    let text = stdout(&output);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{text}");
    assert!(lines[0].starts_with("fail  ") && lines[0].contains("longer than 3 s"), "{}", lines[0]);
    assert!(lines[1].starts_with("pass  "), "in the file's order: {}", lines[1]);
    assert!(started.elapsed().as_secs() < 60, "the slow check was not stopped");
    // No driver chatter on stderr: only the summary.
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.trim(), "error: 1 of 2 links do not pass", "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn diff_writes_the_difference_picture_of_a_failing_check() {
    use texel_topics::ch09::crate_box::exercises::FIRE_ONLY;
    let dir = folder("diff");
    let start = Link {
        exercise: Some("fireball".into()),
        set: vec![format!("shader={}", Value::String(FIRE_ONLY.into()))],
        ..Link::default()
    };
    let output =
        texel(&["check", "--link", &start.to_fragment(), "--diff", &dir.to_string_lossy(), "--format", "json"]);
    let row: Value = serde_json::from_str(stdout(&output).trim()).expect("a JSON line");
    let path = PathBuf::from(row["difference"].as_str().expect("the difference picture's path"));
    let picture = image::open(&path).expect("a PNG").to_rgba8();
    assert_eq!(picture.dimensions(), texel_topics::judge::SIZE);
    assert!(picture.pixels().any(|p| p.0[0] > 200 && p.0[1] < 80), "red where it differs");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_gradescope_bundle_grades_a_submission() {
    let dir = folder("bundle");
    let bundle = dir.join("autograder");
    let made = texel(&[
        "check",
        "--gradescope-bundle",
        &bundle.to_string_lossy(),
        "--exercise",
        "surface-maths",
        "--require-submitter",
    ]);
    assert!(made.status.success(), "{}", String::from_utf8_lossy(&made.stderr));
    for name in ["setup.sh", "run_autograder", "texel"] {
        assert!(bundle.join(name).is_file(), "the bundle has {name}");
    }
    let setup = std::fs::read_to_string(bundle.join("setup.sh")).expect("setup.sh");
    assert!(setup.contains("mesa-vulkan-drivers"), "{setup}");
    // A fake submission as Gradescope lays it out.
    let root = dir.join("root");
    std::fs::create_dir_all(root.join("submission")).expect("a submission folder");
    std::fs::write(root.join("submission/links.txt"), format!("{}\n", surface_link(Some("2024-0042"), true, 0, false)))
        .expect("the links");
    std::fs::write(
        root.join("submission_metadata.json"),
        r#"{"users": [{"name": "Kim", "sid": "2024-0042", "email": "k@example.invalid"}]}"#,
    )
    .expect("the metadata");
    let run = |root: &Path| {
        let status = Command::new("bash")
            .arg(bundle.join("run_autograder"))
            .env("AUTOGRADER_ROOT", root)
            .env("TEXEL", env!("CARGO_BIN_EXE_texel"))
            .env("LANG", "C")
            .status()
            .expect("bash runs");
        assert!(status.success());
        let text = std::fs::read_to_string(root.join("results/results.json")).expect("results.json");
        serde_json::from_str::<Value>(&text).expect("JSON")
    };
    let results = run(&root);
    assert_eq!(results["score"].as_f64(), Some(1.0), "{results:#}");
    assert_eq!(results["tests"][0]["status"], "passed");
    // Another student's submission of the same link fails.
    std::fs::write(root.join("submission_metadata.json"), r#"{"users": [{"sid": "2024-0043"}]}"#)
        .expect("the metadata");
    let results = run(&root);
    assert_eq!(results["score"].as_f64(), Some(0.0), "{results:#}");
    // No links file: a score of 0 and what to submit.
    std::fs::remove_file(root.join("submission/links.txt")).expect("removed");
    let results = run(&root);
    assert!(results["output"].as_str().is_some_and(|o| o.contains("No links file")), "{results:#}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_new_verdicts_are_korean_in_korean() {
    let mine = surface_link(Some("2024-0007"), true, 0, false);
    let borrowed = mine.replace("student=2024-0007", "student=2024-0008");
    let output = texel_in("ko_KR.UTF-8", &["check", "--link", &borrowed]);
    assert!(stdout(&output).contains("수강생 번호 2024-0008의 문제가 아닙니다"), "{}", stdout(&output));
    let columns = Link { exercise: Some("texture-the-columns".into()), ..Link::default() };
    let output = texel_in("ko_KR.UTF-8", &["check", "--link", &columns.to_fragment()]);
    assert!(stdout(&output).contains("교재의 TexColumns에서는"), "{}", stdout(&output));
    let mip = Link { exercise: Some("mip-levels".into()), set: vec!["coloured_mips=false".into()], ..Link::default() };
    let output = texel_in("ko_KR.UTF-8", &["check", "--link", &mip.to_fragment()]);
    let said = stdout(&output);
    assert!(said.contains("색 밉 체인") && said.contains("범위에 있어야"), "{said}");
}
