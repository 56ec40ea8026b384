//! The book's orbit camera (spherical coordinates around a target), in
//! Direct3D's left-handed, y-up convention so pictures match the lecture's.

use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;

/// `XMMatrixPerspectiveFovLH(0.25 * pi, aspect, 1, 1000)` from every demo of the book.
pub const FIELD_OF_VIEW_Y: f32 = 0.25 * PI;
pub const NEAR_PLANE: f32 = 1.0;
pub const FAR_PLANE: f32 = 1000.0;

/// Closest the orbit may come. The book clamps the radius to 5..150, which
/// hides the texels the lecture wants to show; 1.0 keeps the eye outside the
/// unit crate's faces (at 0.5) while a single texel can fill the screen.
pub const MIN_RADIUS: f32 = 1.0;
pub const MAX_RADIUS: f32 = 150.0;
/// Keeps the camera off the poles, where the look-at up vector degenerates.
const PHI_EPSILON: f32 = 0.01;

/// Spherical camera: `theta` around y, `phi` down from +y, `radius` from target.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct OrbitCamera {
    pub theta: f32,
    pub phi: f32,
    pub radius: f32,
    pub target: [f32; 3],
}

impl Default for OrbitCamera {
    /// The Crate demo's camera: theta 1.3 pi, phi 0.4 pi, radius 2.5.
    fn default() -> Self {
        Self::new(1.3 * PI, 0.4 * PI, 2.5)
    }
}

impl OrbitCamera {
    pub fn new(theta: f32, phi: f32, radius: f32) -> Self {
        Self { theta, phi, radius, target: [0.0; 3] }
    }

    /// Eye position exactly as the book's `UpdateCamera` computes it.
    pub fn eye(&self) -> Vec3 {
        let (sin_phi, cos_phi) = self.phi.sin_cos();
        let (sin_theta, cos_theta) = self.theta.sin_cos();
        Vec3::from(self.target) + self.radius * Vec3::new(sin_phi * cos_theta, cos_phi, sin_phi * sin_theta)
    }

    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::lh::view::look_at_mat4(self.eye(), Vec3::from(self.target), Vec3::Y)
    }

    /// The near plane: the book's 1.0, brought closer when zoomed in so that
    /// close-ups of a texel stay visible instead of being clipped away.
    pub fn near_plane(&self) -> f32 {
        NEAR_PLANE.min(self.radius * 0.25)
    }

    /// D3D-style projection: left-handed, depth 0..1 (what wgpu expects too).
    pub fn clip_from_view(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        glam::camera::lh::proj::directx::perspective(FIELD_OF_VIEW_Y, aspect, self.near_plane(), FAR_PLANE)
    }

    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// The book's mouse rule: each pixel is a quarter of a degree.
    pub fn rotate_by_pixels(&mut self, dx: f32, dy: f32) {
        self.theta -= (0.25 * dx).to_radians();
        self.phi -= (0.25 * dy).to_radians();
        self.clamp();
    }

    /// Zoom by a factor (> 1 moves away). Multiplicative so the wheel feels
    /// the same at radius 1 and at radius 100.
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.radius *= factor;
            self.clamp();
        }
    }

    pub fn clamp(&mut self) {
        self.phi = self.phi.clamp(PHI_EPSILON, PI - PHI_EPSILON);
        self.radius = self.radius.clamp(MIN_RADIUS, MAX_RADIUS);
        if !self.theta.is_finite() {
            self.theta = 0.0;
        }
        self.theta = self.theta.rem_euclid(2.0 * PI);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eye_follows_the_books_spherical_formula() {
        let camera = OrbitCamera::new(0.0, PI / 2.0, 5.0);
        assert!((camera.eye() - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-5);
        let camera = OrbitCamera::new(PI / 2.0, PI / 2.0, 5.0);
        assert!((camera.eye() - Vec3::new(0.0, 0.0, 5.0)).length() < 1e-5);
        let top = OrbitCamera::new(0.0, 0.0, 2.0);
        assert!((top.eye() - Vec3::new(0.0, 2.0, 0.0)).length() < 1e-5);
    }

    #[test]
    fn target_lands_at_the_centre_of_the_screen_at_depth_in_zero_one() {
        let camera = OrbitCamera::default();
        let clip = camera.clip_from_world(16.0 / 9.0) * glam::Vec4::new(0.0, 0.0, 0.0, 1.0);
        let ndc = clip.truncate() / clip.w;
        assert!(ndc.x.abs() < 1e-5 && ndc.y.abs() < 1e-5);
        assert!(ndc.z > 0.0 && ndc.z < 1.0);
    }

    #[test]
    fn left_handed_view_looks_down_positive_z() {
        // Eye at -z looking at the origin: +x must land on the right of the screen (LH).
        let camera = OrbitCamera::new(1.5 * PI, PI / 2.0, 5.0);
        let clip = camera.clip_from_world(1.0) * glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!(clip.x / clip.w > 0.0);
        let view = camera.view_from_world() * glam::Vec4::new(0.0, 0.0, 0.0, 1.0);
        assert!((view.z - 5.0).abs() < 1e-4, "target is in front of the eye at +z");
    }

    #[test]
    fn near_and_far_planes_map_to_zero_and_one() {
        let camera = OrbitCamera::new(1.5 * PI, PI / 2.0, 10.0);
        let proj = camera.clip_from_view(1.0);
        let near = proj * glam::Vec4::new(0.0, 0.0, NEAR_PLANE, 1.0);
        let far = proj * glam::Vec4::new(0.0, 0.0, FAR_PLANE, 1.0);
        assert!((near.z / near.w).abs() < 1e-6);
        assert!((far.z / far.w - 1.0).abs() < 1e-6);
    }

    #[test]
    fn clamps_keep_the_camera_valid() {
        let mut camera = OrbitCamera::default();
        camera.rotate_by_pixels(0.0, 1.0e6);
        assert!(camera.phi > 0.0 && camera.phi < PI);
        camera.zoom_by(1.0e-9);
        assert_eq!(camera.radius, MIN_RADIUS);
        camera.zoom_by(f32::NAN);
        assert_eq!(camera.radius, MIN_RADIUS);
        camera.zoom_by(1.0e9);
        assert_eq!(camera.radius, MAX_RADIUS);
        assert!(camera.view_from_world().is_finite());
    }

    #[test]
    fn quarter_degree_per_pixel() {
        let mut camera = OrbitCamera::new(1.0, 1.0, 3.0);
        camera.rotate_by_pixels(4.0, 0.0);
        assert!((camera.theta - (1.0 - 1.0f32.to_radians())).abs() < 1e-6);
    }
}
