//! The native UI half of `cargo xtask bench`: `texel bench --ui --json`
//! (the whole app's frame without a window: side panel, viewport, egui
//! layout) beside the bare shell's UI in the same run, with the side
//! panel's slowest sections and the widget counts.

use serde_json::Value;
use std::fmt::Write as _;

/// The `texel bench --ui --json` lines of a run: its header and one object per scene.
pub fn parse(text: &str) -> (Value, Vec<Value>) {
    let lines: Vec<Value> = text.lines().filter_map(|line| serde_json::from_str::<Value>(line).ok()).collect();
    let header = lines.iter().find(|line| line.get("ui_adapter").is_some()).cloned().unwrap_or(Value::Null);
    (header, lines.into_iter().filter(|line| line.get("ui_scene").is_some()).collect())
}

fn ms(value: &Value) -> String {
    value.as_f64().map_or_else(|| "n/a".to_owned(), |v| format!("{v:.3}"))
}

/// The app's frame natively at 1280 x 800, every scene (issue 26's goal).
pub const APP_FRAME_BUDGET_MS: f64 = 0.5;
/// The side panel's time per widget.
pub const WIDGET_BUDGET_US: f64 = 1.5;

/// µs per widget of a run's timings: its `ms_key` time over the widgets it laid out.
fn us_per_widget(timings: &Value, ms_key: &str) -> Option<f64> {
    timings[ms_key].as_f64().zip(timings["widgets"].as_f64()).map(|(ms, n)| ms * 1000.0 / n.max(1.0))
}

/// The slowest scene's app frame and the highest µs per widget of a run: the goals' figures.
pub fn worst(scenes: &[Value]) -> Option<(f64, &str, f64, &str)> {
    let per_widget = |scene: &Value| us_per_widget(&scene["timings"], "panels_ms").unwrap_or(f64::NAN);
    fn name(scene: &Value) -> &str {
        scene["ui_scene"].as_str().unwrap_or("?")
    }
    let frame = |scene: &Value| scene["timings"]["ui_ms"].as_f64().unwrap_or(f64::NAN);
    let slowest = scenes.iter().max_by(|a, b| frame(a).total_cmp(&frame(b)))?;
    let costliest = scenes.iter().max_by(|a, b| per_widget(a).total_cmp(&per_widget(b)))?;
    Some((frame(slowest), name(slowest), per_widget(costliest), name(costliest)))
}

/// One table: every scene's app frame beside the bare shell's.
pub fn table(out: &mut String, title: &str, header: &Value, scenes: &[Value]) {
    let budget_ms = APP_FRAME_BUDGET_MS;
    let Some(first) = scenes.first() else { return };
    let bare = &first["baseline"];
    let egui_widgets = &first["egui_widgets"];
    let _ = writeln!(
        out,
        "### {title}\n\n{} ({}), a {} x {} window, `{}` build; medians of {} frames. The app's `ui` (what the browser \
         benchmark calls CPU ms per frame: the side panel, the viewport's update + encode + submit, egui's layout), \
         beside the bare shell's UI (one side panel and egui's default window: {} ms, {} widgets) in the same run. \
         egui's tessellation comes after `ui` and is not in either figure.\n",
        header["ui_adapter"].as_str().unwrap_or("?"),
        header["backend"].as_str().unwrap_or("?"),
        header["width"],
        header["height"],
        header["profile"].as_str().unwrap_or("?"),
        bare["frames"],
        ms(&bare["ui_ms"]),
        bare["widgets"],
    );
    let _ = writeln!(
        out,
        "| scene | app frame ms (≤ {budget_ms} ms) | ratio to the bare shell | panels | viewport | the panel's slowest sections (ms) | widgets | µs per widget (panels; ≤ {WIDGET_BUDGET_US}) | tessellation ms | first frame ms (its panels) |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    let bare_per_widget = us_per_widget(bare, "ui_ms");
    for scene in scenes {
        let t = &scene["timings"];
        let frame = t["ui_ms"].as_f64().unwrap_or(f64::NAN);
        let frame_mark = if frame <= budget_ms { format!("{frame:.3}") } else { format!("**{frame:.3}** (over)") };
        let sections: Vec<String> = t["sections"]
            .as_array()
            .into_iter()
            .flatten()
            .take(3)
            .filter_map(|pair| Some(format!("{} {:.3}", pair[0].as_str()?, pair[1].as_f64()?)))
            .collect();
        let per_widget = us_per_widget(t, "panels_ms")
            .map(|us| if us <= WIDGET_BUDGET_US { format!("{us:.1}") } else { format!("**{us:.1}** (over)") });
        let _ = writeln!(
            out,
            "| {} | {frame_mark} | {:.1}x | {} | {} | {} | {} | {} | {} | {} ({}) |",
            scene["ui_scene"].as_str().unwrap_or("?"),
            scene["ui_ratio"].as_f64().unwrap_or(f64::NAN),
            ms(&t["panels_ms"]),
            ms(&t["viewport_ms"]),
            sections.join(", "),
            t["widgets"],
            per_widget.unwrap_or_else(|| "n/a".to_owned()),
            ms(&t["tessellate_ms"]),
            ms(&t["first_frame_ms"]),
            ms(&t["first_frame_panels_ms"]),
        );
    }
    if let Some(per_widget) = bare_per_widget {
        let _ = writeln!(
            out,
            "\nThe bare shell: {per_widget:.1} µs per widget; its first frame {} ms.",
            ms(&bare["first_frame_ms"])
        );
    }
    if let Some(per_widget) = us_per_widget(egui_widgets, "ui_ms") {
        let _ = writeln!(
            out,
            "\negui's own widgets of the side panel's kinds (four open collapsing sections of weak wrapped labels, sliders, \
             checkboxes, combo boxes, buttons, selectable labels with hover texts and drag values, in plain egui, all in view; \
             `texel bench --ui`'s second baseline): {} ms for {} widgets, {per_widget:.1} µs per widget.",
            ms(&egui_widgets["ui_ms"]),
            egui_widgets["widgets"]
        );
    }
    out.push('\n');
}
