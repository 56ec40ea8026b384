//! The book's wave simulation (`Waves.cpp`, chapter 7): the 2D wave
//! equation with damping, solved by finite differences on a grid whose
//! boundary stays fixed at zero.

use crate::mesh::Vertex;
use crate::random::SplitMix64;
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// The Hills and Waves demo's parameters: `Waves(128, 128, 1.0f, 0.03f, 4.0f, 0.2f)`
/// and `UpdateWaves`' disturbance every 0.25 s of `RandF(0.2f, 0.5f)`. The
/// grid's size and spacing are the mesh's, so a state does not carry them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WaveParams {
    #[serde(skip)]
    pub rows: u32,
    #[serde(skip)]
    pub columns: u32,
    /// Grid spacing (dx), world units.
    #[serde(skip)]
    pub spatial_step: f32,
    /// Simulation time step (dt), seconds: one solver step each.
    pub time_step: f32,
    pub speed: f32,
    pub damping: f32,
    /// Seconds between random disturbances.
    pub disturbance_interval: f32,
    /// A disturbance raises a random point by a height in this range.
    pub disturbance_magnitude: [f32; 2],
    /// When the solver steps: as the book's `Waves::Update` (the default), or every dt.
    pub stepping: Stepping,
}

/// When the solver takes a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stepping {
    /// The book's rule: once a frame, when at least dt has built up, and then
    /// the count starts again from zero (what was left over is lost). At the
    /// demo's 60 frames a second that is every other frame, 30 steps a
    /// second: [`BOOK_FRAME_SECONDS`] frames, [`WaveParams::step_interval`].
    #[default]
    Book,
    /// One step for every dt of time (33 a second for dt = 0.03).
    Fixed,
}

/// The frame the book's rule is counted in: the demo's 60 frames a second.
pub const BOOK_FRAME_SECONDS: f64 = 1.0 / 60.0;

impl Default for WaveParams {
    fn default() -> Self {
        Self {
            rows: 128,
            columns: 128,
            spatial_step: 1.0,
            time_step: 0.03,
            speed: 4.0,
            damping: 0.2,
            disturbance_interval: DISTURBANCE_INTERVAL,
            disturbance_magnitude: [0.2, 0.5],
            stepping: Stepping::Book,
        }
    }
}

impl WaveParams {
    /// The fastest stable speed for this time step and spacing: the explicit
    /// scheme needs speed x dt / dx below 1/sqrt(2); 0.7 keeps a margin.
    pub fn max_speed(&self) -> f32 {
        0.7 * self.spatial_step / self.time_step
    }

    /// Seconds between two solver steps: dt, or with the book's rule the
    /// whole 60 Hz frames it takes to build up dt (2/60 s for dt = 0.03).
    pub fn step_interval(&self) -> f64 {
        let dt = f64::from(self.time_step);
        match self.stepping {
            Stepping::Fixed => dt,
            // Within f32 rounding of a whole frame count (0.05 s is 3 frames, not 4).
            Stepping::Book => ((dt / BOOK_FRAME_SECONDS) - 1e-6).ceil().max(1.0) * BOOK_FRAME_SECONDS,
        }
    }

    /// Into the range the solver stays stable and finite in.
    pub fn sanitize(&mut self) {
        let finite_or = |v: f32, d: f32| if v.is_finite() { v } else { d };
        let book = Self::default();
        self.time_step = finite_or(self.time_step, book.time_step).clamp(0.005, 0.1);
        self.speed = finite_or(self.speed, book.speed).clamp(0.0, self.max_speed());
        self.damping = finite_or(self.damping, book.damping).clamp(0.0, 10.0);
        self.disturbance_interval = finite_or(self.disturbance_interval, book.disturbance_interval).clamp(0.01, 60.0);
        let [low, high] = self.disturbance_magnitude.map(|m| finite_or(m, 0.0).clamp(0.0, 2.0));
        self.disturbance_magnitude = [low.min(high), low.max(high)];
    }
}

/// Seconds between the demo's random disturbances.
pub const DISTURBANCE_INTERVAL: f32 = 0.25;
/// Most solver steps one `update` runs (a long pause is not made up all at once).
const MAX_STEPS_PER_UPDATE: u32 = 16;

