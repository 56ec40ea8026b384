//! Chapter 19: a two-channel normal map (BC5 keeps only x and y), done in
//! the Normal-map scene. The student writes the pixel shader's decoding in
//! WGSL (`exercise_normal`, the state's `shader`): from the stored texel,
//! which reads (r, g, 0, 1) as a BC5 texture does, the tangent-space normal,
//! rebuilding z. The check draws the close-up stand and the book's layout
//! with the student's code and with the solution and compares the pictures
//! (docs/ARCHITECTURE.md, "Exercises"). The words are in `words.rs`.

use super::{CameraMode, NormalMapLayout, NormalMapState};
use crate::exercise::Exercise;
use crate::exercise::shader::ShaderCheck;
use serde_json::Value;
use texel_core::scenes::AnyState;

pub static EXERCISES: &[Exercise] = &[Exercise {
    id: "two-channel-normals",
    book: "19",
    topic: super::ID,
    set: &["normal_map.two_channel=true", "normal_map.layout=stand", "normal_map.camera=orbit"],
    check: &TWO_CHANNEL,
}];

/// The first code: the three-channel decoding, which gives z = -1 from a
/// two-channel texel (the normals point into the surface).
pub const THREE_CHANNELS: &str = "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {
    return normalize(2.0 * stored.rgb - 1.0);
}
";

/// The solution: x and y from r and g, z rebuilt as the unit vector's.
pub const REBUILT_Z: &str = "fn exercise_normal(stored: vec4<f32>) -> vec3<f32> {
    let xy = 2.0 * stored.rg - 1.0;
    let z = sqrt(max(1.0 - dot(xy, xy), 0.0));
    return vec3<f32>(xy, z);
}
";

/// The stand (view 1) and the book's layout (view 2), at time 0 and once
/// later; nothing but the code is the student's (normal mapping on, the lit
/// view, the book's lights).
static TWO_CHANNEL: ShaderCheck = ShaderCheck {
    function: "exercise_normal",
    start: THREE_CHANNELS,
    solution: REBUILT_Z,
    frames: &[(1, 0.0), (2, 0.0), (1, crate::exercise::TIMES[0])],
    kept: &[],
    framed,
    code_of,
    variants: None,
};

fn code_of(state: &dyn AnyState) -> Option<&str> {
    state.as_any().downcast_ref::<NormalMapState>().map(|state| state.shader.as_str())
}

/// The state drawn for view `view`: the stand through the orbit camera
/// (view 1) or the book's layout through its first-person camera (view 2),
/// two-channel, with `code`.
fn framed(state: &dyn AnyState, view: u32, code: &str) -> Option<Value> {
    let book = NormalMapState::default();
    let mut framed = state.as_any().downcast_ref::<NormalMapState>()?.clone();
    framed.view.camera = book.view.camera;
    framed.first_person = book.first_person;
    framed.normal_map.two_channel = true;
    (framed.normal_map.layout, framed.normal_map.camera) = match view {
        1 => (NormalMapLayout::Stand, CameraMode::Orbit),
        _ => (NormalMapLayout::Book, CameraMode::FirstPerson),
    };
    framed.shader = code.to_owned();
    serde_json::to_value(framed).ok()
}
