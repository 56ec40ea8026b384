//! The CPU reference sampler: LOD from derivatives or given, anisotropic
//! footprint, mip selection, per-axis taps, addressing, and the weighted (or
//! min/max) combination, with a report of everything it used.

use serde::{Deserialize, Serialize};

use super::{
    AnisotropyUse, Filter, FilterMode, FilterReduction, Level, SamplerDesc, SamplerDescError, Texture2d, TextureError,
    clamp_lod,
};

/// Where the LOD comes from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Lod {
    /// `SampleLevel`: the LOD is given; no derivatives, so no anisotropy (an
    /// ANISOTROPIC filter behaves as trilinear). Bias and clamps still apply.
    Explicit(f32),
    /// `Sample` / `SampleGrad`: derivatives of (u, v) along screen x and y.
    Gradients { ddx: [f32; 2], ddy: [f32; 2] },
}

/// One texel fetch of the sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tap {
    pub level: u32,
    /// Which of the anisotropic steps along the major axis (0 when isotropic).
    pub step: u32,
    /// The texel coordinate before addressing (may be outside the level).
    pub unaddressed: [i64; 2],
    /// The texel after addressing, `None` where the border colour was used.
    pub texel: Option<[u32; 2]>,
    /// This tap's share of the result: filter weight x mip weight / steps.
    pub weight: f32,
    /// The linear RGBA the tap read (the border colour where `texel` is `None`).
    pub value: [f32; 4],
}

/// A mip level used by the sample and its blend weight.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LevelWeight {
    pub level: u32,
    pub width: u32,
    pub height: u32,
    pub weight: f32,
}

