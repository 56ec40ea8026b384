//! `texel bench --ui`: the whole app natively, frame after frame, without a
//! window: each scene opened as a link would open it, its side panel laid
//! out by egui and its picture rendered, beside the bare shell's UI (one
//! side panel and egui's default window, what `crates/bare-shell` draws) in
//! the same run. This is the figure the browser benchmark gives as "CPU ms
//! per frame" (the app's `ui`: update + encode + egui layout), measured
//! natively, with the side panel's sections (where `panels` goes) and
//! egui's tessellation beside it.

use super::{BenchArgs, median};
use crate::app::TexelApp;
use serde::Serialize;
use std::time::Instant;
use texel_render::{GpuContext, SceneEntry};

/// Medians over the measured frames, in ms; sections are means.
#[derive(Clone, Debug, Default, Serialize)]
struct UiTimings {
    /// The app's `ui`: the whole frame of ours (what the browser reports).
    ui_ms: f64,
    panels_ms: f64,
    viewport_ms: f64,
    /// egui's tessellation of the frame's shapes (after `ui`, in eframe).
    tessellate_ms: f64,
    /// The side panel's sections, slowest first (means per frame).
    sections: Vec<(&'static str, f64)>,
    /// The first frame's `ui` (fonts rasterised, every text laid out for the first time).
    first_frame_ms: f64,
    /// The first frame's panels (the side panel's first layout).
    first_frame_panels_ms: f64,
    /// The first frame's slowest sections.
    first_frame_sections: String,
    /// Widgets egui laid out in the last frame (labels, buttons, sliders, ...).
    widgets: usize,
    /// Shapes (text runs, rectangles, lines) the last frame painted.
    shapes: usize,
    frames: usize,
}

/// How many widgets the context's last frame laid out.
fn widget_count(ctx: &egui::Context) -> usize {
    ctx.viewport(|viewport| viewport.prev_pass.widgets.layers().map(|(_, widgets)| widgets.len()).sum())
}

#[derive(Debug, Serialize)]
struct UiReport<'a> {
    ui_scene: &'a str,
    timings: UiTimings,
    baseline: UiTimings,
    /// egui's own widgets of the kinds the side panel has, in plain egui.
    egui_widgets: UiTimings,
    /// scene / bare shell, for `ui_ms`.
    ui_ratio: f64,
}

fn input(args: &BenchArgs, frame: u32) -> egui::RawInput {
    let size = egui::vec2(args.width as f32, args.height as f32);
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        time: Some(f64::from(frame) / 60.0),
        ..Default::default()
    }
}

/// What the bare shell draws each frame (crates/bare-shell/src/main.rs).
fn bare_shell_ui(ui: &mut egui::Ui) {
    egui::Panel::left("bare_shell::side").default_size(300.0).show(ui, |ui| {
        ui.heading("Bare shell");
        ui.label("eframe + wgpu, one side panel, egui's default window.");
    });
    egui::CentralPanel::default().show(ui, |_ui| {});
    egui::Window::new("egui").show(ui.ctx(), |ui| {
        ui.label("Hello");
    });
}

/// The second baseline: the kinds of widget the side panel is made of
/// (collapsing sections, wrapped and weak labels, sliders, checkboxes, combo
/// boxes, buttons, selectable labels with hover texts, drag values), in
/// plain egui, all in view: what egui itself costs per widget of that mix.
#[derive(Default)]
struct EguiWidgets {
    value: f32,
    checked: bool,
    choice: usize,
    drag: f32,
}

impl EguiWidgets {
    fn ui(&mut self, ui: &mut egui::Ui) {
        egui::Panel::left("egui_widgets::side").default_size(300.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading("egui's widgets");
                for section in 0..4 {
                    egui::CollapsingHeader::new(format!("Section {section}")).default_open(true).show(ui, |ui| {
                        ui.weak("A weak label that wraps onto a second line in a narrow side panel.");
                        ui.add(egui::Slider::new(&mut self.value, 0.0..=16.0).text("value"));
                        ui.checkbox(&mut self.checked, "a checkbox");
                        ui.horizontal(|ui| {
                            egui::ComboBox::from_id_salt(("choice", section))
                                .selected_text(["one", "two", "three"][self.choice])
                                .show_ui(ui, |ui| {
                                    for (n, name) in ["one", "two", "three"].into_iter().enumerate() {
                                        ui.selectable_value(&mut self.choice, n, name);
                                    }
                                });
                            let _ = ui.button("Reset");
                        });
                        for name in ["first", "second"] {
                            let _ = ui.selectable_label(self.choice == 0, name).on_hover_text("what it is");
                        }
                        ui.horizontal_wrapped(|ui| {
                            ui.label("drag:");
                            ui.add(egui::DragValue::new(&mut self.drag).speed(0.1));
                        });
                    });
                }
            });
        });
        egui::CentralPanel::default().show(ui, |ui| {
            ui.label("the picture");
        });
    }
}

