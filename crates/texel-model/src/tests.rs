//! The model without a GPU: every command's effect and its refusals, links
//! as commands, and every lesson's start and steps against its topic.

use super::*;
use texel_core::link::Link;

fn refused(events: &[Event]) -> Vec<String> {
    refusals(events).map(ToString::to_string).collect()
}

#[test]
fn a_new_model_is_the_first_topic_in_its_book_state() {
    let model = Model::default();
    assert_eq!(model.topic().id(), texel_topics::TOPICS[0].id());
    assert_eq!(model.state_json(), texel_topics::TOPICS[0].default_state());
    assert_eq!((model.lesson_index(), model.inspected()), (None, None));
    assert_eq!(model.clock(), &Clock::default());
    assert_eq!(model.link(), Link { scene: Some(model.topic().id().into()), ..Link::default() });
}

#[test]
fn assignments_are_checked_one_by_one_and_a_bad_one_changes_nothing() {
    let mut model = Model::default();
    let done = model.apply(Command::Assign(vec!["camera.radius=4".into(), "sampler.filter=MIN_MAG_MIP_POINT".into()]));
    assert_eq!(done, [Event::StateChanged]);
    assert_eq!(model.state_json()["camera"]["radius"], 4.0);
    let before = model.state_json();
    let done = model.apply(Command::Assign(vec!["camera.radius=2".into(), "camera.radios=4".into()]));
    let reasons = refused(&done);
    assert_eq!(reasons.len(), 1, "{done:?}");
    assert!(reasons[0].contains("no field `camera.radios`") && reasons[0].contains("radius"), "{}", reasons[0]);
    assert_eq!(model.state_json(), before, "the first, valid step was not kept either");
    let done = model.apply(Command::Assign(vec!["camera.radius=far".into()]));
    assert!(refused(&done)[0].contains("camera.radius"), "{done:?}");
    assert!(model.apply(Command::Assign(vec!["camera.radius=4".into()])).is_empty(), "no change, no event");
}

#[test]
fn switching_topics_starts_the_new_one_from_the_book() {
    let mut model = Model::default();
    model.apply_all([Command::Assign(vec!["camera.radius=4".into()]), Command::Inspect(Some([0.5, 0.5]))]);
    model.apply(Command::Clock(ClockCommand::SetTime(3.0)));
    let done = model.apply(Command::SwitchTopic("filtering".into()));
    assert!(done.contains(&Event::TopicSwitched { from: "crate", to: "filtering" }), "{done:?}");
    assert!(done.contains(&Event::InspectorMoved(None)));
    assert_eq!(model.state_json(), texel_topics::find("filtering").map(|t| t.default_state()).unwrap_or_default());
    assert_eq!((model.clock().time, model.inspected()), (0.0, None));
    assert!(model.apply(Command::SwitchTopic("filtering".into())).is_empty(), "already open");
    let done = model.apply(Command::SwitchTopic("teapot".into()));
    assert!(refused(&done)[0].starts_with("no scene is called `teapot`; scenes are: crate, "), "{done:?}");
    assert_eq!(model.topic().id(), "filtering");
}

#[test]
fn a_lesson_opens_its_topic_and_state_and_its_steps_change_it() {
    let mut model = Model::default();
    let done = model.apply(Command::OpenLesson("minification".into()));
    assert!(refused(&done).is_empty(), "{done:?}");
    assert_eq!(model.topic().id(), "filtering");
    assert_eq!(model.state_json()["texture"], "coloured_mips");
    assert_eq!(model.inspected(), Some([0.4, 0.47]));
    assert_eq!(model.lesson().map(|l| l.id), Some("minification"));
    model.apply(Command::TryStep(1));
    assert_eq!(
        (model.state_json()["texture"].clone(), model.state_json()["sampler"]["max_lod"].clone()),
        ("checker".into(), 0.0.into())
    );
    // The link carries what differs from the lesson's start, not from the book.
    let link = model.link();
    assert_eq!(link.lesson.as_deref(), Some("minification"));
    assert_eq!(link.set, ["sampler.max_lod=0", "texture=checker"]);
    let done = model.apply(Command::TryStep(9));
    assert_eq!(refused(&done), ["lesson `minification` has try steps 1 to 2"]);
    // A step after the user left the lesson's topic opens the lesson again first.
    model.apply(Command::SwitchTopic("crate".into()));
    model.apply(Command::TryStep(0));
    assert_eq!(model.topic().id(), "filtering");
    assert_eq!(model.state_json()["sampler"]["filter"], "MIN_MAG_LINEAR_MIP_POINT");
    model.apply(Command::LeaveLesson);
    assert_eq!(refused(&model.apply(Command::TryStep(0))), ["no lesson is being followed"]);
    assert_eq!(refused(&model.apply(Command::OpenLesson("nowhere".into()))), ["no lesson is called `nowhere`"]);
}

