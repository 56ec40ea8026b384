//! Where the app is: opening a link (the page's address, the command line,
//! the back and forward buttons), the address bar's history, the link to
//! what is on screen, and the saved form a reload reads back.

use super::TexelApp;
use crate::panels::{self, animation::AnimationClock};
use crate::session::{self, Saved};
use texel_core::link::Link;
use texel_render::SceneEntry;
use texel_topics::lesson as lessons;
use texel_topics::lessons as all_lessons;
use texel_topics::registry;

/// What a link resolves to, and what in it could not be used.
pub(super) struct Resolved {
    pub entry: &'static SceneEntry,
    pub lesson: Option<usize>,
    pub notices: Vec<String>,
}

/// The scene and lesson `link` names; an unknown one falls back to the first
/// scene (or no lesson) with a notice, as do parts that are not Texel Lab's.
pub(super) fn resolve(link: &Link) -> Resolved {
    let mut notices = Vec::new();
    let lesson = link.lesson.as_deref().and_then(|id| {
        let found = lessons::find(id);
        if found.is_none() {
            notices.push(crate::i18n::fill(crate::i18n::ui().msg_unknown_lesson, &[&id]));
        }
        found
    });
    let scene = lesson.map(|(_, lesson)| lesson.scene).or(link.scene.as_deref());
    let entry = match scene.map(registry::find) {
        Some(Ok(entry)) => entry,
        Some(Err(err)) => {
            notices.push(err.to_string());
            registry::first()
        }
        None => registry::first(),
    };
    if !link.ignored.is_empty() {
        notices.push(crate::i18n::fill(crate::i18n::ui().msg_link_parts, &[&link.ignored.join("&")]));
    }
    Resolved { entry, lesson: lesson.map(|(index, _)| index), notices }
}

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
            let link = Link { scene: Some(saved.scene.clone()), lesson: saved.lesson.clone(), ..Link::default() };
            (link, Some(saved), None)
        }
        None => (link.clone(), None, None),
    }
}

impl TexelApp {
    /// The link's lesson state, its `set=` assignments and inspected point,
    /// on the scene that is open (the resolved one).
    pub(super) fn apply_link(&mut self, link: &Link, resolved: &Resolved) {
        for notice in &resolved.notices {
            self.show_message(notice.clone());
        }
        self.lecture.current = resolved.lesson;
        let lesson = resolved.lesson.and_then(|index| all_lessons().get(index).copied());
        let lesson_set = lesson.filter(|lesson| lesson.scene == self.entry.name).map_or(&[][..], |lesson| lesson.set);
        if let Err(err) = texel_render::scene::apply_assignments(self.scene.as_mut(), lesson_set) {
            self.show_message(crate::i18n::fill(crate::i18n::ui().msg_lesson_state, &[&err]));
        }
        if let Err(err) = texel_render::scene::apply_assignments(self.scene.as_mut(), &link.set) {
            self.show_message(crate::i18n::fill(crate::i18n::ui().msg_link_state, &[&err]));
        }
        self.inspector =
            panels::inspector::Inspector::at(link.inspect_point().or(lesson.and_then(|lesson| lesson.inspect)));
    }

    /// Goes where `link` says (the back or forward button, an edited address).
    #[cfg(target_arch = "wasm32")]
    pub(super) fn navigate(&mut self, link: &Link) {
        let resolved = resolve(link);
        if resolved.entry.name == self.entry.name {
            self.scene.reset();
            self.clock = AnimationClock::default();
        } else {
            self.switch_to(resolved.entry);
        }
        self.apply_link(link, &resolved);
        self.shown_address = session::address_of(link).to_fragment();
    }

    /// The address bar follows the scene and lesson: a change is a new
    /// history entry, so the browser's back button returns to the one before.
    pub(super) fn update_link(&mut self) {
        let address = Link {
            scene: Some(self.entry.name.to_owned()),
            lesson: self.lecture.current.map(|index| all_lessons()[index].id.to_owned()),
            ..Link::default()
        };
        let fragment = address.to_fragment();
        if fragment != self.shown_address {
            self.shown_address = fragment;
            #[cfg(target_arch = "wasm32")]
            crate::web::push_address(&address);
        }
    }

    /// The back and forward buttons (and an address typed by hand) change the
    /// page's fragment: open what it names.
    #[cfg(target_arch = "wasm32")]
    pub(super) fn follow_address_bar(&mut self) {
        let hash = crate::web::location_hash();
        let link = Link::parse(&hash);
        if session::address_of(&link).to_fragment() != self.shown_address
            && (link != Link::default() || !self.shown_address.is_empty())
        {
            self.navigate(&link);
        }
    }

    /// The link to exactly what is on screen.
    pub fn current_link(&self) -> Link {
        session::link_to(self.entry, self.lecture.current, &self.scene.state_json(), self.inspector.point())
    }

    /// What a reload brings back.
    pub fn saved(&self) -> Saved {
        Saved {
            version: session::SAVED_VERSION,
            scene: self.entry.name.to_owned(),
            lesson: self.lecture.current.map(|index| all_lessons()[index].id.to_owned()),
            language: self.chosen_language.map(|language| language.code().to_owned()),
            state: self.scene.state_json(),
            time: self.clock.time,
            address: self.shown_address.clone(),
        }
    }

    /// Back to the book's values everywhere: the first scene, no lesson, the
    /// browser's language, egui's panel layout, and nothing saved.
    pub(super) fn reset_everything(&mut self, ctx: &egui::Context) {
        self.lecture.current = None;
        if self.entry.name == registry::first().name {
            self.scene.reset();
            self.clock = AnimationClock::default();
            self.update_link();
        } else {
            self.switch_to(registry::first());
        }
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

    #[test]
    fn malformed_links_open_the_defaults_with_a_notice() {
        let resolved = resolve(&Link::parse("#scene=teapot&lesson=nowhere&zzz"));
        assert_eq!(resolved.entry.name, registry::first().name);
        assert_eq!(resolved.lesson, None);
        assert_eq!(resolved.notices.len(), 3, "{:?}", resolved.notices);
        let resolved = resolve(&Link::parse("#lesson=magnification"));
        assert!(resolved.notices.is_empty());
        assert_eq!(Some(resolved.entry.name), lessons::find("magnification").map(|(_, lesson)| lesson.scene));
    }
}
