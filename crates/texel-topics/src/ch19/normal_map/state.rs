//! The Normal-map scene's state (a focused stand after the book's NormalMap
//! demo, chapter 19) and the CPU side of what its shader does to a texel:
//! the decode, the lecture's TBN, and the key light that can orbit.
//!
//! The renderer's `scenes/normal_map/shader.wgsl` follows [`tangent_space_normal`]
//! and [`world_normal`] step by step, so the inspector's readout
//! ([`texel_readout`]) says exactly what the picture shows (for one texel;
//! the GPU filters between texels).

use glam::{Mat3, Vec3};
use serde::{Deserialize, Serialize};
use texel_core::camera::{FirstPersonCamera, OrbitCamera};
use texel_core::lighting::{KEY_LIGHT_DIRECTIONS, Material};
use texel_core::normal_map::reconstruct_z;
use texel_core::state::{LitView, TextureTransforms, book_default_sampler, materials};
use texel_core::tangent::{bitangent, gram_schmidt, tangent_to_world};
use texel_core::texture_transform::TextureTransform;

/// Range of [`NormalMapOptions::strength`]: 0 is flat, 1 the map as made, 2 twice as steep.
pub const STRENGTH_RANGE: std::ops::RangeInclusive<f32> = 0.0..=2.0;
/// Range of [`NormalMapOptions::tbn_length`], world units.
pub const TBN_LENGTH_RANGE: std::ops::RangeInclusive<f32> = 0.02..=1.0;
/// How fast the key light orbits while [`NormalMapOptions::light_orbit`] is on:
/// one turn in 12 s, slow enough to watch each bump's lit side move round.
pub const ORBIT_DEGREES_PER_SECOND: f32 = 30.0;

/// What the scene's pixels show.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalMapView {
    /// The book's lighting with the (bumped) normal.
    #[default]
    Lit,
    /// The diffuse albedo only (texture times material), no lighting.
    Albedo,
    /// The normal map's stored rgb as a colour (r, g, 0 when read as two-channel).
    NormalMap,
    /// The decoded tangent-space normal (after flip green, two-channel and
    /// strength) as colour `n * 0.5 + 0.5`.
    TangentNormal,
    /// The world-space normal the lighting uses as colour `n * 0.5 + 0.5`
    /// (the vertex normal when normal mapping is off).
    WorldNormal,
}

impl NormalMapView {
    pub const ALL: [Self; 5] = [Self::Lit, Self::Albedo, Self::NormalMap, Self::TangentNormal, Self::WorldNormal];

    /// The shader's number for the view (`NormalMapParams.flags.w`).
    pub fn shader_index(self) -> u32 {
        match self {
            Self::Lit => 0,
            Self::Albedo => 1,
            Self::NormalMap => 2,
            Self::TangentNormal => 3,
            Self::WorldNormal => 4,
        }
    }
}

/// Which render items the scene draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalMapLayout {
    /// The book's NormalMap demo: a box, a mirror globe, the grid, ten
    /// columns with mirror spheres, under a sky sphere.
    #[default]
    Book,
    /// A close-up stand: a brick wall, a tiled floor and a stone sphere.
    Stand,
}

/// Which normal maps the bricks and the tiles have.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalMapFiles {
    /// As the book's bricks2_nmap.dds and tile_nmap.dds: one mip level, gloss (alpha) about 0.5.
    #[default]
    Book,
    /// The site's: full chains renormalised per level, glazed gloss about 0.9
    /// (the floor's reflection about 1.75 times the book's).
    Glazed,
}

impl NormalMapFiles {
    pub fn gloss(self) -> texel_core::procedural::Gloss {
        match self {
            NormalMapFiles::Book => texel_core::procedural::Gloss::Book,
            NormalMapFiles::Glazed => texel_core::procedural::Gloss::Glazed,
        }
    }
}

/// Which camera the scene is seen through.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CameraMode {
    /// The book's first-person `Camera` (W/A/S/D and drag to look).
    #[default]
    FirstPerson,
    /// The chapter 9 demos' orbit camera.
    Orbit,
}

