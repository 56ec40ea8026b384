//! The app presenting: starting and stopping, the remote's keys (in either
//! window), the laser pointer, sending the stage to the audience and, in
//! the audience window, following it (`crate::present` has the parts that
//! do not need the app).

use super::{Source, TexelApp};
use crate::present::presenter::Action;
use crate::present::stage_view::{self, Caption, Marks};
use crate::present::{self, Clicker, Presenting, Role};
use texel_model::present::{Message, Stage};
use texel_model::{ClockCommand, Command, SlideMove};
use texel_render::FrameInfo;

/// The native audience window's viewport.
#[cfg(not(target_arch = "wasm32"))]
fn audience_viewport_id() -> egui::ViewportId {
    egui::ViewportId::from_hash_of("texel_app::audience")
}

impl TexelApp {
    pub(crate) fn presenting(&self) -> bool {
        matches!(self.present, Role::Presenter(_))
    }

    /// What the audience view shows now, while presenting (the tests read it).
    pub fn stage(&self) -> Option<Stage> {
        let Role::Presenter(presenting) = &self.present else { return None };
        Some(Stage::of(&self.model, presenting.blank, presenting.laser, crate::i18n::language().code()))
    }

    pub(crate) fn is_audience(&self) -> bool {
        matches!(self.present, Role::Audience(_))
    }

    /// This window becomes the presenter's and the audience view opens
    /// (a second page of the site, or natively a second window).
    pub(crate) fn start_presenting(&mut self, since_ms: f64) {
        let mut presenting = Box::new(Presenting::new(since_ms));
        #[cfg(target_arch = "wasm32")]
        {
            use crate::platform::web::present as web;
            presenting.channel = web::Channel::open(wake);
            // An audience window already open (the presenter's page reloaded) says its size again.
            send_to_audience(&presenting, &Message::Hello);
            web::keep_view_in_address(web::View::Presenter(since_ms));
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let mut viewport = crate::viewport::SceneViewport::new(&self.gpu);
            viewport.interactive = false;
            presenting.audience = Some(viewport);
        }
        self.viewport.aspect = Some(presenting.picture_aspect());
        self.viewport.arrows_walk = false;
        self.present = Role::Presenter(presenting);
    }

    /// Present (the button, `P`): this window the presenter's, the audience view opened.
    pub(crate) fn begin_presenting(&mut self) {
        self.start_presenting(present::now_ms());
        self.open_audience();
    }

    /// Opens the audience page (web; natively its window is part of the app).
    pub(crate) fn open_audience(&mut self) {
        #[cfg(target_arch = "wasm32")]
        if !crate::platform::web::present::open_audience_window() {
            self.show_message(crate::i18n::ui().presenter_audience_waiting.to_owned());
        }
    }

    pub(crate) fn stop_presenting(&mut self) {
        if let Role::Presenter(presenting) = &self.present {
            send_to_audience(presenting, &Message::Bye);
        }
        #[cfg(target_arch = "wasm32")]
        crate::platform::web::present::keep_view_in_address(crate::platform::web::present::View::Alone);
        self.viewport.aspect = None;
        self.viewport.arrows_walk = true;
        self.present = Role::Alone;
    }

    /// The start of a presenter's frame: what the audience said, the
    /// remote's keys, the laser pointer.
    pub(super) fn presenter_input(&mut self, ctx: &egui::Context) {
        let Role::Presenter(mut presenting) = std::mem::take(&mut self.present) else { return };
        #[cfg_attr(not(target_arch = "wasm32"), allow(unused_mut))]
        let mut keys = Clicker::pressed(ctx);
        #[cfg(target_arch = "wasm32")]
        for text in presenting.channel.as_ref().map(|channel| channel.take()).unwrap_or_default() {
            match Message::from_text(&text) {
                Some(Message::Hello) => presenting.sent = None,
                Some(Message::Picture { width, height }) => presenting.audience_screen = Some((width, height)),
                Some(Message::Key(name)) => keys.extend(egui::Key::from_name(&name)),
                _ => {}
            }
        }
        for key in keys {
            if let Some(clicker) = Clicker::of_key(key) {
                self.clicker(&mut presenting, clicker);
            }
        }
        if !presenting.digits.is_empty()
            && crate::clock::now_seconds() - presenting.digits_at > present::DIGITS_WAIT_SECONDS
        {
            self.jump_to_lesson(&mut presenting);
        }
        presenting.laser = self.laser(ctx, &presenting);
        self.viewport.aspect = Some(presenting.picture_aspect());
        self.present = Role::Presenter(presenting);
    }

