//! Texture transforms: the per-object `gTexTransform` (the lecture uses it
//! for tiling) and the per-material `gMatTransform` (for scrolling water).
//! The shader computes `texC = (uv, 0, 1) * gTexTransform * gMatTransform`.

use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pivot {
    /// Rotate about (0, 0), the texture's top-left corner.
    #[default]
    Origin,
    /// Rotate about (0.5, 0.5), the texture's centre.
    Center,
}

impl Pivot {
    fn point(self) -> Vec3 {
        match self {
            Self::Origin => Vec3::ZERO,
            Self::Center => Vec3::new(0.5, 0.5, 0.0),
        }
    }
}

/// Scale, then rotation about a pivot, then translation, each optionally animated.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TextureTransform {
    pub scale: [f32; 2],
    pub translation: [f32; 2],
    pub rotation_degrees: f32,
    pub pivot: Pivot,
    /// Added to the translation every second (the water's (0.1, 0.02)).
    pub translation_per_second: [f32; 2],
    pub rotation_degrees_per_second: f32,
    /// Keep the animated translation in [0, 1), as the book's AnimateMaterials does.
    pub wrap_translation: bool,
}

impl Default for TextureTransform {
    fn default() -> Self {
        Self {
            scale: [1.0, 1.0],
            translation: [0.0, 0.0],
            rotation_degrees: 0.0,
            pivot: Pivot::Origin,
            translation_per_second: [0.0, 0.0],
            rotation_degrees_per_second: 0.0,
            wrap_translation: true,
        }
    }
}

impl TextureTransform {
    /// `XMMatrixScaling(u, v, 1)`: the lecture's tiling.
    pub fn tiling(u: f32, v: f32) -> Self {
        Self { scale: [u, v], ..Self::default() }
    }

    pub fn is_animated(&self) -> bool {
        self.translation_per_second != [0.0, 0.0] || self.rotation_degrees_per_second != 0.0
    }

    /// Translation at `time` seconds.
    pub fn translation_at(&self, time: f32) -> [f32; 2] {
        let animated = |base: f32, rate: f32| {
            let value = base + rate * time;
            if self.wrap_translation && rate != 0.0 { value.rem_euclid(1.0) } else { value }
        };
        [
            animated(self.translation[0], self.translation_per_second[0]),
            animated(self.translation[1], self.translation_per_second[1]),
        ]
    }

    pub fn rotation_at(&self, time: f32) -> f32 {
        self.rotation_degrees + self.rotation_degrees_per_second * time
    }

    /// The matrix for column vectors (what WGSL multiplies as `m * v`):
    /// translate * rotate-about-pivot * scale.
    pub fn matrix_at(&self, time: f32) -> Mat4 {
        let [tu, tv] = self.translation_at(time);
        let pivot = self.pivot.point();
        Mat4::from_translation(Vec3::new(tu, tv, 0.0))
            * Mat4::from_translation(pivot)
            * Mat4::from_rotation_z(self.rotation_at(time).to_radians())
            * Mat4::from_translation(-pivot)
            * Mat4::from_scale(Vec3::new(self.scale[0], self.scale[1], 1.0))
    }

    /// The same matrix as HLSL sees it with row vectors (`v * M`): the
    /// transpose, rows as the C++ `XMFLOAT4X4` stores them (translation in row 3).
    pub fn hlsl_rows_at(&self, time: f32) -> [[f32; 4]; 4] {
        // Row r of the transpose is column r of the column-vector matrix.
        self.matrix_at(time).to_cols_array_2d()
    }
}

/// `texC = (uv, 0, 1) * gTexTransform * gMatTransform`, in column-vector form.
pub fn transform_uv(uv: [f32; 2], tex_transform: Mat4, mat_transform: Mat4) -> [f32; 2] {
    let p = mat_transform * tex_transform * glam::Vec4::new(uv[0], uv[1], 0.0, 1.0);
    [p.x, p.y]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f32; 2], b: [f32; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-5 && (a[1] - b[1]).abs() < 1e-5
    }

    #[test]
    fn tiling_then_material_scroll_in_the_books_order() {
        let tex = TextureTransform::tiling(5.0, 5.0).matrix_at(0.0);
        let water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        // After 2 s the water has moved (0.2, 0.04): uv * 5 first, then the scroll.
        let uv = transform_uv([0.5, 0.25], tex, water.matrix_at(2.0));
        assert!(close(uv, [2.7, 1.29]), "{uv:?}");
        // The other order would scale the scroll too: (0.5 + 0.2) * 5 = 3.5.
        let swapped = transform_uv([0.5, 0.25], water.matrix_at(2.0), tex);
        assert!(close(swapped, [3.5, 1.45]), "{swapped:?}");
    }

    #[test]
    fn animated_translation_wraps_below_one_like_animate_materials() {
        let water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        assert!(close(water.translation_at(12.5), [0.25, 0.25]));
        let unwrapped = TextureTransform { wrap_translation: false, ..water };
        assert!(close(unwrapped.translation_at(12.5), [1.25, 0.25]));
    }

    #[test]
    fn rotation_about_the_centre_keeps_the_centre() {
        let spin = TextureTransform { rotation_degrees: 90.0, pivot: Pivot::Center, ..TextureTransform::default() };
        let m = spin.matrix_at(0.0);
        assert!(close(transform_uv([0.5, 0.5], m, Mat4::IDENTITY), [0.5, 0.5]));
        assert!(close(transform_uv([1.0, 0.5], m, Mat4::IDENTITY), [0.5, 1.0]));
        let about_origin = TextureTransform { pivot: Pivot::Origin, ..spin };
        assert!(close(transform_uv([1.0, 0.0], about_origin.matrix_at(0.0), Mat4::IDENTITY), [0.0, 1.0]));
    }

    #[test]
    fn hlsl_rows_put_the_translation_in_row_three() {
        let scroll = TextureTransform { translation: [0.3, 0.7], scale: [2.0, 3.0], ..TextureTransform::default() };
        let rows = scroll.hlsl_rows_at(0.0);
        assert_eq!(rows[3], [0.3, 0.7, 0.0, 1.0]);
        assert_eq!(rows[0], [2.0, 0.0, 0.0, 0.0]);
        assert_eq!(rows[1], [0.0, 3.0, 0.0, 0.0]);
    }
}
