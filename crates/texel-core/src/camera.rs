//! The book's orbit camera (spherical coordinates around a target), in
//! Direct3D's left-handed, y-up convention so pictures match the lecture's.

use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;

/// `XMMatrixPerspectiveFovLH(0.25 * pi, aspect, 1, 1000)` from every demo of the book.
pub const FIELD_OF_VIEW_Y: f32 = 0.25 * PI;
pub const NEAR_PLANE: f32 = 1.0;
pub const FAR_PLANE: f32 = 1000.0;

/// Closest the orbit may come with the smooth feel. The book clamps the
/// radius to 5..150 ([`BOOK_RADIUS`]), which hides the texels the lecture
/// wants to show; 1.0 keeps the eye outside the unit crate's faces (at 0.5)
/// while a single texel can fill the screen.
pub const MIN_RADIUS: f32 = 1.0;
pub const MAX_RADIUS: f32 = 150.0;
/// The radius the book's demos clamp a zoom to (`MathHelper::Clamp(mRadius, 5.0f, 150.0f)`).
pub const BOOK_RADIUS: (f32, f32) = (5.0, 150.0);
/// The angle `phi` the book's demos clamp a rotation to (0.1 to pi - 0.1).
pub const BOOK_PHI_MARGIN: f32 = 0.1;
/// Units a pixel of right-drag in the Crate and TexColumns demos (TexWaves: 0.2).
pub const BOOK_ZOOM_PER_PIXEL: f32 = 0.05;
/// Keeps the camera off the poles, where the look-at up vector degenerates.
const PHI_EPSILON: f32 = 0.01;

/// The book's `SetLens(0.25 * pi, aspect, 1, 1000)`: vertical field of view
/// in radians and the near and far planes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Lens {
    pub fov_y: f32,
    pub near: f32,
    pub far: f32,
}

impl Default for Lens {
    fn default() -> Self {
        Self { fov_y: FIELD_OF_VIEW_Y, near: NEAR_PLANE, far: FAR_PLANE }
    }
}

impl Lens {
    /// Into a range that gives a valid projection: 1 to 170 degrees, 0.01 <= near < far.
    pub fn clamp(&mut self) {
        let finite_or = |v: f32, d: f32| if v.is_finite() { v } else { d };
        self.fov_y = finite_or(self.fov_y, FIELD_OF_VIEW_Y).clamp(1f32.to_radians(), 170f32.to_radians());
        self.near = finite_or(self.near, NEAR_PLANE).clamp(0.01, 100.0);
        self.far = finite_or(self.far, FAR_PLANE).clamp(self.near + 1.0, 100_000.0);
    }

    /// D3D-style projection (`XMMatrixPerspectiveFovLH`): left-handed, depth 0..1.
    pub fn clip_from_view(&self, aspect: f32, near: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        glam::camera::lh::proj::directx::perspective(self.fov_y, aspect, near, self.far)
    }
}

/// What a scene is seen from: the orbit camera of the chapter 9 demos or
/// the first-person camera of the NormalMap demo.
pub trait Viewpoint {
    fn eye(&self) -> Vec3;
    fn clip_from_world(&self, aspect: f32) -> Mat4;
}

/// How the orbit camera answers the mouse.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Feel {
    /// As the book's demo: a right-drag moves the camera a fixed distance a
    /// pixel ([`OrbitCamera::book_zoom`]) and clamps the radius to 5..150
    /// (so the Crate, which starts at 2.5, jumps out to 5 on its first
    /// zoom); rotation keeps `phi` within 0.1 of the poles.
    #[default]
    Book,
    /// Zooming scales the distance (the same feel near and far) and may come
    /// within 1 unit, close enough for single texels.
    Smooth,
}

/// Spherical camera: `theta` around y, `phi` down from +y, `radius` from target.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct OrbitCamera {
    pub theta: f32,
    pub phi: f32,
    pub radius: f32,
    pub target: [f32; 3],
    pub lens: Lens,
    pub feel: Feel,
    /// The book demo's right-drag: units a pixel (0.05 in Crate and TexColumns, 0.2 in TexWaves).
    pub book_zoom: f32,
}