#[test]
fn reopening_a_lesson_on_its_own_topic_resets_it() {
    let mut model = Model::default();
    model.apply(Command::OpenLesson("crate-demo".into()));
    model.apply_all([Command::Assign(vec!["camera.radius=9".into()]), Command::Clock(ClockCommand::Pause)]);
    model.apply(Command::OpenLesson("crate-demo".into()));
    assert_eq!(model.state_json(), model.starting_state());
    assert_eq!(model.clock(), &Clock::default());
}

#[test]
fn every_lesson_opens_and_every_step_applies_to_its_topic() {
    for (index, lesson) in texel_topics::lessons().iter().enumerate() {
        let mut model = Model::default();
        let done = model.apply(Command::OpenLesson(lesson.id.into()));
        assert!(refused(&done).is_empty(), "{}: {done:?}", lesson.id);
        assert_eq!((model.topic().id(), model.lesson_index()), (lesson.scene, Some(index)));
        for step in 0..lesson.tries.len() {
            let done = model.apply(Command::TryStep(step));
            assert!(refused(&done).is_empty(), "{} step {}: {done:?}", lesson.id, step + 1);
            assert!(done.contains(&Event::StateChanged), "{} step {} changes nothing", lesson.id, step + 1);
        }
    }
}

#[test]
fn set_state_lays_fields_over_the_state_and_refuses_what_does_not_fit() {
    let mut model = Model::default();
    model.apply(Command::Assign(vec!["camera.theta=1".into()]));
    let done = model.apply(Command::SetState(serde_json::json!({"camera": {"radius": 7}})));
    assert_eq!(done, [Event::StateChanged]);
    assert_eq!(
        (model.state_json()["camera"]["radius"].clone(), model.state_json()["camera"]["theta"].clone()),
        (7.0.into(), 1.0.into())
    );
    let before = model.state_json();
    let done = model.apply(Command::SetState(serde_json::json!({"camera": {"radius": "far"}})));
    assert_eq!(refused(&done).len(), 1);
    assert_eq!(model.state_json(), before);
}

#[test]
fn the_inspector_takes_points_in_the_picture_only() {
    let mut model = Model::default();
    assert_eq!(model.apply(Command::Inspect(Some([0.25, 0.5]))), [Event::InspectorMoved(Some([0.25, 0.5]))]);
    assert_eq!(model.link().inspect.as_deref(), Some("0.2500,0.5000"));
    assert_eq!(refused(&model.apply(Command::Inspect(Some([1.5, 0.0])))).len(), 1);
    assert_eq!(refused(&model.apply(Command::Inspect(Some([f32::NAN, 0.0])))).len(), 1);
    assert_eq!(model.inspected(), Some([0.25, 0.5]));
}

#[test]
fn links_are_commands_and_a_model_reads_its_own_link_back() {
    let mut model = Model::default();
    model.apply_all([
        Command::OpenLesson("address-modes".into()),
        Command::TryStep(0),
        Command::Assign(vec!["camera.radius=3".into()]),
        Command::Inspect(Some([0.125, 0.75])),
    ]);
    let link = model.link();
    let mut again = Model::default();
    let done = again.apply_all(link_commands(&Link::parse(&link.to_fragment())));
    assert!(refused(&done).is_empty(), "{done:?}");
    assert_eq!(again.state_json(), model.state_json());
    assert_eq!((again.lesson_index(), again.inspected()), (model.lesson_index(), model.inspected()));
}

#[test]
fn a_link_always_starts_from_the_book_state() {
    let mut model = Model::default();
    model.apply_all([Command::Assign(vec!["camera.radius=9".into()]), Command::Inspect(Some([0.5, 0.5]))]);
    model.apply_all(link_commands(&Link::parse("#scene=crate&set=camera.phi=1")));
    assert_eq!(model.state_json()["camera"]["radius"], model.topic().default_state()["camera"]["radius"]);
    assert_eq!(model.state_json()["camera"]["phi"], 1.0);
    assert_eq!(model.inspected(), None);
}

