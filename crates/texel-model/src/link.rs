//! A link as commands: the lesson it names (or the topic, from its book
//! state), then its `set=` assignments and its inspected point. An unknown
//! lesson or topic is refused with a notice and the first topic opens.

use texel_core::link::Link;

use crate::{Command, first_topic};

/// What opening `link` asks, in order: [`crate::Model::apply_all`] them.
/// (Parts that are not Texel Lab's are the caller's to tell: `link.ignored`.)
pub fn link_commands(link: &Link) -> Vec<Command> {
    let mut commands = Vec::new();
    // An exercise opens its topic at its start; then the link's settings and work.
    if let Some(id) = link.exercise.as_deref().filter(|id| texel_topics::exercise::find(id).is_some()) {
        commands.push(Command::OpenExercise(id.to_owned()));
        commands.push(Command::Inspect(None));
        if link.student.is_some() {
            commands.push(Command::Student(link.student.clone()));
        }
        if !link.set.is_empty() {
            commands.push(Command::Assign(link.set.clone()));
        }
        if !link.work.is_empty() {
            commands.push(Command::Work(link.work.clone()));
        }
        if link.hints > 0 || link.solution_shown {
            commands.push(Command::Recorded { hints: link.hints as usize, solution_shown: link.solution_shown });
        }
        commands.extend(link.inspect_point().map(|point| Command::Inspect(Some(point))));
        return commands;
    }
    // Refused, for its notice; the rest of the link opens as without it.
    commands.extend(link.exercise.as_ref().map(|id| Command::OpenExercise(id.clone())));
    commands.push(Command::LeaveExercise);
    let lesson = link.lesson.as_deref();
    let known_lesson = lesson.and_then(texel_topics::lesson::find).is_some();
    if let Some(id) = lesson.filter(|_| known_lesson) {
        commands.push(Command::OpenLesson(id.to_owned()));
    } else {
        // Refused, for its notice: the first topic or the link's opens instead.
        commands.extend(lesson.map(|id| Command::OpenLesson(id.to_owned())));
        commands.push(Command::LeaveLesson);
        let first = first_topic().id();
        match link.scene.as_deref() {
            Some(scene) if texel_topics::find(scene).is_some() => commands.push(Command::SwitchTopic(scene.to_owned())),
            Some(scene) => {
                commands.push(Command::SwitchTopic(scene.to_owned()));
                commands.push(Command::SwitchTopic(first.to_owned()));
            }
            None => commands.push(Command::SwitchTopic(first.to_owned())),
        }
        // From the book state, even where that topic was open.
        commands.push(Command::Reset);
        commands.push(Command::Inspect(None));
    }
    if !link.set.is_empty() {
        commands.push(Command::Assign(link.set.clone()));
    }
    if let Some(point) = link.inspect_point() {
        commands.push(Command::Inspect(Some(point)));
    }
    commands
}
