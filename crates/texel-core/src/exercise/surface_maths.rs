//! Chapter 9, exercise 5: a triangle with positions p0, p1, p2 and texture
//! coordinates q0, q1, q2. For a point with texture coordinates (u, v):
//! find (s, t) with (u, v) - q0 = s (q1 - q0) + t (q2 - q0), the point
//! p(u, v) = p0 + s (p1 - p0) + t (p2 - p0), and its derivatives dp/du and
//! dp/dv, which are the triangle's tangent and bitangent before they are
//! normalised (chapter 19: `crate::tangent::triangle_uv_frame`).
//!
//! Every attempt is a new triangle ([`Problem::of_attempt`]), made of small
//! numbers so the student can work it on paper: integer positions, texture
//! coordinates in quarters, and a point whose (s, t) are in eighths.

use super::{Finding, Verdict, check_number};
use crate::random::SplitMix64;
use serde::{Deserialize, Serialize};

/// How close a typed answer must be: 0.5 % (of the value, or absolute
/// below 1), enough for answers worked to three decimals.
pub const TOLERANCE: f64 = 5e-3;

/// One attempt's triangle and point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Problem {
    pub positions: [[f64; 3]; 3],
    pub uvs: [[f64; 2]; 3],
    /// The point's (u, v).
    pub uv: [f64; 2],
}

/// The answers' names, in the panel's order: the fields of [`Answers`].
pub const FIELDS: [&str; 11] =
    ["s", "t", "p_x", "p_y", "p_z", "dp_du_x", "dp_du_y", "dp_du_z", "dp_dv_x", "dp_dv_y", "dp_dv_z"];

/// The right answers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    pub s: f64,
    pub t: f64,
    pub p: [f64; 3],
    pub dp_du: [f64; 3],
    pub dp_dv: [f64; 3],
}

/// What the student typed (none yet: `None`), and which attempt it is.
/// Its fields are the `path=value` names of links and `texel check`
/// (`s=0.25`, `dp_du_x=1.5`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Answers {
    pub attempt: u32,
    pub s: Option<f64>,
    pub t: Option<f64>,
    pub p_x: Option<f64>,
    pub p_y: Option<f64>,
    pub p_z: Option<f64>,
    pub dp_du_x: Option<f64>,
    pub dp_du_y: Option<f64>,
    pub dp_du_z: Option<f64>,
    pub dp_dv_x: Option<f64>,
    pub dp_dv_y: Option<f64>,
    pub dp_dv_z: Option<f64>,
}

impl Solution {
    /// The answers in [`FIELDS`]' order.
    pub fn values(&self) -> [f64; 11] {
        let [p, du, dv] = [self.p, self.dp_du, self.dp_dv];
        [self.s, self.t, p[0], p[1], p[2], du[0], du[1], du[2], dv[0], dv[1], dv[2]]
    }
}

impl Answers {
    /// What was typed, in [`FIELDS`]' order.
    pub fn values(&self) -> [Option<f64>; 11] {
        [
            self.s,
            self.t,
            self.p_x,
            self.p_y,
            self.p_z,
            self.dp_du_x,
            self.dp_du_y,
            self.dp_du_z,
            self.dp_dv_x,
            self.dp_dv_y,
            self.dp_dv_z,
        ]
    }
}

impl Problem {
    /// Attempt `attempt`'s triangle: the same on every machine.
    pub fn of_attempt(attempt: u32) -> Self {
        let mut random = SplitMix64::new(0x0009_0005_7e8e_1000 ^ u64::from(attempt).wrapping_mul(0x9e37_79b9));
        loop {
            let mut int =
                |low: i32, high: i32| -> f64 { f64::from(random.range_u32(0, (high - low) as u32) as i32 + low) };
            let positions = [
                [int(-4, 4), int(-4, 4), int(-4, 4)],
                [int(-4, 4), int(-4, 4), int(-4, 4)],
                [int(-4, 4), int(-4, 4), int(-4, 4)],
            ];
            let uvs = [
                [int(0, 8) / 4.0, int(0, 8) / 4.0],
                [int(0, 8) / 4.0, int(0, 8) / 4.0],
                [int(0, 8) / 4.0, int(0, 8) / 4.0],
            ];
            // (s, t) in eighths, inside the triangle (s, t > 0, s + t < 1).
            let s = int(1, 5) / 8.0;
            let t = int(1, 6 - (s * 8.0) as i32) / 8.0;
            let problem = Self { positions, uvs, uv: [0.0; 2] };
            let edges = problem.edges();
            let det = edges.uv1[0] * edges.uv2[1] - edges.uv2[0] * edges.uv1[1];
            let area = cross(edges.p1, edges.p2).iter().map(|c| c * c).sum::<f64>();
            if det.abs() < 0.25 || area < 1.0 {
                continue;
            }
            let uv = [uvs[0][0] + s * edges.uv1[0] + t * edges.uv2[0], uvs[0][1] + s * edges.uv1[1] + t * edges.uv2[1]];
            return Self { uv, ..problem };
        }
    }

    fn edges(&self) -> Edges {
        let sub3 = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
        let sub2 = |a: [f64; 2], b: [f64; 2]| [a[0] - b[0], a[1] - b[1]];
        let [p0, p1, p2] = self.positions;
        let [q0, q1, q2] = self.uvs;
        Edges { p1: sub3(p1, p0), p2: sub3(p2, p0), uv1: sub2(q1, q0), uv2: sub2(q2, q0) }
    }

