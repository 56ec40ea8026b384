//! Chapter 9, exercise 2, done on the Crate: with a chain whose levels
//! differ (the coloured chain, or a DDS file of the student's own), move
//! the camera until the centre of the picture samples the levels asked
//! for, with MIP_POINT (one level) or MIP_LINEAR (two, with weights). The
//! check measures λ at the picture's centre as D3D12 does
//! (`texel_core::exercise::mip_level`), for the picture's own size (the
//! app keeps the work's `width` and `height` those of the viewport).

use super::{CrateState, TEXTURE_SIZE};
use crate::exercise::Check;
use serde_json::Value;
use std::sync::OnceLock;
use texel_core::d3d12_sampler::Filter;
use texel_core::exercise::mip_level::{self, Footprint};
use texel_core::exercise::{Finding, Verdict};
use texel_core::mesh::MeshData;
use texel_core::scenes::AnyState;

/// Each attempt's task: λ wanted, how far off it may be, and whether the
/// mip filter blends (MIP_LINEAR) or picks one level (MIP_POINT).
const TASKS: [(f32, f32, bool); 4] = [(2.0, 0.5, false), (3.0, 0.5, false), (1.5, 0.1, true), (2.25, 0.1, true)];
/// The chain's levels: 512 down to 1.
const LEVELS: u32 = TEXTURE_SIZE.ilog2() + 1;

pub struct MipLevels;

#[derive(serde::Deserialize)]
struct Work {
    #[serde(default)]
    attempt: u32,
    #[serde(default = "default_width")]
    width: u32,
    #[serde(default = "default_height")]
    height: u32,
}

fn default_width() -> u32 {
    1280
}

fn default_height() -> u32 {
    720
}

fn work_of(work: &Value) -> Result<Work, String> {
    serde_json::from_value(work.clone()).map_err(|err| err.to_string())
}

/// λ of the tasks after the first four, which a student id may give:
/// MIP_POINT's whole levels and MIP_LINEAR's blends, in turn.
const POINT_LEVELS: [f32; 4] = [1.0, 2.0, 3.0, 4.0];
const BLENDS: [f32; 6] = [1.25, 1.75, 2.5, 2.75, 3.25, 3.5];
/// How many tasks there are.
const PROBLEMS: u32 = (TASKS.len() + POINT_LEVELS.len() + BLENDS.len()) as u32;

fn task(attempt: u32) -> (f32, f32, bool) {
    let n = (attempt % PROBLEMS) as usize;
    match n.checked_sub(TASKS.len()) {
        None => TASKS[n],
        Some(k) if k < POINT_LEVELS.len() => (POINT_LEVELS[k], 0.5, false),
        Some(k) => (BLENDS[k - POINT_LEVELS.len()], 0.1, true),
    }
}

/// The Crate's box (CreateBox(1, 1, 1, 3)), made once.
fn box_mesh() -> &'static MeshData {
    static MESH: OnceLock<MeshData> = OnceLock::new();
    MESH.get_or_init(|| texel_core::geometry::create_subdivided_box(1.0, 1.0, 1.0, 3))
}

/// What the centre of the student's picture samples.
fn footprint(work: &Work, state: &CrateState) -> Option<Footprint> {
    let view = &state.view;
    let aspect = work.width.max(1) as f32 / work.height.max(1) as f32;
    let tex_from_mesh = view.texture_transforms.material("wood_crate").matrix_at(0.0)
        * view.texture_transforms.object("box").matrix_at(0.0);
    mip_level::at_centre(
        box_mesh(),
        glam::Mat4::IDENTITY,
        view.camera.clip_from_world(aspect),
        tex_from_mesh,
        (work.width, work.height),
        TEXTURE_SIZE,
        LEVELS,
        &view.sampler,
    )
}

/// The finding on λ at the picture's centre (`given` empty: no box there).
pub const LAMBDA: &str = "λ";
/// The finding on a chain that is not the coloured one (switched off, or
/// hidden by render to texture).
pub const CHAIN: &str = "coloured_mips";

/// Whether `lod` meets the task: MIP_POINT reads level ⌊λ + 0.5⌋, so its
/// range is half open (λ = 3.5 reads level 4); MIP_LINEAR's weights may be
/// off by `within` either way.
fn in_range(lod: f32, wanted: f32, within: f32, blends: bool) -> bool {
    if blends { (lod - wanted).abs() <= within } else { lod - wanted >= -within && lod - wanted < within }
}

