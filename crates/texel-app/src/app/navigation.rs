//! Where the app is: opening a link (the page's address, the command line,
//! the back and forward buttons), the address bar's history, the link to
//! what is on screen, and the saved form a reload reads back.

use super::{Source, TexelApp};
use crate::session::{self, Saved};
use texel_core::link::Link;
use texel_model::{Command, Event, refusals};

/// Which link the app opens: the page's own (a shared link), or what was
/// saved when the page was last open at this address (a reload). A saved
/// form that cannot be read is dropped with a notice.
pub(super) fn starting_point(link: &Link, stored: Option<String>) -> (Link, Option<Saved>, Option<String>) {
    let saved = match stored.map(|text| Saved::from_text(&text)) {
        Some(Ok(saved)) => Some(saved),
        Some(Err(err)) => {
            let notice = crate::i18n::fill(crate::i18n::ui().msg_saved_dropped, &[&err]);
            return (link.clone(), None, Some(notice));
        }
        None => None,
    };
    let reload =
        |saved: &Saved| link.is_empty() || (session::address_of(link) == *link && Link::parse(&saved.address) == *link);
    match saved.filter(reload) {
        Some(saved) => {
            let link = Link {
                scene: Some(saved.scene.clone()),
                lesson: saved.lesson.clone(),
                exercise: saved.exercise.clone(),
                work: saved.work.clone(),
                student: saved.student.clone(),
                hints: saved.hints,
                solution_shown: saved.solution_shown,
                ..Link::default()
            };
            (link, Some(saved), None)
        }
        None => (link.clone(), None, None),
    }
}

impl TexelApp {
    /// What opening `link` could not use: its refusals (`events`, from
    /// [`texel_model::Model::apply_all`]), and parts that are not Texel Lab's.
    pub(super) fn show_link_notices(&mut self, link: &Link, events: &[Event]) {
        let notices: Vec<String> =
            refusals(events).map(|refusal| super::commands::notice(refusal, Source::Link)).collect();
        for notice in notices {
            self.show_message(notice);
        }
        if !link.ignored.is_empty() {
            self.show_message(crate::i18n::fill(crate::i18n::ui().msg_link_parts, &[&link.ignored.join("&")]));
        }
    }

    /// Goes where `link` says (the back or forward button, an edited address).
    #[cfg(target_arch = "wasm32")]
    pub(super) fn navigate(&mut self, link: &Link) {
        // The address bar already shows it: no new history entry.
        self.shown_address = session::address_of(link).to_fragment();
        self.send(texel_model::link_commands(link), Source::Link);
        self.show_link_notices(link, &[]);
    }

    /// The address bar follows the topic and lesson: a change is a new
    /// history entry, so the browser's back button returns to the one before.
    pub(super) fn update_link(&mut self) {
        let address = self.model.address();
        let fragment = address.to_fragment();
        if fragment != self.shown_address {
            self.shown_address = fragment;
            #[cfg(target_arch = "wasm32")]
            crate::platform::web::history::push_address(&address);
        }
    }

    /// The back and forward buttons (and an address typed by hand) change the
    /// page's fragment: open what it names.
    #[cfg(target_arch = "wasm32")]
    pub(super) fn follow_address_bar(&mut self) {
        let hash = crate::platform::web::history::location_hash();
        let link = Link::parse(&hash);
        if session::address_of(&link).to_fragment() != self.shown_address
            && (link != Link::default() || !self.shown_address.is_empty())
        {
            self.navigate(&link);
        }
    }

    /// The link to exactly what is on screen.
    pub fn current_link(&self) -> Link {
        self.model.link()
    }

    /// What a reload brings back.
    pub fn saved(&self) -> Saved {
        Saved {
            version: session::SAVED_VERSION,
            scene: self.model.topic().id().to_owned(),
            lesson: self.model.lesson().map(|lesson| lesson.id.to_owned()),
            language: self.chosen_language.map(|language| language.code().to_owned()),
            state: self.model.state_json(),
            time: self.model.clock().time,
            address: self.shown_address.clone(),
            exercise: self.model.exercise().map(|work| work.exercise().id.to_owned()),
            work: self.model.work_assignments(),
            student: self.model.exercise().and_then(|work| work.student.clone()),
            hints: self.model.exercise().map_or(0, |work| work.hints as u32),
            solution_shown: self.model.exercise().is_some_and(|work| work.solution_shown),
            book_frame: self.book_frame,
        }
    }

    /// Back to the book's values everywhere: the first topic, no lesson, the
    /// browser's language, egui's panel layout, and nothing saved.
    pub(super) fn reset_everything(&mut self, ctx: &egui::Context) {
        let first = texel_model::first_topic().id().to_owned();
        self.send(
            vec![Command::LeaveExercise, Command::LeaveLesson, Command::SwitchTopic(first), Command::Reset],
            Source::Panel,
        );
        self.chosen_language = None;
        crate::i18n::set_language(crate::i18n::preferred_language());
        ctx.memory_mut(|memory| *memory = Default::default());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn saved_at(address: &str) -> String {
        Saved {
            version: session::SAVED_VERSION,
            scene: "filtering".into(),
            lesson: None,
            language: None,
            state: serde_json::json!({}),
            time: 0.0,
            address: address.into(),
            exercise: None,
            work: Vec::new(),
            student: None,
            hints: 0,
            solution_shown: false,
            book_frame: false,
        }
        .to_text()
    }

    #[test]
    fn a_reload_gets_the_saved_state_and_a_shared_link_wins() {
        let (link, saved, notice) = starting_point(&Link::default(), Some(saved_at("#scene=filtering")));
        assert_eq!((link.scene.as_deref(), saved.is_some(), notice), (Some("filtering"), true, None));
        let here = Link::parse("#scene=filtering");
        assert!(starting_point(&here, Some(saved_at("#scene=filtering"))).1.is_some(), "a reload");
        let shared = Link::parse("#scene=filtering&set=camera.radius=3");
        let (link, saved, _) = starting_point(&shared, Some(saved_at("#scene=filtering")));
        assert_eq!((link, saved), (shared, None), "a shared link's settings win");
        let other = Link::parse("#scene=crate");
        assert!(starting_point(&other, Some(saved_at("#scene=filtering"))).1.is_none(), "another address");
    }

    #[test]
    fn a_corrupt_saved_form_gives_the_defaults_and_a_notice() {
        let (link, saved, notice) = starting_point(&Link::default(), Some("{\"version\": 1, \"scene\": ".into()));
        assert_eq!((link, saved), (Link::default(), None));
        assert!(notice.is_some_and(|notice| notice.contains("could not be read")));
        let (_, saved, notice) = starting_point(&Link::default(), Some(r#"{"version":0}"#.into()));
        assert!(saved.is_none() && notice.is_some(), "an older version is dropped");
    }
}
