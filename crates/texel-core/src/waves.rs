//! The book's wave simulation (`Waves.cpp`, chapter 7): the 2D wave
//! equation with damping, solved by finite differences on a grid whose
//! boundary stays fixed at zero.

use crate::mesh::Vertex;
use crate::random::SplitMix64;
use glam::Vec3;

/// The Hills and Waves demo's parameters: `Waves(128, 128, 1.0f, 0.03f, 4.0f, 0.2f)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveParams {
    pub rows: u32,
    pub columns: u32,
    /// Grid spacing (dx), world units.
    pub spatial_step: f32,
    /// Simulation time step (dt), seconds.
    pub time_step: f32,
    pub speed: f32,
    pub damping: f32,
}

impl Default for WaveParams {
    fn default() -> Self {
        Self { rows: 128, columns: 128, spatial_step: 1.0, time_step: 0.03, speed: 4.0, damping: 0.2 }
    }
}

/// Seconds between the demo's random disturbances.
pub const DISTURBANCE_INTERVAL: f32 = 0.25;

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

    /// Advances by `dt` seconds: a solver step only when the accumulated time
    /// reaches the time step (as the book's `Update`), and with `disturb` the
    /// demo's random disturbance every quarter second.
    pub fn update(&mut self, dt: f32, disturb: bool) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        if disturb {
            self.since_disturbance += dt;
            while self.since_disturbance >= DISTURBANCE_INTERVAL {
                self.since_disturbance -= DISTURBANCE_INTERVAL;
                self.random_disturbance();
            }
        }
        self.pending += dt;
        if self.pending >= self.params.time_step {
            self.step();
            self.pending = 0.0;
        }
    }

    /// The demo's `UpdateWaves` disturbance: a random interior point, a random magnitude.
    fn random_disturbance(&mut self) {
        let i = self.random.range_u32(4, self.params.rows - 5);
        let j = self.random.range_u32(4, self.params.columns - 5);
        let magnitude = self.random.range_f32(0.2, 0.5);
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

    /// Writes the grid as vertices (the layout of `create_grid`), with uv
    /// u = 0.5 + x / width, v = 0.5 - z / depth. `out` is resized only when its
    /// length is wrong, so a frame's update reuses the same buffer.
    pub fn write_vertices(&self, out: &mut Vec<Vertex>) {
        let count = self.current.len();
        out.resize(count, Vertex::new([0.0; 3], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0; 2]));
        let (width, depth) = (self.width(), self.depth());
        let dx = self.params.spatial_step;
        for i in 0..self.params.rows {
            let z = 0.5 * depth - i as f32 * dx;
            for j in 0..self.params.columns {
                let x = -0.5 * width + j as f32 * dx;
                let at = self.index(i, j);
                out[at] = Vertex::new(
                    [x, self.current[at], z],
                    self.normals[at].to_array(),
                    self.tangents[at].to_array(),
                    [0.5 + x / width, 0.5 - z / depth],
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
        assert_eq!(vertices[0].uv, [0.0, 0.0]);
        assert_eq!(vertices[128 * 128 - 1].uv, [1.0, 1.0]);
        let capacity = vertices.capacity();
        waves.write_vertices(&mut vertices);
        assert_eq!(vertices.capacity(), capacity, "no reallocation per frame");
    }
}