/// The task's range of λ, as the finding gives it: `[2.50, 3.50)`.
fn range_text(wanted: f32, within: f32, blends: bool) -> String {
    let close = if blends { ']' } else { ')' };
    format!("[{:.2}, {:.2}{close}", wanted - within, wanted + within)
}

/// `L2` or `L1 × 0.50 + L2 × 0.50`: the levels a footprint reads.
fn levels_text(lod: f32, blends: bool) -> String {
    if !blends {
        return format!("L{}", (lod + 0.5).floor());
    }
    let below = lod.floor();
    let weight = lod - below;
    format!("L{below} × {:.2} + L{} × {weight:.2}", 1.0 - weight, below + 1.0)
}

fn finding(what: &str, expected: String, given: String, off_by: Option<f64>) -> Finding {
    Finding { what: what.to_owned(), expected, given, off_by, region: None }
}

impl Check for MipLevels {
    fn start(&self, attempt: u32) -> Value {
        serde_json::json!({ "attempt": attempt, "width": default_width(), "height": default_height() })
    }

    fn accepts(&self, work: &Value) -> Result<(), String> {
        work_of(work).map(|_| ())
    }

    fn check(&self, work: &Value, state: &dyn AnyState) -> Verdict {
        let (Ok(work), Some(state)) = (work_of(work), state.as_any().downcast_ref::<CrateState>()) else {
            return Verdict::from_findings(vec![finding("λ", String::new(), String::new(), None)]);
        };
        let (wanted, within, blends) = task(work.attempt);
        let filter = state.view.sampler.filter;
        let mut findings = Vec::new();
        // The check measures the coloured chain's 512 × 512 levels: a
        // picture of another texture says nothing of which level shows.
        if !state.coloured_mips || state.render_to_texture {
            findings.push(finding(CHAIN, "true".to_owned(), "false".to_owned(), None));
        }
        if filter.is_anisotropic() || mip_level::blends_levels(&state.view.sampler) != blends {
            let expected = if blends { Filter::MinMagMipLinear } else { Filter::MinMagMipPoint };
            findings.push(finding(
                "sampler.filter",
                expected.d3d12_name().to_owned(),
                filter.d3d12_name().to_owned(),
                None,
            ));
        }
        // The levels the task reads and their neighbours must look different.
        let first = (wanted.floor() as usize).saturating_sub(1);
        let colour = |level: usize| state.mip_colours.get(level).or(state.mip_colours.last());
        for level in first..first + 3 {
            if state.coloured_mips && colour(level) == colour(level + 1) {
                findings.push(finding("levels", String::new(), format!("{level},{}", level + 1), None));
            }
        }
        match footprint(&work, state) {
            Some(at) if in_range(at.lod, wanted, within, blends) => {}
            Some(at) => findings.push(finding(
                LAMBDA,
                range_text(wanted, within, blends),
                format!("{:.2}", at.lod),
                Some(f64::from(at.lod - wanted)),
            )),
            None => findings.push(finding(LAMBDA, range_text(wanted, within, blends), String::new(), None)),
        }
        Verdict::from_findings(findings)
    }

    /// The filter, and the camera moved straight out or in until λ is right
    /// (the radius that gives it, found by halving the interval).
    fn solution(&self, work: &Value) -> (Value, Vec<String>) {
        let Ok(parsed) = work_of(work) else { return (work.clone(), Vec::new()) };
        let (wanted, _, blends) = task(parsed.attempt);
        let filter = if blends { "MIN_MAG_MIP_LINEAR" } else { "MIN_MAG_MIP_POINT" };
        let mut state = CrateState::default();
        state.view.sampler.filter = if blends { Filter::MinMagMipLinear } else { Filter::MinMagMipPoint };
        let (mut near, mut far) = (0.6f32, 200.0f32);
        for _ in 0..60 {
            let middle = (near * far).sqrt();
            state.view.camera.radius = middle;
            match footprint(&parsed, &state) {
                Some(at) if at.lod < wanted => near = middle,
                _ => far = middle,
            }
        }
        let radius = (near * far).sqrt();
        let set = vec![
            format!("sampler.filter={filter}"),
            format!("camera={}", serde_json::to_value(CrateState::default().view.camera).unwrap_or(Value::Null)),
            format!("camera.radius={radius}"),
            "coloured_mips=true".to_owned(),
            "render_to_texture=false".to_owned(),
        ];
        (work.clone(), set)
    }

    fn givens(&self, work: &Value) -> Vec<(String, String)> {
        let (wanted, _, blends) = task(work_of(work).map_or(0, |w| w.attempt));
        let filter = if blends { "MIP_LINEAR" } else { "MIP_POINT" };
        vec![(filter.to_owned(), levels_text(wanted, blends)), ("λ".to_owned(), format!("{wanted:.2}"))]
    }

