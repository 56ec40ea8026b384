//! The 3D viewport: turns pointer and touch input into camera moves,
//! renders the scene into its target at the viewport's pixel size, and
//! shows that target through egui.

use texel_core::camera::OrbitCamera;
use texel_render::target::DisplayBlit;
use texel_render::{FrameInfo, GpuContext, RenderError, RenderTarget, Scene};

/// Radius factor per point of wheel scrolling.
const WHEEL_ZOOM_PER_POINT: f32 = 0.0015;

pub struct SceneViewport {
    target: Option<RenderTarget>,
    texture_id: Option<egui::TextureId>,
    /// Only on devices that cannot view the sRGB target as Unorm (WebGL2).
    blit: Option<DisplayBlit>,
    /// The scene's GPU time, where the device has timestamp queries.
    timer: Option<texel_render::gpu_timer::GpuTimer>,
    long_press: crate::long_press::LongPress,
    /// The picture's width over its height, letterboxed in the space given
    /// (the presenter frames its picture as the audience's); none: all of it.
    pub aspect: Option<f32>,
    /// Input moves the camera and inspects (the audience view takes none).
    pub interactive: bool,
    /// The arrow keys walk a first-person camera (a presenter's remote sends them to the lecture instead).
    pub arrows_walk: bool,
    /// Times the scene on the GPU: only while the overlay shows the figure
    /// (two passes, a resolve, a copy and a read-back a frame, for nothing
    /// when nobody looks; docs/benchmark-causes.md).
    pub times_gpu: bool,
}

impl SceneViewport {
    pub fn new(gpu: &GpuContext) -> Self {
        let blit = (!gpu.caps.view_formats).then(|| DisplayBlit::new(gpu));
        let timer = texel_render::gpu_timer::GpuTimer::new(gpu, "texel_app::viewport");
        Self {
            target: None,
            texture_id: None,
            blit,
            timer,
            long_press: Default::default(),
            aspect: None,
            interactive: true,
            arrows_walk: true,
            times_gpu: false,
        }
    }

    /// The scene's latest GPU time in ms (a few frames late).
    pub fn gpu_ms(&mut self, gpu: &GpuContext) -> Option<f64> {
        self.timer.as_mut()?.poll(gpu)
    }

    pub fn has_gpu_timer(&self) -> bool {
        self.timer.is_some()
    }

    /// The texture the scene was last drawn into, as egui shows it (the presenter's small copy).
    pub fn texture_id(&self) -> Option<egui::TextureId> {
        self.texture_id
    }

