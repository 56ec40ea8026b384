//! Chapter 19's water, done in the Hills and Waves scene: the student
//! lights the water through two normal maps scrolling at different speeds
//! and directions, in WGSL (`exercise_water_normal`, the state's
//! `shader`). The check draws the water with the student's code and with
//! the solution at several times and compares the pictures (the waves are
//! the same for both: the same seed and time). The words are in `words.rs`.

use super::HillsWavesState;
use crate::exercise::Exercise;
use crate::exercise::shader::{ShaderCheck, Variants, wgsl_float};
use serde_json::Value;
use texel_core::scenes::AnyState;

pub static EXERCISES: &[Exercise] =
    &[Exercise { id: "water-normal-maps", book: "19", topic: super::ID, set: &[], check: &WATER }];

/// The first code: one normal map, standing still.
pub const ONE_MAP: &str = "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {
    let a = textureSample(water_normal_map_0, layer_sampler, uv).rgb;
    return normalize(2.0 * a - 1.0);
}
";

/// The solution: map 0 scrolls by (0.05, 0.02) a second, map 1 by
/// (-0.03, 0.04); their normals, unpacked, are added and normalised.
pub const TWO_MAPS: &str = "fn exercise_water_normal(uv: vec2<f32>, time: f32) -> vec3<f32> {
    let a = textureSample(water_normal_map_0, layer_sampler, uv + time * vec2<f32>(0.05, 0.02)).rgb;
    let b = textureSample(water_normal_map_1, layer_sampler, uv + time * vec2<f32>(-0.03, 0.04)).rgb;
    return normalize((2.0 * a - 1.0) + (2.0 * b - 1.0));
}
";

/// The book's camera over the water, at three times no simple speed
/// aliases with; nothing but the code is the student's.
static WATER: ShaderCheck = ShaderCheck {
    function: "exercise_water_normal",
    start: ONE_MAP,
    solution: TWO_MAPS,
    frames: &[(1, crate::exercise::TIMES[0]), (1, crate::exercise::TIMES[1]), (1, crate::exercise::TIMES[2])],
    kept: &[],
    framed,
    code_of,
    variants: Some(&VELOCITIES),
};

/// The problems: map 0's and map 1's velocities in texture widths a second
/// (problem 0: the statement's (0.05, 0.02) and (-0.03, 0.04)).
pub const VELOCITY_PAIRS: [[[f32; 2]; 2]; 8] = [
    [[0.05, 0.02], [-0.03, 0.04]],
    [[0.04, 0.03], [-0.04, -0.02]],
    [[0.06, -0.02], [0.02, 0.05]],
    [[0.03, 0.05], [-0.05, 0.01]],
    [[-0.05, 0.02], [0.03, 0.04]],
    [[0.05, 0.05], [-0.02, -0.05]],
    [[0.02, -0.04], [-0.06, 0.02]],
    [[0.07, 0.01], [0.01, 0.06]],
];

static VELOCITIES: Variants = Variants { count: VELOCITY_PAIRS.len() as u32, solution: two_maps_at, givens };

fn pair(n: u32) -> [[f32; 2]; 2] {
    VELOCITY_PAIRS[n as usize % VELOCITY_PAIRS.len()]
}

fn wgsl_vec2([x, y]: [f32; 2]) -> String {
    format!("vec2<f32>({}, {})", wgsl_float(x), wgsl_float(y))
}

fn two_maps_at(n: u32) -> String {
    let [a, b] = pair(n);
    TWO_MAPS.replace("vec2<f32>(0.05, 0.02)", &wgsl_vec2(a)).replace("vec2<f32>(-0.03, 0.04)", &wgsl_vec2(b))
}

fn givens(n: u32) -> Vec<(String, String)> {
    let [[ax, ay], [bx, by]] = pair(n);
    vec![("v0".to_owned(), format!("({ax}, {ay}) /s")), ("v1".to_owned(), format!("({bx}, {by}) /s"))]
}

fn code_of(state: &dyn AnyState) -> Option<&str> {
    state.as_any().downcast_ref::<HillsWavesState>().map(|state| state.shader.as_str())
}

/// A state through the book's camera, with `code`.
fn framed(state: &dyn AnyState, _view: u32, code: &str) -> Option<Value> {
    let mut framed = state.as_any().downcast_ref::<HillsWavesState>()?.clone();
    framed.view.camera = HillsWavesState::default().view.camera;
    framed.shader = code.to_owned();
    serde_json::to_value(framed).ok()
}