#[derive(Clone, Debug)]
pub struct Waves {
    params: WaveParams,
    k1: f32,
    k2: f32,
    k3: f32,
    /// Time accumulated towards the next step.
    pending: f32,
    /// Time accumulated towards the next disturbance.
    since_disturbance: f32,
    previous: Vec<f32>,
    current: Vec<f32>,
    normals: Vec<Vec3>,
    tangents: Vec<Vec3>,
    random: SplitMix64,
    steps: u64,
}

impl Waves {
    pub fn new(params: WaveParams, seed: u64) -> Self {
        let params = WaveParams { rows: params.rows.max(3), columns: params.columns.max(3), ..params };
        let count = (params.rows * params.columns) as usize;
        let d = params.damping * params.time_step + 2.0;
        let e = (params.speed * params.speed) * (params.time_step * params.time_step)
            / (params.spatial_step * params.spatial_step);
        Self {
            params,
            k1: (params.damping * params.time_step - 2.0) / d,
            k2: (4.0 - 8.0 * e) / d,
            k3: (2.0 * e) / d,
            pending: 0.0,
            since_disturbance: 0.0,
            previous: vec![0.0; count],
            current: vec![0.0; count],
            normals: vec![Vec3::Y; count],
            tangents: vec![Vec3::X; count],
            random: SplitMix64::new(seed),
            steps: 0,
        }
    }

    pub fn params(&self) -> &WaveParams {
        &self.params
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    pub fn width(&self) -> f32 {
        (self.params.columns - 1) as f32 * self.params.spatial_step
    }

    pub fn depth(&self) -> f32 {
        (self.params.rows - 1) as f32 * self.params.spatial_step
    }

    fn index(&self, i: u32, j: u32) -> usize {
        (i * self.params.columns + j) as usize
    }

    pub fn height(&self, i: u32, j: u32) -> f32 {
        self.current[self.index(i, j)]
    }

    /// Advances by `dt` seconds: a solver step for every time step of
    /// accumulated time, and with `disturb` the demo's random disturbance
    /// every `disturbance_interval`. (The book's `Update` zeroes what it
    /// accumulated after a step, so at 60 frames a second it steps every
    /// other frame, 1/30 s, and its water runs 10 % slower than dt says.)
    pub fn update(&mut self, dt: f32, disturb: bool) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        if disturb {
            self.since_disturbance += dt;
            while self.since_disturbance >= self.params.disturbance_interval {
                self.since_disturbance -= self.params.disturbance_interval;
                self.random_disturbance();
            }
        }
        self.pending += dt;
        if self.params.stepping == Stepping::Book {
            // Waves::Update: one step when dt has built up, and the timer back to zero.
            if self.pending >= self.params.time_step {
                self.step();
                self.pending = 0.0;
            }
            return;
        }
        let mut steps = 0;
        while self.pending >= self.params.time_step && steps < MAX_STEPS_PER_UPDATE {
            self.step();
            self.pending -= self.params.time_step;
            steps += 1;
        }
        if steps == MAX_STEPS_PER_UPDATE {
            self.pending = self.pending.min(self.params.time_step);
        }
    }

    /// Skips `steps` time steps without solving: the water is left still and
    /// the disturbances of those steps are drawn (and dropped), so what
    /// follows is what a full simulation gives once the dropped ones have
    /// died away. With damping 0.2 an old wave is down to e^(-0.1 t) of its
    /// height after t seconds: 2 minutes take it below 1e-5.
    pub fn skip(&mut self, steps: u64, disturb: bool) {
        self.previous.fill(0.0);
        self.current.fill(0.0);
        self.normals.fill(Vec3::Y);
        self.tangents.fill(Vec3::X);
        self.pending = 0.0;
        if disturb {
            let interval = f64::from(self.params.disturbance_interval);
            let total = f64::from(self.since_disturbance) + steps as f64 * self.params.step_interval();
            let count = (total / interval).floor();
            for _ in 0..count as u64 {
                self.draw_disturbance();
            }
            self.since_disturbance = (total - count * interval) as f32;
        }
        self.steps += steps;
    }

    fn draw_disturbance(&mut self) -> (u32, u32, f32) {
        let i = self.random.range_u32(4, self.params.rows - 5);
        let j = self.random.range_u32(4, self.params.columns - 5);
        let [low, high] = self.params.disturbance_magnitude;
        (i, j, self.random.range_f32(low, high))
    }

