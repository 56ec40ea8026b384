//! Chapter 9, exercise 6, done in the Shapes scene: the TexColumns demo
//! starts untextured (as the book's lit columns of chapter 8) with the
//! floor untiled; the student gives each group of render items its texture
//! and the floor its tiling. The check reads the state: each group's
//! material, and what each group's texture coordinates become, the product
//! of its gTexTransform and its material's gMatTransform (now and a moment
//! later), as the book's TexColumns has them: the floor tiled 8 × 8 through
//! either matrix passes. The words are in `words.rs`.

use super::{GROUPS, ShapesState, UNTEXTURED, book_textures};
use crate::exercise::{Check, Exercise};
use serde_json::Value;
use texel_core::exercise::{Finding, Verdict};
use texel_core::scenes::AnyState;

pub static EXERCISES: &[Exercise] = &[Exercise {
    id: "texture-the-columns",
    book: "9.6",
    topic: super::ID,
    set: &[
        "textures.grid=\"none\"",
        "textures.box=\"none\"",
        "textures.cylinders=\"none\"",
        "textures.spheres=\"none\"",
        "texture_transforms.objects.grid.scale=[1,1]",
    ],
    check: &TextureTheColumns,
}];

struct TextureTheColumns;

/// What a finding on a group's texture coordinates starts with (`tiling.grid`).
pub const TILING: &str = "tiling";

/// The tolerance on each element of a group's texture-coordinate matrix.
const WITHIN: f32 = 1e-3;

/// What group `group` of `state` does to its texture coordinates at `time`:
/// `(uv, 0, 1) * gTexTransform * gMatTransform`, in column-vector form.
fn coordinates(state: &ShapesState, group: &str, time: f32) -> glam::Mat4 {
    let transforms = &state.view.texture_transforms;
    transforms.material(state.texture_of(group)).matrix_at(time) * transforms.object(group).matrix_at(time)
}

/// A texture-coordinate matrix in words: its tiling along u and v, its
/// turn and its offset (`8 × 8`, `4 × 4, 30°`).
pub fn tiling_text(m: glam::Mat4) -> String {
    let (u, v) = (m.x_axis.truncate().truncate(), m.y_axis.truncate().truncate());
    let mut text = format!("{} × {}", rounded(u.length()), rounded(v.length()));
    let degrees = u.y.atan2(u.x).to_degrees();
    if degrees.abs() > 0.05 {
        text.push_str(&format!(", {}°", rounded(degrees)));
    }
    let offset = m.w_axis.truncate().truncate();
    if offset.length() > WITHIN {
        text.push_str(&format!(", + ({}, {})", rounded(offset.x), rounded(offset.y)));
    }
    text
}

fn rounded(value: f32) -> f32 {
    (value * 100.0).round() / 100.0
}

impl Check for TextureTheColumns {
    fn start(&self, _attempt: u32) -> Value {
        Value::Object(Default::default())
    }

    fn accepts(&self, _work: &Value) -> Result<(), String> {
        Ok(())
    }

    fn check(&self, _work: &Value, state: &dyn AnyState) -> Verdict {
        let Some(state) = state.as_any().downcast_ref::<ShapesState>() else {
            return Verdict::from_findings(vec![Finding {
                what: "scene".to_owned(),
                expected: super::ID.to_owned(),
                given: String::new(),
                off_by: None,
                region: None,
            }]);
        };
        let book = book_textures();
        let mut findings = Vec::new();
        for group in GROUPS {
            let given = state.texture_of(group);
            let expected = book.get(group).map_or(UNTEXTURED, String::as_str);
            if given != expected {
                findings.push(Finding {
                    what: format!("textures.{group}"),
                    expected: expected.to_owned(),
                    given: given.to_owned(),
                    off_by: None,
                    region: None,
                });
            }
        }
        // What is drawn: each group's coordinates, now and a moment later
        // (a scroll or a turn the book's has not shows there).
        let book_state = ShapesState::default();
        for group in GROUPS {
            for time in [0.0, crate::exercise::TIMES[0]] {
                let (given, expected) = (coordinates(state, group, time), coordinates(&book_state, group, time));
                if !given.abs_diff_eq(expected, WITHIN) {
                    findings.push(Finding {
                        what: format!("{TILING}.{group}"),
                        expected: tiling_text(expected),
                        given: tiling_text(given),
                        off_by: None,
                        region: None,
                    });
                    break;
                }
            }
        }
        Verdict::from_findings(findings)
    }

    fn solution(&self, _work: &Value) -> (Value, Vec<String>) {
        let mut set: Vec<String> =
            book_textures().iter().map(|(group, material)| format!("textures.{group}=\"{material}\"")).collect();
        set.push("texture_transforms.objects.grid.scale=[8,8]".to_owned());
        (self.start(0), set)
    }

    /// A material for each group and the floor's tiling.
    fn parts(&self, _work: &Value) -> u32 {
        GROUPS.len() as u32 + 1
    }

    fn givens(&self, _work: &Value) -> Vec<(String, String)> {
        Vec::new()
    }

    fn answers(&self) -> &'static [&'static str] {
        &[]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn verdict(more: &[&str]) -> Verdict {
        let mut state: Box<dyn AnyState> = Box::new(ShapesState::default());
        let (_, solution) = TextureTheColumns.solution(&TextureTheColumns.start(0));
        let mut set: Vec<&str> = EXERCISES[0].set.to_vec();
        set.extend(solution.iter().map(String::as_str));
        set.extend(more);
        state.assign(&set).expect("the assignments");
        TextureTheColumns.check(&TextureTheColumns.start(0), state.as_ref())
    }

    #[test]
    fn the_floor_is_judged_by_what_its_coordinates_become() {
        assert!(verdict(&[]).passed, "{:?}", verdict(&[]));
        // The right floor through tile0's gMatTransform instead of the grid's gTexTransform.
        let through_material =
            verdict(&["texture_transforms.objects.grid.scale=[1,1]", "texture_transforms.materials.tile0.scale=[8,8]"]);
        assert!(through_material.passed, "{through_material:?}");
        // 8 × 8 twice over, 4 × 4 through the material, turned 30°, scrolling: each fails, named.
        for (wrong, given) in [
            (&["texture_transforms.materials.tile0.scale=[8,8]"][..], "64 × 64"),
            (&["texture_transforms.materials.tile0.scale=[0.5,0.5]"][..], "4 × 4"),
            (&["texture_transforms.objects.grid.rotation_degrees=30"][..], "8 × 8, 30°"),
            (&["texture_transforms.materials.tile0.translation_per_second=[0.1,0]"][..], "8 × 8, + ("),
        ] {
            let verdict = verdict(wrong);
            let finding = verdict.findings.iter().find(|f| f.what == "tiling.grid").expect("the floor is named");
            assert!(finding.given.starts_with(given), "{wrong:?}: {finding:?}");
            assert_eq!(finding.expected, "8 × 8");
        }
        // Another group's coordinates changed through the material it shares (stone0: the box and the spheres).
        let stone = verdict(&["texture_transforms.materials.stone0.scale=[2,2]"]);
        assert!(
            stone.findings.iter().any(|f| f.what == "tiling.box")
                && stone.findings.iter().any(|f| f.what == "tiling.spheres")
        );
    }
}