impl Default for OrbitCamera {
    /// The Crate demo's camera: theta 1.3 pi, phi 0.4 pi, radius 2.5.
    fn default() -> Self {
        Self::new(1.3 * PI, 0.4 * PI, 2.5)
    }
}

impl OrbitCamera {
    pub fn new(theta: f32, phi: f32, radius: f32) -> Self {
        Self {
            theta,
            phi,
            radius,
            target: [0.0; 3],
            lens: Lens::default(),
            feel: Feel::Book,
            book_zoom: BOOK_ZOOM_PER_PIXEL,
        }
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

    /// The near plane: the lens's (the book's 1.0), brought closer when
    /// zoomed in past the book's closest radius so that close-ups of a texel
    /// stay visible instead of being clipped away.
    pub fn near_plane(&self) -> f32 {
        self.lens.near.min(self.radius * 0.25)
    }

    /// D3D-style projection: left-handed, depth 0..1 (what wgpu expects too).
    pub fn clip_from_view(&self, aspect: f32) -> Mat4 {
        self.lens.clip_from_view(aspect, self.near_plane())
    }

    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// The book's mouse rule (`OnMouseMove`): each pixel is a quarter of a
    /// degree, added to the angles (`mTheta += dx; mPhi += dy`).
    pub fn rotate_by_pixels(&mut self, dx: f32, dy: f32) {
        self.theta += (0.25 * dx).to_radians();
        self.phi += (0.25 * dy).to_radians();
        if self.feel == Feel::Book {
            self.phi = self.phi.clamp(BOOK_PHI_MARGIN, PI - BOOK_PHI_MARGIN);
        }
        self.clamp();
    }

    /// The right-drag zoom: dragging right or up moves away. As the book
    /// (`mRadius += dx - dy`, [`OrbitCamera::book_zoom`] units a pixel, then
    /// clamped to 5..150), or smooth: a factor (0.5 % a pixel), the same
    /// near and far.
    pub fn zoom_by_drag(&mut self, dx: f32, dy: f32) {
        match self.feel {
            Feel::Book if (dx - dy).is_finite() => {
                let step = if self.book_zoom.is_finite() { self.book_zoom } else { BOOK_ZOOM_PER_PIXEL };
                self.radius = (self.radius + step * (dx - dy)).clamp(BOOK_RADIUS.0, BOOK_RADIUS.1);
                self.clamp();
            }
            Feel::Book => {}
            Feel::Smooth => self.zoom_by((0.005 * (dx - dy)).exp()),
        }
    }

    /// Moves the target (and the eye with it) in the picture's plane: a
    /// two-finger drag on a phone, a middle-button drag with a mouse. `dx`,
    /// `dy` are points, `height` the picture's height in points, so the
    /// scene follows the fingers at the target's distance.
    pub fn pan_by_points(&mut self, dx: f32, dy: f32, height: f32) {
        if !(dx.is_finite() && dy.is_finite() && height > 0.0) {
            return;
        }
        let forward = (Vec3::from(self.target) - self.eye()).normalize_or_zero();
        let right = Vec3::Y.cross(forward).normalize_or_zero();
        let up = forward.cross(right);
        let units_per_point = 2.0 * self.radius * (0.5 * self.lens.fov_y).tan() / height;
        let target = Vec3::from(self.target) + units_per_point * (-dx * right + dy * up);
        if target.is_finite() && target.length() < MAX_RADIUS {
            self.target = target.into();
        }
    }

    /// Zoom by a factor (> 1 moves away): the wheel and a pinch, which the
    /// book's demos do not have. Multiplicative so it feels the same at
    /// radius 1 and at radius 100; with the book's feel, within its 5..150.
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.radius *= factor;
            if self.feel == Feel::Book {
                self.radius = self.radius.clamp(BOOK_RADIUS.0, BOOK_RADIUS.1);
            }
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
        self.lens.clamp();
        if !(self.book_zoom.is_finite() && self.book_zoom > 0.0) {
            self.book_zoom = BOOK_ZOOM_PER_PIXEL;
        }
        self.book_zoom = self.book_zoom.min(10.0);
    }
}

impl Viewpoint for OrbitCamera {
    fn eye(&self) -> Vec3 {
        OrbitCamera::eye(self)
    }
    fn clip_from_world(&self, aspect: f32) -> Mat4 {
        OrbitCamera::clip_from_world(self, aspect)
    }
}

