//! The list of topics is the only place that knows them all, and each topic
//! is whole: the "How to add a topic" checklist of docs/ARCHITECTURE.md,
//! kept honest. For every topic of `TOPICS`: its folder has the parts the
//! checklist names (and no folder under `src/ch*/` is missing from the
//! list); each golden state applies to its state and has its picture, and
//! no picture is left without a state; its words exist in every language,
//! for it and each of its lessons; it has an options panel exactly when its
//! state has options the shared panels do not edit; README's Scenes table
//! has its row; naga checks its shader. No GPU needed.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use texel_core::words::language::Language;
use texel_topics::registry::{all_shaders, golden_path};
use texel_topics::{TOPICS, Topic};

fn repository() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn source() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|err| panic!("{}: {err}", path.display()))
}

/// A part of a topic's folder, and whether this topic must have it.
fn parts(topic: &dyn Topic) -> Vec<(&'static str, bool)> {
    vec![
        ("mod.rs", true),
        ("state.rs", true),
        ("words.rs", true),
        ("scene/mod.rs", true),
        ("goldens/", true),
        ("lessons.rs", !topic.lessons().is_empty()),
        ("exercises.rs", !topic.exercises().is_empty()),
        ("panel.rs", topic.panel().is_some()),
    ]
}

#[test]
fn every_topic_folder_has_the_parts_the_checklist_names() {
    let notes = read(&repository().join("docs/ARCHITECTURE.md"));
    let checklist =
        notes.split("## How to add a topic").nth(1).expect("docs/ARCHITECTURE.md has \"## How to add a topic\"");
    let checklist = checklist.split("\n## ").next().unwrap_or(checklist);
    // The checklist names exactly the parts this test checks.
    let named: BTreeSet<&str> =
        checklist.split('`').skip(1).step_by(2).filter_map(|code| code.strip_prefix("<folder>/")).collect();
    let checked: BTreeSet<&str> = parts(TOPICS[0]).into_iter().map(|(part, _)| part).collect();
    assert_eq!(named, checked, "the checklist's `<folder>/...` parts and this test's differ");
    assert!(checklist.contains("`TOPICS`"), "the checklist names the one line in `TOPICS`");
    for topic in TOPICS {
        let folder = source().join(topic.folder());
        for (part, needed) in parts(*topic) {
            let there = folder.join(part).exists();
            assert_eq!(
                there,
                needed,
                "{}: {} {}",
                topic.id(),
                folder.join(part).display(),
                if needed { "is missing" } else { "is there, but the topic does not use it (its lessons or panel)" }
            );
        }
    }
}

#[test]
fn every_topic_folder_is_in_the_list() {
    let listed: BTreeSet<String> = TOPICS.iter().map(|topic| topic.folder().to_owned()).collect();
    let mut found = BTreeSet::new();
    for chapter in std::fs::read_dir(source()).expect("src").flatten() {
        let name = chapter.file_name().to_string_lossy().into_owned();
        if !name.starts_with("ch") || !chapter.path().is_dir() {
            continue;
        }
        for topic in std::fs::read_dir(chapter.path()).expect("chapter folder").flatten() {
            if topic.path().is_dir() {
                found.insert(format!("{name}/{}", topic.file_name().to_string_lossy()));
            }
        }
    }
    assert_eq!(found, listed, "a topic folder that TOPICS does not list, or one TOPICS lists that is not there");
}

#[test]
fn every_golden_state_applies_and_has_its_picture_and_no_picture_is_stale() {
    for topic in TOPICS {
        let entry = topic.scene();
        assert!(!entry.goldens.states.is_empty(), "{} lists no golden states", topic.id());
        let mut expected = BTreeSet::new();
        for state in entry.goldens.states {
            let mut fresh = topic.new_state();
            fresh.assign(state.set).unwrap_or_else(|err| panic!("{} golden `{}`: {err}", topic.id(), state.name));
            let file = golden_path(entry.name, state.name);
            assert!(file.is_file(), "golden missing: {} (cargo xtask bless, then look at it)", file.display());
            expected.insert(format!("{}.png", state.name));
        }
        let folder = source().join(topic.folder()).join("goldens");
        let present: BTreeSet<String> = std::fs::read_dir(&folder)
            .expect("goldens folder")
            .flatten()
            .map(|f| f.file_name().to_string_lossy().into_owned())
            .filter(|name| name.ends_with(".png"))
            .collect();
        let stale: Vec<&String> = present.difference(&expected).collect();
        assert!(stale.is_empty(), "{}: pictures no golden state makes: {stale:?}", folder.display());
    }
}