fn measure_egui_widgets(args: &BenchArgs) -> UiTimings {
    let mut widgets = EguiWidgets::default();
    measure_plain(args, |ui| widgets.ui(ui))
}

fn measure_bare_shell(args: &BenchArgs) -> UiTimings {
    measure_plain(args, bare_shell_ui)
}

/// Frames of plain egui code (no app), as [`measure_app`] measures the app's.
fn measure_plain(args: &BenchArgs, mut draw: impl FnMut(&mut egui::Ui)) -> UiTimings {
    let ctx = egui::Context::default();
    let (mut ui_times, mut tessellate) = (Vec::new(), Vec::new());
    let warm_up = (args.frames / 10).max(1);
    let (mut shapes, mut first_frame_ms) = (0, 0.0);
    for frame in 0..warm_up + args.frames {
        let mut ui_ms = 0.0;
        let mut output = ctx.run_ui(input(args, frame), |ui| {
            let start = Instant::now();
            draw(ui);
            ui_ms = start.elapsed().as_secs_f64() * 1000.0;
        });
        shapes = output.shapes.len();
        // Nothing is painted: the font atlas updates are dropped on purpose.
        output.textures_delta.clear();
        let start = Instant::now();
        let _ = ctx.tessellate(output.shapes, output.pixels_per_point);
        if frame == 0 {
            first_frame_ms = ui_ms;
        }
        if frame >= warm_up {
            ui_times.push(ui_ms);
            tessellate.push(start.elapsed().as_secs_f64() * 1000.0);
        }
    }
    UiTimings {
        ui_ms: median(&mut ui_times),
        tessellate_ms: median(&mut tessellate),
        first_frame_ms,
        widgets: widget_count(&ctx),
        shapes,
        frames: ui_times.len(),
        ..Default::default()
    }
}

