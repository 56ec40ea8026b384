//! Tests of the reference sampler: texel coordinates and filtering, LOD,
//! reductions and robustness.

use super::*;
use crate::d3d12_sampler::AddressMode;
use crate::d3d12_sampler::test_support::{BORDER, RED, assert_color, close, coloured_mips, desc, ramp};

// --- texel coordinates and filtering ---

#[test]
fn bilinear_weights_match_the_lecture_example() {
    // 256 texels, u = 0.126484375: s = 256 u - 0.5 = 31.88, t0 = 31, weight 0.88.
    let [(t0, w0), (t1, w1)] = axis_taps(0.126_484_375, 256, FilterMode::Linear);
    assert_eq!((t0, t1), (31, 32));
    assert!((w1 - 0.88).abs() < 1e-6, "{w1}");
    assert!((w0 - 0.12).abs() < 1e-6, "{w0}");

    let result = sample(
        &ramp(256),
        &desc(Filter::MinMagMipLinear, AddressMode::Clamp),
        [0.126_484_375, 0.5],
        Lod::Explicit(0.0),
        0.0,
    )
    .unwrap();
    // The ramp stores the texel index, so the red channel is 31 * 0.12 + 32 * 0.88.
    assert!(close(result.color[0], 31.88, 1e-4), "{:?}", result.color);
    let report = &result.report;
    assert!(report.magnified);
    assert_eq!(report.texel_filter, FilterMode::Linear);
    let x_weights: Vec<_> =
        report.taps.iter().filter(|tap| tap.unaddressed[1] == 0).map(|t| (t.unaddressed[0], t.weight)).collect();
    assert_eq!(x_weights.len(), 2);
    assert_eq!(x_weights[0].0, 31);
    // v = 0.5 on a 1-texel row is s = 0: row 0 carries all the weight.
    assert!(close(x_weights[0].1, 0.12, 1e-5), "{x_weights:?}");
    assert!(close(x_weights[1].1, 0.88, 1e-5), "{x_weights:?}");
}

#[test]
fn point_uses_floor_of_u_times_n() {
    assert_eq!(axis_taps(0.0, 4, FilterMode::Point)[0].0, 0);
    assert_eq!(axis_taps(0.25, 4, FilterMode::Point)[0].0, 1); // exact integer: the next texel
    assert_eq!(axis_taps(0.2499, 4, FilterMode::Point)[0].0, 0);
    assert_eq!(axis_taps(-0.01, 4, FilterMode::Point)[0].0, -1);
    assert_eq!(axis_taps(1e6, 256, FilterMode::Point)[0].0, 256_000_000);
    assert_eq!(axis_taps(1e30, 256, FilterMode::Point)[0].0, i64::MAX);
    let result =
        sample(&ramp(4), &desc(Filter::MinMagMipPoint, AddressMode::Wrap), [1.3, 0.5], Lod::Explicit(0.0), 0.0)
            .unwrap();
    assert_eq!(result.color, [1.0, 0.0, 0.0, 1.0]); // floor(5.2) = 5 -> wraps to texel 1
    assert_eq!(result.report.taps.len(), 1);
    assert_eq!(result.report.taps[0].texel, Some([1, 0]));
}