    /// The demo's `UpdateWaves` disturbance: a random interior point, a random magnitude.
    fn random_disturbance(&mut self) {
        let (i, j, magnitude) = self.draw_disturbance();
        self.disturb(i, j, magnitude);
    }

    /// Raises point (i, j) by `magnitude` and its four neighbours by half
    /// that. Points on or next to the boundary are ignored (the boundary is fixed).
    pub fn disturb(&mut self, i: u32, j: u32, magnitude: f32) {
        let (rows, columns) = (self.params.rows, self.params.columns);
        if i <= 1 || j <= 1 || i >= rows - 2 || j >= columns - 2 {
            return;
        }
        let half = 0.5 * magnitude;
        let at = self.index(i, j);
        self.current[at] += magnitude;
        for (di, dj) in [(0, 1), (0, -1), (1, 0), (-1, 0)] {
            let neighbour = self.index((i as i32 + di) as u32, (j as i32 + dj) as u32);
            self.current[neighbour] += half;
        }
    }

    /// One finite-difference step, then normals and tangents from the new heights.
    pub fn step(&mut self) {
        let (rows, columns) = (self.params.rows, self.params.columns);
        for i in 1..rows - 1 {
            for j in 1..columns - 1 {
                let at = self.index(i, j);
                let neighbours = self.current[self.index(i + 1, j)]
                    + self.current[self.index(i - 1, j)]
                    + self.current[self.index(i, j + 1)]
                    + self.current[self.index(i, j - 1)];
                // The new solution overwrites the previous one, which is no longer needed.
                self.previous[at] = self.k1 * self.previous[at] + self.k2 * self.current[at] + self.k3 * neighbours;
            }
        }
        std::mem::swap(&mut self.previous, &mut self.current);
        let two_dx = 2.0 * self.params.spatial_step;
        for i in 1..rows - 1 {
            for j in 1..columns - 1 {
                let left = self.current[self.index(i, j - 1)];
                let right = self.current[self.index(i, j + 1)];
                let top = self.current[self.index(i - 1, j)];
                let bottom = self.current[self.index(i + 1, j)];
                let at = self.index(i, j);
                self.normals[at] = Vec3::new(left - right, two_dx, bottom - top).normalize();
                self.tangents[at] = Vec3::new(two_dx, right - left, 0.0).normalize();
            }
        }
        self.steps += 1;
    }

    /// Sum of squared heights and squared velocities (per step): a measure of
    /// the energy in the water, which damping makes decay.
    pub fn energy(&self) -> f32 {
        self.current.iter().zip(&self.previous).map(|(c, p)| c * c + (c - p) * (c - p)).sum()
    }