    /// Lays out the viewport in the rest of `ui`, renders `scene` and shows it.
    /// Returns the target's size in pixels; a click with the inspector on
    /// (or a long press) inspects the pixel under it, after this frame's render.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        (gpu, render_state): (&GpuContext, &egui_wgpu::RenderState),
        scene: &mut dyn Scene,
        frame: FrameInfo,
        default_camera: &OrbitCamera,
        inspector: &mut crate::panels::inspector::Inspector,
    ) -> Result<(u32, u32), RenderError> {
        let space = ui.available_rect_before_wrap();
        let rect = letterbox(space, self.aspect);
        if rect != space {
            ui.painter().rect_filled(space, 0.0, egui::Color32::BLACK);
        }
        let sense = if self.interactive { egui::Sense::click_and_drag() } else { egui::Sense::hover() };
        let response = ui.allocate_rect(rect, sense);
        // I over the picture switches the inspector (keys count only while no text field has them).
        let typing = ui.ctx().memory(|m| m.focused().is_some());
        if response.hovered() && !typing && ui.input(|i| i.key_pressed(egui::Key::I)) {
            inspector.on = !inspector.on;
        }
        let held = self.long_press.observe(ui, &response);
        let clicked = held.fire_at.or_else(|| {
            (inspector.on && response.clicked() && !held.fired).then(|| response.interact_pointer_pos()).flatten()
        });
        let inspect_at = clicked.or_else(|| {
            let [x, y] = inspector.wanted.take()?;
            Some(rect.min + egui::vec2(x * rect.width(), y * rect.height()))
        });
        let walking = self.interactive && walk_input(ui, &response, rect, scene, self.arrows_walk);
        if self.interactive
            && !walking
            && !scene_drag(ui, &response, rect, scene)
            && let Some(camera) = scene.state_mut().camera_mut()
        {
            orbit_input(ui, &response, camera, default_camera);
        }
        let pixels_per_point = ui.ctx().pixels_per_point();
        let max = gpu.caps.max_texture_side;
        let width = ((rect.width() * pixels_per_point).round() as u32).clamp(1, max);
        let height = ((rect.height() * pixels_per_point).round() as u32).clamp(1, max);
        self.ensure_target(gpu, render_state, width, height)?;
        let (Some(target), Some(texture_id)) = (&self.target, self.texture_id) else {
            return Ok((width, height));
        };
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("texel_app::viewport::encoder") });
        let span = self.timer.as_mut().filter(|_| self.times_gpu).and_then(|timer| timer.begin(&mut encoder));
        scene.render(gpu, &mut encoder, target, frame);
        if let (Some(timer), Some(span)) = (self.timer.as_mut(), span.as_ref()) {
            timer.end(&mut encoder, span);
        }
        target.update_display(&mut encoder, self.blit.as_ref());
        gpu.queue.submit([encoder.finish()]);
        if let (Some(timer), Some(span)) = (self.timer.as_mut(), span) {
            timer.submitted(span);
        }
        if let Some(at) = inspect_at.filter(|_| scene.can_inspect()) {
            let pixel = [
                (((at.x - rect.min.x) / rect.width()) * width as f32).clamp(0.0, width as f32 - 1.0) as u32,
                (((at.y - rect.min.y) / rect.height()) * height as f32).clamp(0.0, height as f32 - 1.0) as u32,
            ];
            if let Some(pending) = scene.inspect_pixel(gpu, (width, height), pixel, frame.time) {
                inspector.request(pending);
                inspector.point =
                    Some([(pixel[0] as f32 + 0.5) / width as f32, (pixel[1] as f32 + 0.5) / height as f32]);
                ui.ctx().request_repaint();
            }
        }
        if let Some([x, y]) = inspector.pixel {
            let at = rect.min
                + egui::vec2(
                    (x as f32 + 0.5) / width as f32 * rect.width(),
                    (y as f32 + 0.5) / height as f32 * rect.height(),
                );
            let stroke = egui::Stroke::new(1.5, egui::Color32::from_rgb(255, 220, 0));
            ui.painter().circle_stroke(at, 6.0, stroke);
            ui.painter().line_segment([at - egui::vec2(10.0, 0.0), at + egui::vec2(10.0, 0.0)], stroke);
            ui.painter().line_segment([at - egui::vec2(0.0, 10.0), at + egui::vec2(0.0, 10.0)], stroke);
        }
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        ui.painter().image(texture_id, rect, uv, egui::Color32::WHITE);
        if let Some(pointer) = response.hover_pos().filter(|_| self.interactive) {
            let at = [(pointer.x - rect.min.x) / rect.width(), (pointer.y - rect.min.y) / rect.height()];
            let rows = scene.hover(at, width as f32 / height.max(1) as f32, frame.time);
            if !rows.is_empty() {
                let text: Vec<String> = rows.iter().map(|(name, value)| format!("{name}: {value}")).collect();
                let corner = rect.left_top() + egui::vec2(8.0, 8.0);
                let galley =
                    ui.painter().layout_no_wrap(text.join("\n"), egui::FontId::monospace(12.0), egui::Color32::WHITE);
                let backdrop = egui::Rect::from_min_size(corner, galley.size()).expand(6.0);
                ui.painter().rect_filled(backdrop, 4.0, egui::Color32::from_black_alpha(180));
                ui.painter().galley(corner, galley, egui::Color32::WHITE);
            }
        }
        for label in scene.overlay_labels(width, height, crate::lecture_text().book) {
            let at = rect.min + egui::vec2(label.at[0] * rect.width(), label.at[1] * rect.height());
            ui.painter().text(
                at,
                egui::Align2::CENTER_CENTER,
                label.text,
                egui::FontId::monospace(13.0),
                egui::Color32::WHITE,
            );
        }
        Ok((width, height))
    }

    fn ensure_target(
        &mut self,
        gpu: &GpuContext,
        render_state: &egui_wgpu::RenderState,
        width: u32,
        height: u32,
    ) -> Result<(), RenderError> {
        if self.target.as_ref().is_some_and(|t| t.size() == (width, height)) {
            return Ok(());
        }
        let target = RenderTarget::new(gpu, width, height, self.blit.as_ref())?;
        let mut renderer = render_state.renderer.write();
        // One pixel of the target is one pixel on screen, so no filtering is needed.
        let filter = wgpu::FilterMode::Nearest;
        match self.texture_id {
            Some(id) => renderer.update_egui_texture_from_wgpu_texture(&gpu.device, target.display_view(), filter, id),
            None => {
                self.texture_id = Some(renderer.register_native_texture(&gpu.device, target.display_view(), filter))
            }
        }
        self.target = Some(target);
        Ok(())
    }
}

/// The largest rect of width over height `aspect` centred in `space` (all of it without one).
pub fn letterbox(space: egui::Rect, aspect: Option<f32>) -> egui::Rect {
    let Some(aspect) = aspect.filter(|a| a.is_finite() && *a > 0.0) else { return space };
    let size = if space.width() > space.height() * aspect {
        egui::vec2(space.height() * aspect, space.height())
    } else {
        egui::vec2(space.width(), space.width() / aspect)
    };
    let rect = egui::Rect::from_center_size(space.center(), size);
    egui::Rect::from_min_max(rect.min.round(), rect.max.round())
}

