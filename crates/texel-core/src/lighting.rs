//! The lecture's lights and materials (Luna, chapters 8-9), as plain data.

use serde::{Deserialize, Serialize};

/// `gAmbientLight` of every lit demo.
pub const AMBIENT_LIGHT: [f32; 4] = [0.25, 0.25, 0.35, 1.0];
/// `Colors::LightSteelBlue`, the clear colour of every demo (sRGB values).
pub const CLEAR_COLOR_SRGB: [f32; 4] = [0.690_196_1, 0.768_627_5, 0.870_588_3, 1.0];
/// The three directional lights' directions of `UpdateMainPassCB`.
pub const KEY_LIGHT_DIRECTIONS: [[f32; 3]; 3] =
    [[0.57735, -0.57735, 0.57735], [-0.57735, -0.57735, 0.57735], [0.0, -0.707, -0.707]];

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DirectionalLight {
    pub direction: [f32; 3],
    pub strength: [f32; 3],
}

impl Default for DirectionalLight {
    fn default() -> Self {
        Self { direction: KEY_LIGHT_DIRECTIONS[0], strength: [0.5; 3] }
    }
}

/// The three-light rig with the given grey strengths (the Crate demo uses 0.6 / 0.3 / 0.15).
pub fn three_point_rig(strengths: [f32; 3]) -> [DirectionalLight; 3] {
    std::array::from_fn(|i| DirectionalLight { direction: KEY_LIGHT_DIRECTIONS[i], strength: [strengths[i]; 3] })
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Material {
    pub diffuse_albedo: [f32; 4],
    pub fresnel_r0: [f32; 3],
    /// 0 = mirror-smooth; the shader uses shininess = (1 - roughness) * 256.
    pub roughness: f32,
}

impl Default for Material {
    /// The Crate demo's `woodCrate` material.
    fn default() -> Self {
        Self { diffuse_albedo: [1.0; 4], fresnel_r0: [0.05; 3], roughness: 0.2 }
    }
}

/// Blinn-Phong exponent the book's `BlinnPhong` uses.
pub fn shininess_exponent(roughness: f32) -> f32 {
    (1.0 - roughness) * 256.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crate_rig_and_material_match_the_book() {
        let rig = three_point_rig([0.6, 0.3, 0.15]);
        assert_eq!(rig[2].direction, [0.0, -0.707, -0.707]);
        assert_eq!(rig[1].strength, [0.3; 3]);
        assert_eq!(shininess_exponent(Material::default().roughness), 204.8);
    }
}