    /// Writes the grid as vertices (the layout of `create_grid`), with the
    /// book's uv u = 0.5 + x / (n dx), v = 0.5 - z / (m dx): it divides by
    /// the count of points times dx, one dx more than the grid spans, so u
    /// runs 0.004..0.996, not 0..1. `out` is resized only when its length is
    /// wrong, so a frame's update reuses the same buffer.
    pub fn write_vertices(&self, out: &mut Vec<Vertex>) {
        let count = self.current.len();
        out.resize(count, Vertex::new([0.0; 3], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0; 2]));
        let (width, depth) = (self.width(), self.depth());
        let dx = self.params.spatial_step;
        let (uv_width, uv_depth) = (self.params.columns as f32 * dx, self.params.rows as f32 * dx);
        for i in 0..self.params.rows {
            let z = 0.5 * depth - i as f32 * dx;
            for j in 0..self.params.columns {
                let x = -0.5 * width + j as f32 * dx;
                let at = self.index(i, j);
                out[at] = Vertex::new(
                    [x, self.current[at], z],
                    self.normals[at].to_array(),
                    self.tangents[at].to_array(),
                    [0.5 + x / uv_width, 0.5 - z / uv_depth],
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> WaveParams {
        WaveParams { rows: 32, columns: 32, ..WaveParams::default() }
    }

    #[test]
    fn same_seed_same_waves() {
        let (mut a, mut b) = (Waves::new(small(), 7), Waves::new(small(), 7));
        let mut c = Waves::new(small(), 8);
        for _ in 0..200 {
            a.update(1.0 / 60.0, true);
            b.update(1.0 / 60.0, true);
            c.update(1.0 / 60.0, true);
        }
        assert_eq!(a.current, b.current);
        assert_ne!(a.current, c.current);
    }

    #[test]
    fn steps_only_when_the_time_step_is_reached() {
        let mut waves = Waves::new(small(), 1);
        waves.update(0.02, false);
        assert_eq!(waves.steps(), 0);
        waves.update(0.015, false);
        assert_eq!(waves.steps(), 1);
        waves.update(f32::NAN, false);
        waves.update(-1.0, false);
        assert_eq!(waves.steps(), 1);
    }

    #[test]
    fn one_step_every_time_step_of_simulated_time() {
        // 60 frames of 1/60 s are one second: with a fixed step 33 steps of
        // 0.03 s; with the book's reset-to-zero (the default) 30.
        let mut fixed = Waves::new(WaveParams { stepping: Stepping::Fixed, ..small() }, 1);
        let mut book = Waves::new(small(), 1);
        for _ in 0..60 {
            fixed.update(1.0 / 60.0, false);
            book.update(1.0 / 60.0, false);
        }
        assert_eq!((fixed.steps(), book.steps()), (33, 30));
        assert!((small().step_interval() - 2.0 / 60.0).abs() < 1e-12);
        assert_eq!(WaveParams { stepping: Stepping::Fixed, ..small() }.step_interval(), f64::from(0.03f32));
        let coarse = WaveParams { time_step: 0.05, ..small() };
        assert!((coarse.step_interval() - 3.0 / 60.0).abs() < 1e-12, "0.05 s builds up in 3 frames");
    }

    #[test]
    fn skipping_draws_the_same_disturbances_as_simulating() {
        let (mut full, mut skipped) = (Waves::new(small(), 4), Waves::new(small(), 4));
        // 1010 steps of the book's 1/30 s are 33.67 s: 134 disturbances, with no boundary within rounding.
        let interval = small().step_interval() as f32;
        for _ in 0..1010 {
            full.update(interval, true);
        }
        skipped.skip(1010, true);
        assert_eq!(skipped.steps(), full.steps());
        assert_eq!(skipped.random.next_u64(), full.random.next_u64(), "same draws consumed");
        assert!(skipped.energy() == 0.0);
    }

    #[test]
    fn boundary_stays_at_zero() {
        let mut waves = Waves::new(small(), 3);
        for _ in 0..500 {
            waves.update(0.03, true);
        }
        let (rows, columns) = (small().rows, small().columns);
        for k in 0..rows {
            for (i, j) in [(k, 0), (k, columns - 1), (0, k), (rows - 1, k)] {
                assert_eq!(waves.height(i, j), 0.0, "boundary ({i}, {j}) moved");
            }
        }
        assert!(waves.energy() > 0.0, "the disturbances made waves");
    }

    #[test]
    fn energy_decays_without_disturbances() {
        let mut waves = Waves::new(small(), 5);
        waves.disturb(16, 16, 0.5);
        waves.step();
        let start = waves.energy();
        // 2000 steps are 60 simulated seconds; damping 0.2 takes the amplitude
        // down by about e^(-0.1 t), the energy by its square.
        for _ in 0..2000 {
            waves.step();
        }
        let end = waves.energy();
        assert!(end < 0.05 * start, "energy {start} -> {end}");
        assert!(waves.current.iter().all(|h| h.is_finite()), "the scheme stayed stable");
    }

    #[test]
    fn vertices_follow_the_grid_and_the_uv_rule() {
        let waves = Waves::new(WaveParams::default(), 0);
        let mut vertices = Vec::new();
        waves.write_vertices(&mut vertices);
        assert_eq!(vertices.len(), 128 * 128);
        assert_eq!(vertices[0].position, [-63.5, 0.0, 63.5]);
        // The book's uv divides by n dx = 128: 0.5 - 63.5 / 128 = 0.00390625.
        assert_eq!(vertices[0].uv, [0.00390625, 0.00390625]);
        assert_eq!(vertices[128 * 128 - 1].uv, [0.99609375, 0.99609375]);
        let capacity = vertices.capacity();
        waves.write_vertices(&mut vertices);
        assert_eq!(vertices.capacity(), capacity, "no reallocation per frame");
    }
}