/// The scene's own switches (the panel edits these).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct NormalMapOptions {
    /// Normal mapping on; off lights with the interpolated vertex normal
    /// (the lecture's "Without / With normal mapping").
    pub enabled: bool,
    /// Scales the tangent-space x and y before renormalising (0..2).
    pub strength: f32,
    /// Read the map as OpenGL-convention (green up): y = -y after decoding.
    pub flip_green: bool,
    /// Read the map as a two-channel (BC5 / RG) texture: r and g only,
    /// z = sqrt(1 - x^2 - y^2), and no alpha (gloss 1), as BC5 returns.
    pub two_channel: bool,
    pub view: NormalMapView,
    /// Draw T (red), B (green) and N (blue) at the wall's and sphere's vertices.
    pub show_tbn: bool,
    /// Length of the TBN lines, world units.
    pub tbn_length: f32,
    /// The key light turns round the vertical axis with time.
    pub light_orbit: bool,
    /// The key light's angle round the vertical axis, degrees (0: the book's
    /// direction); while orbiting, the angle at time 0.
    pub light_angle: f32,
    pub layout: NormalMapLayout,
    pub camera: CameraMode,
    /// The book's reflection of the sky's cube map, weighted by Fresnel and shininess.
    pub reflections: bool,
    /// The bricks' and tiles' normal maps: the book's (one level, gloss 0.5) or the site's glazed chains.
    pub maps: NormalMapFiles,
}

impl Default for NormalMapOptions {
    fn default() -> Self {
        Self {
            enabled: true,
            strength: 1.0,
            flip_green: false,
            two_channel: false,
            view: NormalMapView::Lit,
            show_tbn: false,
            tbn_length: 0.25,
            // The book's lights are fixed; orbiting is a switch away.
            light_orbit: false,
            light_angle: 0.0,
            layout: NormalMapLayout::Book,
            camera: CameraMode::FirstPerson,
            reflections: true,
            maps: NormalMapFiles::Book,
        }
    }
}

impl NormalMapOptions {
    /// Brings values from a link or a file into range (a NaN strength would
    /// turn every normal into NaN).
    pub fn sanitize(&mut self) {
        let clamp = |value: f32, range: &std::ops::RangeInclusive<f32>, fallback: f32| {
            if value.is_finite() { value.clamp(*range.start(), *range.end()) } else { fallback }
        };
        self.strength = clamp(self.strength, &STRENGTH_RANGE, 1.0);
        self.tbn_length = clamp(self.tbn_length, &TBN_LENGTH_RANGE, 0.25);
        self.light_angle = if self.light_angle.is_finite() { self.light_angle.rem_euclid(360.0) } else { 0.0 };
    }

    /// The key light's angle (degrees) at `time` seconds.
    pub fn key_light_angle(&self, time: f32) -> f32 {
        let time = if time.is_finite() { time } else { 0.0 };
        let angle =
            if self.light_orbit { self.light_angle + ORBIT_DEGREES_PER_SECOND * time } else { self.light_angle };
        angle.rem_euclid(360.0)
    }

    /// The key light's direction at `time`: the book's first light turned
    /// `key_light_angle` degrees round +y (its downward slope is kept).
    pub fn key_light_direction(&self, time: f32) -> Vec3 {
        Mat3::from_rotation_y(self.key_light_angle(time).to_radians()) * Vec3::from(KEY_LIGHT_DIRECTIONS[0])
    }
}

/// State of the Normal-map scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct NormalMapState {
    #[serde(flatten)]
    pub view: LitView,
    /// Set in links and on the command line as `normal_map.enabled=false` and so on.
    pub normal_map: NormalMapOptions,
    /// The book's first-person camera, at (0, 2, -15) looking down +z.
    pub first_person: FirstPersonCamera,
    /// The tangent-space normal as a student computes it from the stored
    /// texel, in WGSL (the two-channel exercise: `exercise_normal`); empty:
    /// the scene's own decoding.
    pub shader: String,
}

/// The close-up stand, seen through the orbit camera (`texel render --set` each).
pub const STAND: [&str; 2] = ["normal_map.layout=stand", "normal_map.camera=orbit"];

