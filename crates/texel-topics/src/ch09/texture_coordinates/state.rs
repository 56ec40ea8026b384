//! The Texture-coordinate scene's state and its arithmetic: a triangle with
//! a (u, v) per vertex, a point inside it, the point's barycentric weights,
//! the interpolated (u, v) (perspective-correct as the GPU does it, or
//! affine), and the texel that (u, v) lands in.

use serde::{Deserialize, Serialize};
use texel_core::d3d12_sampler::{Filter, Level, Lod, SamplerDesc, StaticSamplerPreset, Texture2d, sample};
use texel_core::mip::ColorSpace;
use texel_core::scenes::SceneState;

/// The texture's side in texels (the Address modes scene's "F": asymmetric,
/// so its orientation on the triangle shows at a glance).
pub const TEXTURE_SIZE: u32 = 64;
/// Farthest a vertex can be: w from 1 (nearest) to this.
pub const MAX_DEPTH: f32 = 8.0;

/// A vertex: where it is on the picture, how far away, and its texture coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TexVertex {
    /// 0..1 across the picture's width and height, top-left origin.
    pub position: [f32; 2],
    /// The vertex's clip-space w (its distance from the eye): 1 is nearest.
    pub depth: f32,
    pub uv: [f32; 2],
}

impl Default for TexVertex {
    fn default() -> Self {
        Self { position: [0.5, 0.5], depth: 1.0, uv: [0.0, 0.0] }
    }
}

/// State of the Texture-coordinate scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TextureCoordinatesState {
    pub vertices: [TexVertex; 3],
    /// The probe point, 0..1 across the picture (drag it).
    pub point: [f32; 2],
    /// Perspective-correct interpolation (what the GPU does); off: affine in screen space.
    pub perspective: bool,
    /// Draw the u (red) and v (green) axes on the texture.
    pub show_axes: bool,
    pub sampler: SamplerDesc,
}

impl Default for TextureCoordinatesState {
    /// The lecture's picture: the texture's (0, 0), (1, 0) and (0, 1) corners
    /// on a triangle, the right vertex twice as far away as the others, so
    /// the perspective switch makes a visible difference. Point filtering
    /// (s0 pointWrap) shows single texels.
    fn default() -> Self {
        Self {
            vertices: [
                TexVertex { position: [0.15, 0.15], depth: 1.0, uv: [0.0, 0.0] },
                TexVertex { position: [0.85, 0.2], depth: 3.0, uv: [1.0, 0.0] },
                TexVertex { position: [0.2, 0.85], depth: 1.0, uv: [0.0, 1.0] },
            ],
            point: [0.4, 0.4],
            perspective: true,
            show_axes: true,
            sampler: StaticSamplerPreset::all()[0].desc,
        }
    }
}

impl SceneState for TextureCoordinatesState {
    fn sanitize(&mut self) {
        for vertex in &mut self.vertices {
            vertex.position = vertex.position.map(|c| if c.is_finite() { c.clamp(0.0, 1.0) } else { 0.5 });
            vertex.depth = if vertex.depth.is_finite() { vertex.depth.clamp(1.0, MAX_DEPTH) } else { 1.0 };
            vertex.uv = vertex.uv.map(|c| if c.is_finite() { c.clamp(-16.0, 16.0) } else { 0.0 });
        }
        self.point = self.point.map(|c| if c.is_finite() { c.clamp(0.0, 1.0) } else { 0.5 });
    }
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        Some(&mut self.sampler)
    }
}

/// Barycentric weights of `p` in triangle (a, b, c), all in the same 2D
/// space (pixels, so the picture's aspect counts): `p = w0 a + w1 b + w2 c`,
/// `w0 + w1 + w2 = 1`. `None` for a degenerate triangle.
pub fn barycentric(p: [f32; 2], [a, b, c]: [[f32; 2]; 3]) -> Option<[f32; 3]> {
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if area.abs() < 1e-9 {
        return None;
    }
    let w1 = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / area;
    let w2 = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / area;
    Some([1.0 - w1 - w2, w1, w2])
}