    fn answers(&self) -> &'static [&'static str] {
        &[]
    }

    /// The chain, the filter and λ.
    fn parts(&self, _work: &Value) -> u32 {
        3
    }

    fn problems(&self) -> Option<u32> {
        Some(PROBLEMS)
    }

    fn readout(&self, work: &Value, state: &dyn AnyState) -> Vec<(String, String)> {
        let (Ok(work), Some(state)) = (work_of(work), state.as_any().downcast_ref::<CrateState>()) else {
            return Vec::new();
        };
        let Some(at) = footprint(&work, state) else { return vec![("λ".to_owned(), "-".to_owned())] };
        vec![
            ("λ".to_owned(), format!("{:.2}", at.lod)),
            ("MIP_POINT".to_owned(), levels_text(at.lod, false)),
            ("MIP_LINEAR".to_owned(), levels_text(at.lod, true)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::scenes::AnyState;

    fn state_after(set: &[String]) -> Box<dyn AnyState> {
        let mut state: Box<dyn AnyState> = Box::new(CrateState::default());
        state.assign(&set.iter().map(String::as_str).collect::<Vec<_>>()).expect("the assignments");
        state
    }

    #[test]
    fn each_task_passes_its_solution_and_not_the_near_misses() {
        for attempt in 0..PROBLEMS {
            let work = MipLevels.start(attempt);
            let (_, set) = MipLevels.solution(&work);
            let solved = state_after(&set);
            assert!(MipLevels.check(&work, solved.as_ref()).passed, "task {attempt}: {set:?}");
            // The other mip filter at the same distance: the filter is named.
            let other = if task(attempt).2 { "MIN_MAG_MIP_POINT" } else { "MIN_MAG_MIP_LINEAR" };
            let mut swapped = set.clone();
            swapped[0] = format!("sampler.filter={other}");
            let verdict = MipLevels.check(&work, state_after(&swapped).as_ref());
            assert!(verdict.findings.iter().any(|f| f.what == "sampler.filter"), "task {attempt}: {verdict:?}");
            // The same camera in a picture half as tall samples a level further down.
            let small = serde_json::json!({ "attempt": attempt, "width": 640, "height": 360 });
            let verdict = MipLevels.check(&small, solved.as_ref());
            let lod = verdict.findings.iter().find(|f| f.what == "λ").expect("λ is off");
            assert!((lod.off_by.expect("a number") - 1.0).abs() < 0.1, "task {attempt}: {lod:?}");
        }
        // A chain made by hand with two neighbouring levels alike is named.
        let mut alike = state_after(&MipLevels.solution(&MipLevels.start(0)).1);
        alike.assign(&["mip_colours.2=[60,200,60]"]).expect("a colour");
        let verdict = MipLevels.check(&MipLevels.start(0), alike.as_ref());
        assert!(verdict.findings.iter().any(|f| f.what == "levels" && f.given == "2,3"), "{verdict:?}");
        // The chain switched off, or hidden by render to texture: named.
        for off in ["coloured_mips=false", "render_to_texture=true"] {
            let mut hidden = state_after(&MipLevels.solution(&MipLevels.start(0)).1);
            hidden.assign(&[off]).expect("a switch");
            let verdict = MipLevels.check(&MipLevels.start(0), hidden.as_ref());
            assert!(verdict.findings.iter().any(|f| f.what == CHAIN), "{off}: {verdict:?}");
        }
        // MIP_POINT at λ = 3.5 reads level 4 (⌊λ + 0.5⌋): task 2 (L3) is not met; 2.5 reads L3.
        assert!(!in_range(3.5, 3.0, 0.5, false) && in_range(2.5, 3.0, 0.5, false));
        assert_eq!(levels_text(3.5, false), "L4");
        assert!(in_range(1.59, 1.5, 0.1, true) && !in_range(1.62, 1.5, 0.1, true));
        // The book's Crate up close samples level 0 or so: not level 2.
        assert!(!MipLevels.check(&MipLevels.start(0), &CrateState::default()).passed);
        let rows = MipLevels.readout(&MipLevels.start(2), &CrateState::default());
        assert_eq!(rows.iter().map(|(label, _)| label.as_str()).collect::<Vec<_>>(), ["λ", "MIP_POINT", "MIP_LINEAR"]);
        assert_eq!(levels_text(1.25, true), "L1 × 0.75 + L2 × 0.25");
        assert_eq!(levels_text(1.6, false), "L2");
    }
}