/// The book's `Camera` class (chapter 15), as the NormalMap demo uses it:
/// a position and a heading; `W`/`S` walk, `A`/`D` strafe at 10 units a
/// second, a drag pitches and turns a quarter of a degree a pixel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FirstPersonCamera {
    pub position: [f32; 3],
    /// Turn about the world's y axis from looking down +z, radians (`RotateY`).
    pub yaw: f32,
    /// Up and down about the camera's right axis, radians (`Pitch`; positive looks down).
    pub pitch: f32,
    pub lens: Lens,
}

/// Units a second the first-person camera walks (`mCamera.Walk(10.0f * dt)`).
pub const WALK_SPEED: f32 = 10.0;

impl Default for FirstPersonCamera {
    /// The NormalMap demo's `mCamera.SetPosition(0.0f, 2.0f, -15.0f)`, looking down +z.
    fn default() -> Self {
        Self { position: [0.0, 2.0, -15.0], yaw: 0.0, pitch: 0.0, lens: Lens::default() }
    }
}

impl FirstPersonCamera {
    /// Where the camera looks (unit length).
    pub fn look(&self) -> Vec3 {
        let (sin_yaw, cos_yaw) = self.yaw.sin_cos();
        let (sin_pitch, cos_pitch) = self.pitch.sin_cos();
        Vec3::new(sin_yaw * cos_pitch, -sin_pitch, cos_yaw * cos_pitch)
    }

    /// The camera's right, in the ground plane.
    pub fn right(&self) -> Vec3 {
        let (sin_yaw, cos_yaw) = self.yaw.sin_cos();
        Vec3::new(cos_yaw, 0.0, -sin_yaw)
    }

    /// The book's `OnMouseMove` for this camera: `Pitch(dy)`, `RotateY(dx)`,
    /// a quarter of a degree a pixel.
    pub fn turn_by_pixels(&mut self, dx: f32, dy: f32) {
        self.yaw += (0.25 * dx).to_radians();
        self.pitch += (0.25 * dy).to_radians();
        self.clamp();
    }

    /// `Walk(forward * d)` and `Strafe(right * d)` with d = 10 units a second.
    pub fn walk(&mut self, forward: f32, right: f32, seconds: f32) {
        if !(seconds.is_finite() && seconds > 0.0) {
            return;
        }
        let step = WALK_SPEED * seconds.min(0.25);
        let moved = Vec3::from(self.position) + self.look() * forward * step + self.right() * right * step;
        if moved.is_finite() {
            self.position = moved.to_array();
        }
    }

    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::lh::view::look_to_mat4(Vec3::from(self.position), self.look(), Vec3::Y)
    }

    pub fn clamp(&mut self) {
        let limit = 89f32.to_radians();
        self.pitch = if self.pitch.is_finite() { self.pitch.clamp(-limit, limit) } else { 0.0 };
        self.yaw = if self.yaw.is_finite() { self.yaw.rem_euclid(2.0 * PI) } else { 0.0 };
        if !Vec3::from(self.position).is_finite() {
            self.position = Self::default().position;
        }
        self.lens.clamp();
    }
}

impl Viewpoint for FirstPersonCamera {
    fn eye(&self) -> Vec3 {
        Vec3::from(self.position)
    }
    fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.lens.clip_from_view(aspect, self.lens.near) * self.view_from_world()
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
        let mut camera = OrbitCamera { feel: Feel::Smooth, ..OrbitCamera::default() };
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
    fn a_pan_moves_the_target_with_the_fingers() {
        let mut camera = OrbitCamera::default();
        let eye_before = camera.eye();
        camera.pan_by_points(100.0, 0.0, 500.0);
        let moved = Vec3::from(camera.target);
        assert!(moved.length() > 0.1, "{moved}");
        assert!(moved.y.abs() < 1e-5, "a sideways drag stays level");
        assert!((camera.eye() - eye_before - moved).length() < 1e-5, "the eye moves with the target");
        // Dragging right moves the scene right: the target moves to the camera's left.
        let forward = (Vec3::ZERO - eye_before).normalize();
        assert!(Vec3::Y.cross(forward).dot(moved) < 0.0);
        camera.pan_by_points(0.0, 100.0, 500.0);
        assert!(camera.target[1] > 0.0, "dragging down moves the target up");
        camera.pan_by_points(f32::NAN, 0.0, 500.0);
        assert!(Vec3::from(camera.target).is_finite());
    }

