//! Chapter 9, exercise 1, done on the Crate: reproduce target pictures by
//! choosing the texture coordinates' scale, the address modes and the
//! filter (checked by picture against each target). Exercises 3 and 4: multitexturing. The
//! student writes the pixel shader's texture lookup in WGSL
//! (`exercise_colour`, the state's `shader`), combining a fire texture and
//! its alpha mask into a fireball on every face (9.3), then turning it
//! about each face's centre with time (9.4). The check draws the Crate with
//! the student's code and with the solution, from two views and at several
//! times, and compares the pictures (the topic's scene draws them; see
//! docs/ARCHITECTURE.md, "Exercises"). The words are in `words.rs`.

use super::CrateState;
use crate::exercise::shader::{ShaderCheck, Variants, wgsl_float};
use crate::exercise::{Check, Exercise, PictureFrame, TIMES, attempt_of};
use serde_json::Value;
use texel_core::exercise::Verdict;
use texel_core::scenes::AnyState;

pub static EXERCISES: &[Exercise] = &[
    Exercise { id: "address-modes", book: "9.1", topic: super::ID, set: &[], check: &AddressTargets },
    Exercise {
        id: "mip-levels",
        book: "9.2",
        topic: super::ID,
        set: &["coloured_mips=true"],
        check: &super::mip_exercise::MipLevels,
    },
    Exercise { id: "fireball", book: "9.3", topic: super::ID, set: &[], check: &MULTIPLY },
    Exercise { id: "fireball-turning", book: "9.4", topic: super::ID, set: &[], check: &TURN },
];

/// Exercise 9.1's targets, one an attempt: the Crate with its texture
/// coordinates scaled to 0..3 (gTexTransform) and an address mode, border
/// colour and filter each (the book's Figures 9.11 to 9.14 and a mixed one).
pub const TARGETS: &[&[&str]] = &[
    &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=wrap", "sampler.address_v=wrap"],
    &[
        "texture_transforms.objects.box.scale=[3,3]",
        "sampler.address_u=border",
        "sampler.address_v=border",
        "sampler.border_color=[0,0,1,1]",
    ],
    &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=clamp", "sampler.address_v=clamp"],
    &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=mirror", "sampler.address_v=mirror"],
    &[
        "texture_transforms.objects.box.scale=[2,3]",
        "sampler.address_u=wrap",
        "sampler.address_v=clamp",
        "sampler.filter=MIN_MAG_MIP_LINEAR",
    ],
];

/// The tilings a student id may give 9.1's targets (first: each target's own).
pub const TILINGS: [Option<[f32; 2]>; 4] = [None, Some([2.0, 2.0]), Some([4.0, 4.0]), Some([2.0, 4.0])];

/// Problem `attempt` of 9.1: its target (`attempt` mod 5) and its tiling
/// (the target's own for the first five, then each of [`TILINGS`]).
pub fn target_set(attempt: u32) -> Vec<String> {
    let target = TARGETS[attempt as usize % TARGETS.len()];
    let tiling = TILINGS[attempt as usize / TARGETS.len() % TILINGS.len()];
    target
        .iter()
        .map(|assignment| match tiling {
            Some([u, v]) if assignment.starts_with("texture_transforms.objects.box.scale=") => {
                format!("texture_transforms.objects.box.scale=[{u},{v}]")
            }
            _ => (*assignment).to_owned(),
        })
        .collect()
}

/// Exercise 9.1: reproduce a target picture of the Crate by choosing its
/// texture coordinates' scale, the address modes and the filter.
struct AddressTargets;

impl AddressTargets {
    /// The target of `attempt`: the exercise's own Crate (`start`: the
    /// book's, seen by the book's camera) with the book's sampler and
    /// tiling changed by the target's assignments.
    fn target(attempt: u32, start: &CrateState) -> CrateState {
        let mut json = serde_json::to_value(start).unwrap_or(Value::Null);
        for assignment in target_set(attempt) {
            let _ = texel_core::state::assign(&mut json, &assignment);
        }
        serde_json::from_value(json).unwrap_or_else(|_| start.clone())
    }
}