fn measure_app(
    args: &BenchArgs,
    render_state: &egui_wgpu::RenderState,
    gpu: &GpuContext,
    entry: &SceneEntry,
) -> anyhow::Result<UiTimings> {
    let ctx = egui::Context::default();
    ctx.set_fonts(crate::fonts::native_definitions(false));
    let link = texel_core::link::Link::parse(&format!("#scene={}", entry.name));
    let mut app = TexelApp::with_render_state(render_state.clone(), &ctx, None, &link).map_err(anyhow::Error::msg)?;
    let (mut all, mut panels, mut viewport, mut tessellate) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let warm_up = (args.frames / 10).max(1);
    let mut sections_before = Vec::new();
    let mut shapes = 0;
    let mut first_frame = (0.0, 0.0, String::new());
    for frame in 0..warm_up + args.frames {
        let before = app.cpu_totals().clone();
        let mut output = ctx.run_ui(input(args, frame), |ui| app.frame_ui(ui, None));
        shapes = output.shapes.len();
        output.textures_delta.clear();
        let start = Instant::now();
        let _ = ctx.tessellate(output.shapes, output.pixels_per_point);
        let tessellate_ms = start.elapsed().as_secs_f64() * 1000.0;
        // The app submits its picture each frame; wait so the queue cannot run ahead.
        gpu.device
            .poll(wgpu::PollType::Wait { submission_index: None, timeout: None })
            .map_err(|e| anyhow::anyhow!("waiting for the GPU: {e}"))?;
        let after = app.cpu_totals();
        if frame == 0 {
            first_frame = (after.all, after.panels, after.slowest_sections(3));
        }
        if frame + 1 == warm_up {
            sections_before = after.sections.clone();
        }
        if frame >= warm_up {
            all.push(after.all - before.all);
            panels.push(after.panels - before.panels);
            viewport.push(after.viewport - before.viewport);
            tessellate.push(tessellate_ms);
        }
    }
    let frames = all.len().max(1) as f64;
    let mut sections: Vec<(&'static str, f64)> = app
        .cpu_totals()
        .sections
        .iter()
        .map(|&(id, total)| {
            let earlier = sections_before.iter().find(|(seen, _)| *seen == id).map_or(0.0, |(_, ms)| *ms);
            (id, (total - earlier) / frames)
        })
        .collect();
    sections.sort_by(|a, b| b.1.total_cmp(&a.1));
    let errors = gpu.errors.take();
    if !errors.is_empty() {
        anyhow::bail!("the GPU reported errors while running the app's frames: {}", errors.join("; "));
    }
    Ok(UiTimings {
        ui_ms: median(&mut all),
        panels_ms: median(&mut panels),
        viewport_ms: median(&mut viewport),
        tessellate_ms: median(&mut tessellate),
        sections,
        first_frame_ms: first_frame.0,
        first_frame_panels_ms: first_frame.1,
        first_frame_sections: first_frame.2,
        widgets: widget_count(&ctx),
        shapes,
        frames: all.len(),
    })
}

/// `texel bench --ui`: the bare shell first, then each scene's app frames.
pub fn bench_ui(args: &BenchArgs, entries: &[&SceneEntry]) -> anyhow::Result<()> {
    let (render_state, gpu) = crate::setup::headless_render_state(args.adapter.as_deref())?;
    if args.json {
        let header = serde_json::json!({
            "ui_adapter": gpu.caps.adapter_label(), "backend": gpu.caps.backend_label(),
            "width": args.width, "height": args.height,
            "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
        });
        println!("{header}");
    } else {
        println!(
            "bench --ui: the app's frame (ui: panels + viewport) in a {} x {} window on {} ({}); medians of {} frames",
            args.width,
            args.height,
            gpu.caps.adapter_label(),
            gpu.caps.backend_label(),
            args.frames
        );
    }
    let baseline = measure_bare_shell(args);
    let egui_widgets = measure_egui_widgets(args);
    if !args.json {
        println!(
            "bench --ui: {:<14} ui {:.3} ms; {} widgets ({:.2} µs per widget)",
            "egui's widgets",
            egui_widgets.ui_ms,
            egui_widgets.widgets,
            egui_widgets.ui_ms * 1000.0 / egui_widgets.widgets.max(1) as f64
        );
        println!(
            "bench --ui: {:<14} ui {:.3} ms (first frame {:.1} ms); {} widgets, {} shapes; tessellation {:.3} ms",
            "bare shell",
            baseline.ui_ms,
            baseline.first_frame_ms,
            baseline.widgets,
            baseline.shapes,
            baseline.tessellate_ms
        );
    }
    for entry in entries {
        let timings = measure_app(args, &render_state, &gpu, entry)?;
        let ui_ratio = timings.ui_ms / baseline.ui_ms.max(1e-6);
        if args.json {
            let line = UiReport {
                ui_scene: entry.name,
                timings,
                baseline: baseline.clone(),
                egui_widgets: egui_widgets.clone(),
                ui_ratio,
            };
            println!("{}", serde_json::to_string(&line).unwrap_or_default());
            continue;
        }
        let slowest: Vec<String> = timings.sections.iter().take(3).map(|(id, ms)| format!("{id} {ms:.3}")).collect();
        println!(
            "bench --ui: {:<14} ui {:.3} ms ({ui_ratio:.1}x the bare shell): panels {:.3}, viewport {:.3}; slowest sections (ms): {}; {} widgets ({:.2} µs each in the panels), {} shapes; tessellation {:.3} ms; first frame {:.1} ms (panels {:.1} ms: {})",
            entry.name,
            timings.ui_ms,
            timings.panels_ms,
            timings.viewport_ms,
            slowest.join(", "),
            timings.widgets,
            timings.panels_ms * 1000.0 / timings.widgets.max(1) as f64,
            timings.shapes,
            timings.tessellate_ms,
            timings.first_frame_ms,
            timings.first_frame_panels_ms,
            timings.first_frame_sections
        );
    }
    Ok(())
}