    /// Where the laser pointer is: the pointer over the small copy, or over
    /// the picture while L is held.
    fn laser(&self, ctx: &egui::Context, presenting: &Presenting) -> Option<[f32; 2]> {
        let pointer = ctx.input(|i| i.pointer.hover_pos())?;
        let inside = |rect: egui::Rect| {
            let at = [(pointer.x - rect.min.x) / rect.width(), (pointer.y - rect.min.y) / rect.height()];
            at.iter().all(|c| (0.0..=1.0).contains(c)).then_some(at)
        };
        let over_copy = presenting.copy_rect.and_then(|copy| inside(stage_view::layout(copy).0));
        let holding = !ctx.egui_wants_keyboard_input() && ctx.input(|i| i.key_down(egui::Key::L));
        over_copy.or_else(|| {
            holding.then(|| inside(crate::viewport::letterbox(self.viewport_rect, self.viewport.aspect))).flatten()
        })
    }

    /// What a remote's key does.
    fn clicker(&mut self, presenting: &mut Presenting, clicker: Clicker) {
        match clicker {
            Clicker::Next => {
                self.send(vec![Command::Slide(SlideMove::Next)], Source::Panel);
            }
            Clicker::Previous => {
                self.send(vec![Command::Slide(SlideMove::Previous)], Source::Panel);
            }
            Clicker::Blank => presenting.blank = !presenting.blank,
            Clicker::FullScreen => full_screen(presenting),
            Clicker::Inspector => {
                let point = match self.model.inspected() {
                    Some(_) => None,
                    None => Some(self.model.lesson().and_then(|lesson| lesson.inspect).unwrap_or([0.5, 0.5])),
                };
                self.send(vec![Command::Inspect(point)], Source::Panel);
            }
            Clicker::Digit(digit) => {
                if presenting.digits.len() < 3 {
                    presenting.digits.push(char::from(b'0' + digit));
                }
                presenting.digits_at = crate::clock::now_seconds();
            }
            Clicker::Enter => self.jump_to_lesson(presenting),
        }
    }

    fn jump_to_lesson(&mut self, presenting: &mut Presenting) {
        let digits = std::mem::take(&mut presenting.digits);
        if let Ok(number) = digits.parse::<usize>() {
            self.send(vec![Command::Slide(SlideMove::Lesson(number))], Source::Panel);
        }
    }