#[test]
fn border_taps_return_the_border_colour_and_are_filtered() {
    let texture = Texture2d::new(vec![Level::solid(4, 4, RED).unwrap()]).unwrap();
    let point = desc(Filter::MinMagMipPoint, AddressMode::Border);
    let outside = sample(&texture, &point, [-0.5, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    assert_eq!(outside.color, BORDER);
    assert_eq!(outside.report.taps[0].texel, None);
    let inside = sample(&texture, &point, [0.5, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    assert_eq!(inside.color, RED);

    // Bilinear exactly on the left edge (u = 0): s = -0.5, half border, half texel.
    let linear = desc(Filter::MinMagMipLinear, AddressMode::Border);
    let edge = sample(&texture, &linear, [0.0, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    assert_color(edge.color, std::array::from_fn(|c| 0.5 * BORDER[c] + 0.5 * RED[c]));
    // The same tap under CLAMP never sees the border.
    let clamped =
        sample(&texture, &desc(Filter::MinMagMipLinear, AddressMode::Clamp), [0.0, 0.5], Lod::Explicit(0.0), 0.0)
            .unwrap();
    assert_color(clamped.color, RED);
}

#[test]
fn mirror_once_sample_mirrors_negative_u() {
    let texture = ramp(8);
    let sampler = desc(Filter::MinMagMipLinear, AddressMode::MirrorOnce);
    let negative = sample(&texture, &sampler, [-0.3, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    let positive = sample(&texture, &sampler, [0.3, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    assert_color(negative.color, positive.color);
    let far = sample(&texture, &sampler, [-5.0, 0.5], Lod::Explicit(0.0), 0.0).unwrap();
    assert_color(far.color, [7.0, 0.0, 0.0, 1.0]);
}

#[test]
fn weights_sum_to_one_and_reproduce_a_solid_colour() {
    let texture = Texture2d::new(vec![
        Level::solid(8, 8, RED).unwrap(),
        Level::solid(4, 4, RED).unwrap(),
        Level::solid(2, 2, RED).unwrap(),
    ])
    .unwrap();
    let mut sampler = desc(Filter::Anisotropic, AddressMode::Wrap);
    sampler.max_anisotropy = 16;
    let grads = Lod::Gradients { ddx: [0.9, 0.05], ddy: [0.02, 0.15] };
    let result = sample(&texture, &sampler, [0.37, 0.61], grads, 0.0).unwrap();
    let total: f32 = result.report.taps.iter().map(|tap| tap.weight).sum();
    assert!(close(total, 1.0, 1e-5), "{total}");
    assert_color(result.color, RED);
    assert!(result.report.anisotropic_steps > 1);
}

// --- LOD ---

#[test]
fn isotropic_lod_is_log2_of_the_longer_derivative_in_texels() {
    let texture = coloured_mips(256);
    let sampler = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
    let grads = Lod::Gradients { ddx: [4.0 / 256.0, 0.0], ddy: [0.0, 1.0 / 256.0] };
    let result = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
    assert!(close(result.report.computed_lod, 2.0, 1e-6));
    assert_color(result.color, [2.0, 0.0, 0.0, 1.0]);
    // |dX| is the length of (du/dx W, dv/dx H): (3, 4) texels -> 5.
    let diagonal = Lod::Gradients { ddx: [3.0 / 256.0, 4.0 / 256.0], ddy: [0.0, 0.0] };
    let result = sample(&texture, &sampler, [0.5, 0.5], diagonal, 0.0).unwrap();
    assert!(close(result.report.computed_lod, 5.0f32.log2(), 1e-6));
    // Zero derivatives: LOD -inf, clamped up to MinLOD 0 and magnified.
    let zero = Lod::Gradients { ddx: [0.0; 2], ddy: [0.0; 2] };
    let result = sample(&texture, &sampler, [0.5, 0.5], zero, 0.0).unwrap();
    assert_eq!(result.report.computed_lod, f32::NEG_INFINITY);
    assert_eq!(result.report.clamped_lod, 0.0);
    assert!(result.report.magnified);
}

#[test]
fn biases_add_before_the_clamps() {
    let texture = coloured_mips(16);
    let mut sampler = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
    sampler.mip_lod_bias = 1.0;
    sampler.max_lod = 2.0;
    let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.0), -0.25).unwrap();
    assert!(close(result.report.biased_lod, 1.75, 1e-6));
    assert!(close(result.report.clamped_lod, 1.75, 1e-6));
    let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.0), 0.5).unwrap();
    assert!(close(result.report.biased_lod, 2.5, 1e-6));
    assert_eq!(result.report.clamped_lod, 2.0);
    // A negative bias can push an explicit LOD below MinLOD: clamped to MinLOD.
    sampler.min_lod = 0.5;
    let result = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(0.0), -3.0).unwrap();
    assert_eq!(result.report.clamped_lod, 0.5);
    assert!(!result.report.magnified);
}

#[test]
fn magnification_uses_the_mag_filter_at_and_below_zero() {
    let texture = coloured_mips(16);
    let sampler = SamplerDesc { min_lod: -4.0, ..desc(Filter::MinPointMagLinearMipPoint, AddressMode::Wrap) };
    for (lod, magnified, filter) in
        [(-1.0, true, FilterMode::Linear), (0.0, true, FilterMode::Linear), (0.25, false, FilterMode::Point)]
    {
        let result = sample(&texture, &sampler, [0.3, 0.3], Lod::Explicit(lod), 0.0).unwrap();
        assert_eq!(result.report.magnified, magnified, "lod {lod}");
        assert_eq!(result.report.texel_filter, filter, "lod {lod}");
        assert_eq!(result.report.levels[0].level, 0, "lod {lod}");
    }
}

#[test]
fn mip_point_rounds_and_mip_linear_blends() {
    let texture = coloured_mips(16); // levels 0..=4
    let point = desc(Filter::MinMagMipPoint, AddressMode::Wrap);
    let linear = desc(Filter::MinMagMipLinear, AddressMode::Wrap);
    let levels = |sampler: &SamplerDesc, lod: f32| {
        let result = sample(&texture, sampler, [0.5, 0.5], Lod::Explicit(lod), 0.0).unwrap();
        (result.report.levels.iter().map(|l| (l.level, l.weight)).collect::<Vec<_>>(), result.color[0])
    };
    assert_eq!(levels(&point, 1.4).0, [(1, 1.0)]);
    assert_eq!(levels(&point, 1.5).0, [(2, 1.0)]);
    assert_eq!(levels(&point, 1.6).0, [(2, 1.0)]);
    assert_eq!(levels(&point, 10.0).0, [(4, 1.0)]);
    assert_eq!(levels(&point, f32::INFINITY).0, [(4, 1.0)]);
    let (blend, red) = levels(&linear, 1.25);
    assert_eq!(blend, [(1, 0.75), (2, 0.25)]);
    assert!(close(red, 1.25, 1e-6));
    assert_eq!(levels(&linear, 2.0).0, [(2, 1.0)]);
    assert_eq!(levels(&linear, 3.5).0, [(3, 0.5), (4, 0.5)]);
    assert_eq!(levels(&linear, 4.5).0, [(4, 1.0)]); // past the chain: the last level only
}

#[test]
fn anisotropic_ratio_is_capped_by_max_anisotropy() {
    let texture = coloured_mips(256);
    // 16 texels along x, 1 along y: ratio 16.
    let grads = Lod::Gradients { ddx: [16.0 / 256.0, 0.0], ddy: [0.0, 1.0 / 256.0] };
    let mut sampler = desc(Filter::Anisotropic, AddressMode::Wrap);
    sampler.max_anisotropy = 8;
    let capped = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
    assert_eq!(capped.report.anisotropy_ratio, 8.0);
    assert_eq!(capped.report.anisotropic_steps, 8);
    assert!(close(capped.report.computed_lod, 1.0, 1e-6)); // log2(16 / 8)
    sampler.max_anisotropy = 16;
    let full = sample(&texture, &sampler, [0.5, 0.5], grads, 0.0).unwrap();
    assert_eq!(full.report.anisotropy_ratio, 16.0);
    assert!(close(full.report.computed_lod, 0.0, 1e-6)); // the minor axis: 1 texel
    // The same footprint without ANISOTROPIC is isotropic: LOD from the major axis.
    let trilinear =
        sample(&texture, &desc(Filter::MinMagMipLinear, AddressMode::Wrap), [0.5, 0.5], grads, 0.0).unwrap();
    assert_eq!(trilinear.report.anisotropy_ratio, 1.0);
    assert!(close(trilinear.report.computed_lod, 4.0, 1e-6));
    // SampleLevel ignores derivatives, so ANISOTROPIC degrades to trilinear.
    let explicit = sample(&texture, &sampler, [0.5, 0.5], Lod::Explicit(1.5), 0.0).unwrap();
    assert_eq!(explicit.report.anisotropic_steps, 1);
    assert_eq!(explicit.report.levels.len(), 2);
}

// --- reductions ---

#[test]
fn min_max_reductions_pick_among_weighted_taps_and_comparison_is_refused() {
    let texture = ramp(2); // texels 0 and 1
    let at_middle = |filter| sample(&texture, &desc(filter, AddressMode::Clamp), [0.5, 0.5], Lod::Explicit(0.0), 0.0);
    assert_color(at_middle(Filter::MinMagMipLinear).unwrap().color, [0.5, 0.0, 0.0, 1.0]);
    assert_color(at_middle(Filter::MinimumMinMagMipLinear).unwrap().color, [0.0, 0.0, 0.0, 1.0]);
    assert_color(at_middle(Filter::MaximumMinMagMipLinear).unwrap().color, [1.0, 0.0, 0.0, 1.0]);
    assert!(matches!(at_middle(Filter::ComparisonMinMagMipPoint), Err(SampleError::ComparisonFilter(_))));
}

// --- robustness ---

#[test]
fn bad_inputs_are_errors_not_panics() {
    let texture = coloured_mips(4);
    let sampler = SamplerDesc::default();
    let at = |uv, lod, bias| sample(&texture, &sampler, uv, lod, bias);
    assert!(matches!(at([f32::NAN, 0.0], Lod::Explicit(0.0), 0.0), Err(SampleError::NonFiniteCoordinate(..))));
    assert!(matches!(at([0.0, f32::INFINITY], Lod::Explicit(0.0), 0.0), Err(SampleError::NonFiniteCoordinate(..))));
    assert!(matches!(at([0.0, 0.0], Lod::Explicit(f32::NAN), 0.0), Err(SampleError::NanLod)));
    assert!(matches!(at([0.0, 0.0], Lod::Explicit(0.0), f32::NAN), Err(SampleError::NonFiniteShaderBias(_))));
    let infinite_grads = Lod::Gradients { ddx: [f32::INFINITY, 0.0], ddy: [0.0; 2] };
    assert!(matches!(at([0.0, 0.0], infinite_grads, 0.0), Err(SampleError::NonFiniteGradients { .. })));
    // Huge but finite inputs sample normally.
    assert!(at([1e30, -1e30], Lod::Explicit(f32::INFINITY), 0.0).is_ok());
    assert!(at([1e6, -1e6], Lod::Gradients { ddx: [f32::MAX, f32::MAX], ddy: [f32::MIN, 0.0] }, 0.0).is_ok());
    assert!(at([0.5, 0.5], Lod::Explicit(f32::NEG_INFINITY), 0.0).is_ok());
    let huge_aniso = SamplerDesc { filter: Filter::Anisotropic, ..SamplerDesc::default() };
    let result =
        sample(&texture, &huge_aniso, [0.5, 0.5], Lod::Gradients { ddx: [f32::MAX, 0.0], ddy: [0.0, 0.0] }, 0.0)
            .unwrap();
    assert_eq!(result.report.anisotropic_steps, 16);

    let nan_bias = SamplerDesc { mip_lod_bias: f32::NAN, ..SamplerDesc::default() };
    assert!(matches!(
        sample(&texture, &nan_bias, [0.0, 0.0], Lod::Explicit(0.0), 0.0),
        Err(SampleError::Sampler(SamplerDescError::NotANumber { .. }))
    ));
}

#[test]
fn report_serialises_for_the_cli() {
    let result = sample(&coloured_mips(8), &SamplerDesc::default(), [0.1, 0.2], Lod::Explicit(1.5), 0.0).unwrap();
    let json = serde_json::to_value(&result).unwrap();
    assert_eq!(json["report"]["levels"].as_array().map(Vec::len), Some(2));
    assert_eq!(json["report"]["taps"].as_array().map(Vec::len), Some(8));
    assert!(json["color"].is_array());
}
