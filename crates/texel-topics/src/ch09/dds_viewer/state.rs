//! The DDS viewer's state and the picture it shows: one surface of a file
//! (mip, array layer, cube face, depth slice), or a cube map unfolded as a
//! cross, as display-ready RGBA8 (HDR formats scaled by the exposure).

use serde::{Deserialize, Serialize};
use texel_core::dds::{CUBE_FACE_NAMES, DdsError, DdsFile};
use texel_core::image::RgbaImage;

/// Largest zoom offered: one texel covers 64 x 64 pixels.
pub const MAX_ZOOM: f32 = 64.0;

/// What the viewer shows and how.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DdsViewState {
    pub mip: u32,
    pub layer: u32,
    pub face: u32,
    pub slice: u32,
    /// Pixels per texel; 0 fits the surface into the view.
    pub zoom: f32,
    /// The texel at the view's centre, in 0..1 of the surface (with zoom > 0).
    pub centre: [f32; 2],
    /// R, G, B, A shown. One channel alone is shown as grey; alpha with colour
    /// is drawn over a checkerboard.
    pub channels: [bool; 4],
    /// HDR formats: colours times 2^exposure before display.
    pub exposure: f32,
    /// Lines between texels once a texel is at least 6 pixels wide.
    pub texel_grid: bool,
    /// Cube maps: all six faces unfolded (+Y above, -X +Z +X -Z across, -Y below).
    pub cube_cross: bool,
}

impl Default for DdsViewState {
    fn default() -> Self {
        Self {
            mip: 0,
            layer: 0,
            face: 0,
            slice: 0,
            zoom: 0.0,
            centre: [0.5, 0.5],
            channels: [true; 4],
            exposure: 0.0,
            texel_grid: true,
            cube_cross: true,
        }
    }
}

impl texel_core::scenes::SceneState for DdsViewState {
    /// The indices are kept inside the open file by the viewer ([`DdsViewState::clamp_to`]).
    fn sanitize(&mut self) {}
}

impl DdsViewState {
    /// Keeps every index inside the file (a new file may have fewer levels).
    pub fn clamp_to(&mut self, file: &DdsFile) {
        self.mip = self.mip.min(file.mip_levels().saturating_sub(1));
        self.layer = self.layer.min(file.array_size().saturating_sub(1));
        self.face = self.face.min(file.faces().saturating_sub(1));
        let (_, _, depth) = file.mip_size(self.mip);
        self.slice = self.slice.min(depth.saturating_sub(1));
        self.zoom = self.zoom.clamp(0.0, MAX_ZOOM);
        if !self.exposure.is_finite() {
            self.exposure = 0.0;
        }
    }

    /// What the picture is, in words ("mip 2 (64 x 64), layer 0, face -X").
    pub fn describe(&self, file: &DdsFile) -> String {
        let (w, h, d) = file.mip_size(self.mip);
        let mut text = format!("mip {} ({w} x {h}", self.mip);
        if file.is_volume() {
            text.push_str(&format!(" x {d}), slice {}", self.slice));
        } else {
            text.push(')');
        }
        if file.array_size() > 1 {
            text.push_str(&format!(", layer {}", self.layer));
        }
        if file.is_cube() {
            if self.cube_cross {
                text.push_str(", all faces");
            } else {
                text.push_str(&format!(", face {}", CUBE_FACE_NAMES.get(self.face as usize).unwrap_or(&"?")));
            }
        }
        text
    }
}

/// Where each cube face sits in the 4 x 3 cross (column, row).
const CROSS_CELLS: [(u32, u32); 6] = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];

/// The picture for `state`: the selected surface, or the unfolded cross.
pub fn view_image(file: &DdsFile, state: &DdsViewState) -> Result<RgbaImage, DdsError> {
    let surface = |face: u32| file.decode(state.layer, face, state.mip, state.slice)?.to_rgba_image(state.exposure);
    if !(file.is_cube() && state.cube_cross && file.faces() == 6) {
        return surface(state.face);
    }
    let (w, h, _) = file.mip_size(state.mip);
    let invalid = |reason: &str| DdsError::Decode { format: file.format_name().to_owned(), reason: reason.to_owned() };
    let cross_w = w.checked_mul(4).ok_or_else(|| invalid("the cube cross is too wide"))?;
    let cross_h = h.checked_mul(3).ok_or_else(|| invalid("the cube cross is too tall"))?;
    let mut cross = RgbaImage::new(cross_w, cross_h).map_err(|e| invalid(&e.to_string()))?;
    for (face, (column, row)) in CROSS_CELLS.iter().enumerate() {
        let image = surface(face as u32)?;
        for y in 0..image.height {
            for x in 0..image.width {
                cross.put(column * w + x, row * h + y, image.get(x, y));
            }
        }
    }
    Ok(cross)
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::dds::{DdsLimits, EncodeFormat, EncodeOptions, encode_dds};

    fn solid(size: u32, rgba: [u8; 4]) -> RgbaImage {
        let mut image = RgbaImage::new(size, size).expect("image");
        for y in 0..size {
            for x in 0..size {
                image.put(x, y, rgba);
            }
        }
        image
    }

    fn options(format: EncodeFormat, cube: bool) -> EncodeOptions {
        EncodeOptions { format, mips: true, cube, ..EncodeOptions::default() }
    }

    #[test]
    fn a_cube_unfolds_into_the_cross() {
        let faces: Vec<RgbaImage> = (0..6).map(|i| solid(4, [i * 40, 0, 0, 255])).collect();
        let bytes = encode_dds(&faces, &options(EncodeFormat::Rgba8, true)).expect("cube");
        let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parse");
        let cross = view_image(&file, &DdsViewState::default()).expect("cross");
        assert_eq!((cross.width, cross.height), (16, 12));
        assert_eq!(cross.get(9, 5)[0], 0, "+X on the right of +Z");
        assert_eq!(cross.get(5, 1)[0], 80, "+Y on top");
        assert_eq!(cross.get(5, 5)[0], 160, "+Z in the middle");
        assert_eq!(cross.get(0, 0), [0, 0, 0, 0], "outside the cross stays transparent");
        let one =
            view_image(&file, &DdsViewState { cube_cross: false, face: 3, ..DdsViewState::default() }).expect("face");
        assert_eq!(one.get(0, 0)[0], 120);
    }

    #[test]
    fn indices_are_kept_inside_the_file() {
        let bytes = encode_dds(&[solid(8, [1, 2, 3, 4])], &options(EncodeFormat::Rgba8, false)).expect("dds");
        let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parse");
        let mut state = DdsViewState { mip: 99, layer: 5, face: 4, slice: 7, zoom: 1e9, ..DdsViewState::default() };
        state.clamp_to(&file);
        assert_eq!((state.mip, state.layer, state.face, state.slice, state.zoom), (3, 0, 0, 0, MAX_ZOOM));
        assert_eq!(state.describe(&file), "mip 3 (1 x 1)");
        assert_eq!(view_image(&file, &state).expect("level").width, 1);
    }
}