/// What 9.1 lets the student change: the sampler and the texture
/// transforms (gTexTransform, and gMatTransform, which tiles as well).
const ADDRESS_KEPT: &[&str] = &["sampler", "texture_transforms"];

impl Check for AddressTargets {
    fn start(&self, attempt: u32) -> Value {
        serde_json::json!({ "attempt": attempt })
    }

    fn accepts(&self, work: &Value) -> Result<(), String> {
        match work.get("attempt") {
            Some(Value::Number(n)) if n.as_u64().is_some() => Ok(()),
            _ => Err("the work is the target's number (attempt)".to_owned()),
        }
    }

    fn check(&self, _work: &Value, _state: &dyn AnyState) -> Verdict {
        Verdict::from_findings(Vec::new())
    }

    fn solution(&self, work: &Value) -> (Value, Vec<String>) {
        let set = target_set(attempt_of(work));
        // From the book's sampler and tiling, then the target's.
        let mut all = vec![
            "texture_transforms.objects.box.scale=[1,1]".to_owned(),
            format!("sampler={}", serde_json::to_value(CrateState::default().view.sampler).unwrap_or(Value::Null)),
        ];
        all.extend(set);
        (work.clone(), all)
    }

    fn givens(&self, work: &Value) -> Vec<(String, String)> {
        vec![("#".to_owned(), format!("{} / {}", attempt_of(work) as usize % TARGETS.len() + 1, TARGETS.len()))]
    }

    fn answers(&self) -> &'static [&'static str] {
        &[]
    }

    /// The target and the student's Crate, both from the exercise's own
    /// frame, at time 0 and at a time no scrolling speed aliases with.
    fn pictures(&self, work: &Value, state: &dyn AnyState, start: &dyn AnyState) -> Vec<PictureFrame> {
        if state.as_any().downcast_ref::<CrateState>().is_none() {
            return Vec::new();
        }
        let Some(start) = start.as_any().downcast_ref::<CrateState>() else { return Vec::new() };
        let reference = serde_json::to_value(Self::target(attempt_of(work), start)).unwrap_or(Value::Null);
        let student = crate::exercise::pinned(start, state, ADDRESS_KEPT).to_json();
        [0.0, TIMES[0]]
            .into_iter()
            .map(|time| PictureFrame { view: 1, student: student.clone(), reference: reference.clone(), time })
            .collect()
    }

    fn parts(&self, _work: &Value) -> u32 {
        2
    }

    fn problems(&self) -> Option<u32> {
        Some((TARGETS.len() * TILINGS.len()) as u32)
    }

    fn shows_target(&self) -> bool {
        true
    }
}

/// 9.3's first code: the fire alone.
pub const FIRE_ONLY: &str = "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let fire = textureSample(flare_map, layer_sampler, uv);
    return fire;
}
";

/// 9.3's solution (and 9.4's first code): the fire times its mask.
pub const FIREBALL: &str = "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let fire = textureSample(flare_map, layer_sampler, uv);
    let mask = textureSample(flare_alpha_map, layer_sampler, uv);
    return fire * mask;
}
";

/// 9.4's solution: the texture coordinates turned by `time` radians about
/// the face's centre (0.5, 0.5), then the fireball read there.
pub const TURNING: &str = "fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {
    let c = cos(time);
    let s = sin(time);
    let centred = uv - vec2<f32>(0.5, 0.5);
    let turned = vec2<f32>(c * centred.x - s * centred.y, s * centred.x + c * centred.y) + vec2<f32>(0.5, 0.5);
    let fire = textureSample(flare_map, layer_sampler, turned);
    let mask = textureSample(flare_alpha_map, layer_sampler, turned);
    return fire * mask;
}
";