    /// The answers, by the book's steps: invert the 2 x 2 matrix of uv edges.
    pub fn solution(&self) -> Solution {
        let e = self.edges();
        let det = e.uv1[0] * e.uv2[1] - e.uv2[0] * e.uv1[1];
        // [s t] = inverse([uv1 uv2]) ((u, v) - q0)
        let (du, dv) = (self.uv[0] - self.uvs[0][0], self.uv[1] - self.uvs[0][1]);
        let s = (du * e.uv2[1] - dv * e.uv2[0]) / det;
        let t = (dv * e.uv1[0] - du * e.uv1[1]) / det;
        let p0 = self.positions[0];
        let p = std::array::from_fn(|i| p0[i] + s * e.p1[i] + t * e.p2[i]);
        // ds/du, dt/du, ds/dv, dt/dv are the inverse's entries.
        let (ds_du, dt_du) = (e.uv2[1] / det, -e.uv1[1] / det);
        let (ds_dv, dt_dv) = (-e.uv2[0] / det, e.uv1[0] / det);
        let dp_du = std::array::from_fn(|i| ds_du * e.p1[i] + dt_du * e.p2[i]);
        let dp_dv = std::array::from_fn(|i| ds_dv * e.p1[i] + dt_dv * e.p2[i]);
        Solution { s, t, p, dp_du, dp_dv }
    }

    /// The verdict on `answers` (for this problem): each answer within
    /// [`TOLERANCE`], or a finding naming it, the right value and how far off.
    pub fn check(&self, answers: &Answers) -> Verdict {
        let typed = answers.values();
        let right = self.solution().values();
        let findings: Vec<Finding> = FIELDS
            .iter()
            .zip(right.iter().zip(typed))
            .filter_map(|(what, (expected, given))| check_number(what, *expected, given, TOLERANCE))
            .collect();
        Verdict::from_findings(findings)
    }

    /// The answers of [`Problem::solution`], as the student would type them.
    pub fn solved(&self, attempt: u32) -> Answers {
        let r = self.solution();
        Answers {
            attempt,
            s: Some(r.s),
            t: Some(r.t),
            p_x: Some(r.p[0]),
            p_y: Some(r.p[1]),
            p_z: Some(r.p[2]),
            dp_du_x: Some(r.dp_du[0]),
            dp_du_y: Some(r.dp_du[1]),
            dp_du_z: Some(r.dp_du[2]),
            dp_dv_x: Some(r.dp_dv[0]),
            dp_dv_y: Some(r.dp_dv[1]),
            dp_dv_z: Some(r.dp_dv[2]),
        }
    }
}

struct Edges {
    p1: [f64; 3],
    p2: [f64; 3],
    uv1: [f64; 2],
    uv2: [f64; 2],
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Vec2, Vec3};

    #[test]
    fn every_attempt_is_a_new_workable_triangle() {
        let first = Problem::of_attempt(0);
        assert_eq!(first, Problem::of_attempt(0), "the same attempt, the same triangle");
        assert_ne!(first, Problem::of_attempt(1));
        for attempt in 0..200 {
            let problem = Problem::of_attempt(attempt);
            let r = problem.solution();
            assert!(r.s > 0.0 && r.t > 0.0 && r.s + r.t < 1.0, "attempt {attempt}: the point is inside");
            assert!(((r.s * 8.0) - (r.s * 8.0).round()).abs() < 1e-9, "attempt {attempt}: s in eighths");
        }
    }

    #[test]
    fn the_derivatives_are_the_tangent_and_bitangent_of_normal_mapping() {
        for attempt in 0..50 {
            let problem = Problem::of_attempt(attempt);
            let r = problem.solution();
            let positions = problem.positions.map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32));
            let uvs = problem.uvs.map(|q| Vec2::new(q[0] as f32, q[1] as f32));
            let (tangent, bitangent) = crate::tangent::triangle_uv_frame(positions, uvs).expect("a uv frame");
            for i in 0..3 {
                assert!((f64::from(tangent[i]) - r.dp_du[i]).abs() < 1e-4, "attempt {attempt}");
                assert!((f64::from(bitangent[i]) - r.dp_dv[i]).abs() < 1e-4, "attempt {attempt}");
            }
            // p(u, v) moves along dp/du as u grows: p(u + h) - p(u) = h dp/du.
            let h = 1e-3;
            let moved = Problem { uv: [problem.uv[0] + h, problem.uv[1]], ..problem.clone() }.solution();
            for i in 0..3 {
                assert!(((moved.p[i] - r.p[i]) / h - r.dp_du[i]).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn the_check_fails_at_the_start_and_on_a_near_miss_and_passes_the_solution() {
        let problem = Problem::of_attempt(3);
        let start = problem.check(&Answers { attempt: 3, ..Answers::default() });
        assert!(!start.passed);
        assert_eq!(start.findings.len(), 11, "every answer is missing");
        let solved = problem.solved(3);
        assert!(problem.check(&solved).passed);
        // A near miss: dp/du and dp/dv swapped (the columns of the inverse taken as rows).
        let r = problem.solution();
        let swapped = Answers {
            dp_du_x: Some(r.dp_dv[0]),
            dp_du_y: Some(r.dp_dv[1]),
            dp_du_z: Some(r.dp_dv[2]),
            dp_dv_x: Some(r.dp_du[0]),
            dp_dv_y: Some(r.dp_du[1]),
            dp_dv_z: Some(r.dp_du[2]),
            ..solved.clone()
        };
        let verdict = problem.check(&swapped);
        assert!(!verdict.passed);
        assert!(verdict.findings.iter().all(|f| f.what.starts_with("dp_d")), "{verdict:?}");
        // Rounded to three decimals still passes.
        let rounded = Answers { s: solved.s.map(|s| (s * 1000.0).round() / 1000.0), ..solved };
        assert!(problem.check(&rounded).passed);
    }
}