    #[test]
    fn a_drag_adds_to_the_angles_as_the_book_does() {
        // OnMouseMove: mTheta += dx; mPhi += dy, a quarter of a degree a pixel.
        let mut camera = OrbitCamera::new(1.0, 1.0, 20.0);
        camera.rotate_by_pixels(4.0, 0.0);
        assert!((camera.theta - (1.0 + 1.0f32.to_radians())).abs() < 1e-6, "positive dx increases theta");
        camera.rotate_by_pixels(0.0, 8.0);
        assert!((camera.phi - (1.0 + 2.0f32.to_radians())).abs() < 1e-6, "positive dy increases phi");
        // Right-drag: mRadius += dx - dy, so right or up moves away.
        let radius = camera.radius;
        camera.zoom_by_drag(10.0, 0.0);
        assert!(camera.radius > radius);
        camera.zoom_by_drag(0.0, 30.0);
        assert!(camera.radius < radius);
    }

    /// The book's feel: the Crate starts at 2.5, inside the book's own clamp,
    /// so its first zoom jumps out to 5; then 0.05 units a pixel, up to 150;
    /// rotation stops 0.1 from the poles and never touches the radius.
    #[test]
    fn the_books_camera_zooms_linearly_within_5_to_150() {
        let mut camera = OrbitCamera::default();
        assert_eq!((camera.feel, camera.radius, camera.book_zoom), (Feel::Book, 2.5, 0.05));
        camera.rotate_by_pixels(30.0, 1.0e4);
        assert_eq!(camera.radius, 2.5, "rotating leaves the radius");
        assert!((camera.phi - (PI - BOOK_PHI_MARGIN)).abs() < 1e-6, "{}", camera.phi);
        camera.zoom_by_drag(1.0, 0.0);
        assert_eq!(camera.radius, 5.0, "the first zoom: 2.5 + 0.05, clamped to 5");
        camera.zoom_by_drag(20.0, 0.0);
        assert!((camera.radius - 6.0).abs() < 1e-5, "{}", camera.radius);
        camera.zoom_by_drag(0.0, -1.0e5);
        assert_eq!(camera.radius, BOOK_RADIUS.1);
        let mut waves = OrbitCamera { book_zoom: 0.2, ..OrbitCamera::new(0.0, 1.0, 50.0) };
        waves.zoom_by_drag(10.0, 0.0);
        assert!((waves.radius - 52.0).abs() < 1e-4, "TexWaves: 0.2 a pixel");
        let mut smooth = OrbitCamera { feel: Feel::Smooth, ..OrbitCamera::default() };
        smooth.zoom_by_drag(-100.0, 0.0);
        assert!(smooth.radius < 2.5 && smooth.radius >= MIN_RADIUS, "smooth comes closer: {}", smooth.radius);
    }

    #[test]
    fn first_person_camera_starts_where_the_normal_map_demo_does() {
        let mut camera = FirstPersonCamera::default();
        assert_eq!(Viewpoint::eye(&camera), Vec3::new(0.0, 2.0, -15.0));
        // Looking down +z: the origin is in front, at the centre of the screen's width.
        let clip = Viewpoint::clip_from_world(&camera, 1.0) * glam::Vec4::new(0.0, 2.0, 0.0, 1.0);
        assert!(clip.w > 0.0 && (clip.x / clip.w).abs() < 1e-5);
        camera.walk(1.0, 0.0, 0.1);
        assert!((camera.position[2] + 14.0).abs() < 1e-5, "W walks 10 units a second");
        camera.walk(0.0, 1.0, 0.1);
        assert!((camera.position[0] - 1.0).abs() < 1e-5, "D strafes right (+x)");
        camera.turn_by_pixels(360.0, 0.0);
        assert!((camera.yaw - 90f32.to_radians()).abs() < 1e-5, "positive dx turns right");
        camera.turn_by_pixels(0.0, 1.0e6);
        assert!(camera.pitch <= 89f32.to_radians());
    }
}