#[test]
fn every_topic_and_lesson_has_its_words_in_every_language() {
    for topic in TOPICS {
        for language in Language::ALL {
            let words = topic.words(language);
            assert!(!words.title.trim().is_empty(), "{} has no title in {language:?}", topic.id());
            assert!(!words.summary.trim().is_empty(), "{} has no summary in {language:?}", topic.id());
            let lessons = topic.lesson_words(language);
            assert_eq!(lessons.len(), topic.lessons().len(), "{}: lesson words in {language:?}", topic.id());
            for (lesson, text) in topic.lessons().iter().zip(lessons) {
                assert!(!text.title.trim().is_empty(), "lesson {} has no title in {language:?}", lesson.id);
            }
        }
        let (en, ko) = (topic.words(Language::En), topic.words(Language::Ko));
        assert_ne!(en.summary, ko.summary, "{}: the Korean summary is the English one", topic.id());
    }
}

#[test]
fn every_exercise_fails_at_its_start_passes_its_solution_and_has_its_words() {
    let exercises = texel_topics::exercises();
    assert!(!exercises.is_empty());
    let mut ids = BTreeSet::new();
    for exercise in exercises {
        assert!(ids.insert(exercise.id), "two exercises are called {}", exercise.id);
        let topic = texel_topics::find(exercise.topic)
            .unwrap_or_else(|| panic!("{}: no topic {}", exercise.id, exercise.topic));
        assert!(topic.exercises().iter().any(|e| e.id == exercise.id), "{} is not its topic's", exercise.id);
        let mut state = topic.new_state();
        state.assign(exercise.set).unwrap_or_else(|err| panic!("{}'s start: {err}", exercise.id));
        let more = exercise.check.state_start();
        state.assign(&more.iter().map(String::as_str).collect::<Vec<_>>()).unwrap_or_else(|err| panic!("{err}"));
        // Every problem a student id may give, or the first few.
        let views =
            exercise.pictures(&exercise.check.start(0), state.as_ref()).iter().map(|f| f.view).max().unwrap_or(0);
        for attempt in 0..exercise.check.problems().unwrap_or(5).min(40) {
            let work = exercise.check.start(attempt);
            exercise.check.accepts(&work).unwrap_or_else(|err| panic!("{}'s start: {err}", exercise.id));
            // A check by picture is judged on the GPU (tests/exercise_pictures.rs).
            let by_picture = !exercise.pictures(&work, state.as_ref()).is_empty();
            let at_start = exercise.check.check(&work, state.as_ref()).passed;
            assert!(by_picture || !at_start, "{} passes at its start", exercise.id);
            let (solved, set) = exercise.check.solution(&work);
            let mut solved_state = state.clone_box();
            solved_state
                .assign(&set.iter().map(String::as_str).collect::<Vec<_>>())
                .unwrap_or_else(|err| panic!("{}'s solution: {err}", exercise.id));
            let verdict = exercise.check.check(&solved, solved_state.as_ref());
            assert!(verdict.passed, "{}'s solution fails: {verdict:?}", exercise.id);
        }
        for language in Language::ALL {
            let text = texel_topics::exercise::text(exercise.id, language)
                .unwrap_or_else(|| panic!("{} has no words in {language:?}", exercise.id));
            assert!(!text.title.is_empty() && !text.statement.is_empty() && !text.hints.is_empty(), "{}", exercise.id);
            assert_eq!(text.labels.len(), exercise.check.answers().len(), "{}: a label per answer", exercise.id);
            assert_eq!(text.views.len(), views as usize, "{}: a name per view", exercise.id);
        }
    }
}

#[test]
fn every_lesson_starts_and_steps_from_its_topics_state() {
    for topic in TOPICS {
        for lesson in topic.lessons() {
            assert_eq!(
                lesson.scene,
                topic.id(),
                "lesson {} is held by {} but opens {}",
                lesson.id,
                topic.id(),
                lesson.scene
            );
            let mut state = topic.new_state();
            state.assign(lesson.set).unwrap_or_else(|err| panic!("lesson {}'s start: {err}", lesson.id));
            let start = state.to_json();
            for (n, step) in lesson.tries.iter().enumerate() {
                let mut tried = state.clone_box();
                tried.assign(step).unwrap_or_else(|err| panic!("lesson {} try {}: {err}", lesson.id, n + 1));
                assert_ne!(tried.to_json(), start, "lesson {} try {} changes nothing", lesson.id, n + 1);
            }
            let words = topic.lesson_words(Language::En).iter().find(|text| text.id == lesson.id);
            let words = words.unwrap_or_else(|| panic!("lesson {} has no English words", lesson.id));
            assert_eq!(words.tries.len(), lesson.tries.len(), "lesson {}: a sentence per try step", lesson.id);
        }
    }
}