/// The book's NormalMap demo's materials (`BuildMaterials`), and the
/// stand's stone sphere (TexColumns' stone0).
pub fn book_materials() -> std::collections::BTreeMap<String, Material> {
    materials(&[
        ("bricks0", Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.1; 3], roughness: 0.3 }),
        ("tile0", Material { diffuse_albedo: [0.9, 0.9, 0.9, 1.0], fresnel_r0: [0.2; 3], roughness: 0.1 }),
        ("mirror0", Material { diffuse_albedo: [0.0, 0.0, 0.0, 1.0], fresnel_r0: [0.98, 0.97, 0.95], roughness: 0.1 }),
        ("stone0", Material { diffuse_albedo: [1.0; 4], fresnel_r0: [0.05; 3], roughness: 0.3 }),
    ])
}

impl Default for NormalMapState {
    /// The book's NormalMap demo: its layout, first-person camera, fixed
    /// lights (0.8, 0.4, 0.2) and materials; the box's texture scale
    /// (1, 0.5), the grid's 8 x 8 and the columns' (1.5, 2). The orbit
    /// camera (for the stand) looks at the brick wall from the front, a
    /// little above and to the left.
    fn default() -> Self {
        let objects = [
            ("box", [1.0, 0.5]),
            ("globe", [1.0, 1.0]),
            ("grid", [8.0, 8.0]),
            ("columns", [1.5, 2.0]),
            ("spheres", [1.0, 1.0]),
            ("wall", [1.0, 1.0]),
            ("floor", [8.0, 8.0]),
            ("sphere", [4.0, 2.0]),
        ];
        let materials = ["bricks0", "tile0", "mirror0", "stone0"];
        Self {
            view: LitView {
                // The close-up stand is the site's own view (the book's layout walks): the smooth zoom.
                camera: OrbitCamera {
                    target: [0.5, 1.3, 1.0],
                    feel: texel_core::camera::Feel::Smooth,
                    ..OrbitCamera::new(1.45 * std::f32::consts::PI, 0.45 * std::f32::consts::PI, 6.0)
                },
                sampler: book_default_sampler(),
                light_strengths: [0.8, 0.4, 0.2],
                materials: book_materials(),
                texture_transforms: TextureTransforms {
                    objects: objects
                        .iter()
                        .map(|(name, [u, v])| ((*name).to_owned(), TextureTransform::tiling(*u, *v)))
                        .collect(),
                    materials: materials.iter().map(|name| ((*name).to_owned(), TextureTransform::default())).collect(),
                },
                ..LitView::default()
            },
            normal_map: NormalMapOptions::default(),
            first_person: FirstPersonCamera::default(),
            shader: String::new(),
        }
    }
}

impl texel_core::scenes::SceneState for NormalMapState {
    fn sanitize(&mut self) {
        self.view.sanitize();
        self.first_person.clamp();
        self.normal_map.sanitize();
    }
    texel_core::lit_view_facets!();
    /// The orbit camera only while it is the one in use (the first-person
    /// camera has its own controls in the scene's panel).
    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        (self.normal_map.camera == CameraMode::Orbit).then_some(&mut self.view.camera)
    }
}

impl NormalMapState {
    /// The camera in use.
    pub fn viewpoint(&self) -> &dyn texel_core::camera::Viewpoint {
        match self.normal_map.camera {
            CameraMode::FirstPerson => &self.first_person,
            CameraMode::Orbit => &self.view.camera,
        }
    }
}

/// A normal-map sample (each channel 0..1, as a UNORM texture returns it)
/// to the tangent-space normal the shader uses, in the shader's order:
/// decode `2c - 1`; flip green (y = -y); two-channel: z from x and y;
/// scale x and y by the strength; renormalise ((0, 0, 1) if nothing is left).
pub fn tangent_space_normal(sample: [f32; 3], options: &NormalMapOptions) -> Vec3 {
    let mut n = Vec3::from(sample.map(|c| 2.0 * c - 1.0));
    if options.flip_green {
        n.y = -n.y;
    }
    if options.two_channel {
        n.z = reconstruct_z(n.x, n.y);
    }
    let strength = if options.strength.is_finite() { options.strength } else { 1.0 };
    let scaled = Vec3::new(n.x * strength, n.y * strength, n.z);
    scaled.normalize_or(Vec3::Z)
}