/// The multitexturing exercises, each view at time 0 and at times no
/// simple speed aliases with ([`TIMES`]). 9.3 keeps nothing but the code;
/// 9.4 keeps the texture transforms too: the book turns the texture with a
/// gTexTransform rotation about the centre, with 9.3's code unchanged.
static MULTIPLY: ShaderCheck = ShaderCheck {
    function: "exercise_colour",
    start: FIRE_ONLY,
    solution: FIREBALL,
    frames: &[(1, 0.0), (2, 0.0), (1, TIMES[0]), (2, TIMES[1])],
    kept: &[],
    framed,
    code_of,
    variants: Some(&TINTED),
};
static TURN: ShaderCheck = ShaderCheck {
    function: "exercise_colour",
    start: FIREBALL,
    solution: TURNING,
    frames: &[(1, 0.0), (1, TIMES[0]), (1, TIMES[1]), (2, TIMES[2])],
    kept: &["texture_transforms"],
    framed,
    code_of,
    variants: Some(&SPEEDS),
};

/// 9.3's problems: the fireball times a tint `c` (problem 0: white, the book's).
pub const TINTS: [[f32; 3]; 6] =
    [[1.0, 1.0, 1.0], [1.0, 0.8, 0.5], [0.6, 0.8, 1.0], [1.0, 0.6, 0.6], [0.7, 1.0, 0.7], [1.0, 1.0, 0.5]];
/// 9.4's problems: the turning speed ω in radians a second (problem 0: 1, the book's).
/// The centre stays (0.5, 0.5): the book turns the texture with gTexTransform's
/// rotation about the centre, which a centre elsewhere would rule out.
pub const OMEGAS: [f32; 8] = [1.0, 0.6, 0.8, 1.2, 1.4, 1.6, 1.8, 2.0];

static TINTED: Variants = Variants { count: TINTS.len() as u32, solution: tinted, givens: tint_givens };
static SPEEDS: Variants = Variants { count: OMEGAS.len() as u32, solution: turning_at, givens: speed_givens };

fn tint(n: u32) -> [f32; 3] {
    TINTS[n as usize % TINTS.len()]
}

fn tinted(n: u32) -> String {
    let [r, g, b] = tint(n);
    if n == 0 {
        return FIREBALL.to_owned();
    }
    let c = format!("vec4<f32>({}, {}, {}, 1.0)", wgsl_float(r), wgsl_float(g), wgsl_float(b));
    FIREBALL.replace("return fire * mask;", &format!("return fire * mask * {c};"))
}

fn tint_givens(n: u32) -> Vec<(String, String)> {
    let [r, g, b] = tint(n);
    vec![("c".to_owned(), format!("({r}, {g}, {b}, 1)"))]
}

fn omega(n: u32) -> f32 {
    OMEGAS[n as usize % OMEGAS.len()]
}

fn turning_at(n: u32) -> String {
    if n == 0 {
        return TURNING.to_owned();
    }
    let angle = format!("{} * time", wgsl_float(omega(n)));
    TURNING.replace("cos(time)", &format!("cos({angle})")).replace("sin(time)", &format!("sin({angle})"))
}

fn speed_givens(n: u32) -> Vec<(String, String)> {
    vec![("ω".to_owned(), format!("{} rad/s", omega(n)))]
}

fn code_of(state: &dyn AnyState) -> Option<&str> {
    state.as_any().downcast_ref::<CrateState>().map(|state| state.shader.as_str())
}

/// The state drawn for view `view`, seen by the book's camera (view 1) or
/// from behind (view 2, the other three faces), with `code`.
fn framed(state: &dyn AnyState, view: u32, code: &str) -> Option<Value> {
    let mut framed = state.as_any().downcast_ref::<CrateState>()?.clone();
    framed.view.camera = CrateState::default().view.camera;
    if view == 2 {
        framed.view.camera.theta += std::f32::consts::PI;
        framed.view.camera.phi = 1.2;
    }
    framed.shader = code.to_owned();
    serde_json::to_value(framed).ok()
}