/// The state's own keys: those no shared panel edits (the lit scenes'
/// view, the sampler and the camera have theirs; a shader exercise's code
/// is the Exercises section's editor's).
fn own_keys(topic: &dyn Topic) -> Vec<String> {
    let shared = serde_json::to_value(texel_core::state::LitView::default()).expect("LitView as JSON");
    let shared = shared.as_object().expect("an object");
    let edited_by_exercises: Vec<&str> =
        topic.exercises().iter().filter_map(|exercise| exercise.check.shader_path()).collect();
    let state = topic.default_state();
    state
        .as_object()
        .expect("a topic's state is a JSON object")
        .keys()
        .filter(|key| !shared.contains_key(*key) && !["camera", "sampler"].contains(&key.as_str()))
        .filter(|key| !edited_by_exercises.contains(&key.as_str()))
        .cloned()
        .collect()
}

#[test]
fn a_topic_has_an_options_panel_exactly_when_its_state_has_options_of_its_own() {
    for topic in TOPICS {
        let own = own_keys(*topic);
        assert_eq!(
            topic.panel().is_some(),
            !own.is_empty(),
            "{}: its own options are {own:?}; a topic with options of its own has a panel (its panel.rs), one without has none",
            topic.id()
        );
    }
}

#[test]
fn every_topic_has_a_readme_row_with_its_words() {
    let readme = read(&repository().join("README.md"));
    let table = readme.split("## Scenes").nth(1).expect("README.md has ## Scenes");
    let rows: Vec<&str> =
        table.lines().take_while(|line| !line.starts_with("## ")).filter(|l| l.starts_with("| `")).collect();
    let ids: Vec<String> = rows.iter().filter_map(|row| row.split('`').nth(1).map(str::to_owned)).collect();
    let listed: Vec<String> = TOPICS.iter().map(|topic| topic.id().to_owned()).collect();
    assert_eq!(ids, listed, "README.md's Scenes table: one row per topic, in the picker's order");
    for (topic, row) in TOPICS.iter().zip(&rows) {
        // The row tells what the topic's own summary tells: its first words.
        let summary = topic.words(Language::En).summary.to_lowercase();
        let first: String = summary.split_whitespace().take(3).collect::<Vec<_>>().join(" ");
        assert!(
            row.to_lowercase().contains(&first),
            "README row for `{}` does not begin as its summary does (\"{first}\"): {row}",
            topic.id()
        );
    }
}

#[test]
fn every_topic_shader_is_validated() {
    let shaders = all_shaders();
    for topic in TOPICS {
        let entry = topic.scene();
        let source = (entry.shader_source)();
        assert!(source.contains("fn "), "{}'s shader_source is empty", entry.name);
        assert!(
            shaders.iter().any(|(name, checked)| *name == entry.name && checked.as_ref() == source),
            "{}'s shader is not among registry::all_shaders(), so naga does not check it",
            entry.name
        );
    }
}

#[test]
fn the_architecture_notes_exist_and_the_readme_links_them() {
    let readme = read(&repository().join("README.md"));
    assert!(readme.contains("docs/ARCHITECTURE.md"), "README.md links docs/ARCHITECTURE.md");
}

/// The DDS lesson's texconv line is the code panel's for the wood crate as
/// BC1_UNORM_SRGB with its full chain (the line `tests/d3d12_code.rs`
/// covers): with `-srgb`, without which texconv reads the PNG as linear
/// and the texture comes out washed out.
#[test]
fn the_lessons_texconv_line_is_the_code_panels() {
    use texel_core::d3d12_sampler::SamplerDesc;
    use texel_core::lecture::code_path::{CodeFacts, SrvDimension, TextureFacts, code_path};
    use texel_core::sampler_plan::{BackendSupport, PlanOptions, plan};
    let texture = TextureFacts {
        name: "wood_crate.dds".into(),
        dxgi_format: "BC1_UNORM_SRGB".into(),
        wgpu_format: "Bc1RgbaUnormSrgb".into(),
        width: 256,
        height: 256,
        mip_levels: 9,
        heap_index: 0,
        heap_size: 1,
        dimension: SrvDimension::Texture2D,
        shown_layer: 0,
        view: Default::default(),
    };
    let sampler = SamplerDesc::default();
    let support = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };
    let steps = code_path(
        &CodeFacts::crate_demo(texture),
        &sampler,
        &plan(&sampler, support, PlanOptions::default()),
        None,
        &texel_core::words::code_text::EN,
    );
    let texconv = steps.iter().find(|step| step.id == "texconv").expect("a texconv step").d3d12.text();
    let line = texconv.lines().find(|line| line.starts_with("texconv ")).expect("the texconv line");
    assert!(line.contains(" -srgb"), "{line}");
    for language in [Language::En, Language::Ko] {
        let lesson = texel_topics::lesson::text("creating-and-loading", language).expect("the DDS lesson");
        assert!(lesson.formula.starts_with(line), "{language:?}: {} is not the code panel's {line}", lesson.formula);
    }
}