/// Screen-space weights turned perspective-correct: each divided by its
/// vertex's w, renormalised (what the rasterizer does to every attribute).
pub fn perspective_weights(screen: [f32; 3], depth: [f32; 3]) -> [f32; 3] {
    let raw = [screen[0] / depth[0], screen[1] / depth[1], screen[2] / depth[2]];
    let sum = raw[0] + raw[1] + raw[2];
    if sum.abs() < 1e-12 { screen } else { raw.map(|w| w / sum) }
}

/// What the panel and the inspector say of the probe point.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    /// Screen-space barycentric weights (the point's position in the triangle).
    pub screen_weights: [f32; 3],
    /// The weights the interpolation used (perspective-correct or affine).
    pub weights: [f32; 3],
    pub inside: bool,
    pub uv: [f32; 2],
    /// `(u x N, v x N)` and the texel it lands in (before addressing).
    pub texel_coordinate: [f32; 2],
    pub texel: [i64; 2],
    /// Linear RGBA from the CPU reference sampler: point and bilinear, with the state's address modes.
    pub nearest: [f32; 4],
    pub bilinear: [f32; 4],
}

/// Making the scene's texture failed (only where memory runs out).
#[derive(Debug, thiserror::Error)]
pub enum TextureMakeError {
    #[error(transparent)]
    Image(#[from] texel_core::image::ImageError),
    #[error(transparent)]
    Texture(#[from] texel_core::d3d12_sampler::TextureError),
}

/// The scene's texture on the CPU (the reference sampler's input).
pub fn texture() -> Result<Texture2d, TextureMakeError> {
    let image = texel_core::lab::address_texture(TEXTURE_SIZE)?;
    let level = Level::from_rgba8(&image, ColorSpace::Srgb)?;
    Ok(Texture2d::new(vec![level])?)
}

impl TextureCoordinatesState {
    /// The vertices' positions in pixels of a `width` x `height` picture.
    pub fn pixel_positions(&self, width: f32, height: f32) -> [[f32; 2]; 3] {
        self.vertices.map(|v| [v.position[0] * width, v.position[1] * height])
    }

    /// The probe point's numbers on a `width` x `height` picture, sampled from `texture`.
    pub fn probe(&self, width: f32, height: f32, texture: &Texture2d) -> Option<Probe> {
        let p = [self.point[0] * width, self.point[1] * height];
        let screen_weights = barycentric(p, self.pixel_positions(width, height))?;
        let weights = if self.perspective {
            perspective_weights(screen_weights, self.vertices.map(|v| v.depth))
        } else {
            screen_weights
        };
        let uv = [0, 1].map(|axis| (0..3).map(|i| weights[i] * self.vertices[i].uv[axis]).sum::<f32>());
        let size = texture.levels.first().map_or(1, |level| level.width) as f32;
        let texel_coordinate = uv.map(|c| c * size);
        let at = |filter: Filter| {
            let desc = SamplerDesc { filter, ..self.sampler };
            sample(texture, &desc, uv, Lod::Explicit(0.0), 0.0).map(|r| r.color).unwrap_or([0.0; 4])
        };
        Some(Probe {
            screen_weights,
            weights,
            inside: screen_weights.iter().all(|w| *w >= -1e-6),
            uv,
            texel_coordinate,
            texel: texel_coordinate.map(|c| c.floor() as i64),
            nearest: at(Filter::MinMagMipPoint),
            bilinear: at(Filter::MinMagMipLinear),
        })
    }

    /// The handle (vertex 0-2, or 3 for the probe point) within `radius`
    /// pixels of `at` (0..1 of the picture), nearest first.
    pub fn handle_at(&self, at: [f32; 2], width: f32, height: f32, radius: f32) -> Option<usize> {
        let p = [at[0] * width, at[1] * height];
        let mut handles: Vec<(usize, f32)> = self
            .vertices
            .iter()
            .map(|v| v.position)
            .chain([self.point])
            .enumerate()
            .map(|(i, h)| (i, ((h[0] * width - p[0]).powi(2) + (h[1] * height - p[1]).powi(2)).sqrt()))
            .filter(|(_, d)| *d <= radius)
            .collect();
        handles.sort_by(|a, b| a.1.total_cmp(&b.1));
        handles.first().map(|(i, _)| *i)
    }

    /// Moves handle `index` (see [`Self::handle_at`]) to `at`.
    pub fn move_handle(&mut self, index: usize, at: [f32; 2]) {
        let at = at.map(|c| c.clamp(0.0, 1.0));
        match index {
            0..=2 => self.vertices[index].position = at,
            _ => self.point = at,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f32], b: &[f32]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn barycentric_weights_by_hand() {
        let triangle = [[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]];
        assert!(close(&barycentric([0.0, 0.0], triangle).expect("weights"), &[1.0, 0.0, 0.0]));
        assert!(close(&barycentric([1.0, 1.0], triangle).expect("weights"), &[0.5, 0.25, 0.25]));
        assert!(close(&barycentric([2.0, 2.0], triangle).expect("weights"), &[0.0, 0.5, 0.5]));
        // Outside: a negative weight.
        assert!(barycentric([5.0, 0.0], triangle).expect("weights")[0] < 0.0);
        assert!(barycentric([1.0, 1.0], [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]).is_none());
    }

    #[test]
    fn perspective_correction_by_hand() {
        // Halfway along an edge whose far end is at w = 3: screen weights
        // (0.5, 0.5) become (0.5/1, 0.5/3) / (0.5 + 0.1667) = (0.75, 0.25).
        assert!(close(&perspective_weights([0.5, 0.5, 0.0], [1.0, 3.0, 1.0]), &[0.75, 0.25, 0.0]));
        // Equal depths: no change.
        assert!(close(&perspective_weights([0.2, 0.3, 0.5], [2.0, 2.0, 2.0]), &[0.2, 0.3, 0.5]));
    }

    #[test]
    fn the_probe_interpolates_uv_and_finds_the_texel() {
        let texture = texture().expect("texture");
        let mut state = TextureCoordinatesState::default();
        // Midpoint of the top edge (p0 at w 1, p1 at w 3).
        let [p0, p1] = [state.vertices[0].position, state.vertices[1].position];
        state.point = [(p0[0] + p1[0]) / 2.0, (p0[1] + p1[1]) / 2.0];
        let probe = state.probe(800.0, 600.0, &texture).expect("a triangle");
        assert!(close(&probe.screen_weights, &[0.5, 0.5, 0.0]));
        assert!(close(&probe.uv, &[0.25, 0.0]), "perspective: u = 0.25, {:?}", probe.uv);
        assert_eq!(probe.texel, [16, 0]);
        state.perspective = false;
        let affine = state.probe(800.0, 600.0, &texture).expect("a triangle");
        assert!(close(&affine.uv, &[0.5, 0.0]), "affine: u = 0.5, {:?}", affine.uv);
        assert_eq!(affine.texel, [32, 0]);
        assert!(probe.inside);
        assert!(probe.nearest[3] > 0.99);
    }

    #[test]
    fn handles_are_found_and_moved() {
        let mut state = TextureCoordinatesState::default();
        assert_eq!(state.handle_at([0.151, 0.151], 100.0, 100.0, 4.0), Some(0));
        assert_eq!(state.handle_at([0.4, 0.4], 100.0, 100.0, 4.0), Some(3));
        assert_eq!(state.handle_at([0.6, 0.6], 100.0, 100.0, 4.0), None);
        state.move_handle(1, [2.0, 0.3]);
        assert_eq!(state.vertices[1].position, [1.0, 0.3]);
    }
}
