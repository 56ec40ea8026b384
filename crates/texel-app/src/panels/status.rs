//! The status line: backend, adapter, frame time, target size, errors.

use texel_render::Capabilities;

#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    /// Smoothed CPU time of one frame of ours (UI + scene encoding), in ms.
    pub cpu_ms: f64,
    /// Smoothed interval between frames, in ms (meaningful while redrawing continuously).
    pub interval_ms: f64,
    pub target_size: (u32, u32),
    /// The scene's GPU time from timestamp queries, a few frames late (none without them).
    pub gpu_ms: Option<f64>,
    /// The figures the status line and the overlay show, taken from the
    /// ones above twice a second: a figure that changed every frame would
    /// be laid out as new text every frame (docs/benchmark-causes.md).
    pub shown: ShownFigures,
    /// Frame time (ms) since `shown` was last taken.
    since_shown_ms: f64,
}

/// What [`FrameStats::shown`] holds: the figures of a moment.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShownFigures {
    pub cpu_ms: f64,
    pub interval_ms: f64,
    pub gpu_ms: Option<f64>,
}

/// How often the shown figures change, in ms.
const SHOWN_EVERY_MS: f64 = 500.0;

/// CPU ms spent in `ui` since the start, and where (the browser benchmark's
/// per-frame means and their breakdown).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CpuTotals {
    /// The whole of `ui`.
    pub all: f64,
    /// From the frame's start to the viewport: the status line, the side
    /// panel (or the phone's sheet) and what they poll.
    pub panels: f64,
    /// The viewport: the scene's update, encode and submit, and its picture.
    pub viewport: f64,
    /// The side panel's sections, by a stable id (`lecture`, `sampler`,
    /// ...), in the order first drawn: where `panels` goes.
    pub sections: Vec<(&'static str, f64)>,
    /// When the section being drawn began (seconds), for [`CpuTotals::lap`].
    lap_from: f64,
}

impl CpuTotals {
    /// The side panel starts at `now` (seconds).
    pub fn start_laps(&mut self, now: f64) {
        self.lap_from = now;
    }

    /// The `n` sections that took the longest so far, "id N ms, ...".
    pub fn slowest_sections(&self, n: usize) -> String {
        let mut sections = self.sections.clone();
        sections.sort_by(|a, b| b.1.total_cmp(&a.1));
        sections.iter().take(n).map(|(id, ms)| format!("{id} {ms:.0} ms")).collect::<Vec<_>>().join(", ")
    }

    /// The section `id` ends at `now` (seconds): its time since the last lap is added to it.
    pub fn lap(&mut self, id: &'static str, now: f64) {
        let ms = (now - self.lap_from) * 1000.0;
        self.lap_from = now;
        match self.sections.iter_mut().find(|(seen, _)| *seen == id) {
            Some((_, total)) => *total += ms,
            None => self.sections.push((id, ms)),
        }
    }

    /// Adds one frame, from its start, the viewport's start and end, and its end (seconds).
    pub fn add(&mut self, start: f64, viewport_start: f64, viewport_end: f64, end: f64) {
        self.all += (end - start) * 1000.0;
        self.panels += (viewport_start - start) * 1000.0;
        self.viewport += (viewport_end - viewport_start) * 1000.0;
    }
}

impl FrameStats {
    /// Exponential smoothing over roughly the last 20 frames.
    pub fn record(&mut self, cpu_ms: f64, interval_ms: f64) {
        const KEEP: f64 = 0.95;
        let smooth = |old: f64, new: f64| {
            if old == 0.0 { new } else { old * KEEP + new * (1.0 - KEEP) }
        };
        self.cpu_ms = smooth(self.cpu_ms, cpu_ms);
        self.interval_ms = smooth(self.interval_ms, interval_ms.min(1000.0));
        // A frame without an interval (the first, or one after a pause) counts its own time.
        self.since_shown_ms += interval_ms.max(cpu_ms);
        if self.shown == ShownFigures::default() || self.since_shown_ms >= SHOWN_EVERY_MS {
            self.shown = ShownFigures { cpu_ms: self.cpu_ms, interval_ms: self.interval_ms, gpu_ms: self.gpu_ms };
            self.since_shown_ms = 0.0;
        }
    }
}

pub fn ui(ui: &mut egui::Ui, caps: &Capabilities, stats: &FrameStats, message: Option<&str>) {
    let shown = &stats.shown;
    // Wraps on a narrow screen (a phone) instead of running off its edge.
    ui.horizontal_wrapped(|ui| {
        ui.label(format!("{} · {}", caps.backend_label(), caps.adapter_label()));
        ui.separator();
        ui.label(crate::i18n::fill(crate::i18n::ui().status_frame, &[&format!("{:.1}", shown.cpu_ms)]));
        if shown.interval_ms > 0.0 {
            ui.label(format!("({:.0} FPS)", 1000.0 / shown.interval_ms));
        }
        ui.separator();
        ui.label(format!("{} × {}", stats.target_size.0, stats.target_size.1));
        if let Some(message) = message {
            ui.separator();
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::CpuTotals;

    #[test]
    fn shown_figures_change_twice_a_second() {
        let mut stats = super::FrameStats::default();
        stats.record(2.0, 16.0);
        let first = stats.shown;
        assert_eq!(first.cpu_ms, 2.0);
        for _ in 0..31 {
            stats.record(4.0, 16.0);
        }
        assert_eq!(stats.shown, first, "496 ms later the same figures are shown");
        stats.record(4.0, 16.0);
        assert!(stats.shown.cpu_ms > 2.0, "after 512 ms: {:?}", stats.shown);
        let second = stats.shown;
        stats.record(4.0, 16.0);
        assert_eq!(stats.shown, second);
    }

    #[test]
    fn cpu_totals_add_each_part_in_ms() {
        let mut totals = CpuTotals::default();
        totals.add(1.0, 1.002, 1.005, 1.006);
        totals.add(2.0, 2.001, 2.002, 2.002);
        assert!((totals.all - 8.0).abs() < 1e-9);
        assert!((totals.panels - 3.0).abs() < 1e-9);
        assert!((totals.viewport - 4.0).abs() < 1e-9);
    }

    #[test]
    fn laps_add_up_per_section_in_the_order_first_drawn() {
        let mut totals = CpuTotals::default();
        for frame in [1.0, 2.0] {
            totals.start_laps(frame);
            totals.lap("lecture", frame + 0.001);
            totals.lap("sampler", frame + 0.004);
        }
        let ids: Vec<_> = totals.sections.iter().map(|(id, _)| *id).collect();
        assert_eq!(ids, ["lecture", "sampler"]);
        assert!((totals.sections[0].1 - 2.0).abs() < 1e-9);
        assert!((totals.sections[1].1 - 6.0).abs() < 1e-9);
        assert_eq!(totals.slowest_sections(1), "sampler 6 ms");
    }
}
