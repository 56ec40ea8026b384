//! Checks by picture: the student's render and the reference's, of the same
//! state at the same time, compared pixel by pixel. Both come from the same
//! GPU through the same pipeline but for the student's code, so equal maths
//! gives equal pixels; the tolerance only forgives the last bits of maths
//! written another way (a rotation by matrix or by sin and cos).

use super::Finding;
use crate::image::RgbaImage;

/// A pixel differs when a channel is further off than this (of 255): the
/// same maths on the same GPU differs by a level or two at most, while z
/// rebuilt without its square root (a near miss) is off by more.
pub const PIXEL_TOLERANCE: u8 = 4;
/// A picture passes when at most this share of its pixels differs.
pub const MAX_DIFFERING: f64 = 0.002;

/// What a comparison found: the share of pixels that differ, where they
/// are, and the difference picture (the reference in grey, differing
/// pixels in red).
#[derive(Clone, Debug)]
pub struct Comparison {
    pub differing: f64,
    /// The differing pixels' bounding box: x, y, width, height.
    pub region: Option<[u32; 4]>,
    pub difference: RgbaImage,
}

impl Comparison {
    pub fn passed(&self) -> bool {
        self.differing <= MAX_DIFFERING
    }

    /// The finding for picture `what` (none when it passes).
    pub fn finding(&self, what: &str) -> Option<Finding> {
        if self.passed() {
            return None;
        }
        Some(Finding {
            what: what.to_owned(),
            expected: format!("{:.1}%", MAX_DIFFERING * 100.0),
            given: format!("{:.1}%", self.differing * 100.0),
            off_by: Some(self.differing),
            region: self.region,
        })
    }
}

/// Compares two pictures of the same size (a size mismatch differs everywhere).
pub fn compare(student: &RgbaImage, reference: &RgbaImage) -> Comparison {
    let (width, height) = (reference.width, reference.height);
    let mut difference = reference.clone();
    let (mut count, mut min, mut max) = (0u64, [u32::MAX; 2], [0u32; 2]);
    let same_size = student.width == width && student.height == height;
    for y in 0..height {
        for x in 0..width {
            let r = reference.get(x, y);
            let s = student.get(x, y);
            let differs = !same_size || (0..3).any(|c| r[c].abs_diff(s[c]) > PIXEL_TOLERANCE);
            let grey = ((u32::from(r[0]) + u32::from(r[1]) + u32::from(r[2])) / 6) as u8;
            if differs {
                count += 1;
                min = [min[0].min(x), min[1].min(y)];
                max = [max[0].max(x), max[1].max(y)];
                difference.put(x, y, [255, 0, 0, 255]);
            } else {
                difference.put(x, y, [grey, grey, grey, 255]);
            }
        }
    }
    let total = (u64::from(width) * u64::from(height)).max(1);
    let region = (count > 0).then(|| [min[0], min[1], max[0] - min[0] + 1, max[1] - min[1] + 1]);
    Comparison { differing: count as f64 / total as f64, region, difference }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn filled(rgba: [u8; 4]) -> RgbaImage {
        let mut image = RgbaImage::new(10, 10).expect("image");
        for y in 0..10 {
            for x in 0..10 {
                image.put(x, y, rgba);
            }
        }
        image
    }

    #[test]
    fn equal_pictures_pass_and_a_changed_corner_is_found_where_it_is() {
        let reference = filled([100, 100, 100, 255]);
        assert!(compare(&reference, &reference).passed());
        let mut near = reference.clone();
        near.put(3, 3, [100 + PIXEL_TOLERANCE, 100, 100, 255]);
        assert!(compare(&near, &reference).passed(), "within the tolerance");
        let mut student = reference.clone();
        for (x, y) in [(7, 8), (9, 9), (8, 7)] {
            student.put(x, y, [200, 100, 100, 255]);
        }
        let comparison = compare(&student, &reference);
        assert!(!comparison.passed());
        assert_eq!(comparison.region, Some([7, 7, 3, 3]));
        assert!((comparison.differing - 0.03).abs() < 1e-9);
        assert_eq!(comparison.difference.get(9, 9), [255, 0, 0, 255]);
        assert_eq!(comparison.difference.get(0, 0), [50, 50, 50, 255]);
        let finding = comparison.finding("t = 0 s").expect("a finding");
        assert_eq!((finding.given.as_str(), finding.region), ("3.0%", Some([7, 7, 3, 3])));
    }

    #[test]
    fn pictures_of_other_sizes_differ_everywhere() {
        let small = RgbaImage::new(4, 4).expect("image");
        assert!((compare(&small, &filled([0; 4])).differing - 1.0).abs() < 1e-9);
    }
}