/// The world-space normal the lighting uses: `normal_t * [T; B; N]` with
/// the lecture's Gram-Schmidt `T = normalize(T0 - (T0.N)N)` and `B = N x T`,
/// or the interpolated vertex normal when normal mapping is off.
pub fn world_normal(normal_t: Vec3, options: &NormalMapOptions, tangent: Vec3, normal: Vec3) -> Vec3 {
    let n = normal.normalize_or(Vec3::Y);
    if !options.enabled {
        return n;
    }
    let t = gram_schmidt(tangent, n);
    tangent_to_world(normal_t, t, bitangent(n, t), n)
}

/// What the inspector shows for the normal-map texel under the cursor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readout {
    /// The texel as stored (rgba bytes).
    pub stored: [u8; 4],
    /// The stored rgb as 0..1 values (b is 0 when read as two-channel).
    pub stored_rgb: Vec3,
    /// The decoded tangent-space normal ([`tangent_space_normal`]).
    pub tangent_space: Vec3,
    /// The world-space normal the lighting uses ([`world_normal`]).
    pub world: Vec3,
    /// The gloss mask the shader multiplies into the shininess (1 when two-channel).
    pub gloss: f32,
}

/// The readout of one stored texel on a surface with the given vertex
/// `tangent` and `normal` (world space, as interpolated at that pixel).
pub fn texel_readout(stored: [u8; 4], options: &NormalMapOptions, tangent: Vec3, normal: Vec3) -> Readout {
    let unorm = |byte: u8| f32::from(byte) / 255.0;
    let blue = if options.two_channel { 0.0 } else { unorm(stored[2]) };
    let stored_rgb = Vec3::new(unorm(stored[0]), unorm(stored[1]), blue);
    let tangent_space = tangent_space_normal(stored_rgb.to_array(), options);
    let world = world_normal(tangent_space, options, tangent, normal);
    let gloss = if options.two_channel { 1.0 } else { unorm(stored[3]) };
    Readout { stored, stored_rgb, tangent_space, world, gloss }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::normal_map::encode_texel;
    use texel_core::state::apply_assignments;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 0.01
    }

    #[test]
    fn a_flat_texel_gives_the_vertex_normal() {
        let options = NormalMapOptions::default();
        // The wall's front faces -z with T = +x, so B = N x T = (0, -1, 0): down the wall, +v.
        let readout = texel_readout([128, 128, 255, 200], &options, Vec3::X, Vec3::NEG_Z);
        assert!(close(readout.tangent_space, Vec3::Z), "{readout:?}");
        assert!(close(readout.world, Vec3::NEG_Z), "{readout:?}");
        assert!((readout.gloss - 200.0 / 255.0).abs() < 1e-6);
    }

    #[test]
    fn tilted_texels_lean_along_t_and_b_and_flip_green_reverses_b() {
        let tilt = Vec3::new(0.6, 0.0, 0.8);
        let options = NormalMapOptions::default();
        let right = texel_readout(encode_texel(tilt, 1.0), &options, Vec3::X, Vec3::NEG_Z);
        assert!(close(right.world, Vec3::new(0.6, 0.0, -0.8)), "{right:?}");
        // Green above 128 is +y = +v = B, which on the wall points down (-y).
        let down = texel_readout(encode_texel(Vec3::new(0.0, 0.6, 0.8), 1.0), &options, Vec3::X, Vec3::NEG_Z);
        assert!(close(down.world, Vec3::new(0.0, -0.6, -0.8)), "{down:?}");
        let flipped = NormalMapOptions { flip_green: true, ..options.clone() };
        let up = texel_readout(encode_texel(Vec3::new(0.0, 0.6, 0.8), 1.0), &flipped, Vec3::X, Vec3::NEG_Z);
        assert!(
            close(up.tangent_space, Vec3::new(0.0, -0.6, 0.8)) && close(up.world, Vec3::new(0.0, 0.6, -0.8)),
            "{up:?}"
        );
        // Off: the vertex normal, whatever the texel says.
        let off = NormalMapOptions { enabled: false, ..options };
        assert_eq!(texel_readout(encode_texel(tilt, 1.0), &off, Vec3::X, Vec3::NEG_Z).world, Vec3::NEG_Z);
    }

    #[test]
    fn strength_scales_the_tilt_and_zero_is_flat() {
        let texel = encode_texel(Vec3::new(0.6, 0.0, 0.8), 1.0);
        let at = |strength: f32| {
            texel_readout(texel, &NormalMapOptions { strength, ..NormalMapOptions::default() }, Vec3::X, Vec3::Y)
                .tangent_space
        };
        assert!(close(at(0.0), Vec3::Z));
        assert!(close(at(2.0), Vec3::new(1.2, 0.0, 0.8).normalize()));
        assert!((at(2.0).length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn two_channel_rebuilds_z_and_has_no_gloss_mask() {
        let options = NormalMapOptions { two_channel: true, ..NormalMapOptions::default() };
        // Blue and alpha are ignored: BC5 stores r and g only.
        let readout = texel_readout([204, 128, 0, 10], &options, Vec3::X, Vec3::Y);
        let x = 2.0 * 204.0 / 255.0 - 1.0;
        assert!(close(readout.tangent_space, Vec3::new(x, 0.0, (1.0 - x * x).sqrt())), "{readout:?}");
        assert_eq!((readout.stored_rgb.z, readout.gloss), (0.0, 1.0));
    }

    #[test]
    fn world_normal_uses_gram_schmidt_on_a_skewed_tangent() {
        // An interpolated tangent that is no longer perpendicular to N still gives a unit normal.
        let n =
            texel_readout([128, 128, 255, 255], &NormalMapOptions::default(), Vec3::new(1.0, 0.5, 0.0), Vec3::Y).world;
        assert!(close(n, Vec3::Y));
        let tilted = texel_readout(
            encode_texel(Vec3::new(0.6, 0.0, 0.8), 1.0),
            &NormalMapOptions::default(),
            Vec3::new(1.0, 0.5, 0.0),
            Vec3::Y,
        );
        assert!(close(tilted.world, Vec3::new(0.6, 0.8, 0.0)), "{tilted:?}");
    }

    #[test]
    fn the_key_light_orbits_round_the_vertical_axis() {
        let fixed = NormalMapOptions { light_orbit: false, light_angle: 90.0, ..NormalMapOptions::default() };
        assert_eq!(fixed.key_light_angle(5.0), 90.0);
        let book = Vec3::from(KEY_LIGHT_DIRECTIONS[0]);
        let turned = fixed.key_light_direction(0.0);
        assert!((turned.y - book.y).abs() < 1e-6 && (turned.length() - book.length()).abs() < 1e-5);
        assert!(turned.dot(Vec3::new(book.x, 0.0, book.z)).abs() < 1e-5, "a quarter turn: {turned}");
        let orbiting = NormalMapOptions { light_orbit: true, ..NormalMapOptions::default() };
        assert!(close(orbiting.key_light_direction(0.0), book));
        assert!((orbiting.key_light_angle(3.0) - 90.0).abs() < 1e-4);
        assert!(orbiting.key_light_angle(f32::NAN).is_finite());
    }

    #[test]
    fn state_takes_assignments_and_sanitises() {
        let state = apply_assignments(
            &NormalMapState::default(),
            &["normal_map.view=world_normal", "normal_map.strength=5", "camera.radius=4"],
        )
        .expect("valid assignments");
        assert_eq!(state.normal_map.view, NormalMapView::WorldNormal);
        let mut options = state.normal_map;
        options.sanitize();
        assert_eq!(options.strength, 2.0);
        options.strength = f32::NAN;
        options.sanitize();
        assert_eq!(options.strength, 1.0);
        assert_eq!(NormalMapState::default().view.texture_transforms.object("floor").scale, [8.0, 8.0]);
    }
}