/// Points from the press to full speed on the touch joystick.
const JOYSTICK_RADIUS: f32 = 60.0;

/// W/A/S/D (and the arrow keys) walk a first-person camera; on a touch
/// screen a drag that starts in the left quarter of the picture is a
/// joystick. Returns whether the drag was the joystick's (the look drag
/// then does not also turn the camera). Keeps the app drawing while walking.
fn walk_input(ui: &egui::Ui, response: &egui::Response, rect: egui::Rect, scene: &mut dyn Scene, arrows: bool) -> bool {
    // A walk of no time asks whether the scene walks at all.
    if !scene.walk(0.0, 0.0, 0.0) {
        return false;
    }
    let (forward, right, seconds, touch) = ui.input(|i| {
        let held = |keys: [egui::Key; 2]| keys.iter().take(if arrows { 2 } else { 1 }).any(|k| i.key_down(*k));
        let axis = |plus: [egui::Key; 2], minus: [egui::Key; 2]| {
            f32::from(u8::from(held(plus))) - f32::from(u8::from(held(minus)))
        };
        let forward = axis([egui::Key::W, egui::Key::ArrowUp], [egui::Key::S, egui::Key::ArrowDown]);
        let right = axis([egui::Key::D, egui::Key::ArrowRight], [egui::Key::A, egui::Key::ArrowLeft]);
        (forward, right, i.stable_dt, i.any_touches())
    });
    // Keys count only while no text field has them.
    let typing = ui.ctx().memory(|m| m.focused().is_some());
    let mut joystick = None;
    if touch
        && response.dragged_by(egui::PointerButton::Primary)
        && let (Some(origin), Some(pointer)) = (ui.input(|i| i.pointer.press_origin()), response.interact_pointer_pos())
        && origin.x < rect.min.x + 0.25 * rect.width()
    {
        let offset = (pointer - origin) / JOYSTICK_RADIUS;
        joystick = Some((-offset.y.clamp(-1.0, 1.0), offset.x.clamp(-1.0, 1.0)));
    }
    let (forward, right) = match joystick {
        Some(stick) => stick,
        None if !typing && (response.hovered() || response.has_focus()) => (forward, right),
        None => (0.0, 0.0),
    };
    if (forward != 0.0 || right != 0.0) && scene.walk(forward, right, seconds) {
        ui.ctx().request_repaint();
    }
    joystick.is_some()
}

/// A one-finger or primary drag the scene takes for itself (its markers);
/// returns whether it did, so the camera does not move too.
fn scene_drag(ui: &egui::Ui, response: &egui::Response, rect: egui::Rect, scene: &mut dyn Scene) -> bool {
    if !response.dragged_by(egui::PointerButton::Primary) || ui.input(|i| i.multi_touch().is_some()) {
        return false;
    }
    let Some(pointer) = response.interact_pointer_pos() else { return false };
    let relative = |p: egui::Pos2| [(p.x - rect.min.x) / rect.width(), (p.y - rect.min.y) / rect.height()];
    let start = response.drag_started();
    // On the first frame: where the press began (the marker grabbed); later, last frame's position.
    let from = if start {
        ui.input(|i| i.pointer.press_origin()).unwrap_or(pointer - response.drag_delta())
    } else {
        pointer - response.drag_delta()
    };
    scene.drag(relative(from), relative(pointer), [rect.width(), rect.height()], start)
}

/// Left-drag (or one finger) rotates, right-drag / wheel / pinch zooms,
/// double-click resets: the book's controls; a middle-drag or two fingers pan.
fn orbit_input(ui: &egui::Ui, response: &egui::Response, camera: &mut OrbitCamera, default_camera: &OrbitCamera) {
    if response.double_clicked() {
        *camera = *default_camera;
        return;
    }
    let (multi_touch, zoom_delta, scroll) = ui.input(|i| (i.multi_touch(), i.zoom_delta(), i.smooth_scroll_delta.y));
    let delta = response.drag_delta();
    if multi_touch.is_none() && response.dragged_by(egui::PointerButton::Primary) {
        camera.rotate_by_pixels(delta.x, delta.y);
    }
    if response.dragged_by(egui::PointerButton::Secondary) {
        camera.zoom_by_drag(delta.x, delta.y);
    }
    let height = response.rect.height();
    if response.dragged_by(egui::PointerButton::Middle) {
        camera.pan_by_points(delta.x, delta.y, height);
    }
    if let Some(touch) = multi_touch.filter(|_| response.hovered() || response.dragged()) {
        camera.pan_by_points(touch.translation_delta.x, touch.translation_delta.y, height);
    }
    if response.hovered() || response.dragged() {
        if zoom_delta != 1.0 {
            camera.zoom_by(1.0 / zoom_delta);
        } else if scroll != 0.0 {
            camera.zoom_by((-WHEEL_ZOOM_PER_POINT * scroll).exp());
        }
    }
}