#[test]
fn malformed_links_open_the_first_topic_with_a_refusal_each() {
    let mut model = Model::default();
    model.apply(Command::SwitchTopic("filtering".into()));
    let done = model.apply_all(link_commands(&Link::parse("#scene=teapot&lesson=nowhere&set=camera.radios=1")));
    let reasons = refused(&done);
    assert_eq!(reasons.len(), 3, "{reasons:?}");
    assert!(reasons[0].contains("nowhere") && reasons[1].contains("teapot") && reasons[2].contains("radios"));
    assert_eq!((model.topic().id(), model.lesson_index()), (first_topic().id(), None));
    // A known lesson wins over the link's scene.
    model.apply_all(link_commands(&Link::parse("#scene=crate&lesson=magnification")));
    assert_eq!(model.topic().id(), "filtering");
}

#[test]
fn commands_are_serde_data() {
    let commands = vec![
        Command::OpenLesson("magnification".into()),
        Command::TryStep(1),
        Command::Assign(vec!["camera.radius=4".into()]),
        Command::Inspect(Some([0.5, 0.25])),
        Command::Clock(ClockCommand::SetTime(2.5)),
        Command::Reset,
    ];
    let text = serde_json::to_string(&commands).unwrap_or_default();
    assert!(
        text.starts_with(r#"[{"open_lesson":"magnification"},{"try_step":1},{"assign":["camera.radius=4"]}"#),
        "{text}"
    );
    let back: Vec<Command> = serde_json::from_str(&text).unwrap_or_default();
    assert_eq!(back, commands);
}

#[test]
fn the_journal_keeps_what_was_done_and_replays_it() {
    let mut model = Model::default();
    model.apply_all([
        Command::OpenLesson("minification".into()),
        Command::Assign(vec!["camera.radios=1".into()]),
        Command::Clock(ClockCommand::Advance(0.05)),
        Command::TryStep(0),
        Command::Inspect(Some([0.5, 0.5])),
    ]);
    let journal: Vec<Command> = model.journal().cloned().collect();
    assert_eq!(
        journal,
        [Command::OpenLesson("minification".into()), Command::TryStep(0), Command::Inspect(Some([0.5, 0.5]))],
        "not the refused one, not the frame's advance"
    );
    let mut replayed = Model::default();
    replayed.apply_all(journal);
    assert!(replayed.state().same_as(model.state()));
    for _ in 0..JOURNAL_LENGTH + 10 {
        model.apply(Command::Reset);
    }
    assert_eq!(model.journal().count(), JOURNAL_LENGTH);
}

#[test]
fn an_exercise_opens_its_topic_takes_answers_and_gives_a_verdict() {
    let mut model = Model::default();
    model.apply(Command::OpenLesson("minification".into()));
    let done = model.apply(Command::OpenExercise("surface-maths".into()));
    assert!(refused(&done).is_empty(), "{done:?}");
    assert!(done.contains(&Event::LessonLeft) && done.contains(&Event::ExerciseOpened("surface-maths")), "{done:?}");
    assert_eq!((model.topic().id(), model.lesson_index()), ("texture-coordinates", None));
    let checked = model.apply(Command::Check);
    assert!(matches!(&checked[..], [Event::Checked(verdict)] if !verdict.passed), "{checked:?}");
    // A typed answer that is no number is refused; a number is kept and clears the verdict.
    assert!(refused(&model.apply(Command::Work(vec!["s=soon".into()])))[0].starts_with("the answer: "));
    assert!(refused(&model.apply(Command::Work(vec!["speed=1".into()])))[0].contains("no field `speed`"));
    assert_eq!(model.apply(Command::Work(vec!["s=0.25".into()])), [Event::WorkChanged]);
    assert_eq!(model.exercise().map(|work| work.verdict.clone()), Some(None));
    assert_eq!(model.work_assignments(), ["s=0.25"]);
    // The solution passes; a new problem is a new triangle, unanswered.
    model.apply(Command::ShowSolution);
    let checked = model.apply(Command::Check);
    assert!(matches!(&checked[..], [Event::Checked(verdict)] if verdict.passed), "{checked:?}");
    model.apply(Command::NewProblem);
    assert_eq!(model.work_assignments(), ["attempt=1"]);
    assert_eq!(model.apply(Command::Hint), [Event::HintShown(1)]);
    // Leaving the topic leaves the exercise; without one, its commands are refused.
    let done = model.apply(Command::SwitchTopic("crate".into()));
    assert!(done.contains(&Event::ExerciseLeft), "{done:?}");
    assert_eq!(refused(&model.apply(Command::Check)), ["no exercise is being done"]);
    assert_eq!(refused(&model.apply(Command::OpenExercise("teapot".into()))), ["no exercise is called `teapot`"]);
}

#[test]
fn an_exercise_link_carries_the_work_and_opens_it_again() {
    let mut model = Model::default();
    model.apply_all([
        Command::OpenExercise("surface-maths".into()),
        Command::NewProblem,
        Command::Work(vec!["s=0.125".into(), "dp_du_x=-1.5".into()]),
        Command::Assign(vec!["perspective=false".into()]),
    ]);
    let link = model.link();
    assert_eq!(link.exercise.as_deref(), Some("surface-maths"));
    let read = Link::parse(&link.to_fragment());
    let mut opened = Model::default();
    let done = opened.apply_all(link_commands(&read));
    assert!(refused(&done).is_empty(), "{done:?}");
    assert_eq!(opened.exercise().map(|w| &w.work), model.exercise().map(|w| &w.work));
    assert!(opened.state().same_as(model.state()));
    assert_eq!(opened.address().exercise.as_deref(), Some("surface-maths"));
    // An unknown exercise is refused and the rest of the link opens as without it.
    let mut odd = Model::default();
    let done = odd.apply_all(link_commands(&Link::parse("#exercise=nope&scene=filtering")));
    assert_eq!(refused(&done), ["no exercise is called `nope`"]);
    assert_eq!((odd.topic().id(), odd.exercise().is_none()), ("filtering", true));
}

#[test]
fn a_check_by_picture_asks_for_its_pictures_and_gives_its_verdict_with_them() {
    let mut model = Model::default();
    let done = model.apply(Command::OpenExercise("fireball".into()));
    assert!(refused(&done).is_empty(), "{done:?}");
    let shader = model.state().to_json()["shader"].as_str().map(str::to_owned).unwrap_or_default();
    assert!(shader.contains("fn exercise_colour"), "the exercise starts with its code: {shader:?}");
    let asked = model.apply(Command::Check);
    let [Event::PicturesWanted { topic, frames }] = &asked[..] else { panic!("{asked:?}") };
    assert_eq!(*topic, "crate");
    assert!(frames.len() >= 2 && frames.iter().all(|f| f.student["shader"] == shader.as_str()), "{frames:?}");
    assert!(frames.iter().all(|f| f.reference["shader"] != shader.as_str()), "the reference draws the solution");
    let picture = texel_core::exercise::Finding {
        what: frames[0].what(),
        expected: "0.2 %".into(),
        given: "31.0%".into(),
        off_by: Some(0.31),
        region: None,
    };
    let judged = model.apply(Command::PicturesJudged(vec![picture.clone()]));
    assert!(matches!(&judged[..], [Event::Checked(v)] if !v.passed && v.findings == [picture.clone()]), "{judged:?}");
    // Only once per check.
    assert_eq!(refused(&model.apply(Command::PicturesJudged(Vec::new()))), ["no check is waiting for its pictures"]);
    model.apply(Command::Check);
    let judged = model.apply(Command::PicturesJudged(Vec::new()));
    assert!(matches!(&judged[..], [Event::Checked(v)] if v.passed), "{judged:?}");
    // With no code at all, the check fails whatever the pictures say.
    model.apply(Command::Assign(vec!["shader=\"\"".into()]));
    model.apply(Command::Check);
    let judged = model.apply(Command::PicturesJudged(Vec::new()));
    assert!(matches!(&judged[..], [Event::Checked(v)] if !v.passed), "{judged:?}");
    // The solution is the code; a link carries it.
    model.apply(Command::ShowSolution);
    let link = model.link();
    assert!(link.set.iter().any(|s| s.starts_with("shader=") && s.contains("flare_alpha_map")), "{link:?}");
}

/// A presentation remote walks the lecture: each try step, then the next
/// lesson; back one step is the lesson's start with the steps before it
/// taken again; back from a start is the previous lesson's last step.
#[test]
fn the_clicker_steps_through_try_steps_then_lessons() {
    let lessons = texel_topics::lessons();
    let mut model = Model::default();
    assert_eq!(refused(&model.apply(Command::Slide(SlideMove::Previous))), vec!["no lesson is being followed"]);
    model.apply(Command::Slide(SlideMove::Next));
    assert_eq!((model.lesson().map(|l| l.id), model.step()), (Some(lessons[0].id), 0));
    assert_eq!(
        refused(&model.apply(Command::Slide(SlideMove::Previous))),
        vec!["this is the start of the first lesson"]
    );
    // Every step of every lesson in order, and each step back gives the state the step forward had.
    let mut states = vec![(0, 0, model.state_json())];
    loop {
        let events = model.apply(Command::Slide(SlideMove::Next));
        if !refused(&events).is_empty() {
            assert_eq!(refused(&events), vec!["this is the last step of the last lesson"]);
            break;
        }
        let index = model.lesson_index().expect("a lesson");
        assert!(model.step() <= lessons[index].tries.len());
        states.push((index, model.step(), model.state_json()));
    }
    let steps: usize = lessons.iter().map(|lesson| lesson.tries.len() + 1).sum();
    assert_eq!(states.len(), steps, "every lesson's start and each try step");
    for (index, step, state) in states.iter().rev().skip(1) {
        model.apply(Command::Slide(SlideMove::Previous));
        assert_eq!((model.lesson_index(), model.step()), (Some(*index), *step));
        assert_eq!(&model.state_json(), state, "{} step {step}", lessons[*index].id);
    }
    model.apply(Command::Slide(SlideMove::Lesson(3)));
    assert_eq!((model.lesson().map(|l| l.id), model.step()), (Some(lessons[2].id), 0));
    let too_far = Command::Slide(SlideMove::Lesson(lessons.len() + 1));
    assert_eq!(refused(&model.apply(too_far)), vec![format!("the lecture has lessons 1 to {}", lessons.len())]);
    assert_eq!(refused(&model.apply(Command::Slide(SlideMove::Lesson(0)))).len(), 1);
}

#[test]
fn a_student_id_picks_the_problem_and_the_link_carries_it_with_the_hints_and_the_solution_shown() {
    let verdict_of = |events: &[Event]| {
        events.iter().find_map(|e| match e {
            Event::Checked(verdict) => Some(verdict.clone()),
            _ => None,
        })
    };
    let solved_link = |student: &str| {
        let mut model = Model::default();
        model.apply_all([
            Command::OpenExercise("surface-maths".into()),
            Command::Student(Some(student.into())),
            Command::Hint,
            Command::ShowSolution,
        ]);
        model.link()
    };
    // Two ids, two problems; each id's solved link passes for that id.
    let (a, b) = (solved_link("2024-0001"), solved_link("2024-0002"));
    assert_ne!(a.work, b.work, "the same problem for two students");
    assert_eq!((a.student.as_deref(), a.hints, a.solution_shown), (Some("2024-0001"), 1, true));
    let mut opened = Model::default();
    let done = opened.apply_all(link_commands(&Link::parse(&a.to_fragment())));
    assert!(refused(&done).is_empty(), "{done:?}");
    let work = opened.exercise().expect("the exercise");
    assert_eq!((work.hints, work.solution_shown, work.student.as_deref()), (1, true, Some("2024-0001")));
    assert!(verdict_of(&opened.apply(Command::Check)).is_some_and(|v| v.passed));
    // A classmate's link with the id changed fails, naming the problem.
    let mut borrowed = Link::parse(&a.to_fragment());
    borrowed.student = b.student.clone();
    let mut copied = Model::default();
    copied.apply_all(link_commands(&borrowed));
    let verdict = verdict_of(&copied.apply(Command::Check)).expect("a verdict");
    assert!(!verdict.passed && verdict.findings.iter().any(|f| f.what == crate::exercise::STUDENT), "{verdict:?}");
    // With an id, the problem is the id's: no other one.
    assert_eq!(refused(&copied.apply(Command::NewProblem)), [Refusal::StudentsProblem.to_string()]);
    // Leaving the exercise and opening it again keeps the record.
    let mut again = Model::default();
    again.apply_all([Command::OpenExercise("surface-maths".into()), Command::ShowSolution, Command::LeaveExercise]);
    again.apply(Command::OpenExercise("surface-maths".into()));
    assert!(again.link().solution_shown, "opening the exercise again cleared that its solution was shown");
    // No id, no record: the link says nothing of either.
    let mut plain = Model::default();
    plain.apply(Command::OpenExercise("surface-maths".into()));
    let link = plain.link();
    assert_eq!((link.student, link.hints, link.solution_shown), (None, 0, false));
}