    /// The presenter's panel, on the right of the picture.
    pub(super) fn presenter_panel(&mut self, ui: &mut egui::Ui) {
        let Role::Presenter(mut presenting) = std::mem::take(&mut self.present) else { return };
        let picture = self.viewport.texture_id();
        let mut actions = Vec::new();
        // The picture keeps most of the window; long notes wrap.
        let max = (ui.available_width() * 0.4).max(260.0);
        egui::Panel::right("texel_app::presenter").resizable(true).default_size(340.0).max_size(max).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                actions = present::presenter::ui(ui, &self.model, &mut presenting, picture, present::now_ms());
            });
        });
        self.present = Role::Presenter(presenting);
        for action in actions {
            let Role::Presenter(presenting) = &mut self.present else { return };
            match action {
                Action::Stop => self.stop_presenting(),
                Action::OpenAudience => self.open_audience(),
                Action::Blank => presenting.blank = !presenting.blank,
                Action::FullScreen => full_screen(presenting),
                Action::RestartTimer => {
                    presenting.since_ms = present::now_ms();
                    #[cfg(target_arch = "wasm32")]
                    crate::platform::web::present::keep_view_in_address(
                        crate::platform::web::present::View::Presenter(presenting.since_ms),
                    );
                }
            }
        }
    }

    /// The end of a presenter's frame: the stage to the audience when it
    /// changed (a running clock's time a few times a second), and natively
    /// the audience window.
    pub(super) fn presenter_output(&mut self, ctx: &egui::Context) {
        let Role::Presenter(mut presenting) = std::mem::take(&mut self.present) else { return };
        let now = crate::clock::now_seconds();
        let stage = Stage::of(&self.model, presenting.blank, presenting.laser, crate::i18n::language().code());
        let changed = presenting.sent.as_ref().is_none_or(|sent| !sent.same_but_time(&stage));
        let time_due = stage.playing && now - presenting.sent_at > present::TIME_RESEND_SECONDS;
        if changed || time_due {
            send_to_audience(&presenting, &Message::Stage(stage.clone()));
            presenting.sent = Some(stage);
            presenting.sent_at = now;
        }
        #[cfg(not(target_arch = "wasm32"))]
        let closed = self.native_audience(ctx, &mut presenting);
        #[cfg(target_arch = "wasm32")]
        {
            let _ = ctx;
            let report = serde_json::json!({
                "view": "presenter",
                "lesson": self.model.lesson().map(|lesson| lesson.id),
                "step": self.model.step(),
                "link": self.current_link().to_fragment(),
                "blank": presenting.blank,
                "laser": presenting.laser,
                "audience": presenting.audience_screen,
                "digits": presenting.digits,
            });
            crate::platform::web::report::report_present(Some(report.to_string()));
        }
        self.present = Role::Presenter(presenting);
        #[cfg(not(target_arch = "wasm32"))]
        if closed {
            self.stop_presenting();
        }
    }

    /// Natively: the audience window, a second egui viewport of this app,
    /// drawing the scene again at its own size; its keys are the remote's
    /// too. Returns whether the user closed it (presenting then stops).
    #[cfg(not(target_arch = "wasm32"))]
    fn native_audience(&mut self, ctx: &egui::Context, presenting: &mut Presenting) -> bool {
        let Some(mut viewport) = presenting.audience.take() else { return false };
        let builder = egui::ViewportBuilder::default()
            .with_title(crate::i18n::ui().audience_window_title)
            .with_inner_size([1280.0, 720.0])
            .with_fullscreen(presenting.full_screen);
        let caption = Caption::of(&self.model);
        let marks = Marks { inspect: self.model.inspected(), laser: presenting.laser, blank: presenting.blank };
        let frame = FrameInfo { time: self.model.clock().time, interactive: true };
        let (keys, closed, screen, shown) =
            ctx.show_viewport_immediate(audience_viewport_id(), builder, |ui, class| {
                let ppp = ui.ctx().pixels_per_point();
                let screen = ui.ctx().content_rect();
                let shown =
                    egui::CentralPanel::default().frame(egui::Frame::NONE.fill(egui::Color32::BLACK)).show(ui, |ui| {
                        let scene = (&self.gpu, &self.render_state, self.scene.as_mut(), &self.default_camera);
                        audience_stage(ui, &mut viewport, scene, frame, &caption, &marks)
                    });
                let closed = ui.input(|i| i.viewport().close_requested());
                let size = ((screen.width() * ppp) as u32, (screen.height() * ppp) as u32);
                // Embedded (a backend with one window) it shares the presenter's input: its keys are already taken.
                let keys =
                    if class == egui::ViewportClass::EmbeddedWindow { Vec::new() } else { Clicker::pressed(ui.ctx()) };
                (keys, closed, size, shown.inner)
            });
        if let Err(err) = shown {
            self.show_message(err.to_string());
        }
        presenting.audience = Some(viewport);
        presenting.audience_screen = Some(screen);
        for key in keys {
            if let Some(clicker) = Clicker::of_key(key) {
                self.clicker(presenting, clicker);
            }
        }
        closed
    }

    /// This window is the audience's: start listening and say hello.
    #[cfg(target_arch = "wasm32")]
    pub(crate) fn become_audience(&mut self) {
        self.viewport.interactive = false;
        let audience = Box::new(present::Audience {
            stage: None,
            told: None,
            hello_at: f64::NEG_INFINITY,
            hint_from: crate::clock::now_seconds(),
            #[cfg(target_arch = "wasm32")]
            channel: crate::platform::web::present::Channel::open(wake),
        });
        self.present = Role::Audience(audience);
    }

    /// The audience window's whole frame (web): follow the presenter's
    /// stage, pass the remote's keys on, draw the stage full-window.
    pub(super) fn audience_frame(&mut self, ui: &mut egui::Ui) {
        let Role::Audience(mut audience) = std::mem::take(&mut self.present) else { return };
        let ctx = ui.ctx().clone();
        let now = crate::clock::now_seconds();
        #[cfg(target_arch = "wasm32")]
        {
            use crate::platform::web::present as web;
            let channel = audience.channel.as_ref();
            for text in channel.map(|channel| channel.take()).unwrap_or_default() {
                match Message::from_text(&text) {
                    Some(Message::Stage(stage)) => {
                        self.follow_stage(&ctx, &stage);
                        audience.stage = Some(stage);
                    }
                    Some(Message::FullScreen) => {
                        // The browser allows it only after a key or click here: the hint says so.
                        web::toggle_full_screen();
                        audience.hint_from = now;
                    }
                    Some(Message::Bye) => audience.stage = None,
                    // A presenter (re)started: it needs this window's size again.
                    Some(Message::Hello) => audience.told = None,
                    _ => {}
                }
            }
            if audience.stage.is_none() && now - audience.hello_at > present::HELLO_SECONDS {
                audience.hello_at = now;
                if let Some(channel) = channel {
                    channel.send(&Message::Hello.to_text());
                }
                ctx.request_repaint_after(std::time::Duration::from_secs_f64(present::HELLO_SECONDS));
            }
            let double_click = ctx.input(|i| i.pointer.button_double_clicked(egui::PointerButton::Primary));
            for key in Clicker::pressed(&ctx) {
                if key == egui::Key::F {
                    web::toggle_full_screen();
                } else if let Some(channel) = channel {
                    channel.send(&Message::Key(key.name().to_owned()).to_text());
                }
            }
            if double_click {
                web::toggle_full_screen();
            }
        }
        let interval = self.last_frame_at.map_or(0.0, |last| now - last);
        self.last_frame_at = Some(now);
        if self.scene.is_animated() {
            self.model.apply(Command::Clock(ClockCommand::Advance(interval as f32)));
        }
        let stage = audience.stage.clone();
        let marks = stage.as_ref().map_or(Marks::default(), |stage| Marks {
            inspect: stage.inspect,
            laser: stage.laser,
            blank: stage.blank,
        });
        let caption = Caption::of(&self.model);
        let frame = FrameInfo { time: self.model.clock().time, interactive: true };
        let shown = egui::CentralPanel::default().frame(egui::Frame::NONE.fill(egui::Color32::BLACK)).show(ui, |ui| {
            let scene = (&self.gpu, &self.render_state, self.scene.as_mut(), &self.default_camera);
            audience_stage(ui, &mut self.viewport, scene, frame, &caption, &marks)
        });
        if let Err(err) = shown.inner {
            self.show_message(err.to_string());
        }
        let text = crate::i18n::ui();
        let screen = ctx.content_rect();
        #[cfg(target_arch = "wasm32")]
        let full_screen = crate::platform::web::present::is_full_screen();
        #[cfg(not(target_arch = "wasm32"))]
        let full_screen = false;
        let hint = match &stage {
            None => Some(text.audience_waiting),
            Some(_) if !full_screen && now - audience.hint_from < 8.0 => Some(text.audience_full_screen_hint),
            Some(_) => None,
        };
        if let Some(hint) = hint {
            let painter = ctx.layer_painter(egui::LayerId::new(
                egui::Order::Foreground,
                egui::Id::unique("texel_app::audience_hint"),
            ));
            let at = screen.left_top() + egui::vec2(16.0, 16.0);
            let galley =
                painter.layout_no_wrap(hint.to_owned(), egui::FontId::proportional(18.0), egui::Color32::WHITE);
            painter.rect_filled(
                egui::Rect::from_min_size(at, galley.size()).expand(8.0),
                6.0,
                egui::Color32::from_black_alpha(200),
            );
            painter.galley(at, galley, egui::Color32::WHITE);
            ctx.request_repaint_after(std::time::Duration::from_secs(1));
        }
        let ppp = ctx.pixels_per_point();
        let size = ((screen.width() * ppp).round() as u32, (screen.height() * ppp).round() as u32);
        #[cfg(target_arch = "wasm32")]
        {
            if audience.told != Some(size)
                && let Some(channel) = &audience.channel
            {
                channel.send(&Message::Picture { width: size.0, height: size.1 }.to_text());
            }
            let report = serde_json::json!({
                "view": "audience",
                "following": stage.is_some(),
                "lesson": self.model.lesson().map(|lesson| lesson.id),
                "step": stage.as_ref().map_or(0, |stage| stage.step),
                "link": self.current_link().to_fragment(),
                "camera": self.model.state_json().get("camera"),
                "blank": marks.blank,
                "laser": marks.laser,
                "inspect": marks.inspect,
                "screen": size,
                "caption": caption.title,
                "time": self.model.clock().time,
            });
            crate::platform::web::report::report_present(Some(report.to_string()));
        }
        audience.told = Some(size);
        if self.scene.is_animated() && self.model.clock().playing {
            ctx.request_repaint();
        }
        self.present = Role::Audience(audience);
    }

    /// The audience's model to the presenter's stage, by commands; the language follows too.
    #[cfg(target_arch = "wasm32")]
    fn follow_stage(&mut self, ctx: &egui::Context, stage: &Stage) {
        if let Some(language) = crate::i18n::Language::from_tag(&stage.language)
            && language != crate::i18n::language()
        {
            crate::i18n::set_language(language);
            crate::fonts::ensure_language(ctx, language);
        }
        let commands = stage.commands_for(&self.model);
        if !commands.is_empty() {
            self.send(commands, Source::Link);
        }
    }
}