/// What the sampler did, for the texel inspector and `texel sample --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleReport {
    /// LOD before bias and clamps (`-inf` for zero derivatives; JSON writes it as null).
    pub computed_lod: f32,
    /// Footprint anisotropy used (1 when isotropic).
    pub anisotropy_ratio: f32,
    /// Number of taps along the major axis (`ceil(anisotropy_ratio)`).
    pub anisotropic_steps: u32,
    /// `computed_lod + MipLODBias + shader bias`.
    pub biased_lod: f32,
    /// `L` after MinLOD/MaxLOD, the value the filter decisions use.
    pub clamped_lod: f32,
    /// `L <= 0`: the mag filter was used on level 0.
    pub magnified: bool,
    /// The min or mag filter, whichever applied.
    pub texel_filter: FilterMode,
    pub mip_filter: FilterMode,
    pub levels: Vec<LevelWeight>,
    pub taps: Vec<Tap>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleResult {
    /// Linear RGBA.
    pub color: [f32; 4],
    pub report: SampleReport,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    #[error(transparent)]
    Texture(#[from] TextureError),
    #[error(transparent)]
    Sampler(#[from] SamplerDescError),
    #[error("texture coordinate ({0}, {1}) is not finite")]
    NonFiniteCoordinate(f32, f32),
    #[error("derivatives ddx {ddx:?}, ddy {ddy:?} are not all finite")]
    NonFiniteGradients { ddx: [f32; 2], ddy: [f32; 2] },
    #[error("explicit LOD is NaN")]
    NanLod,
    #[error("shader LOD bias {0} is not finite")]
    NonFiniteShaderBias(f32),
    #[error("{0} compares taps with a reference value (SampleCmp on a depth texture); it is not a colour filter")]
    ComparisonFilter(Filter),
}

/// The LOD before bias and clamps, and the anisotropy it implies.
struct Footprint {
    lod: f32,
    ratio: f32,
    /// The major axis in uv units (zero when isotropic).
    major_axis_uv: [f64; 2],
}

/// LOD from derivatives in texels of level 0.
///
/// Isotropic: `LOD = log2(max(|dX|, |dY|))`, `|dX| = length(du/dx * W, dv/dx * H)`.
///
/// Anisotropic, as docs/ARCHITECTURE.md (sampler semantics) describes it:
/// `major = max(|dX|, |dY|)`, `ratio = min(major² / |det|, MaxAnisotropy)` with
/// `det = dX.x * dY.y - dX.y * dY.x` (the footprint's area, so `|det| / major` is
/// its extent across the major axis), at least 1, and
/// `LOD = log2(major / ratio)`: the minor axis while the ratio is not capped, and a
/// coarser level once it is, so the taps still cover the footprint. A degenerate
/// footprint (`det = 0`, `major > 0`) takes the full `MaxAnisotropy`.
fn footprint(base: &Level, ddx: [f32; 2], ddy: [f32; 2], max_anisotropy: Option<u32>) -> Footprint {
    let (width, height) = (f64::from(base.width), f64::from(base.height));
    let dx = [f64::from(ddx[0]) * width, f64::from(ddx[1]) * height];
    let dy = [f64::from(ddy[0]) * width, f64::from(ddy[1]) * height];
    let (len_x, len_y) = (dx[0].hypot(dx[1]), dy[0].hypot(dy[1]));
    let major = len_x.max(len_y);
    let Some(max_anisotropy) = max_anisotropy else {
        return Footprint { lod: major.log2() as f32, ratio: 1.0, major_axis_uv: [0.0; 2] };
    };
    let cap = f64::from(max_anisotropy);
    let det = (dx[0] * dy[1] - dx[1] * dy[0]).abs();
    let ratio = if major == 0.0 {
        1.0
    } else if det == 0.0 {
        cap
    } else {
        (major * major / det).min(cap)
    }
    .max(1.0);
    let axis = if len_x >= len_y { ddx } else { ddy };
    Footprint {
        lod: (major / ratio).log2() as f32,
        ratio: ratio as f32,
        major_axis_uv: if ratio > 1.0 { [f64::from(axis[0]), f64::from(axis[1])] } else { [0.0; 2] },
    }
}

/// Mip levels and weights for the clamped LOD `l` (`l > 0`, minification).
/// Point: `floor(l + 0.5)`; linear: `floor(l)` and `floor(l) + 1` blended by
/// `frac(l)`; both clamped to the chain.
fn mip_levels(l: f32, mip_filter: FilterMode, level_count: usize) -> Vec<(usize, f32)> {
    let last = level_count.saturating_sub(1);
    // `as usize` saturates (and maps negatives to 0), so huge LODs land on the last level.
    let clamp_to_chain = |level: f32| (level as usize).min(last);
    match mip_filter {
        FilterMode::Point => vec![(clamp_to_chain((l + 0.5).floor()), 1.0)],
        FilterMode::Linear => {
            let floor = l.floor();
            let fraction = l - floor;
            let (lower, upper) = (clamp_to_chain(floor), clamp_to_chain(floor + 1.0));
            if lower == upper || fraction == 0.0 {
                vec![(lower, 1.0)]
            } else {
                vec![(lower, 1.0 - fraction), (upper, fraction)]
            }
        }
    }
}

/// Texel coordinates and weights along one axis of a level of `size` texels.
/// Point: `t = floor(u * N)`. Linear: `s = u * N - 0.5`, taps `floor(s)` and
/// `floor(s) + 1` with weights `1 - frac(s)` and `frac(s)`.
pub fn axis_taps(coordinate: f64, size: u32, filter: FilterMode) -> [(i64, f64); 2] {
    let scaled = coordinate * f64::from(size);
    match filter {
        // `as i64` saturates, so coordinates like 1e30 stay well defined.
        FilterMode::Point => [(scaled.floor() as i64, 1.0), (0, 0.0)],
        FilterMode::Linear => {
            let s = scaled - 0.5;
            let floor = s.floor();
            let t0 = floor as i64;
            let weight = s - floor;
            [(t0, 1.0 - weight), (t0.saturating_add(1), weight)]
        }
    }
}

/// Samples `texture` as D3D12 would with `desc` (D3D11.3 spec §7.18, as
/// summarised in docs/ARCHITECTURE.md (sampler semantics)).
///
/// Anisotropic filters take `ceil(ratio)` trilinear steps spaced evenly along
/// the footprint's major axis (at `((i + 0.5) / n - 0.5)` of it) and average
/// them. The exact footprint of real hardware is vendor-specific, so tests
/// compare anisotropic results with a tolerance. `MINIMUM_`/`MAXIMUM_` filters
/// return the component-wise min/max of the taps with non-zero weight;
/// `COMPARISON_` filters are an error (they need a reference value and depth).
///
/// Never panics: NaN coordinates, NaN LODs and malformed textures are errors;
/// infinite explicit LODs and huge coordinates are sampled normally.
pub fn sample(
    texture: &Texture2d,
    desc: &SamplerDesc,
    uv: [f32; 2],
    lod: Lod,
    shader_bias: f32,
) -> Result<SampleResult, SampleError> {
    texture.validate()?;
    desc.validate()?;
    if desc.filter.reduction() == FilterReduction::Comparison {
        return Err(SampleError::ComparisonFilter(desc.filter));
    }
    if !uv[0].is_finite() || !uv[1].is_finite() {
        return Err(SampleError::NonFiniteCoordinate(uv[0], uv[1]));
    }
    if !shader_bias.is_finite() {
        return Err(SampleError::NonFiniteShaderBias(shader_bias));
    }
    let base = texture.levels.first().ok_or(TextureError::NoLevels)?;
    let anisotropy = match desc.anisotropy_use()? {
        AnisotropyUse::Active { max_anisotropy } => Some(max_anisotropy),
        AnisotropyUse::Off | AnisotropyUse::IgnoredByFilter { .. } => None,
    };

    let footprint = match lod {
        Lod::Explicit(value) => {
            if value.is_nan() {
                return Err(SampleError::NanLod);
            }
            Footprint { lod: value, ratio: 1.0, major_axis_uv: [0.0; 2] }
        }
        Lod::Gradients { ddx, ddy } => {
            if !ddx.iter().chain(&ddy).all(|d| d.is_finite()) {
                return Err(SampleError::NonFiniteGradients { ddx, ddy });
            }
            footprint(base, ddx, ddy, anisotropy)
        }
    };

    // Both biases are finite, so the sum is NaN-free even for an infinite LOD.
    let biased_lod = footprint.lod + desc.mip_lod_bias + shader_bias;
    let clamped_lod = clamp_lod(biased_lod, desc.min_lod, desc.max_lod);
    let magnified = clamped_lod <= 0.0;
    // ANISOTROPIC's stages all decode as linear, which is what each step uses.
    let texel_filter = if magnified { desc.filter.mag() } else { desc.filter.min() };
    let mip_filter = desc.filter.mip();
    let levels = if magnified { vec![(0, 1.0)] } else { mip_levels(clamped_lod, mip_filter, texture.levels.len()) };

    // ceil(ratio) is in 1..=16 because the ratio is capped by MaxAnisotropy.
    let steps = (footprint.ratio.ceil() as u32).max(1);
    let mut taps = Vec::new();
    for step in 0..steps {
        let offset = (f64::from(step) + 0.5) / f64::from(steps) - 0.5;
        let u = f64::from(uv[0]) + offset * footprint.major_axis_uv[0];
        let v = f64::from(uv[1]) + offset * footprint.major_axis_uv[1];
        for &(level_index, level_weight) in &levels {
            let level = texture.levels.get(level_index).ok_or(TextureError::NoLevels)?;
            let level_number = u32::try_from(level_index).unwrap_or(u32::MAX);
            let xs = axis_taps(u, level.width, texel_filter);
            let ys = axis_taps(v, level.height, texel_filter);
            let tap_count = if texel_filter == FilterMode::Point { 1 } else { 2 };
            for &(y, weight_y) in &ys[..tap_count] {
                for &(x, weight_x) in &xs[..tap_count] {
                    let texel = desc
                        .address_u
                        .resolve(x, level.width)
                        .zip(desc.address_v.resolve(y, level.height))
                        .map(|(tx, ty)| [tx, ty]);
                    let value = match texel {
                        Some([tx, ty]) => level.texel(tx, ty).unwrap_or(desc.border_color),
                        None => desc.border_color,
                    };
                    let weight = weight_x * weight_y * f64::from(level_weight) / f64::from(steps);
                    taps.push(Tap {
                        level: level_number,
                        step,
                        unaddressed: [x, y],
                        texel,
                        weight: weight as f32,
                        value,
                    });
                }
            }
        }
    }

    let color = combine(&taps, desc.filter.reduction());
    let report = SampleReport {
        computed_lod: footprint.lod,
        anisotropy_ratio: footprint.ratio,
        anisotropic_steps: steps,
        biased_lod,
        clamped_lod,
        magnified,
        texel_filter,
        mip_filter,
        levels: levels
            .iter()
            .filter_map(|&(index, weight)| {
                let level = texture.levels.get(index)?;
                Some(LevelWeight {
                    level: u32::try_from(index).ok()?,
                    width: level.width,
                    height: level.height,
                    weight,
                })
            })
            .collect(),
        taps,
    };
    Ok(SampleResult { color, report })
}

/// Weighted sum (accumulated in f64), or the min/max of the taps that carry weight.
fn combine(taps: &[Tap], reduction: FilterReduction) -> [f32; 4] {
    match reduction {
        FilterReduction::Minimum | FilterReduction::Maximum => {
            let pick = if reduction == FilterReduction::Minimum { f32::min } else { f32::max };
            let mut weighted = taps.iter().filter(|tap| tap.weight > 0.0).map(|tap| tap.value);
            let first = weighted.next().unwrap_or([0.0; 4]);
            weighted.fold(first, |acc, value| std::array::from_fn(|c| pick(acc[c], value[c])))
        }
        FilterReduction::Standard | FilterReduction::Comparison => {
            let mut sum = [0.0f64; 4];
            for tap in taps {
                for (total, channel) in sum.iter_mut().zip(tap.value) {
                    *total += f64::from(tap.weight) * f64::from(channel);
                }
            }
            sum.map(|channel| channel as f32)
        }
    }
}

#[cfg(test)]
mod tests;
