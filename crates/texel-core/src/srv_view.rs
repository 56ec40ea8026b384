//! The shader resource view's mip range (`D3D12_TEX2D_SRV`): which levels
//! of a texture a shader sees, and the lowest LOD it may sample.
//!
//! - `MostDetailedMip` m0 and `MipLevels` n (-1: all the rest) pick the
//!   resource's levels m0 .. m0 + n - 1. The view's level 0 is the
//!   resource's level m0: the LOD is computed from that level's size, and
//!   L = 0 reads it.
//! - `ResourceMinLODClamp` c keeps every sample at LOD c or above, counted
//!   from the resource's level 0 (Microsoft's documentation advises setting
//!   only one of m0 and c; with both, this site reads c in the resource's
//!   levels, so in the view it is c - m0).
//!
//! A sampler's MinLOD and the view's clamp are both lower bounds of the
//! same L, so sampling through a view clamped at c is sampling with
//! MinLOD = max(MinLOD, c - m0) ([`SrvView::sampler_seen`]): that is how
//! the GPU path and the CPU reference both apply it.

use crate::d3d12_sampler::SamplerDesc;
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// A Texture2D SRV's mip fields, as `D3D12_TEX2D_SRV` holds them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SrvView {
    pub most_detailed_mip: u32,
    /// -1: every level from `most_detailed_mip` down.
    pub mip_levels: i32,
    pub resource_min_lod_clamp: f32,
}

impl Default for SrvView {
    /// The book's view: every level, no clamp.
    fn default() -> Self {
        Self { most_detailed_mip: 0, mip_levels: -1, resource_min_lod_clamp: 0.0 }
    }
}

impl SrvView {
    /// Whether this is the whole chain with no clamp (what the book creates).
    pub fn is_whole(&self) -> bool {
        *self == Self::default()
    }

    /// The resource's levels the view exposes, for a texture of `count` levels
    /// (at least one level: an out-of-range field is clamped, as
    /// [`SrvView::sanitize`] does).
    pub fn levels(&self, count: u32) -> Range<u32> {
        let count = count.max(1);
        let first = self.most_detailed_mip.min(count - 1);
        let left = count - first;
        let n = if self.mip_levels < 0 { left } else { (self.mip_levels as u32).clamp(1, left) };
        first..first + n
    }

    /// The lowest LOD a sample may reach, in the view's own levels.
    pub fn min_lod_in_view(&self) -> f32 {
        let clamp = if self.resource_min_lod_clamp.is_finite() { self.resource_min_lod_clamp.max(0.0) } else { 0.0 };
        (clamp - self.most_detailed_mip as f32).max(0.0)
    }

    /// The sampler as sampling through this view behaves: its MinLOD raised to the view's clamp.
    pub fn sampler_seen(&self, sampler: &SamplerDesc) -> SamplerDesc {
        let clamp = self.min_lod_in_view();
        if clamp <= 0.0 || sampler.min_lod >= clamp {
            return *sampler;
        }
        SamplerDesc { min_lod: clamp, ..*sampler }
    }

    /// The fields kept in range for a texture of `count` levels (what CreateShaderResourceView would accept).
    pub fn sanitize(&mut self, count: u32) {
        let levels = self.levels(count);
        self.most_detailed_mip = levels.start;
        if self.mip_levels >= 0 {
            self.mip_levels = (levels.end - levels.start) as i32;
        }
        if !self.resource_min_lod_clamp.is_finite() || self.resource_min_lod_clamp < 0.0 {
            self.resource_min_lod_clamp = 0.0;
        }
        self.resource_min_lod_clamp = self.resource_min_lod_clamp.min((count.max(1) - 1) as f32);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_view_is_every_level() {
        let view = SrvView::default();
        assert!(view.is_whole());
        assert_eq!(view.levels(9), 0..9);
        assert_eq!(view.min_lod_in_view(), 0.0);
        let sampler = SamplerDesc::default();
        assert_eq!(view.sampler_seen(&sampler), sampler);
    }

    /// MostDetailedMip 2, MipLevels 3 of a nine-level chain: the resource's levels 2, 3 and 4.
    #[test]
    fn most_detailed_mip_and_mip_levels_pick_a_range() {
        let view = SrvView { most_detailed_mip: 2, mip_levels: 3, resource_min_lod_clamp: 0.0 };
        assert_eq!(view.levels(9), 2..5);
        assert_eq!(SrvView { mip_levels: -1, ..view }.levels(9), 2..9);
        // Out of range: clamped to what the texture has.
        assert_eq!(SrvView { most_detailed_mip: 20, ..view }.levels(9), 8..9);
        assert_eq!(SrvView { mip_levels: 50, ..view }.levels(9), 2..9);
        assert_eq!(SrvView { mip_levels: 0, ..view }.levels(9), 2..3);
    }

    /// The view's clamp raises MinLOD, never lowers it, and counts from the resource's level 0.
    #[test]
    fn the_resource_clamp_is_a_min_lod() {
        let clamped = SrvView { resource_min_lod_clamp: 3.0, ..SrvView::default() };
        assert_eq!(clamped.sampler_seen(&SamplerDesc::default()).min_lod, 3.0);
        let higher = SamplerDesc { min_lod: 4.0, ..SamplerDesc::default() };
        assert_eq!(clamped.sampler_seen(&higher).min_lod, 4.0);
        let both = SrvView { most_detailed_mip: 2, mip_levels: -1, resource_min_lod_clamp: 3.0 };
        assert_eq!(both.min_lod_in_view(), 1.0);
        assert_eq!(SrvView { resource_min_lod_clamp: f32::NAN, ..both }.min_lod_in_view(), 0.0);
    }

    #[test]
    fn sanitize_keeps_what_create_shader_resource_view_accepts() {
        let mut view = SrvView { most_detailed_mip: 12, mip_levels: 7, resource_min_lod_clamp: -2.0 };
        view.sanitize(9);
        assert_eq!(view, SrvView { most_detailed_mip: 8, mip_levels: 1, resource_min_lod_clamp: 0.0 });
        let mut view = SrvView { resource_min_lod_clamp: 40.0, ..SrvView::default() };
        view.sanitize(9);
        assert_eq!(view.resource_min_lod_clamp, 8.0);
    }
}