/// What the audience's picture is drawn with: the device, egui's renderer, the scene, its default camera.
type AudienceScene<'a> = (
    &'a texel_render::GpuContext,
    &'a egui_wgpu::RenderState,
    &'a mut dyn texel_render::Scene,
    &'a texel_core::camera::OrbitCamera,
);

/// The stage in `ui`: the scene drawn by `viewport` in the picture's part,
/// the caption and the marks over it.
fn audience_stage(
    ui: &mut egui::Ui,
    viewport: &mut crate::viewport::SceneViewport,
    (gpu, render_state, scene, default_camera): AudienceScene<'_>,
    frame: FrameInfo,
    caption: &Caption,
    marks: &Marks,
) -> Result<(u32, u32), texel_render::RenderError> {
    let stage = ui.available_rect_before_wrap();
    let (picture, _) = stage_view::layout(stage);
    let mut inside = ui.new_child(egui::UiBuilder::new().max_rect(picture));
    // The audience's inspector only marks the point (the presenter's panel has the report).
    let mut inspector = crate::panels::inspector::Inspector::default();
    let shown = viewport.show(&mut inside, (gpu, render_state), scene, frame, default_camera, &mut inspector);
    stage_view::paint(ui.painter(), stage, None, caption, marks);
    shown
}

fn send_to_audience(presenting: &Presenting, message: &Message) {
    #[cfg(target_arch = "wasm32")]
    if let Some(channel) = &presenting.channel {
        channel.send(&message.to_text());
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (presenting, message);
}

/// The audience window full screen, or not.
fn full_screen(presenting: &mut Presenting) {
    #[cfg(target_arch = "wasm32")]
    send_to_audience(presenting, &Message::FullScreen);
    #[cfg(not(target_arch = "wasm32"))]
    {
        presenting.full_screen = !presenting.full_screen;
    }
}

/// A message arrived: draw a frame to take it.
#[cfg(target_arch = "wasm32")]
fn wake() {
    if let Some(ctx) = crate::platform::web::context::egui_context() {
        ctx.request_repaint();
    }
}
